// The scene parser: every scene of Data/Scenes, the defaults, and each kind of error message.
#include "vtkShadeKitSceneParser.h"

#include <gtest/gtest.h>

#include <dirent.h>

namespace
{
const std::string Scenes = std::string(SHADEKIT_DATA_DIR) + "/Scenes";

// Parses `text` as if it were the file Data/Scenes/test.json.
bool Parse(const std::string& text, vtkShadeKitSceneDescription& scene, std::string& error)
{
  return vtkShadeKitSceneParser::ParseText(text, "test.json", Scenes, scene, error);
}

std::string ErrorOf(const std::string& text)
{
  vtkShadeKitSceneDescription scene;
  std::string error;
  EXPECT_FALSE(Parse(text, scene, error)) << text;
  return error;
}

const char* const Sphere = R"({"source": {"type": "sphere"}})";
} // namespace

TEST(SceneParser, ParsesEverySceneOfTheGallery)
{
  DIR* dir = opendir(Scenes.c_str());
  ASSERT_NE(dir, nullptr);
  int count = 0;
  while (dirent* entry = readdir(dir))
  {
    const std::string name = entry->d_name;
    if (name.size() < 5 || name.compare(name.size() - 5, 5, ".json") != 0 || name.find(".schema.") != std::string::npos)
    {
      continue;
    }
    vtkShadeKitSceneDescription scene;
    std::string error;
    EXPECT_TRUE(vtkShadeKitSceneParser::ParseFile(Scenes + "/" + name, scene, error)) << error;
    EXPECT_FALSE(scene.Objects.empty()) << name;
    ++count;
  }
  closedir(dir);
  EXPECT_GE(count, 5);
}

TEST(SceneParser, FillsOpenGLDefaults)
{
  vtkShadeKitSceneDescription scene;
  std::string error;
  ASSERT_TRUE(Parse(std::string(R"({"objects": [)") + Sphere + "]}", scene, error)) << error;
  EXPECT_EQ(scene.Output.Width, 512);
  EXPECT_EQ(scene.Output.MultiSamples, 0);
  EXPECT_FALSE(scene.View.Given);
  EXPECT_FALSE(scene.LightsGiven);
  EXPECT_EQ(scene.Model.GlobalAmbient[0], 0.2);
  EXPECT_FALSE(scene.Model.LocalViewer);
  EXPECT_STREQ(vtkShadeKitSceneName(scene.Model.Attenuation), "opengl");
  const auto& object = scene.Objects.at(0);
  EXPECT_EQ(object.Surface.Ambient[1], 0.2);
  EXPECT_EQ(object.Surface.Diffuse[2], 0.8);
  EXPECT_EQ(object.Surface.Specular[0], 0.0);
  EXPECT_EQ(object.Surface.Emission[0], 0.0);
  EXPECT_EQ(object.Surface.Shininess, 0.0);
  EXPECT_EQ(object.Surface.Opacity, 1.0);
  EXPECT_STREQ(vtkShadeKitSceneName(object.Shading), "gouraud");
  EXPECT_STREQ(vtkShadeKitSceneName(object.Reflection), "blinn");
  EXPECT_EQ(object.SourceParameters.at("theta_resolution").at(0), 24);
}

TEST(SceneParser, ReadsLightsAsOpenGLDefinesThem)
{
  vtkShadeKitSceneDescription scene;
  std::string error;
  ASSERT_TRUE(Parse(std::string(R"({"lights": [
      {"type": "spot", "position": [1, 2, 3], "direction": [0, 0, -1], "spot_cutoff": 180},
      {"type": "point", "position": [0, 0, 1], "attenuation": [0, 0, 1], "ambient": 0.5}],
    "objects": [)") + Sphere +
                      "]}",
                    scene, error))
    << error;
  ASSERT_EQ(scene.Lights.size(), 2u);
  EXPECT_EQ(scene.Lights[0].SpotCutoff, 180);
  EXPECT_EQ(scene.Lights[0].Diffuse[0], 1.0); // default white
  EXPECT_EQ(scene.Lights[0].Ambient[0], 0.0); // default black
  EXPECT_EQ(scene.Lights[1].Attenuation[2], 1.0);
  EXPECT_EQ(scene.Lights[1].Ambient[2], 0.5); // one number is a grey colour
}

TEST(SceneParser, ReadsThePhysicalMaterial)
{
  vtkShadeKitSceneDescription scene;
  std::string error;
  ASSERT_TRUE(Parse(R"({"objects": [{"source": {"type": "sphere"}, "reflection": "cook-torrance",
    "material": {"fresnel": "schlick", "index_of_refraction": 1.33, "roughness": 0.2, "metallic": 1}}]})",
                    scene, error))
    << error;
  const auto& m = scene.Objects.at(0).Surface;
  EXPECT_STREQ(vtkShadeKitSceneName(scene.Objects.at(0).Reflection), "cook-torrance");
  EXPECT_STREQ(vtkShadeKitSceneName(m.Fresnel), "schlick");
  EXPECT_EQ(m.IndexOfRefraction, 1.33);
  EXPECT_EQ(m.Roughness, 0.2);
  EXPECT_EQ(m.Metallic, 1.0);
  EXPECT_NE(ErrorOf(R"({"objects": [{"source": {"type": "sphere"}, "material": {"roughness": 2}}]})")
              .find("objects[0].material.roughness: must be from 0 to 1"),
            std::string::npos);
  EXPECT_NE(ErrorOf(R"({"objects": [{"source": {"type": "sphere"}, "material": {"index_of_refraction": 0}}]})")
              .find("objects[0].material.index_of_refraction: must be > 0"),
            std::string::npos);
}

TEST(SceneParser, SyntaxErrorGivesLineAndColumn)
{
  const std::string error = ErrorOf("{\n  \"image\": {\"width\": 10,,\n}");
  EXPECT_EQ(error.rfind("test.json:2:", 0), 0u) << error;
  EXPECT_NE(error.find("invalid JSON"), std::string::npos) << error;
}

TEST(SceneParser, UnknownKeyNamesItsPath)
{
  const std::string error = ErrorOf(R"({"objects": [{"source": {"type": "sphere"}, "material": {"shinines": 10}}]})");
  EXPECT_NE(error.find("test.json: objects[0].material.shinines: unknown key"), std::string::npos) << error;
  EXPECT_NE(error.find("shininess"), std::string::npos) << "the message lists the known keys";
  EXPECT_NE(ErrorOf(std::string(R"({"objects": [)") + Sphere + R"(], "lightz": []})").find(": lightz: unknown key"),
            std::string::npos);
}

TEST(SceneParser, WrongTypeNamesItsPath)
{
  EXPECT_NE(ErrorOf(std::string(R"({"lights": [{"type": "point", "position": "up"}], "objects": [)") + Sphere + "]}")
              .find("lights[0].position: expected an array of 3 numbers, got string"),
            std::string::npos);
  EXPECT_NE(ErrorOf(std::string(R"({"image": {"width": 10.5}, "objects": [)") + Sphere + "]}")
              .find("image.width: must be a whole number"),
            std::string::npos);
  EXPECT_NE(ErrorOf(std::string(R"({"camera": {"view_angle": "wide"}, "objects": [)") + Sphere + "]}")
              .find("camera.view_angle: expected a number, got string"),
            std::string::npos);
  EXPECT_NE(ErrorOf(R"({"objects": [{"source": {"type": "sphere"}, "shading": "toon"}]})")
              .find("objects[0].shading: 'toon' is not one of: constant, flat, gouraud, phong, auto"),
            std::string::npos);
  EXPECT_NE(ErrorOf(R"({"objects": {"source": 1}})").find("objects: expected a list"), std::string::npos);
  EXPECT_NE(ErrorOf(R"([1, 2])").find("(top level): expected an object"), std::string::npos);
}

