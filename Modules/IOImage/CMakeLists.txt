vtk_module_add_module(ShadeKit::IOImage
  CLASSES
    vtkShadeKitOpenImageIOWriter
    vtkShadeKitImageErrorMetrics)
vtk_module_link(ShadeKit::IOImage PRIVATE PkgConfig::OpenImageIO)
