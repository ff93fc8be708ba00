vtk_module_add_module(ShadeKit::IOImage
  CLASSES
    vtkShadeKitOpenImageIOReader
    vtkShadeKitOpenImageIOWriter
    vtkShadeKitImageErrorMetrics
  SOURCES
    vtkShadeKitImageBackend.cxx
  PRIVATE_HEADERS
    vtkShadeKitImageBackend.h)
vtk_module_link(ShadeKit::IOImage PRIVATE ${CMAKE_DL_LIBS})

# OpenImageIO itself is linked only by the backend, a plugin loaded on the first image read or
# written (vtkShadeKitImageBackend.h says why), built and installed beside the module's library.
add_library(ShadeKitOpenImageIO MODULE OpenImageIO/vtkShadeKitOpenImageIOBackend.cxx)
target_include_directories(ShadeKitOpenImageIO PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(ShadeKitOpenImageIO PRIVATE PkgConfig::OpenImageIO)
target_compile_options(ShadeKitOpenImageIO PRIVATE ${SHADEKIT_WARNING_FLAGS})
set_target_properties(ShadeKitOpenImageIO PROPERTIES
  LIBRARY_OUTPUT_DIRECTORY "${CMAKE_LIBRARY_OUTPUT_DIRECTORY}"
  CXX_VISIBILITY_PRESET hidden)
add_dependencies(IOImage ShadeKitOpenImageIO)
install(TARGETS ShadeKitOpenImageIO LIBRARY DESTINATION "${CMAKE_INSTALL_LIBDIR}" COMPONENT runtime)