TEST(SceneParser, RejectsValuesOutsideTheirRange)
{
  const std::string spot = R"({"type": "spot", "position": [0,0,1], "direction": [0,0,-1], "spot_cutoff": 120})";
  EXPECT_NE(ErrorOf(R"({"lights": [)" + spot + "], \"objects\": [" + Sphere + "]}")
              .find("lights[0].spot_cutoff: must be from 0 to 90 degrees, or 180"),
            std::string::npos);
  EXPECT_NE(ErrorOf(std::string(R"({"image": {"width": 100000}, "objects": [)") + Sphere + "]}")
              .find("image.width: must be a whole number from 1 to 16384"),
            std::string::npos);
  EXPECT_NE(ErrorOf(R"({"objects": [{"source": {"type": "sphere", "theta_resolution": 100000}}]})")
              .find("objects[0].source.theta_resolution: must be a whole number from 3 to 4096"),
            std::string::npos);
  EXPECT_NE(ErrorOf(R"({"objects": [{"source": {"type": "sphere", "radius": 0}}]})")
              .find("objects[0].source.radius: must be > 0"),
            std::string::npos);
  EXPECT_NE(ErrorOf(R"({"objects": [{"source": {"type": "sphere"}, "material": {"opacity": 2}}]})")
              .find("objects[0].material.opacity: must be from 0 to 1"),
            std::string::npos);
  EXPECT_NE(ErrorOf(R"({"objects": [{"source": {"type": "sphere"}, "transform": {"scale": 0}}]})")
              .find("objects[0].transform.scale: scale factors must not be 0"),
            std::string::npos);
  EXPECT_NE(
    ErrorOf(std::string(R"({"camera": {"position": [0,0,1], "focal_point": [0,0,1]}, "objects": [)") + Sphere + "]}")
      .find("camera.focal_point: must differ from camera.position"),
    std::string::npos);
  EXPECT_NE(ErrorOf(std::string(R"({"camera": {"view_up": [0,0,1]}, "objects": [)") + Sphere + "]}")
              .find("camera.view_up: must not be parallel"),
            std::string::npos);
  EXPECT_NE(ErrorOf(R"({"objects": []})").find("objects: is empty"), std::string::npos);
}

TEST(SceneParser, MeshPathsAreRelativeToTheSceneFile)
{
  vtkShadeKitSceneDescription scene;
  std::string error;
  // ../Meshes leaves the scene's folder: allowed only with allowAnyPath.
  ASSERT_TRUE(vtkShadeKitSceneParser::ParseText(R"({"objects": [{"mesh": "../Meshes/cube.off"}]})", "test.json", Scenes,
                                                scene, error, true))
    << error;
  EXPECT_EQ(scene.Objects.at(0).Mesh, Scenes + "/../Meshes/cube.off");
  EXPECT_EQ(scene.Objects.at(0).Name, "cube.off");
}

TEST(SceneParser, ConfinesMeshesToTheScenesFolderAndItsDataRoots)
{
  const std::string outside = ErrorOf(R"({"objects": [{"mesh": "../Meshes/cube.off"}]})");
  EXPECT_NE(outside.find("test.json: objects[0].mesh: " + Scenes + "/../Meshes/cube.off: refused: it resolves to "),
            std::string::npos)
    << outside;
  EXPECT_NE(outside.find("which is outside the scene's folder (--allow-any-path allows it)"), std::string::npos)
    << outside;
  EXPECT_NE(ErrorOf(R"({"objects": [{"mesh": "/etc/passwd.obj"}]})").find("/etc/passwd.obj"), std::string::npos);
  // A data root the scene names is a folder it may read, but only below it.
  vtkShadeKitSceneDescription scene;
  std::string error;
  ASSERT_TRUE(Parse(R"({"objects": [{"mesh": "@meshes/cube.off"}]})", scene, error)) << error;
  EXPECT_EQ(scene.Objects.at(0).Name, "cube.off");
  EXPECT_NE(ErrorOf(R"({"objects": [{"mesh": "@meshes/../../CMakeLists.txt"}]})").find("refused"), std::string::npos);
  EXPECT_NE(ErrorOf(R"({"objects": [{"mesh": "@meshes"}]})").find("expected @root/file"), std::string::npos);
  EXPECT_NE(ErrorOf(R"({"objects": [{"mesh": "@../x.off"}]})").find("expected @root/file"), std::string::npos);
}

TEST(SceneParser, EveryNumberFitsAFloat)
{
  // 3.5e38 is a double but an infinite float: refused wherever it appears.
  for (const char* text :
       { R"({"image": {"background": 3.5e38}, "objects": [{"source": {"type": "sphere"}}]})",
         R"({"lights": [{"type": "point", "position": [0, 0, 1e300]}], "objects": [{"source": {"type": "sphere"}}]})",
         R"({"objects": [{"source": {"type": "sphere"}, "material": {"index_of_refraction": 1e300}}]})",
         R"({"objects": [{"source": {"type": "sphere", "radius": 1e39}}]})" })
  {
    EXPECT_NE(ErrorOf(text).find("must be within the range of a float"), std::string::npos) << text;
  }
  vtkShadeKitSceneDescription scene;
  std::string error;
  EXPECT_TRUE(Parse(R"({"image": {"background": 3.0e38}, "objects": [{"source": {"type": "sphere"}}]})", scene, error))
    << error;
}

TEST(SceneParser, ImagesHaveARealSizeLimit)
{
  EXPECT_NE(ErrorOf(R"({"image": {"width": 12000, "height": 12000}, "objects": [{"source": {"type": "sphere"}}]})")
              .find("image: 12000x12000 is 144000000 pixels, more than the 67108864 (8192x8192)"),
            std::string::npos);
  EXPECT_NE(ErrorOf(R"({"image": {"width": 16385}, "objects": [{"source": {"type": "sphere"}}]})")
              .find("image.width: must be a whole number from 1 to 16384"),
            std::string::npos);
  vtkShadeKitSceneDescription scene;
  std::string error;
  EXPECT_TRUE(
    Parse(R"({"image": {"width": 16384, "height": 4096}, "objects": [{"source": {"type": "sphere"}}]})", scene, error))
    << error;
}

TEST(SceneParser, MissingMeshNamesTheFile)
{
  const std::string error = ErrorOf(R"({"objects": [{"mesh": "no/such/mesh.obj"}]})");
  EXPECT_NE(error.find("objects[0].mesh: "), std::string::npos) << error;
  EXPECT_NE(error.find("no/such/mesh.obj"), std::string::npos) << error;
  EXPECT_NE(error.find("No such file"), std::string::npos) << error;
  EXPECT_NE(ErrorOf(R"({"objects": [{"mesh": "x.obj", "source": {"type": "cube"}}]})")
              .find("needs exactly one of 'mesh', 'source', 'volume' or 'isosurface'"),
            std::string::npos);
}

TEST(SceneParser, MissingSceneFileIsNamed)
{
  vtkShadeKitSceneDescription scene;
  std::string error;
  EXPECT_FALSE(vtkShadeKitSceneParser::ParseFile("/no/such/scene.json", scene, error));
  EXPECT_EQ(error, "/no/such/scene.json: cannot read the scene file: No such file or directory");
}

TEST(SceneParser, FailureLeavesTheDescriptionUntouched)
{
  vtkShadeKitSceneDescription scene;
  scene.Output.Width = 77;
  std::string error;
  EXPECT_FALSE(Parse(R"({"image": {"width": 300}, "objects": [{"source": {"type": "blob"}}]})", scene, error));
  EXPECT_EQ(scene.Output.Width, 77);
}

TEST(SceneParser, RejectsNegativeAndNonFiniteLightingParameters)
{
  // JSON has no NaN; a number too large for a double reads as infinity, and is rejected too.
  const struct
  {
    std::string Material, Light, Expected;
  } cases[] = {
    { R"({"shininess": -1})", "", "objects[0].material.shininess: must be >= 0" },
    { R"({"diffuse": [0.5, -0.1, 0.5]})", "", "objects[0].material.diffuse" },
    { R"({"specular": 1e400})", "", "test.json: invalid JSON: number overflow parsing '1e400' (not a finite double)" },
    { "{}", R"({"type": "point", "position": [0, 0, 1], "attenuation": [1, -0.1, 0]})", "lights[0].attenuation" },
    { "{}", R"({"type": "spot", "position": [0, 0, 1], "direction": [0, 0, -1], "spot_exponent": -2})",
      "lights[0].spot_exponent" },
    { "{}", R"({"type": "point", "position": [0, -1e400, 1]})", "number overflow parsing '-1e400'" },
    { "{}", R"({"type": "directional", "direction": [0, 0, 0]})", "lights[0].direction" },
  };
  for (const auto& c : cases)
  {
    const std::string light = c.Light.empty() ? "" : R"("lights": [)" + c.Light + "], ";
    const std::string error =
      ErrorOf("{" + light + R"("objects": [{"source": {"type": "sphere"}, "material": )" + c.Material + "}]}");
    EXPECT_NE(error.find(c.Expected), std::string::npos) << "expected '" << c.Expected << "', got: " << error;
  }
}

