# The GLSL text of the shared formulas, compiled into the library so that shaders embed exactly
# the file that the C++ reference includes.
set(glsl_file "${CMAKE_CURRENT_SOURCE_DIR}/glsl/shadekit_lighting.glsl")
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS "${glsl_file}")
file(READ "${glsl_file}" SHADEKIT_LIGHTING_GLSL)
configure_file(vtkShadeKitLightingFormulasSource.cxx.in
  "${CMAKE_CURRENT_BINARY_DIR}/vtkShadeKitLightingFormulasSource.cxx" @ONLY)

vtk_module_add_module(ShadeKit::Lighting
  CLASSES
    vtkShadeKitLightingEquation
    vtkShadeKitTextureEnvironment
  HEADERS
    vtkShadeKitGLSLMath.h
    vtkShadeKitLight.h
    vtkShadeKitMaterial.h
    vtkShadeKitLightingModel.h
    vtkShadeKitLightingFormulas.h
  SOURCES
    "${CMAKE_CURRENT_BINARY_DIR}/vtkShadeKitLightingFormulasSource.cxx")
vtk_module_install_headers(SUBDIR glsl FILES glsl/shadekit_lighting.glsl)
