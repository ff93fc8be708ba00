vtk_module_add_module(ShadeKit::SceneFormat
  CLASSES
    vtkShadeKitSceneParser
  HEADERS
    vtkShadeKitSceneDescription.h)
vtk_module_link(ShadeKit::SceneFormat PRIVATE nlohmann_json::nlohmann_json)
# "@cgal/fandisk.off" in a scene: the real data extracted into the build tree (see the top level).
vtk_module_definitions(ShadeKit::SceneFormat PRIVATE SHADEKIT_EXTERNAL_DATA_DIR="${SHADEKIT_EXTERNAL_DATA_DIR}")
