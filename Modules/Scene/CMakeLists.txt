vtk_module_add_module(ShadeKit::Scene
  CLASSES
    vtkShadeKitSceneParser
    vtkShadeKitScene
    vtkShadeKitSceneRenderer
  HEADERS
    vtkShadeKitSceneDescription.h)
vtk_module_link(ShadeKit::Scene PRIVATE nlohmann_json::nlohmann_json)
# "@cgal/fandisk.off" in a scene: the real data extracted into the build tree (see the top level).
vtk_module_definitions(ShadeKit::Scene PRIVATE SHADEKIT_EXTERNAL_DATA_DIR="${SHADEKIT_EXTERNAL_DATA_DIR}")