TEST(SceneParser, ReadsTheNormalsKey)
{
  vtkShadeKitSceneDescription scene;
  std::string error;
  ASSERT_TRUE(Parse(R"({"objects": [{"source": {"type": "sphere"},
    "normals": {"method": "three_vertex", "weighting": "area", "feature_angle": 45}}]})",
                    scene, error))
    << error;
  const auto& n = scene.Objects.at(0).Normal;
  EXPECT_TRUE(n.Given);
  EXPECT_STREQ(vtkShadeKitSceneName(n.Method), "three_vertex");
  EXPECT_STREQ(vtkShadeKitSceneName(n.Weighting), "area");
  EXPECT_EQ(n.FeatureAngle, 45);
  EXPECT_NE(ErrorOf(R"({"objects": [{"source": {"type": "sphere"}, "normals": {"feature_angle": 200}}]})")
              .find("objects[0].normals.feature_angle: must be from 0 to 180 degrees"),
            std::string::npos);
  EXPECT_NE(ErrorOf(R"({"objects": [{"source": {"type": "sphere"}, "normals": {"method": "magic"}}]})")
              .find("objects[0].normals.method: 'magic' is not one of: file, triangle, newell, three_vertex"),
            std::string::npos);
  EXPECT_NE(ErrorOf(R"({"objects": [{"source": {"type": "sphere"}, "normals": {"smooth": true}}]})")
              .find("objects[0].normals.smooth: unknown key"),
            std::string::npos);
  EXPECT_NE(ErrorOf(R"({"objects": [{"mesh": "@cgal/no_such_mesh.off"}]})").find("no_such_mesh.off"),
            std::string::npos);
}

TEST(SceneParser, ReadsRepresentations)
{
  vtkShadeKitSceneDescription scene;
  std::string error;
  ASSERT_TRUE(Parse(R"({"hidden_line_removal": true, "objects": [{"source": {"type": "sphere"},
    "representation": "surface_with_edges", "line_width": 2.5, "point_size": 4, "edge_colour": [0, 0.5, 1]},
    {"source": {"type": "cube"}}]})",
                    scene, error))
    << error;
  using R = vtkShadeKitSceneDescription::Representation;
  EXPECT_TRUE(scene.HiddenLineRemoval);
  const auto& o = scene.Objects.at(0);
  EXPECT_EQ(o.Drawn, R::SurfaceWithEdges);
  EXPECT_EQ(o.LineWidth, 2.5);
  EXPECT_EQ(o.PointSize, 4);
  EXPECT_EQ(o.EdgeColour[2], 1.0);
  // OpenGL's defaults: filled polygons, 1-pixel lines and points.
  EXPECT_EQ(scene.Objects.at(1).Drawn, R::Surface);
  EXPECT_EQ(scene.Objects.at(1).LineWidth, 1.0);
  EXPECT_EQ(scene.Objects.at(1).PointSize, 1.0);
  vtkShadeKitSceneDescription plain;
  ASSERT_TRUE(Parse(R"({"objects": [{"source": {"type": "sphere"}}]})", plain, error)) << error;
  EXPECT_FALSE(plain.HiddenLineRemoval);
  EXPECT_NE(ErrorOf(R"({"objects": [{"source": {"type": "sphere"}, "representation": "edges"}]})")
              .find("objects[0].representation: 'edges' is not one of: surface, wireframe, points, surface_with_edges"),
            std::string::npos);
  EXPECT_NE(ErrorOf(R"({"objects": [{"source": {"type": "sphere"}, "line_width": 0}]})")
              .find("objects[0].line_width: must be in (0, 100] pixels"),
            std::string::npos);
  EXPECT_NE(ErrorOf(R"({"objects": [{"source": {"type": "sphere"}, "point_size": 1000}]})")
              .find("objects[0].point_size: must be in (0, 100] pixels"),
            std::string::npos);
  EXPECT_NE(ErrorOf(R"({"objects": [{"source": {"type": "sphere"}, "edge_colour": [0, -1, 0]}]})")
              .find("objects[0].edge_colour"),
            std::string::npos);
  EXPECT_NE(ErrorOf(R"({"hidden_line_removal": "yes", "objects": [{"source": {"type": "sphere"}}]})")
              .find("hidden_line_removal: expected true or false"),
            std::string::npos);
  EXPECT_NE(ErrorOf(R"({"objects": [{"volume": {"phantom": {}, "opacity": [[0, 1]]}, "representation": "points"}]})")
              .find("objects[0].representation: does not apply to a volume"),
            std::string::npos);
  EXPECT_NE(ErrorOf(R"({"objects": [{"source": {"type": "sphere"}, "culling": "back"}]})").find("objects[0].culling"),
            std::string::npos);
  EXPECT_NE(ErrorOf(R"({"objects": [{"volume": {"phantom": {}, "opacity": [[0, 1]]}, "culling": "none"}]})")
              .find("objects[0].culling: does not apply to a volume"),
            std::string::npos);
}

TEST(SceneParser, EveryChoiceNameReadsBackAsItsValue)
{
  // The tables the parser reads with: each name is one value, and each value has its name.
  const auto roundTrip = [](auto value)
  {
    using Enum = decltype(value);
    const std::string name = vtkShadeKitSceneName(value);
    Enum back{};
    return !name.empty() && vtkShadeKitSceneValue(name, back) && back == value;
  };
  using D = vtkShadeKitSceneDescription;
  for (auto v : { D::Shading::Constant, D::Shading::Flat, D::Shading::Gouraud, D::Shading::Phong, D::Shading::Auto })
  {
    EXPECT_TRUE(roundTrip(v));
  }
  for (auto v : { vtkShadeKitMaterial::Reflection::Lambert, vtkShadeKitMaterial::Reflection::Phong,
                  vtkShadeKitMaterial::Reflection::Blinn, vtkShadeKitMaterial::Reflection::CookTorrance })
  {
    EXPECT_TRUE(roundTrip(v));
  }
  for (auto v : { D::LightType::Directional, D::LightType::Point, D::LightType::Spot, D::LightType::Headlight,
                  D::LightType::Area })
  {
    EXPECT_TRUE(roundTrip(v));
  }
  for (auto v : { D::AreaShape::Rectangle, D::AreaShape::Disc, D::AreaShape::Sphere })
  {
    EXPECT_TRUE(roundTrip(v));
  }
  for (auto v : { D::Renderer::Raster, D::Renderer::RayTrace, D::Renderer::PathTrace, D::Renderer::Radiosity })
  {
    EXPECT_TRUE(roundTrip(v));
  }
  EXPECT_TRUE(roundTrip(D::FormFactorMethod::Hemicube));
  EXPECT_TRUE(roundTrip(D::FormFactorMethod::RayCasting));
  for (auto v :
       { D::NormalMethod::File, D::NormalMethod::Triangle, D::NormalMethod::Newell, D::NormalMethod::ThreeVertex })
  {
    EXPECT_TRUE(roundTrip(v));
  }
  EXPECT_TRUE(roundTrip(D::Interpolation::ScreenSpace));
  EXPECT_TRUE(roundTrip(D::FlatRule::ProvokingVertex));
  EXPECT_TRUE(roundTrip(D::Culling::Auto));
  EXPECT_TRUE(roundTrip(D::Culling::None));
  for (auto v : { D::Representation::Surface, D::Representation::Wireframe, D::Representation::Points,
                  D::Representation::SurfaceWithEdges })
  {
    EXPECT_TRUE(roundTrip(v));
  }
  EXPECT_TRUE(roundTrip(vtkShadeKitMaterial::Fresnel::Schlick));
  EXPECT_TRUE(roundTrip(vtkShadeKitLightingModel::Attenuation::Lecture));
  EXPECT_TRUE(roundTrip(D::NormalWeighting::Uniform));
  D::Shading unknown = D::Shading::Phong;
  EXPECT_FALSE(vtkShadeKitSceneValue("Phong", unknown)) << "names are case-sensitive, as the file format says";
  EXPECT_EQ(unknown, D::Shading::Phong);
}

