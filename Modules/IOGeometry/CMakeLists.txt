vtk_module_add_module(ShadeKit::IOGeometry
  CLASSES
    vtkMeshFileReader
    vtkShadeKitMeshReader
    vtkShadeKitSTLReader
    vtkShadeKitPLYReader
    vtkShadeKitOBJReader
    vtkShadeKitOFFReader
    vtkShadeKitGLTFReader
    vtkShadeKitTextScanner
    vtkShadeKitPolygonBuilder
  HEADERS
    vtkShadeKitFileMaterial.h)
# tinygltf's implementation is compiled into this module (vtkShadeKitGLTFReader.cxx) without its
# image and file code, so it needs nlohmann's JSON only.
vtk_module_link(ShadeKit::IOGeometry PRIVATE nlohmann_json::nlohmann_json)
