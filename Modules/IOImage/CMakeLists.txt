vtk_module_add_module(ShadeKit::IOImage
  CLASSES
    vtkShadeKitOpenImageIOReader
    vtkShadeKitOpenImageIOWriter
    vtkShadeKitImageErrorMetrics)
vtk_module_link(ShadeKit::IOImage PRIVATE PkgConfig::OpenImageIO)
