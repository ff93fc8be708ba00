// vtkShadeKitScene and vtkShadeKitSceneRenderer: the VTK objects a scene builds, and its pixels.
#include "vtkShadeKitPolyDataMapper.h"
#include "vtkShadeKitScene.h"
#include "vtkShadeKitSceneParser.h"
#include "vtkShadeKitSceneRenderer.h"

#include "vtkActor.h"
#include "vtkActorCollection.h"
#include "vtkCamera.h"
#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkLight.h"
#include "vtkLightCollection.h"
#include "vtkMapper.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkProperty.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkVolumeCollection.h"

#include <gtest/gtest.h>

#include <fstream>
#include <iostream>
#include <unistd.h>

namespace
{
const std::string Scenes = std::string(SHADEKIT_DATA_DIR) + "/Scenes";

bool Load(vtkShadeKitScene* scene, const std::string& text, bool allowAnyPath = false)
{
  vtkShadeKitSceneDescription description;
  std::string error;
  if (!vtkShadeKitSceneParser::ParseText(text, "test.json", Scenes, description, error, allowAnyPath))
  {
    ADD_FAILURE() << error;
    return false;
  }
  scene->SetDescription(description);
  return true;
}

std::array<double, 4> Pixel(vtkImageData* image, int x, int y)
{
  vtkDataArray* rgba = image->GetPointData()->GetScalars();
  const vtkIdType i = static_cast<vtkIdType>(y) * image->GetDimensions()[0] + x;
  return { { rgba->GetComponent(i, 0), rgba->GetComponent(i, 1), rgba->GetComponent(i, 2), rgba->GetComponent(i, 3) } };
}
} // namespace

TEST(ShadeKitScene, BuildsActorsLightsAndCamera)
{
  vtkNew<vtkShadeKitScene> scene;
  ASSERT_TRUE(scene->LoadFile(Scenes + "/point_and_spot.json")) << scene->GetErrorMessage();
  vtkNew<vtkRenderer> renderer;
  ASSERT_TRUE(scene->Populate(renderer)) << scene->GetErrorMessage();
  EXPECT_EQ(renderer->GetActors()->GetNumberOfItems(), 2);
  ASSERT_EQ(renderer->GetLights()->GetNumberOfItems(), 2);
  vtkLight* spot = vtkLight::SafeDownCast(renderer->GetLights()->GetItemAsObject(1));
  EXPECT_TRUE(spot->GetPositional());
  EXPECT_DOUBLE_EQ(spot->GetConeAngle(), 25);
  EXPECT_DOUBLE_EQ(spot->GetExponent(), 8);
  vtkLight* point = vtkLight::SafeDownCast(renderer->GetLights()->GetItemAsObject(0));
  EXPECT_DOUBLE_EQ(point->GetAttenuationValues()[1], 0.2);
  EXPECT_DOUBLE_EQ(point->GetConeAngle(), 180);
  double position[3];
  renderer->GetActiveCamera()->GetPosition(position);
  EXPECT_DOUBLE_EQ(position[1], -3.5);
  double range[2];
  renderer->GetActiveCamera()->GetClippingRange(range);
  EXPECT_DOUBLE_EQ(range[0], 0.5);
  EXPECT_DOUBLE_EQ(range[1], 20);
  vtkActor* box = vtkActor::SafeDownCast(renderer->GetActors()->GetItemAsObject(1));
  EXPECT_EQ(box->GetProperty()->GetInterpolation(), VTK_FLAT);
  EXPECT_DOUBLE_EQ(box->GetProperty()->GetSpecularPower(), 60);
}

