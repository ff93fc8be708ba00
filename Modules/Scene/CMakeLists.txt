vtk_module_add_module(ShadeKit::Scene
  CLASSES
    vtkShadeKitSceneParser
    vtkShadeKitScene
    vtkShadeKitSceneRenderer
  HEADERS
    vtkShadeKitSceneDescription.h)
vtk_module_link(ShadeKit::Scene PRIVATE nlohmann_json::nlohmann_json)
