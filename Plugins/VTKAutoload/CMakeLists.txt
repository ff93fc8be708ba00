# The VTK_AUTOLOAD_PATH plugin, alone in its folder (VTK tries to load every library there):
#   build/lib/vtk-autoload/libShadeKitAutoload.so, installed as lib/shadekit/vtk-autoload/.
add_library(ShadeKitAutoload MODULE vtkShadeKitAutoloadFactory.cxx)
target_link_libraries(ShadeKitAutoload PRIVATE
  ShadeKit::RenderingEGL ShadeKit::RenderingShading VTK::CommonCore VTK::RenderingOpenGL2)
target_compile_options(ShadeKitAutoload PRIVATE ${SHADEKIT_WARNING_FLAGS})
set(shadekit_autoload_dir "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}/vtk-autoload")
set_target_properties(ShadeKitAutoload PROPERTIES
  LIBRARY_OUTPUT_DIRECTORY "${shadekit_autoload_dir}"
  BUILD_RPATH "$ORIGIN/.."
  INSTALL_RPATH "$ORIGIN/../..")
install(TARGETS ShadeKitAutoload LIBRARY DESTINATION "${CMAKE_INSTALL_LIBDIR}/shadekit/vtk-autoload")
set(SHADEKIT_AUTOLOAD_DIR "${shadekit_autoload_dir}" PARENT_SCOPE)
