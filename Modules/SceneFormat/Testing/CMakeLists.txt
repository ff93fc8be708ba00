shadekit_add_gtest(ShadeKitSceneFormatTests
  SOURCES TestShadeKitSceneParser.cxx
  LIBRARIES ShadeKit::SceneFormat)
