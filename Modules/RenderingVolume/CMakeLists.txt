vtk_module_add_module(ShadeKit::RenderingVolume
  CLASSES
    vtkShadeKitVolumeRayCastMapper
  HEADERS
    vtkShadeKitVolumeRayCaster.h
  SOURCES
    vtkShadeKitVolumeRayCaster.cxx)
