shadekit_add_gtest(ShadeKitSceneTests
  SOURCES TestShadeKitScene.cxx TestShadingExtremes.cxx
  LIBRARIES ShadeKit::Scene ShadeKit::SceneFormat ShadeKit::RenderingEGL VTK::RenderingCore VTK::RenderingOpenGL2
    VTK::CommonDataModel
  AUTOINIT ShadeKit::RenderingEGL VTK::RenderingOpenGL2)
