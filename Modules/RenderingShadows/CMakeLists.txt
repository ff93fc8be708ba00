vtk_module_add_module(ShadeKit::RenderingShadows
  CLASSES
    vtkShadeKitShadowMapPass)
# It calls OpenGL itself (core functions from libOpenGL, later ones through GLEW).
vtk_module_link(ShadeKit::RenderingShadows PRIVATE OpenGL::OpenGL GLEW::GLEW)
