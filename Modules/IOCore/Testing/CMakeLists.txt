shadekit_add_gtest(ShadeKitIOCoreTests
  SOURCES TestInputFile.cxx TestPathPolicy.cxx TestOutputFile.cxx TestOutputWindow.cxx TestAlgorithmErrors.cxx
  LIBRARIES ShadeKit::IOCore VTK::CommonCore VTK::CommonExecutionModel)