TEST(ShadeKitScene, CullingReachesTheMapper)
{
  vtkNew<vtkShadeKitScene> scene;
  ASSERT_TRUE(Load(scene, R"({"objects": [{"source": {"type": "sphere"}},
                                         {"source": {"type": "sphere"}, "culling": "none"}]})"));
  vtkNew<vtkRenderer> renderer;
  ASSERT_TRUE(scene->Populate(renderer)) << scene->GetErrorMessage();
  ASSERT_EQ(renderer->GetActors()->GetNumberOfItems(), 2);
  const auto culls = [&](int i)
  {
    auto* actor = vtkActor::SafeDownCast(renderer->GetActors()->GetItemAsObject(i));
    auto* mapper = vtkShadeKitPolyDataMapper::SafeDownCast(actor->GetMapper());
    EXPECT_NE(mapper, nullptr);
    return mapper && mapper->GetClosedSurfaceCulling();
  };
  EXPECT_TRUE(culls(0)) << "auto, the default";
  EXPECT_FALSE(culls(1));
}

TEST(ShadeKitScene, DirectionalLightShinesAlongItsDirection)
{
  vtkNew<vtkShadeKitScene> scene;
  ASSERT_TRUE(Load(scene, R"({"lights": [{"type": "directional", "direction": [0, -1, 0]}],
                              "objects": [{"source": {"type": "cube"}}]})"));
  vtkNew<vtkRenderer> renderer;
  ASSERT_TRUE(scene->Populate(renderer));
  vtkLight* light = vtkLight::SafeDownCast(renderer->GetLights()->GetItemAsObject(0));
  EXPECT_FALSE(light->GetPositional());
  double p[3], f[3];
  light->GetPosition(p);
  light->GetFocalPoint(f);
  EXPECT_DOUBLE_EQ(f[1] - p[1], -1.0); // VTK lights point from position to focal point
}

TEST(ShadeKitScene, WithoutLightsHasOneHeadlight)
{
  vtkNew<vtkShadeKitScene> scene;
  ASSERT_TRUE(Load(scene, R"({"objects": [{"source": {"type": "cube"}}]})"));
  vtkNew<vtkRenderer> renderer;
  ASSERT_TRUE(scene->Populate(renderer));
  ASSERT_EQ(renderer->GetLights()->GetNumberOfItems(), 1);
  EXPECT_TRUE(vtkLight::SafeDownCast(renderer->GetLights()->GetItemAsObject(0))->LightTypeIsHeadlight());
  EXPECT_FALSE(renderer->GetAutomaticLightCreation());
}

TEST(ShadeKitScene, MtlMaterialFillsWhatTheSceneLeavesOut)
{
  vtkNew<vtkShadeKitScene> scene;
  ASSERT_TRUE(Load(scene, R"({"objects": [{"mesh": "@meshes/icosphere.obj",
                                           "material": {"diffuse": [0, 0, 1]}}]})"));
  vtkNew<vtkRenderer> renderer;
  ASSERT_TRUE(scene->Populate(renderer)) << scene->GetErrorMessage();
  vtkProperty* property = vtkActor::SafeDownCast(renderer->GetActors()->GetItemAsObject(0))->GetProperty();
  EXPECT_DOUBLE_EQ(property->GetDiffuseColor()[2], 1.0);  // the scene's
  EXPECT_DOUBLE_EQ(property->GetAmbientColor()[0], 0.19); // the .mtl's Ka
  EXPECT_DOUBLE_EQ(property->GetSpecularPower(), 12.8);   // the .mtl's Ns
}

TEST(ShadeKitScene, UnreadableMeshAddsNothing)
{
  const std::string path = std::string(SHADEKIT_TEST_TEMP_DIR) + "/" + std::to_string(getpid()) + "-broken.off";
  std::ofstream(path) << "OFF\n3 1 0\n0 0 0\n";
  vtkNew<vtkShadeKitScene> scene;
  ASSERT_TRUE(Load(scene, R"({"objects": [{"source": {"type": "cube"}}, {"mesh": ")" + path + R"("}]})", true));
  vtkNew<vtkRenderer> renderer;
  EXPECT_FALSE(scene->Populate(renderer));
  EXPECT_NE(scene->GetErrorMessage().find(path), std::string::npos) << scene->GetErrorMessage();
  EXPECT_EQ(renderer->GetActors()->GetNumberOfItems(), 0);
}

