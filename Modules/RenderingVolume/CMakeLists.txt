vtk_module_add_module(ShadeKit::RenderingVolume
  HEADERS
    vtkShadeKitVolumeRayCaster.h
  SOURCES
    vtkShadeKitVolumeRayCaster.cxx)
