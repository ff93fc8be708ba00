vtk_module_add_module(ShadeKit::IOImage
  CLASSES
    vtkOpenImageIOWriter
    vtkImageErrorMetrics)
vtk_module_link(ShadeKit::IOImage PRIVATE PkgConfig::OpenImageIO)