TEST(ShadeKitSceneRenderer, RendersTheSceneBackgroundAndObjects)
{
  vtkNew<vtkShadeKitScene> scene;
  ASSERT_TRUE(Load(scene, R"({"image": {"width": 40, "height": 30, "background": [0, 0.5, 1]},
    "camera": {"position": [0, 0, 5], "focal_point": [0, 0, 0]},
    "objects": [{"source": {"type": "sphere"}, "shading": "constant",
                 "material": {"ambient": 0, "diffuse": [1, 0, 0]}}]})"));
  vtkNew<vtkShadeKitSceneRenderer> renderer;
  ASSERT_TRUE(renderer->Render(scene)) << renderer->GetErrorMessage();
  vtkImageData* image = renderer->GetImage();
  ASSERT_NE(image, nullptr);
  EXPECT_EQ(image->GetDimensions()[0], 40);
  EXPECT_EQ(image->GetDimensions()[1], 30);
  const auto corner = Pixel(image, 0, 0);
  EXPECT_NEAR(corner[1], 0.5, 1.0 / 255);
  EXPECT_NEAR(corner[2], 1.0, 1.0 / 255);
  EXPECT_EQ(corner[3], 1.0); // opaque
  const auto centre = Pixel(image, 20, 15);
  EXPECT_NEAR(centre[0], 1.0, 1.0 / 255);
  EXPECT_NEAR(centre[1], 0.0, 1.0 / 255);
  EXPECT_STREQ(renderer->GetRenderWindow()->GetClassName(), "vtkShadeKitEGLRenderWindow");
}

TEST(ShadeKitSceneRenderer, RepresentationsAndHiddenLineRemoval)
{
  // A wireframe sphere in white on black: with hidden lines removed fewer pixels are lines (the
  // back half's are gone), with and without multisampling (VTK's renderer removes them itself
  // then, a pass of ShadeKit's does without). The property says what the scene says.
  const auto linePixels = [](bool removed, int samples, vtkProperty* copy = nullptr)
  {
    vtkNew<vtkShadeKitScene> scene;
    EXPECT_TRUE(Load(scene,
                     std::string(R"({"image": {"width": 160, "height": 160, "multisamples": )") +
                       std::to_string(samples) + R"(}, "hidden_line_removal": )" + (removed ? "true" : "false") +
                       R"(, "camera": {"position": [0, 0, 5], "focal_point": [0, 0, 0]},
      "objects": [{"source": {"type": "sphere", "theta_resolution": 16, "phi_resolution": 12},
        "material": {"ambient": 1, "diffuse": 0, "specular": 0}, "shading": "flat",
        "representation": "wireframe", "line_width": 1.5, "point_size": 5}]})"));
    vtkNew<vtkShadeKitSceneRenderer> renderer;
    EXPECT_TRUE(renderer->Render(scene)) << renderer->GetErrorMessage();
    if (copy)
    {
      copy->DeepCopy(renderer->GetRenderer()->GetActors()->GetLastActor()->GetProperty());
    }
    int lines = 0;
    vtkImageData* image = renderer->GetImage();
    for (int y = 0; y < 160; ++y)
      for (int x = 0; x < 160; ++x)
        lines += Pixel(image, x, y)[0] > 0.1 ? 1 : 0;
    return lines;
  };
  vtkNew<vtkProperty> property;
  linePixels(false, 0, property);
  EXPECT_EQ(property->GetRepresentation(), VTK_WIREFRAME);
  EXPECT_EQ(property->GetLineWidth(), 1.5f);
  EXPECT_EQ(property->GetPointSize(), 5.0f);
  EXPECT_EQ(property->GetInterpolation(), VTK_GOURAUD) << "flat lines keep the point normals VTK drops under flat";
  for (int samples : { 0, 4 })
  {
    const int all = linePixels(false, samples), front = linePixels(true, samples);
    std::cout << samples << " samples: " << all << " line pixels, " << front << " with hidden lines removed\n";
    EXPECT_GT(front, 300);
    EXPECT_LT(front, 0.8 * all) << samples << " samples";
  }
}

