shadekit_add_gtest(ShadeKitIOGeometryTests
  SOURCES TestMeshFileReader.cxx
  LIBRARIES ShadeKit::IOGeometry ShadeKit::IOCore VTK::CommonDataModel VTK::IOXML VTK::IOLegacy VTK::FiltersSources VTK::FiltersTexture)
