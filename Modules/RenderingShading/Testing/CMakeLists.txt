shadekit_add_gtest(ShadeKitRenderingShadingTests
  SOURCES TestShaderFeatures.cxx TestShaderBuilder.cxx TestShadingPredictor.cxx TestProvokingMesh.cxx
    TestClosedSurface.cxx
  LIBRARIES ShadeKit::RenderingShading VTK::FiltersSources VTK::FiltersCore)

# Every variant compiled by the OpenGL driver (headless EGL) and evaluated against the double
# reference of ShadeKit::Lighting.
shadekit_add_gtest(ShadeKitRenderingShadingGPUTests
  SOURCES TestShaderVariantsOnGPU.cxx
  LIBRARIES ShadeKit::RenderingShading ShadeKit::RenderingEGL VTK::RenderingOpenGL2
    OpenGL::OpenGL GLEW::GLEW
  AUTOINIT ShadeKit::RenderingEGL VTK::RenderingOpenGL2)

# The mapper in a VTK pipeline: its pixels against the lighting core at the exact surface point.
shadekit_add_gtest(ShadeKitShadingMapperTests
  SOURCES TestShadingPolyDataMapper.cxx TestVTKAdapter.cxx TestRepresentations.cxx TestTextures.cxx
    TestClosedSurfaceCulling.cxx
  LIBRARIES ShadeKit::RenderingShading ShadeKit::RenderingEGL VTK::RenderingOpenGL2
    VTK::FiltersSources VTK::FiltersCore VTK::RenderingCore
  AUTOINIT ShadeKit::RenderingEGL VTK::RenderingOpenGL2)

# The OpenGL fixed-function pipeline itself (Mesa, compatibility profile) as the reference.
shadekit_add_gtest(ShadeKitFixedFunctionTests
  SOURCES TestFixedFunctionEquivalence.cxx
  LIBRARIES ShadeKit::RenderingShading ShadeKit::RenderingEGL VTK::RenderingOpenGL2
    VTK::FiltersSources VTK::FiltersCore VTK::FiltersTexture VTK::RenderingCore OpenGL::OpenGL OpenGL::EGL
    GLEW::GLEW
  AUTOINIT ShadeKit::RenderingEGL VTK::RenderingOpenGL2)

# Every shading, reflection and light type against the core on the mesh itself (what each
# model defines at each pixel), flat's rules, screen-space interpolation, point scalars.
shadekit_add_gtest(ShadeKitShadingAccuracyTests
  SOURCES TestShadingAccuracy.cxx
  LIBRARIES ShadeKit::RenderingShading ShadeKit::Geometry ShadeKit::RenderingEGL VTK::RenderingOpenGL2
    VTK::FiltersSources VTK::FiltersCore VTK::RenderingCore
  AUTOINIT ShadeKit::RenderingEGL VTK::RenderingOpenGL2)
