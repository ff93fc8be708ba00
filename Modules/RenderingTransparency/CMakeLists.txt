vtk_module_add_module(ShadeKit::RenderingTransparency
  CLASSES
    vtkShadeKitSortedTranslucentPass
    vtkShadeKitWeightedTranslucentPass
    vtkShadeKitTransparencyPredictor)
# It calls OpenGL itself (core functions from libOpenGL, later ones through GLEW): linked here, not
# found through whatever VTK happens to load.
vtk_module_link(ShadeKit::RenderingTransparency PRIVATE OpenGL::OpenGL GLEW::GLEW)
