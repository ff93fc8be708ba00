vtk_module_add_module(ShadeKit::IOGeometry
  CLASSES
    vtkShadeKitMeshFileReader
    vtkShadeKitMeshReader
    vtkShadeKitSTLReader
    vtkShadeKitPLYReader
    vtkShadeKitOBJReader
    vtkShadeKitOFFReader
    vtkShadeKitGLTFReader
    vtkShadeKitLegacyVTKReader
    vtkShadeKitVTPReader
    vtkShadeKitTextScanner
    vtkShadeKitPolygonBuilder
  HEADERS
    vtkShadeKitFileMaterial.h)
# tinygltf's implementation is compiled into this module (vtkShadeKitGLTFReader.cxx) without its
# image and file code, so it needs nlohmann's JSON only.
vtk_module_link(ShadeKit::IOGeometry PRIVATE nlohmann_json::nlohmann_json)
# .vtp: expat for the XML, and VTK's three compressors (zlib, LZ4, LZMA) for compressed arrays.
find_package(EXPAT REQUIRED)
find_package(ZLIB REQUIRED)
find_package(LibLZMA REQUIRED)
pkg_check_modules(LZ4 REQUIRED IMPORTED_TARGET liblz4)
vtk_module_link(ShadeKit::IOGeometry PRIVATE EXPAT::EXPAT ZLIB::ZLIB LibLZMA::LibLZMA PkgConfig::LZ4)
