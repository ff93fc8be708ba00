shadekit_add_gtest(ShadeKitIOImageTests
  SOURCES TestOpenImageIOWriter.cxx TestImageErrorMetrics.cxx
  LIBRARIES ShadeKit::IOImage VTK::CommonCore VTK::CommonDataModel PkgConfig::OpenImageIO)
