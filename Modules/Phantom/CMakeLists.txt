vtk_module_add_module(ShadeKit::Phantom
  CLASSES
    vtkShadeKitSheppLoganPhantom
    vtkShadeKitSheppLoganSource
    vtkShadeKitCheckerboard
    vtkShadeKitShadowReference)