TEST(ShadeKitSceneRenderer, SizeOverridesTheScene)
{
  vtkNew<vtkShadeKitScene> scene;
  ASSERT_TRUE(scene->LoadFile(Scenes + "/sphere_directional.json"));
  vtkNew<vtkShadeKitSceneRenderer> renderer;
  renderer->SetSize(64, 48);
  ASSERT_TRUE(renderer->Render(scene)) << renderer->GetErrorMessage();
  EXPECT_EQ(renderer->GetImage()->GetDimensions()[0], 64);
  EXPECT_EQ(renderer->GetImage()->GetDimensions()[1], 48);
  ASSERT_TRUE(renderer->RenderAgain());
}

TEST(ShadeKitSceneRenderer, KeepsHighDynamicRangeWithoutMultisampling)
{
  // A plane facing a directional light of intensity 4: diffuse = 4 * Kd, above 1 in red and green.
  const std::string text = R"({"image": {"width": 16, "height": 16, "multisamples": SAMPLES},
    "camera": {"position": [0, 0, 5], "focal_point": [0, 0, 0]},
    "lights": [{"type": "directional", "direction": [0, 0, -1], "diffuse": 4}],
    "objects": [{"source": {"type": "plane", "width": 8, "height": 8}, "shading": "SHADING",
                 "material": {"ambient": 0, "diffuse": [1, 0.5, 0.125]}}]})";
  // Per-fragment (Phong) lighting keeps values above 1 in the float target.
  for (int samples : { 0, 4 })
  {
    std::string scene_text = text;
    scene_text.replace(scene_text.find("SAMPLES"), 7, std::to_string(samples));
    scene_text.replace(scene_text.find("SHADING"), 7, "phong");
    vtkNew<vtkShadeKitScene> scene;
    ASSERT_TRUE(Load(scene, scene_text));
    vtkNew<vtkShadeKitSceneRenderer> renderer;
    ASSERT_TRUE(renderer->Render(scene)) << renderer->GetErrorMessage();
    const auto centre = Pixel(renderer->GetImage(), 8, 8);
    EXPECT_EQ(renderer->IsFloatImage(), samples == 0);
    if (samples == 0)
    {
      EXPECT_FLOAT_EQ(centre[0], 4.0);
      EXPECT_FLOAT_EQ(centre[1], 2.0);
      EXPECT_FLOAT_EQ(centre[2], 0.5);
    }
    else // the window's 8-bit buffer: clamped
    {
      EXPECT_FLOAT_EQ(centre[0], 1.0);
      EXPECT_NEAR(centre[2], 0.5, 1.0 / 255);
    }
  }
}

TEST(ShadeKitSceneRenderer, GouraudClampsEachVertexAsOpenGLDoes)
{
  // OpenGL clamps the lit colour of each vertex to [0, 1] before interpolating it: a Gouraud
  // surface never exceeds 1, even in the float target.
  vtkNew<vtkShadeKitScene> scene;
  ASSERT_TRUE(Load(scene, R"({"image": {"width": 16, "height": 16},
    "camera": {"position": [0, 0, 5], "focal_point": [0, 0, 0]},
    "lights": [{"type": "directional", "direction": [0, 0, -1], "diffuse": 4}],
    "objects": [{"source": {"type": "plane", "width": 8, "height": 8}, "shading": "gouraud",
                 "material": {"ambient": 0, "diffuse": [1, 0.5, 0.125]}}]})"));
  vtkNew<vtkShadeKitSceneRenderer> renderer;
  ASSERT_TRUE(renderer->Render(scene)) << renderer->GetErrorMessage();
  ASSERT_TRUE(renderer->IsFloatImage());
  const auto centre = Pixel(renderer->GetImage(), 8, 8);
  EXPECT_FLOAT_EQ(centre[0], 1.0);
  EXPECT_FLOAT_EQ(centre[1], 1.0);
  EXPECT_FLOAT_EQ(centre[2], 0.5);
}

