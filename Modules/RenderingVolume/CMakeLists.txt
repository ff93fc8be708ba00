vtk_module_add_module(ShadeKit::RenderingVolume
  CLASSES
    vtkShadeKitVolumeRayCastMapper
  HEADERS
    vtkShadeKitVolumeRayCaster.h
    vtkShadeKitVolumeSampling.h
  SOURCES
    vtkShadeKitVolumeRayCaster.cxx
    vtkShadeKitVolumeSampling.cxx)
# It calls OpenGL itself (core functions from libOpenGL, later ones through GLEW): linked here, not
# found through whatever VTK happens to load.
vtk_module_link(ShadeKit::RenderingVolume PRIVATE OpenGL::OpenGL GLEW::GLEW)
