vtk_module_add_module(ShadeKit::Scene
  CLASSES
    vtkShadeKitScene
    vtkShadeKitSceneRenderer)