TEST(ShadeKitScene, VolumesAndIsosurfacesOfThePhantom)
{
  vtkNew<vtkShadeKitScene> scene;
  ASSERT_TRUE(Load(scene, R"({"objects": [
      {"volume": {"phantom": {"dimensions": 24, "size": 2}, "mode": "maximum", "opacity": [[0, 1], [1, 1]]}},
      {"isosurface": {"phantom": {"dimensions": 24, "size": 2}, "iso_value": 0.5}, "shading": "phong"}]})"));
  vtkNew<vtkRenderer> renderer;
  ASSERT_TRUE(scene->Populate(renderer)) << scene->GetErrorMessage();
  EXPECT_EQ(renderer->GetVolumes()->GetNumberOfItems(), 1);
  ASSERT_EQ(renderer->GetActors()->GetNumberOfItems(), 1);
  // The isosurface is the phantom's skull, a closed surface of the 2-unit box's scale.
  vtkActorCollection* actors = renderer->GetActors(); // (each call refills the collection)
  actors->InitTraversal();
  double bounds[6];
  actors->GetNextActor()->GetMapper()->GetInputAsDataSet()->GetBounds(bounds);
  EXPECT_NEAR(bounds[1] - bounds[0], 2 * 0.69, 0.1); // the skull's semi-axes, a voxel (0.083) close
  EXPECT_NEAR(bounds[3] - bounds[2], 2 * 0.92, 0.1);
  EXPECT_NEAR(bounds[5] - bounds[4], 2 * 0.81, 0.1);
}

TEST(ShadeKitSceneRenderer, DrawsAVolumeBehindAndInFrontOfAMesh)
{
  // A maximum-intensity phantom, white where its density is 1, and a red cube in front of its
  // centre: the cube's pixels stay red, the volume's show around it.
  vtkNew<vtkShadeKitScene> scene;
  ASSERT_TRUE(Load(scene, R"({"image": {"width": 48, "height": 48},
    "camera": {"position": [0, 0, 8], "focal_point": [0, 0, 0], "projection": "parallel", "parallel_scale": 1.1},
    "objects": [
      {"volume": {"phantom": {"dimensions": 24, "size": 2}, "mode": "maximum", "shade": false,
                  "colour": [[0, 0, 0, 0], [1, 1, 1, 1]], "opacity": [[0, 1], [1, 1]]}},
      {"source": {"type": "cube", "x_length": 0.4, "y_length": 0.4, "z_length": 0.4, "center": [0, 0, 1.5]},
       "shading": "constant", "material": {"ambient": 0, "diffuse": [1, 0, 0]}}]})"));
  vtkNew<vtkShadeKitSceneRenderer> renderer;
  ASSERT_TRUE(renderer->Render(scene)) << renderer->GetErrorMessage();
  const auto centre = Pixel(renderer->GetImage(), 24, 24);
  EXPECT_NEAR(centre[0], 1.0, 1.0 / 255);
  EXPECT_NEAR(centre[1], 0.0, 1.0 / 255);
  // Beside the cube, inside the skull's outline, the volume shows (the brain's 0.2 at least; the
  // shell is thinner than a voxel there); outside it, the black background.
  const auto side = Pixel(renderer->GetImage(), 24, 10);
  EXPECT_GT(side[1], 0.15);
  EXPECT_NEAR(side[0], side[1], 1.0 / 255); // grey, not the cube's red
  const auto corner = Pixel(renderer->GetImage(), 1, 1);
  EXPECT_LT(corner[0] + corner[1] + corner[2], 1.0 / 255);
}