TEST(SceneParser, ReadsVolumesAndIsosurfaces)
{
  vtkShadeKitSceneDescription scene;
  std::string error;
  ASSERT_TRUE(Parse(R"({"objects": [
      {"volume": {"phantom": {"dimensions": [32, 48, 20], "size": 200, "supersampling": 2},
                  "mode": "isosurface", "iso_value": 0.5, "opacity": [[0, 0], [1, 0.5]],
                  "colour": [[0, 1, 0, 0], [1, 0, 0, 1]], "sample_distance": 0.25, "interpolation": "tricubic",
                  "shade": false, "jitter": true, "shadows": true, "scattering": {"anisotropy": 0.4}}},
      {"isosurface": {"phantom": {}, "labels": [1, 3], "method": "cgal-mesher", "smoothing": 10,
                      "normals": "gradient"}, "shading": "phong"}]})",
                    scene, error))
    << error;
  using D = vtkShadeKitSceneDescription;
  ASSERT_EQ(scene.Objects.size(), 2u);
  const auto& volume = scene.Objects[0];
  EXPECT_EQ(volume.Kind, D::ObjectKind::Volume);
  EXPECT_TRUE(volume.Data.File.empty());
  EXPECT_EQ(volume.Data.PhantomDimensions, (std::array<int, 3>{ { 32, 48, 20 } }));
  EXPECT_EQ(volume.Data.PhantomSize, 200);
  EXPECT_EQ(volume.Data.PhantomSupersampling, 2);
  EXPECT_EQ(volume.VolumeStyle.Mode, D::VolumeMode::Isosurface);
  EXPECT_EQ(volume.VolumeStyle.IsoValue, 0.5);
  ASSERT_EQ(volume.VolumeStyle.Opacity.size(), 2u);
  EXPECT_EQ(volume.VolumeStyle.Opacity[1][1], 0.5);
  ASSERT_EQ(volume.VolumeStyle.Colour.size(), 2u);
  EXPECT_EQ(volume.VolumeStyle.Colour[1][3], 1);
  EXPECT_EQ(volume.VolumeStyle.SampleDistance, 0.25);
  EXPECT_EQ(volume.VolumeStyle.Interpolation, D::VolumeInterpolation::Tricubic);
  EXPECT_FALSE(volume.VolumeStyle.Shade);
  EXPECT_TRUE(volume.VolumeStyle.Jitter);
  EXPECT_TRUE(volume.VolumeStyle.Shadows);
  EXPECT_EQ(volume.VolumeStyle.ScatteringBlend, 0.5); // the blend's default once scattering is given
  EXPECT_EQ(volume.VolumeStyle.Anisotropy, 0.4);
  const auto& surface = scene.Objects[1];
  EXPECT_EQ(surface.Kind, D::ObjectKind::Isosurface);
  EXPECT_EQ(surface.Data.PhantomDimensions, (std::array<int, 3>{ { 64, 64, 64 } }));
  EXPECT_TRUE(surface.Extraction.ByLabel);
  EXPECT_EQ(surface.Extraction.Labels, (std::vector<int>{ 1, 3 }));
  EXPECT_EQ(surface.Extraction.Method, D::IsosurfaceMethod::CGALMesher);
  EXPECT_EQ(surface.Extraction.SmoothingIterations, 10);
  EXPECT_EQ(surface.Extraction.Normals, D::IsosurfaceNormals::Gradient);
  EXPECT_EQ(surface.Shading, D::Shading::Phong);

  ASSERT_TRUE(Parse(R"({"objects": [{"volume": {"phantom": {"dimensions": 40, "slice": -0.25},
                                                 "opacity": [[0, 1]]}}]})",
                    scene, error))
    << error;
  EXPECT_TRUE(scene.Objects[0].Data.PhantomSlice);
  EXPECT_EQ(scene.Objects[0].Data.PhantomSliceZ, -0.25);
  EXPECT_EQ(scene.Objects[0].Data.PhantomDimensions, (std::array<int, 3>{ { 40, 40, 2 } })); // two layers
}

TEST(SceneParser, RejectsBadTransferFunctionsAndGrids)
{
  const auto volumeWith = [](const std::string& keys)
  { return R"({"objects": [{"name": "v", "volume": {"phantom": {}, )" + keys + "}}]}"; };
  EXPECT_NE(ErrorOf(volumeWith(R"("opacity": [])")).find("objects[0].volume.opacity: expected a non-empty list"),
            std::string::npos);
  EXPECT_NE(ErrorOf(volumeWith(R"("colour": [[0, 1, 1, 1]])")).find("objects[0].volume.opacity: missing"),
            std::string::npos);
  EXPECT_NE(
    ErrorOf(volumeWith(R"("opacity": [[1, 0], [0.5, 1]])")).find("objects[0].volume.opacity[1]: scalars must increase"),
    std::string::npos);
  EXPECT_NE(
    ErrorOf(volumeWith(R"("opacity": [[0, 0], [0, 1]])")).find("objects[0].volume.opacity[1]: scalars must increase"),
    std::string::npos);
  EXPECT_NE(
    ErrorOf(volumeWith(R"("opacity": [[0, 1.5]])")).find("objects[0].volume.opacity[0][1]: must be from 0 to 1"),
    std::string::npos);
  EXPECT_NE(ErrorOf(volumeWith(R"("opacity": [[0, 0, 0]])")).find("objects[0].volume.opacity[0]: expected 2 numbers"),
            std::string::npos);
  EXPECT_NE(ErrorOf(volumeWith(R"("opacity": [[0, 1]], "colour": [[0, 1, 2, 1]])"))
              .find("objects[0].volume.colour[0][2]: must be from 0 to 1"),
            std::string::npos);
  EXPECT_NE(ErrorOf(volumeWith(R"("opacity": [[0, 1]], "mode": "isosurface")"))
              .find("objects[0].volume.iso_value: is given exactly when the mode is 'isosurface'"),
            std::string::npos);
  EXPECT_NE(ErrorOf(volumeWith(R"("opacity": [[0, 1]], "iso_value": 1)"))
              .find("objects[0].volume.iso_value: is given exactly when the mode is 'isosurface'"),
            std::string::npos);
  EXPECT_NE(ErrorOf(volumeWith(R"("opacity": [[0, 1]], "sample_distance": -1)"))
              .find("objects[0].volume.sample_distance: must be >= 0"),
            std::string::npos);
  EXPECT_NE(ErrorOf(volumeWith(R"("opacity": [[0, 1]], "opacity_unit_distance": 0)"))
              .find("objects[0].volume.opacity_unit_distance: must be > 0"),
            std::string::npos);
  EXPECT_NE(ErrorOf(R"({"objects": [{"volume": {"phantom": {"dimensions": 1}, "opacity": [[0, 1]]}}]})")
              .find("objects[0].volume.phantom.dimensions: must be a whole number from 2 to 1024"),
            std::string::npos);
  EXPECT_NE(ErrorOf(R"({"objects": [{"volume": {"phantom": {"dimensions": 1024}, "opacity": [[0, 1]]}}]})")
              .find("objects[0].volume.phantom.dimensions: more than 512^3 voxels"),
            std::string::npos);
  EXPECT_NE(ErrorOf(R"({"objects": [{"volume": {"phantom": {"slice": 1.5}, "opacity": [[0, 1]]}}]})")
              .find("objects[0].volume.phantom.slice: must be from -1 to 1"),
            std::string::npos);
  EXPECT_NE(ErrorOf(R"({"objects": [{"volume": {"opacity": [[0, 1]]}}]})").find("needs exactly one of 'file'"),
            std::string::npos);
  EXPECT_NE(ErrorOf(R"({"objects": [{"volume": {"phantom": {}, "opacity": [[0, 1]]}, "shading": "phong"}]})")
              .find("objects[0].shading: does not apply to a volume"),
            std::string::npos);
  EXPECT_NE(ErrorOf(R"({"objects": [{"isosurface": {"phantom": {}}}]})")
              .find("objects[0].isosurface.iso_value: needs exactly one of 'iso_value' or 'labels'"),
            std::string::npos);
  EXPECT_NE(ErrorOf(R"({"objects": [{"isosurface": {"phantom": {}, "labels": []}}]})")
              .find("objects[0].isosurface.labels: expected \"all\" or a non-empty list"),
            std::string::npos);
  EXPECT_NE(ErrorOf(R"({"objects": [{"isosurface": {"phantom": {}, "iso_value": 1, "method": "dual"}}]})")
              .find("objects[0].isosurface.method: 'dual' is not one of"),
            std::string::npos);
  const std::string outside = ErrorOf(R"({"objects": [{"isosurface": {"file": "../outside.nii", "iso_value": 1}}]})");
  EXPECT_NE(outside.find("objects[0].isosurface.file: "), std::string::npos) << outside;
  EXPECT_NE(outside.find("outside.nii: refused"), std::string::npos) << outside;
  EXPECT_NE(ErrorOf(R"({"objects": [{"source": {"type": "sphere"}, "volume": {"phantom": {}}}]})")
              .find("needs exactly one of 'mesh', 'source', 'volume' or 'isosurface'"),
            std::string::npos);
}

