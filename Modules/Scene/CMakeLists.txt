vtk_module_add_module(ShadeKit::Scene
  CLASSES
    vtkShadeKitScene
    vtkShadeKitSceneRenderer)
# It calls OpenGL itself (core functions from libOpenGL, later ones through GLEW): linked here, not
# found through whatever VTK happens to load.
vtk_module_link(ShadeKit::Scene PRIVATE OpenGL::OpenGL GLEW::GLEW)