TEST(ShadeKitScene, UnreadableVolumeAddsNothing)
{
  const std::string path = std::string(SHADEKIT_TEST_TEMP_DIR) + "/" + std::to_string(getpid()) + "-broken.nii";
  std::ofstream(path) << "not a NIfTI header";
  vtkNew<vtkShadeKitScene> scene;
  ASSERT_TRUE(Load(scene,
                   R"({"objects": [{"source": {"type": "cube"}},
    {"volume": {"file": ")" +
                     path + R"(", "opacity": [[0, 1]]}}]})",
                   true));
  vtkNew<vtkRenderer> renderer;
  EXPECT_FALSE(scene->Populate(renderer));
  EXPECT_NE(scene->GetErrorMessage().find(path), std::string::npos) << scene->GetErrorMessage();
  EXPECT_NE(scene->GetErrorMessage().find("objects[1]"), std::string::npos) << scene->GetErrorMessage();
  EXPECT_EQ(renderer->GetActors()->GetNumberOfItems(), 0);
  EXPECT_EQ(renderer->GetVolumes()->GetNumberOfItems(), 0);
}

TEST(ShadeKitScene, AnIsovalueOutsideTheDataIsAnError)
{
  vtkNew<vtkShadeKitScene> scene;
  ASSERT_TRUE(Load(scene, R"({"objects": [{"isosurface": {"phantom": {"dimensions": 16}, "iso_value": 5}}]})"));
  vtkNew<vtkRenderer> renderer;
  EXPECT_FALSE(scene->Populate(renderer));
  EXPECT_NE(scene->GetErrorMessage().find("objects[0].isosurface: the surface is empty"), std::string::npos)
    << scene->GetErrorMessage();
}

TEST(ShadeKitScene, AMeshsOwnTextureIsDrawnWithItsCoordinates)
{
  // The quad's texture, named by the OBJ's .mtl (map_Kd) and by the glTF's material
  // (baseColorTexture): red lower left, green lower right, blue upper left, white upper right.
  for (const char* mesh : { "@meshes/textured_quad.obj", "@meshes/textured_quad.gltf" })
  {
    vtkNew<vtkShadeKitScene> scene;
    ASSERT_TRUE(Load(scene,
                     std::string(R"({"image": {"width": 64, "height": 64}, "camera": {"position": [0, 0, 5]},
      "objects": [{"mesh": ")") +
                       mesh + R"(", "shading": "constant",
      "material": {"ambient": 0, "diffuse": 1}}]})"));
    vtkNew<vtkShadeKitSceneRenderer> renderer;
    ASSERT_TRUE(renderer->Render(scene)) << renderer->GetErrorMessage();
    ASSERT_NE(renderer->GetRenderer()->GetActors()->GetLastActor()->GetTexture(), nullptr) << mesh;
    vtkImageData* image = renderer->GetImage();
    const auto lowerLeft = Pixel(image, 26, 26), lowerRight = Pixel(image, 38, 26), upperLeft = Pixel(image, 26, 38);
    EXPECT_GT(lowerLeft[0], 0.9) << mesh;
    EXPECT_LT(lowerLeft[1] + lowerLeft[2], 0.1) << mesh;
    EXPECT_GT(lowerRight[1], 0.9) << mesh;
    EXPECT_LT(lowerRight[0] + lowerRight[2], 0.1) << mesh;
    EXPECT_GT(upperLeft[2], 0.9) << mesh;
    EXPECT_LT(upperLeft[0] + upperLeft[1], 0.1) << mesh;
  }
  // The scene's own texture key wins over the file's.
  vtkNew<vtkShadeKitScene> scene;
  ASSERT_TRUE(Load(scene, R"({"image": {"width": 64, "height": 64}, "camera": {"position": [0, 0, 5]},
    "objects": [{"mesh": "@meshes/textured_quad.obj", "shading": "constant",
    "material": {"ambient": 0, "diffuse": 1, "texture": {"file": "@textures/checkerboard.png", "colour_space": "linear"}}}]})"));
  vtkNew<vtkShadeKitSceneRenderer> renderer;
  ASSERT_TRUE(renderer->Render(scene)) << renderer->GetErrorMessage();
  const auto p = Pixel(renderer->GetImage(), 26, 26);
  EXPECT_NEAR(p[0], p[2], 0.01) << "grey checks, not the quad's red";
}
