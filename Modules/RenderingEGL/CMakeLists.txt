vtk_module_add_module(ShadeKit::RenderingEGL
  CLASSES
    vtkShadeKitEGLRenderWindow
    vtkShadeKitEGLObjectFactory)
# EGL for the context, GLEW because VTK 9.1's OpenGL2 loads its entry points with it.
vtk_module_link(ShadeKit::RenderingEGL PRIVATE OpenGL::EGL OpenGL::OpenGL GLEW::GLEW)
