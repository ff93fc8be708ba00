# The VTK_AUTOLOAD_PATH plugin, alone in its folder (VTK tries to load every library there):
#   build/lib/vtk-autoload/libShadeKitAutoload.so, installed as lib/shadekit/vtk-autoload/.
add_library(ShadeKitAutoload MODULE vtkShadeKitAutoloadFactory.cxx)
target_link_libraries(ShadeKitAutoload PRIVATE
  ShadeKit::RenderingEGL ShadeKit::RenderingShading VTK::CommonCore VTK::RenderingOpenGL2)
target_compile_options(ShadeKitAutoload PRIVATE ${SHADEKIT_WARNING_FLAGS})
# One RUNPATH for both trees (the build tree takes the install RUNPATH): the libraries are one
# folder up in the build tree, two in an install.
set_target_properties(ShadeKitAutoload PROPERTIES
  LIBRARY_OUTPUT_DIRECTORY "${SHADEKIT_AUTOLOAD_DIR}"
  INSTALL_RPATH "$ORIGIN/..:$ORIGIN/../..")
install(TARGETS ShadeKitAutoload LIBRARY DESTINATION "${CMAKE_INSTALL_LIBDIR}/shadekit/vtk-autoload")