TEST(SceneParser, ReadsTexturesAndNormalMaps)
{
  vtkShadeKitSceneDescription scene;
  std::string error;
  ASSERT_TRUE(Parse(R"({"objects": [{"source": {"type": "sphere"}, "material": {"texture": {
    "file": "@textures/uv_grid.png", "mode": "decal", "filter": "anisotropic", "wrap": "mirror",
    "coordinates": "spherical", "colour_space": "linear", "scale": [2, 3]},
    "normal_map": {"file": "@textures/ripples_normal.png", "strength": 0.5, "coordinates": "spherical",
    "scale": [2, 3]}}},
    {"source": {"type": "plane"}, "material": {"texture": "@textures/checkerboard.png"}}]})",
                    scene, error))
    << error;
  using D = vtkShadeKitSceneDescription;
  const auto& t = scene.Objects.at(0).Surface.Map;
  EXPECT_EQ(t.File.substr(t.File.find_last_of('/') + 1), "uv_grid.png");
  EXPECT_EQ(t.Mode, vtkShadeKitTextureEnvironment::Mode::Decal);
  EXPECT_EQ(t.Filter, D::TextureFilter::Anisotropic);
  EXPECT_EQ(t.Wrap, D::TextureWrap::Mirror);
  EXPECT_EQ(t.Coordinates, D::TextureCoordinates::Spherical);
  EXPECT_EQ(t.Space, D::ColourSpace::Linear);
  EXPECT_EQ(t.Scale[1], 3.0);
  EXPECT_EQ(scene.Objects.at(0).Surface.NormalStrength, 0.5);
  EXPECT_EQ(scene.Objects.at(0).Surface.NormalMap.Space, D::ColourSpace::Linear) << "normals are data";
  // A file name alone: OpenGL's GL_MODULATE, trilinear mipmaps, repeat, the mesh's coordinates.
  const auto& plain = scene.Objects.at(1).Surface.Map;
  EXPECT_EQ(plain.Mode, vtkShadeKitTextureEnvironment::Mode::Modulate);
  EXPECT_EQ(plain.Filter, D::TextureFilter::Mipmap);
  EXPECT_EQ(plain.Wrap, D::TextureWrap::Repeat);
  EXPECT_EQ(plain.Coordinates, D::TextureCoordinates::Mesh);
  EXPECT_EQ(plain.Space, D::ColourSpace::File);
  EXPECT_EQ(plain.Scale[0], 1.0);

  EXPECT_NE(ErrorOf(R"({"objects": [{"source": {"type": "plane"}, "material": {"texture": {"mode": "decal"}}}]})")
              .find("objects[0].material.texture.file: missing"),
            std::string::npos);
  EXPECT_NE(ErrorOf(R"({"objects": [{"source": {"type": "plane"}, "material": {"texture": {
    "file": "@textures/uv_grid.png", "filter": "cubic"}}}]})")
              .find("objects[0].material.texture.filter: 'cubic' is not one of: nearest, linear, mipmap, anisotropic"),
            std::string::npos);
  EXPECT_NE(ErrorOf(R"({"objects": [{"source": {"type": "plane"}, "material": {"normal_map": {
    "file": "@textures/ripples_normal.png", "mode": "decal"}}}]})")
              .find("objects[0].material.normal_map.mode: unknown key"),
            std::string::npos);
  EXPECT_NE(ErrorOf(R"({"objects": [{"source": {"type": "plane"}, "material": {
    "texture": "@textures/uv_grid.png", "normal_map": {"file": "@textures/ripples_normal.png", "scale": 2}}}]})")
              .find("objects[0].material.normal_map: must have the texture's 'coordinates' and 'scale'"),
            std::string::npos);
  EXPECT_NE(ErrorOf(R"({"objects": [{"source": {"type": "plane"}, "material": {"normal_map": {
    "file": "@textures/ripples_normal.png", "strength": -1}}}]})")
              .find("objects[0].material.normal_map.strength: must be from 0 to 100"),
            std::string::npos);
  EXPECT_NE(ErrorOf(R"({"objects": [{"source": {"type": "plane"}, "material": {"texture": 7}}]})")
              .find("objects[0].material.texture: expected an image file path or an object, got number"),
            std::string::npos);
}

TEST(SceneParser, ReadsThinShells)
{
  vtkShadeKitSceneDescription scene;
  std::string error;
  ASSERT_TRUE(Parse(R"({"objects": [{"source": {"type": "sphere"}, "material": {"opacity": 0.2,
    "thin_shell": {"edge_opacity": 0.9, "exponent": 3}}}, {"source": {"type": "sphere"},
    "material": {"thin_shell": {}}}, {"source": {"type": "sphere"}}]})",
                    scene, error))
    << error;
  EXPECT_EQ(scene.Objects.at(0).Surface.EdgeOpacity, 0.9);
  EXPECT_EQ(scene.Objects.at(0).Surface.ShellExponent, 3.0);
  EXPECT_EQ(scene.Objects.at(1).Surface.EdgeOpacity, 1.0) << "opaque at the rim by default";
  EXPECT_LT(scene.Objects.at(2).Surface.EdgeOpacity, 0.0) << "none without the key";
  EXPECT_NE(ErrorOf(R"({"objects": [{"source": {"type": "sphere"}, "material": {"thin_shell": {"exponent": 0}}}]})")
              .find("objects[0].material.thin_shell.exponent: must be in (0, 1000]"),
            std::string::npos);
  EXPECT_NE(ErrorOf(R"({"objects": [{"source": {"type": "sphere"}, "material": {"thin_shell": {"edge_opacity": 2}}}]})")
              .find("objects[0].material.thin_shell.edge_opacity: must be from 0 to 1"),
            std::string::npos);
}

