vtk_module_add_module(ShadeKit::RenderingTransparency
  CLASSES
    vtkShadeKitSortedTranslucentPass
    vtkShadeKitWeightedTranslucentPass)
