shadekit_add_gtest(ShadeKitIOGeometryTests
  SOURCES TestMeshFileReader.cxx
  LIBRARIES ShadeKit::IOGeometry VTK::CommonDataModel VTK::IOXML VTK::FiltersSources)