TEST(SceneParser, ReadsShadows)
{
  vtkShadeKitSceneDescription scene;
  std::string error;
  ASSERT_TRUE(Parse(std::string(R"({"lights": [
      {"type": "directional", "direction": [0, 0, -1], "shadows": true},
      {"type": "spot", "position": [0, 0, 3], "direction": [0, 0, -1],
       "shadows": {"map_size": 512, "filter": 2.5, "light_size": 0.3}},
      {"type": "point", "position": [0, 0, 3], "shadows": {"on": false, "map_size": 64}},
      {"type": "point", "position": [0, 0, 3]}],
    "objects": [)") + Sphere +
                      "]}",
                    scene, error))
    << error;
  ASSERT_EQ(scene.Lights.size(), 4u);
  EXPECT_TRUE(scene.Lights[0].Shadow.On);
  EXPECT_EQ(scene.Lights[0].Shadow.MapSize, 2048) << "the default";
  EXPECT_EQ(scene.Lights[0].Shadow.Filter, 1.0);
  EXPECT_EQ(scene.Lights[0].Shadow.LightSize, 0.0);
  EXPECT_TRUE(scene.Lights[1].Shadow.On) << "settings mean shadows on";
  EXPECT_EQ(scene.Lights[1].Shadow.MapSize, 512);
  EXPECT_EQ(scene.Lights[1].Shadow.Filter, 2.5);
  EXPECT_EQ(scene.Lights[1].Shadow.LightSize, 0.3);
  EXPECT_FALSE(scene.Lights[2].Shadow.On);
  EXPECT_EQ(scene.Lights[2].Shadow.MapSize, 64);
  EXPECT_FALSE(scene.Lights[3].Shadow.On) << "none without the key";
  const std::string sun = R"({"objects": [{"source": {"type": "sphere"}}], "lights": [{"type": "directional",
    "direction": [0, 0, -1], "shadows": )";
  EXPECT_NE(ErrorOf(sun + R"({"map_size": 1.5}}]})").find("lights[0].shadows.map_size: must be a whole number"),
            std::string::npos);
  EXPECT_NE(ErrorOf(sun + R"({"filter": 65}}]})").find("lights[0].shadows.filter: must be from 0 to 64"),
            std::string::npos);
  EXPECT_NE(ErrorOf(sun + R"("yes"}]})").find("lights[0].shadows: expected an object"), std::string::npos);
}

