shadekit_add_gtest(ShadeKitIOImageTests
  SOURCES TestOpenImageIOReader.cxx TestOpenImageIOWriter.cxx TestImageErrorMetrics.cxx
  LIBRARIES ShadeKit::IOImage VTK::CommonCore VTK::CommonDataModel PkgConfig::OpenImageIO)
