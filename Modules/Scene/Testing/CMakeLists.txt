shadekit_add_gtest(ShadeKitSceneTests
  SOURCES TestShadeKitSceneParser.cxx TestShadeKitScene.cxx TestShadingExtremes.cxx
  LIBRARIES ShadeKit::Scene ShadeKit::RenderingEGL VTK::RenderingCore VTK::RenderingOpenGL2
    VTK::CommonDataModel
  AUTOINIT ShadeKit::RenderingEGL VTK::RenderingOpenGL2)