TEST(SceneParser, ReadsTheRendererAndItsSamples)
{
  using D = vtkShadeKitSceneDescription;
  vtkShadeKitSceneDescription scene;
  std::string error;
  ASSERT_TRUE(Parse(std::string(R"({"objects": [)") + Sphere + "]}", scene, error)) << error;
  EXPECT_EQ(scene.Global.Method, D::Renderer::Raster);
  EXPECT_EQ(scene.Global.SamplesPerPixel, 0) << "the renderer's own default";
  EXPECT_EQ(scene.Global.MaxDepth, 8);
  EXPECT_EQ(scene.Global.Seed, 0u);
  ASSERT_TRUE(Parse(std::string(R"({"renderer": "pathtrace", "samples_per_pixel": 256, "max_depth": 64,
    "seed": 9007199254740992, "objects": [)") +
                      Sphere + "]}",
                    scene, error))
    << error;
  EXPECT_EQ(scene.Global.Method, D::Renderer::PathTrace);
  EXPECT_EQ(scene.Global.SamplesPerPixel, 256);
  EXPECT_EQ(scene.Global.MaxDepth, 64);
  EXPECT_EQ(scene.Global.Seed, 9007199254740992ull) << "2^53, the largest";
  for (const char* name : { "raster", "raytrace", "pathtrace", "radiosity" })
  {
    ASSERT_TRUE(Parse(std::string(R"({"renderer": ")") + name + R"(", "objects": [)" + Sphere + "]}", scene, error))
      << error;
    EXPECT_STREQ(vtkShadeKitSceneName(scene.Global.Method), name);
  }
  ASSERT_TRUE(Parse(std::string(R"({"samples_per_pixel": 1, "max_depth": 1, "seed": 0, "objects": [)") + Sphere + "]}",
                    scene, error))
    << error;
  EXPECT_EQ(scene.Global.SamplesPerPixel, 1);
  EXPECT_EQ(scene.Global.MaxDepth, 1);

  const struct
  {
    std::string Keys, Expected;
  } cases[] = {
    { R"("renderer": "foo")", "test.json: renderer: 'foo' is not one of: raster, raytrace, pathtrace, radiosity" },
    { R"("renderer": 1)", "renderer: expected a string, got number" },
    { R"("samples_per_pixel": 0)", "samples_per_pixel: must be a whole number from 1 to 65536" },
    { R"("samples_per_pixel": 1e9)", "samples_per_pixel: must be a whole number from 1 to 65536" },
    { R"("samples_per_pixel": 65537)", "samples_per_pixel: must be a whole number from 1 to 65536" },
    { R"("samples_per_pixel": 2.5)", "samples_per_pixel: must be a whole number from 1 to 65536" },
    { R"("samples_per_pixel": "many")", "samples_per_pixel: expected a number, got string" },
    { R"("max_depth": 0)", "max_depth: must be a whole number from 1 to 64" },
    { R"("max_depth": 1000)", "max_depth: must be a whole number from 1 to 64" },
    { R"("seed": -1)", "seed: must be a whole number from 0 to 2^53 (9007199254740992)" },
    { R"("seed": 0.5)", "seed: must be a whole number from 0 to 2^53" },
    { R"("seed": 9007199254740993)", "seed: must be a whole number from 0 to 2^53" },
    { R"("seed": 18446744073709551615)", "seed: must be a whole number from 0 to 2^53" },
    { R"("seed": 1e16)", "seed: must be a whole number from 0 to 2^53" },
    { R"("seed": true)", "seed: expected a number, got boolean" },
  };
  for (const auto& c : cases)
  {
    const std::string message = ErrorOf("{" + c.Keys + R"(, "objects": [)" + Sphere + "]}");
    EXPECT_NE(message.find(c.Expected), std::string::npos) << "expected '" << c.Expected << "', got: " << message;
  }
}

TEST(SceneParser, ReadsTheRadiositySolver)
{
  using D = vtkShadeKitSceneDescription;
  vtkShadeKitSceneDescription scene;
  std::string error;
  ASSERT_TRUE(
    Parse(std::string(R"({"renderer": "radiosity", "radiosity": {}, "objects": [)") + Sphere + "]}", scene, error))
    << error;
  const auto& defaults = scene.RadiositySolver;
  EXPECT_EQ(defaults.FormFactors, D::FormFactorMethod::Hemicube);
  EXPECT_EQ(defaults.HemicubeResolution, 128);
  EXPECT_EQ(defaults.Rays, 64);
  EXPECT_EQ(defaults.PatchSize, 0.0) << "automatic";
  EXPECT_EQ(defaults.Subdivision, 0.1);
  EXPECT_EQ(defaults.Convergence, 1.0e-3);
  EXPECT_EQ(defaults.MaxIterations, 100000);
  ASSERT_TRUE(Parse(std::string(R"({"renderer": "radiosity", "radiosity": {"form_factors": "ray_casting",
    "hemicube_resolution": 2048, "rays": 65536, "patch_size": 0.25, "subdivision": 0, "convergence": 0.5,
    "max_iterations": 10000000}, "objects": [)") +
                      Sphere + "]}",
                    scene, error))
    << error;
  const auto& s = scene.RadiositySolver;
  EXPECT_EQ(s.FormFactors, D::FormFactorMethod::RayCasting);
  EXPECT_EQ(s.HemicubeResolution, 2048);
  EXPECT_EQ(s.Rays, 65536);
  EXPECT_EQ(s.PatchSize, 0.25);
  EXPECT_EQ(s.Subdivision, 0.0) << "no adaptive subdivision";
  EXPECT_EQ(s.Convergence, 0.5);
  EXPECT_EQ(s.MaxIterations, 10000000);
  ASSERT_TRUE(Parse(std::string(R"({"radiosity": {"hemicube_resolution": 4, "rays": 1, "subdivision": 1,
    "max_iterations": 1}, "objects": [)") +
                      Sphere + "]}",
                    scene, error))
    << error;
  EXPECT_EQ(scene.RadiositySolver.HemicubeResolution, 4);
  EXPECT_EQ(scene.RadiositySolver.Subdivision, 1.0);

  const struct
  {
    std::string Keys, Expected;
  } cases[] = {
    { R"("form_factors": "monte_carlo")",
      "radiosity.form_factors: 'monte_carlo' is not one of: hemicube, ray_casting" },
    { R"("hemicube_resolution": 127)",
      "radiosity.hemicube_resolution: must be even (each side face is half of the top "
      "face): 127 is odd" },
    { R"("hemicube_resolution": 2)", "radiosity.hemicube_resolution: must be a whole number from 4 to 2048" },
    { R"("hemicube_resolution": 4096)", "radiosity.hemicube_resolution: must be a whole number from 4 to 2048" },
    { R"("hemicube_resolution": 64.5)", "radiosity.hemicube_resolution: must be a whole number from 4 to 2048" },
    { R"("rays": 0)", "radiosity.rays: must be a whole number from 1 to 65536" },
    { R"("rays": 100000)", "radiosity.rays: must be a whole number from 1 to 65536" },
    { R"("patch_size": -0.5)",
      "radiosity.patch_size: must be > 0 (an initial patch's longest edge, in world units), or 0 for automatic" },
    { R"("patch_size": 1e39)", "radiosity.patch_size: must be within the range of a float" },
    { R"("subdivision": -0.1)", "radiosity.subdivision: must be from 0 (no adaptive subdivision) to 1" },
    { R"("subdivision": 1.5)", "radiosity.subdivision: must be from 0 (no adaptive subdivision) to 1" },
    { R"("convergence": 0)", "radiosity.convergence: must be in (0, 1)" },
    { R"("convergence": 1)", "radiosity.convergence: must be in (0, 1)" },
    { R"("max_iterations": 0)", "radiosity.max_iterations: must be a whole number from 1 to 10000000" },
    { R"("max_iterations": 10000001)", "radiosity.max_iterations: must be a whole number from 1 to 10000000" },
    { R"("patches": 10)",
      "radiosity.patches: unknown key (expected one of: form_factors, hemicube_resolution, rays, "
      "patch_size, subdivision, convergence, max_iterations)" },
  };
  for (const auto& c : cases)
  {
    const std::string message = ErrorOf(R"({"radiosity": {)" + c.Keys + R"(}, "objects": [)" + Sphere + "]}");
    EXPECT_NE(message.find(c.Expected), std::string::npos) << "expected '" << c.Expected << "', got: " << message;
  }
  EXPECT_NE(ErrorOf(std::string(R"({"radiosity": true, "objects": [)") + Sphere + "]}")
              .find("radiosity: expected an object, got boolean"),
            std::string::npos);
}

TEST(SceneParser, ReadsAreaLights)
{
  using D = vtkShadeKitSceneDescription;
  vtkShadeKitSceneDescription scene;
  std::string error;
  ASSERT_TRUE(Parse(std::string(R"({"lights": [
      {"type": "area", "position": [0, 2, 0], "direction": [0, -1, 0], "diffuse": 5},
      {"type": "area", "shape": "rectangle", "position": [0, 2, 0], "direction": [0, -1, 0], "size": [2, 0.5],
       "up": [0, 0, 1], "shadows": {"map_size": 512, "light_size": 0.5}},
      {"type": "area", "position": [0, 2, 0], "direction": [0, -1, 0], "size": 3},
      {"type": "area", "shape": "disc", "position": [1, 2, 3], "direction": [0, 0, -1], "size": 0.25},
      {"type": "area", "shape": "sphere", "position": [1, 2, 3], "size": 0.1, "shadows": true}],
    "objects": [)") + Sphere +
                      "]}",
                    scene, error))
    << error;
  ASSERT_EQ(scene.Lights.size(), 5u);
  const auto& plain = scene.Lights[0];
  EXPECT_EQ(plain.Type, D::LightType::Area);
  EXPECT_EQ(plain.Shape, D::AreaShape::Rectangle) << "the default shape";
  EXPECT_EQ(plain.Size, (std::array<double, 2>{ { 1.0, 1.0 } })) << "the default: a unit square";
  EXPECT_EQ(plain.Up, (vtkShadeKitVector{ { 0.0, 0.0, 0.0 } })) << "absent: chosen by the renderer";
  EXPECT_EQ(plain.Position[1], 2.0);
  EXPECT_EQ(plain.Direction[1], -1.0);
  EXPECT_EQ(plain.Diffuse[2], 5.0) << "the radiance, HDR";
  EXPECT_FALSE(plain.Shadow.On);
  const auto& rectangle = scene.Lights[1];
  EXPECT_EQ(rectangle.Size, (std::array<double, 2>{ { 2.0, 0.5 } }));
  EXPECT_EQ(rectangle.Up, (vtkShadeKitVector{ { 0.0, 0.0, 1.0 } }));
  EXPECT_TRUE(rectangle.Shadow.On) << "shadow map settings, as for a point light";
  EXPECT_EQ(rectangle.Shadow.MapSize, 512);
  EXPECT_EQ(rectangle.Shadow.LightSize, 0.5);
  EXPECT_EQ(scene.Lights[2].Size, (std::array<double, 2>{ { 3.0, 3.0 } })) << "one number: a square";
  const auto& disc = scene.Lights[3];
  EXPECT_EQ(disc.Shape, D::AreaShape::Disc);
  EXPECT_EQ(disc.Size[0], 0.25) << "the diameter";
  EXPECT_EQ(disc.Direction[2], -1.0);
  const auto& sphere = scene.Lights[4];
  EXPECT_EQ(sphere.Shape, D::AreaShape::Sphere);
  EXPECT_EQ(sphere.Size[0], 0.1);
  EXPECT_EQ(sphere.Position, (vtkShadeKitVector{ { 1.0, 2.0, 3.0 } }));
  EXPECT_TRUE(sphere.Shadow.On);

  const std::string at = R"("type": "area", "position": [0, 2, 0], "direction": [0, -1, 0])";
  const std::string disc2 = R"("type": "area", "shape": "disc", "position": [0, 2, 0], "direction": [0, -1, 0])";
  const std::string ball = R"("type": "area", "shape": "sphere", "position": [0, 2, 0])";
  const struct
  {
    std::string Light, Expected;
  } cases[] = {
    { R"("type": "area", "direction": [0, -1, 0])", "lights[0].position: missing (an area light needs one)" },
    { R"("type": "area", "position": [0, 2, 0])", "lights[0].direction: missing (an area light needs one)" },
    { R"("type": "area", "shape": "disc", "position": [0, 2, 0])",
      "lights[0].direction: missing (an area light needs one)" },
    { R"("type": "area", "position": [0, 2, 0], "direction": [0, 0, 0])",
      "lights[0].direction: must not be the zero vector" },
    { R"("type": "area", "shape": "sphere", "position": [0, 2, 0], "direction": [0, -1, 0])",
      "lights[0].direction: a sphere light emits in every direction: it has no direction key" },
    { at + R"(, "shape": "square")", "lights[0].shape: 'square' is not one of: rectangle, disc, sphere" },
    { at + R"(, "attenuation": [1, 0, 0])",
      "lights[0].attenuation: an area light has the physical inverse-square falloff: no attenuation key" },
    { at + R"(, "spot_cutoff": 45)", "lights[0].spot_cutoff: unknown key" },
    { at + R"(, "spot_exponent": 2)", "lights[0].spot_exponent: unknown key" },
    { at + R"(, "size": 0)",
      "lights[0].size: must be [width, height] or one number (a square), each > 0 and at most "
      "1e6 world units" },
    { at + R"(, "size": [1, 0])", "lights[0].size[1]: must be [width, height] or one number (a square), each > 0" },
    { at + R"(, "size": [-1, 1])", "lights[0].size[0]: must be [width, height]" },
    { at + R"(, "size": [1e7, 1])", "lights[0].size[0]: must be [width, height]" },
    { at + R"(, "size": [1, 2, 3])", "lights[0].size: must be [width, height] or one number" },
    { at + R"(, "size": "big")", "lights[0].size: must be [width, height] or one number" },
    { at + R"(, "size": [1, "x"])", "lights[0].size[1]: expected a number, got string" },
    { disc2 + R"(, "size": [1, 1])",
      "lights[0].size: a disc's size is one number, its diameter (> 0, at most 1e6 world units), not an array" },
    { disc2 + R"(, "size": 0)", "lights[0].size: a disc's diameter must be > 0 and at most 1e6 world units" },
    { ball + R"(, "size": [1])", "lights[0].size: a sphere's size is one number, its diameter" },
    { ball + R"(, "size": 2e6)", "lights[0].size: a sphere's diameter must be > 0 and at most 1e6 world units" },
    { ball + R"(, "size": -1)", "lights[0].size: a sphere's diameter must be > 0" },
    { disc2 + R"(, "up": [0, 0, 1])",
      "lights[0].up: applies to a rectangle only (a disc or a sphere is the same about its axis)" },
    { ball + R"(, "up": [0, 0, 1])", "lights[0].up: applies to a rectangle only" },
    { at + R"(, "up": [0, 0, 0])", "lights[0].up: must not be the zero vector" },
    { at + R"(, "up": [0, 3, 0])", "lights[0].up: must not be parallel to the light's direction" },
    { at + R"(, "up": [0, 1])", "lights[0].up: expected an array of 3 numbers, got an array of 2" },
    { R"("type": "point", "position": [0, 2, 0], "size": 1)", "lights[0].size: unknown key" },
    { R"("type": "spot", "position": [0, 2, 0], "direction": [0, -1, 0], "shape": "disc")",
      "lights[0].shape: unknown key" },
    { R"("type": "directional", "direction": [0, -1, 0], "up": [0, 0, 1])", "lights[0].up: unknown key" },
    { R"("position": [0, 2, 0])", "lights[0].type: missing (one of: directional, point, spot, headlight, area)" },
    { R"("type": "panel")", "lights[0].type: 'panel' is not one of: directional, point, spot, headlight, area" },
  };
  for (const auto& c : cases)
  {
    const std::string message = ErrorOf(R"({"lights": [{)" + c.Light + R"(}], "objects": [)" + Sphere + "]}");
    EXPECT_NE(message.find(c.Expected), std::string::npos) << "expected '" << c.Expected << "', got: " << message;
  }
}

TEST(SceneParser, ReadsTheGlobalMaterialKeys)
{
  vtkShadeKitSceneDescription scene;
  std::string error;
  ASSERT_TRUE(Parse(R"({"objects": [{"source": {"type": "sphere"}},
    {"source": {"type": "sphere"}, "material": {"reflectivity": 0.25, "transmission": [0.5, 0.6, 0.75],
     "absorption": [0.1, 0, 2.5], "index_of_refraction": 1.33}},
    {"source": {"type": "sphere"}, "material": {"reflectivity": [0.35, 1, 0], "transmission": [0.65, 0, 1],
     "absorption": 0.5}}]})",
                    scene, error))
    << error;
  const auto& none = scene.Objects.at(0).Surface;
  EXPECT_EQ(none.Reflectivity, (vtkShadeKitColor{ { 0.0, 0.0, 0.0 } }));
  EXPECT_EQ(none.Transmission, (vtkShadeKitColor{ { 0.0, 0.0, 0.0 } }));
  EXPECT_EQ(none.Absorption, (vtkShadeKitColor{ { 0.0, 0.0, 0.0 } }));
  EXPECT_EQ(none.IndexOfRefraction, 1.5);
  EXPECT_TRUE(none.Given.empty());
  const auto& glass = scene.Objects.at(1).Surface;
  EXPECT_EQ(glass.Reflectivity, (vtkShadeKitColor{ { 0.25, 0.25, 0.25 } })) << "one number: every channel";
  EXPECT_EQ(glass.Transmission, (vtkShadeKitColor{ { 0.5, 0.6, 0.75 } }));
  EXPECT_EQ(glass.Absorption, (vtkShadeKitColor{ { 0.1, 0.0, 2.5 } }));
  EXPECT_EQ(glass.IndexOfRefraction, 1.33);
  for (const char* key : { "reflectivity", "transmission", "absorption", "index_of_refraction" })
  {
    EXPECT_EQ(glass.Given.count(key), 1u) << key;
  }
  const auto& full = scene.Objects.at(2).Surface;
  EXPECT_EQ(full.Reflectivity[0] + full.Transmission[0], 1.0) << "0.35 + 0.65: at most 1, as the decimals say";
  EXPECT_EQ(full.Absorption, (vtkShadeKitColor{ { 0.5, 0.5, 0.5 } }));

  const struct
  {
    std::string Material, Expected;
  } cases[] = {
    { R"({"reflectivity": 1.5})", "objects[0].material.reflectivity: each component must be from 0 to 1" },
    { R"({"reflectivity": [0, -0.5, 0]})", "objects[0].material.reflectivity: each component must be from 0 to 1" },
    { R"({"reflectivity": [0.5, 0.5]})",
      "objects[0].material.reflectivity: expected an array of 3 numbers (or one number), got an array of 2" },
    { R"({"reflectivity": "mirror"})", "objects[0].material.reflectivity: expected an array of 3 numbers" },
    { R"({"transmission": 2})", "objects[0].material.transmission: each component must be from 0 to 1" },
    { R"({"transmission": [0, 0, -1]})", "objects[0].material.transmission: each component must be from 0 to 1" },
    { R"({"reflectivity": 0.5, "transmission": [0.5, 0.75, 0.5]})",
      "objects[0].material.transmission: reflectivity + transmission must be at most 1 in each channel, but the "
      "green one is 0.5 + 0.75" },
    { R"({"reflectivity": [0, 0, 0.9], "transmission": 0.2})",
      "objects[0].material.transmission: reflectivity + transmission must be at most 1 in each channel, but the "
      "blue one is 0.9 + 0.2" },
    { R"({"absorption": -1})",
      "objects[0].material.absorption: each component must be >= 0 (Beer's law coefficient, per world unit)" },
    { R"({"absorption": [0, 1, -0.1]})", "objects[0].material.absorption: each component must be >= 0" },
    { R"({"absorption": 1e39})", "objects[0].material.absorption: must be within the range of a float" },
    { R"({"absorption": 1e400})", "invalid JSON: number overflow parsing '1e400'" },
    { R"({"index_of_refraction": 0})", "objects[0].material.index_of_refraction: must be > 0" },
    { R"({"index_of_refraction": -1.5})", "objects[0].material.index_of_refraction: must be > 0" },
    { R"({"index_of_refraction": "nan"})", "objects[0].material.index_of_refraction: expected a number, got string" },
    { R"({"transmision": 0.5})", "objects[0].material.transmision: unknown key" },
    { R"({"ior": 0})", "objects[0].material.ior: must be > 0" },
    { R"({"ior": 1.33, "index_of_refraction": 1.5})",
      "objects[0].material.ior: is another name of index_of_refraction: give one of the two" },
  };
  for (const auto& c : cases)
  {
    const std::string message =
      ErrorOf(R"({"objects": [{"source": {"type": "sphere"}, "material": )" + c.Material + "}]}");
    EXPECT_NE(message.find(c.Expected), std::string::npos) << "expected '" << c.Expected << "', got: " << message;
  }
  // A volume has no surface to mirror or refract at.
  for (const char* key : { "reflectivity", "transmission", "absorption" })
  {
    const std::string message = ErrorOf(std::string(R"({"objects": [{"volume": {"phantom": {}, "opacity": [[0, 1]]},
      "material": {")") + key + R"(": 0.5}}]})");
    EXPECT_NE(message.find(std::string("objects[0].material.") + key + ": does not apply to a volume"),
              std::string::npos)
      << message;
  }
  // `ior` is the same number as index_of_refraction, given as that.
  ASSERT_TRUE(Parse(R"({"objects": [{"source": {"type": "sphere"}, "material": {"ior": 2.4}}]})", scene, error))
    << error;
  EXPECT_EQ(scene.Objects.at(0).Surface.IndexOfRefraction, 2.4);
  EXPECT_EQ(scene.Objects.at(0).Surface.Given.count("index_of_refraction"), 1u);
  // The index of refraction keeps its old bound (> 0, finite, within a float): the hostile corpus
  // renders 3e38 (Fresnel tends to 1 without overflowing).
  EXPECT_TRUE(
    Parse(R"({"objects": [{"source": {"type": "sphere"}, "material": {"index_of_refraction": 3e38}}]})", scene, error))
    << error;
}
