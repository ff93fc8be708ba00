shadekit_add_gtest(ShadeKitSceneTests
  SOURCES TestShadeKitScene.cxx TestShadingExtremes.cxx
  LIBRARIES ShadeKit::Scene ShadeKit::SceneFormat ShadeKit::RenderingShading ShadeKit::RenderingEGL VTK::RenderingCore
    VTK::RenderingOpenGL2 VTK::CommonDataModel
  AUTOINIT ShadeKit::RenderingEGL VTK::RenderingOpenGL2)

# Texture filtering against the analytic, area-averaged checkerboard; the screen-space anomaly.
shadekit_add_gtest(ShadeKitTextureFilteringTests
  SOURCES TestTextureFiltering.cxx
  LIBRARIES ShadeKit::Scene ShadeKit::SceneFormat ShadeKit::Phantom ShadeKit::IOImage ShadeKit::RenderingEGL
    PkgConfig::OpenImageIO
    VTK::RenderingCore
    VTK::RenderingOpenGL2 VTK::CommonDataModel
  AUTOINIT ShadeKit::RenderingEGL VTK::RenderingOpenGL2)

# The transparency methods against the linear blend computed on the CPU, 2 to 16 layers.
shadekit_add_gtest(ShadeKitTransparencyMethodTests
  SOURCES TestTransparencyMethods.cxx
  LIBRARIES ShadeKit::Scene ShadeKit::SceneFormat ShadeKit::RenderingEGL VTK::RenderingCore VTK::RenderingOpenGL2
    VTK::CommonDataModel
  AUTOINIT ShadeKit::RenderingEGL VTK::RenderingOpenGL2)

# The CPU renderers through scene files: Whitted without global effects against the raster Phong
# image, shadows only where asked, the path tracer's interreflection.
shadekit_add_gtest(ShadeKitRayTracedSceneTests
  SOURCES TestRayTracedScenes.cxx
  LIBRARIES ShadeKit::Scene ShadeKit::SceneFormat ShadeKit::RenderingRayTraced ShadeKit::RenderingEGL
    VTK::RenderingCore VTK::RenderingOpenGL2 VTK::CommonDataModel
  AUTOINIT ShadeKit::RenderingEGL VTK::RenderingOpenGL2)
