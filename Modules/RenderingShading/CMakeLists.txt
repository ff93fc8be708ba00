# Every chunk of glsl/ is compiled into the library as text (vtkShadeKitShaderChunks), so that the
# shaders a scene gets are built from exactly these files.
file(GLOB shadekit_chunk_files CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/glsl/*.glsl")
set(SHADEKIT_CHUNK_ENTRIES "")
foreach (chunk_file IN LISTS shadekit_chunk_files)
  get_filename_component(chunk_name "${chunk_file}" NAME_WE)
  file(READ "${chunk_file}" chunk_text)
  string(APPEND SHADEKIT_CHUNK_ENTRIES
    "    { \"${chunk_name}\", R\"shadekit_chunk(${chunk_text})shadekit_chunk\" },\n")
endforeach ()
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${shadekit_chunk_files})
configure_file(vtkShadeKitShaderChunks.cxx.in "${CMAKE_CURRENT_BINARY_DIR}/vtkShadeKitShaderChunks.cxx" @ONLY)

vtk_module_add_module(ShadeKit::RenderingShading
  CLASSES
    vtkShadeKitShaderFeatures
    vtkShadeKitShaderBuilder
    vtkShadeKitShadingPredictor
    vtkShadeKitVTKAdapter
    vtkShadeKitPolyDataMapper
    vtkShadeKitShadingObjectFactory
    vtkShadeKitShadowingPass
    vtkShadeKitMipmapTexture
    vtkShadeKitProvokingMesh
    vtkShadeKitClosedSurface
  HEADERS
    vtkShadeKitShaderChunks.h
  SOURCES
    "${CMAKE_CURRENT_BINARY_DIR}/vtkShadeKitShaderChunks.cxx")
# The mipmap texture calls OpenGL itself (core functions from libOpenGL, later ones through GLEW).
vtk_module_link(ShadeKit::RenderingShading PRIVATE OpenGL::OpenGL GLEW::GLEW)
