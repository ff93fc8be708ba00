// Texture filtering measured: a receding checkerboard plane, each filter's image against the
// exact area average of the checks under each pixel (vtkShadeKitCheckerboard), and the
// lecture's anomaly: coordinates interpolated in screen space bend the checks; a file's own MIP
// levels as the mipmaps.
#include "vtkShadeKitCheckerboard.h"
#include "vtkShadeKitOpenImageIOWriter.h"
#include "vtkShadeKitScene.h"
#include "vtkShadeKitSceneParser.h"
#include "vtkShadeKitSceneRenderer.h"

#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkSmartPointer.h"

#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <map>
#include <string>
#include <unistd.h>
#include <vector>

namespace
{
const std::string Scenes = SHADEKIT_DATA_DIR "/Scenes";
const int Width = 160, Height = 100;

// The image of the scene `text` (its files relative to `folder`); null, with a failure added, if
// it does not parse or render.
vtkSmartPointer<vtkImageData> RenderText(const std::string& text, const std::string& folder, bool allowAnyPath = false)
{
  vtkShadeKitSceneDescription description;
  std::string error;
  if (!vtkShadeKitSceneParser::ParseText(text, "test.json", folder, description, error, allowAnyPath))
  {
    ADD_FAILURE() << error;
    return nullptr;
  }
  vtkNew<vtkShadeKitScene> scene;
  scene->SetDescription(description);
  vtkNew<vtkShadeKitSceneRenderer> renderer;
  if (!renderer->Render(scene))
  {
    ADD_FAILURE() << renderer->GetErrorMessage();
    return nullptr;
  }
  return renderer->GetImage();
}

vtkShadeKitCheckerboard::Camera View()
{
  vtkShadeKitCheckerboard::Camera camera;
  camera.Position = { { 0.0, -6.0, 1.2 } };
  camera.FocalPoint = { { 0.0, 3.0, 0.0 } };
  camera.ViewUp = { { 0.0, 0.0, 1.0 } };
  camera.ViewAngle = 40;
  return camera;
}

// The plane z = 0, 8 by 8, its texture repeated `repeats` times: constant shading and GL_REPLACE,
// so that each pixel is the filtered texel, with the image's values taken as they are.
std::string Scene(const std::string& filter, double repeats, int resolution, const std::string& interpolation)
{
  return std::string(R"({"image": {"width": )") + std::to_string(Width) + R"(, "height": )" + std::to_string(Height) +
    R"(}, "camera": {"position": [0, -6, 1.2], "focal_point": [0, 3, 0], "view_up": [0, 0, 1], "view_angle": 40},
    "objects": [{"source": {"type": "plane", "width": 8, "height": 8, "x_resolution": )" +
    std::to_string(resolution) + R"(, "y_resolution": )" + std::to_string(resolution) +
    R"(}, "shading": "constant", "interpolation": ")" + interpolation +
    R"(", "material": {"texture": {"file": "@textures/checkerboard.png", "mode": "replace", "filter": ")" + filter +
    R"(", "colour_space": "linear", "scale": )" + std::to_string(repeats) + "}}}]}";
}

// The RMSE of the image's red channel against the reference over the pixels it covers whole.
double Error(const std::string& filter, double repeats, int resolution = 1,
             const std::string& interpolation = "perspective")
{
  vtkSmartPointer<vtkImageData> image = RenderText(Scene(filter, repeats, resolution, interpolation), Scenes);
  if (!image)
  {
    return -1;
  }
  vtkShadeKitCheckerboard::Plane plane;
  plane.Origin = { { -4.0, -4.0, 0.0 } };
  plane.U = { { 8.0, 0.0, 0.0 } };
  plane.V = { { 0.0, 8.0, 0.0 } };
  plane.Repeats = repeats;
  static std::map<double, vtkShadeKitCheckerboard> references;
  auto reference = references.find(repeats);
  if (reference == references.end())
  {
    reference = references.emplace(repeats, vtkShadeKitCheckerboard(View(), plane, Width, Height, 24)).first;
  }
  vtkDataArray* rgba = image->GetPointData()->GetScalars();
  double sum = 0;
  int count = 0;
  for (int y = 0; y < Height; ++y)
  {
    for (int x = 0; x < Width; ++x)
    {
      if (reference->second.Covered(x, y))
      {
        const double d = rgba->GetComponent(y * Width + x, 0) - reference->second.At(x, y);
        sum += d * d;
        ++count;
      }
    }
  }
  EXPECT_GT(count, Width * Height / 3);
  return std::sqrt(sum / std::max(count, 1));
}
} // namespace

TEST(TextureFiltering, MagnifiedChecksAreExactWithNearestTexels)
{
  // One repeat: each check spans many pixels, and nearest texels are the exact checks but at
  // the pixels an edge crosses.
  const double nearest = Error("nearest", 1);
  std::cout << "one repeat, nearest: RMSE " << nearest << "\n";
  EXPECT_LT(nearest, 0.12);
}

TEST(TextureFiltering, EachFilterAgainstTheAreaAveragedCheckerboard)
{
  // 64 by 64 checks: far away many checks fall in one pixel. Nearest aliases; mipmaps average
  // (isotropically: too much across the plane's foreshortened direction); anisotropic sampling
  // follows the footprint.
  double errors[4];
  const char* filters[] = { "nearest", "linear", "mipmap", "anisotropic" };
  for (int i = 0; i < 4; ++i)
  {
    errors[i] = Error(filters[i], 8);
    std::cout << filters[i] << ": RMSE " << errors[i] << " against the area-averaged checks\n";
  }
  EXPECT_LT(errors[2], 0.8 * errors[0]) << "mipmaps must beat nearest texels";
  EXPECT_LT(errors[2], 0.8 * errors[1]) << "mipmaps must beat bilinear without them";
  EXPECT_LE(errors[3], errors[2] * 1.01) << "anisotropic filtering is at least as close as trilinear";
}

TEST(TextureFiltering, ScreenSpaceCoordinatesBendTheChecks)
{
  // The lecture's anomaly: the plane as two triangles, coordinates interpolated linearly on the
  // screen, not in depth. Perspective-correct coordinates stay exact, whatever the tessellation.
  const double correct = Error("nearest", 1, 1, "perspective");
  const double affine = Error("nearest", 1, 1, "screen-space");
  const double affineFine = Error("nearest", 1, 5, "screen-space");
  std::cout << "perspective-correct " << correct << ", screen-space " << affine << " (2 triangles), " << affineFine
            << " (50 triangles)\n";
  EXPECT_GT(affine, 3 * correct);
  EXPECT_LT(affineFine, affine) << "smaller triangles bend less";
  EXPECT_GT(affineFine, 1.5 * correct) << "but still bend";
}

namespace
{
// The value a plane textured with one grey `texel` renders (constant shading, GL_REPLACE), the
// texture written as `file` in the test folder with `type` samples and read as `space`.
double RenderedGrey(const std::string& file, int type, double texel, const std::string& space)
{
  const std::string path = std::string(SHADEKIT_TEST_TEMP_DIR) + "/" + std::to_string(getpid()) + "-" + file;
  vtkNew<vtkImageData> image;
  image->SetDimensions(4, 4, 1);
  image->AllocateScalars(type, 3);
  vtkDataArray* texels = image->GetPointData()->GetScalars();
  for (vtkIdType i = 0; i < 16; ++i)
  {
    for (int c = 0; c < 3; ++c)
    {
      texels->SetComponent(i, c, type == VTK_UNSIGNED_CHAR ? std::round(255 * texel) : texel);
    }
  }
  vtkNew<vtkShadeKitOpenImageIOWriter> writer;
  writer->SetInputData(image);
  writer->SetFileName(path);
  if (!writer->Write())
  {
    ADD_FAILURE() << "could not write " << path;
    return -1;
  }
  const std::string text = R"({"image": {"width": 16, "height": 16}, "camera": {"position": [0, 0, 3]},
    "objects": [{"source": {"type": "plane", "width": 4, "height": 4}, "shading": "constant",
    "material": {"texture": {"file": ")" +
    path + R"(", "mode": "replace", "filter": "nearest", "colour_space": ")" + space + R"("}}}]})";
  vtkSmartPointer<vtkImageData> rendered = RenderText(text, SHADEKIT_TEST_TEMP_DIR, true);
  std::remove(path.c_str());
  return rendered ? rendered->GetPointData()->GetScalars()->GetComponent(8 * 16 + 8, 0) : -1;
}
} // namespace

TEST(TextureColourSpace, SRGBTexelsAreDecodedBeforeLightingAndLinearOnesAreNot)
{
  // sRGB 0.5 is linear 0.2140; 8-bit images are decoded by the GPU, others on the CPU.
  const double decoded = std::pow((0.5 + 0.055) / 1.055, 2.4);
  EXPECT_NEAR(RenderedGrey("grey.png", VTK_UNSIGNED_CHAR, 0.5, "srgb"), std::pow((128 / 255.0 + 0.055) / 1.055, 2.4),
              1.5 / 255);
  EXPECT_NEAR(RenderedGrey("grey.png", VTK_UNSIGNED_CHAR, 0.5, "linear"), 128 / 255.0, 0.5 / 255);
  EXPECT_NEAR(RenderedGrey("grey.exr", VTK_FLOAT, 0.5, "srgb"), decoded, 1e-3);
  EXPECT_NEAR(RenderedGrey("grey.exr", VTK_FLOAT, 0.5, "linear"), 0.5, 1e-3);
  // An EXR declares itself linear.
  EXPECT_NEAR(RenderedGrey("grey-file.exr", VTK_FLOAT, 0.5, "file"), 0.5, 1e-3);
}

namespace
{
// The normal of texel (i, j) of the test's normal map, in tangent space (not unit length: the
// shader normalises it, as the texel decodes to).
std::array<double, 3> BumpNormal(int i, int j)
{
  return { { 0.6 * std::sin(1.3 * i + 0.4), 0.5 * std::cos(0.9 * j + 1.1 * i), 1.0 } };
}
} // namespace

TEST(NormalMaps, EachPixelIsLitWithItsTexelsNormal)
{
  // A plane (tangent +x, bitangent +y, normal +z, as its coordinates run) seen straight on in
  // parallel projection, 8 by 8 texels over 64 by 64 pixels, nearest texels, Lambert: each pixel
  // is kd max(N.L, 0) with N the texel's decoded normal, its tilt scaled by the strength.
  const int texels = 8, size = 64;
  const std::string path = std::string(SHADEKIT_TEST_TEMP_DIR) + "/" + std::to_string(getpid()) + "-normals.png";
  vtkNew<vtkImageData> image;
  image->SetDimensions(texels, texels, 1);
  image->AllocateScalars(VTK_UNSIGNED_CHAR, 3);
  std::vector<std::array<double, 3>> decoded(texels * texels);
  for (int j = 0; j < texels; ++j)
  {
    for (int i = 0; i < texels; ++i)
    {
      auto n = BumpNormal(i, j);
      const double length = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
      auto* texel = static_cast<unsigned char*>(image->GetScalarPointer(i, j, 0));
      for (int c = 0; c < 3; ++c)
      {
        texel[c] = static_cast<unsigned char>(std::lround(255 * (0.5 + 0.5 * n[c] / length)));
        decoded[j * texels + i][c] = texel[c] / 255.0 * 2.0 - 1.0;
      }
    }
  }
  vtkNew<vtkShadeKitOpenImageIOWriter> writer;
  writer->SetInputData(image);
  writer->SetFileName(path);
  ASSERT_TRUE(writer->Write());
  // Towards the light: minus its direction, normalised.
  const double norm = std::sqrt(0.3 * 0.3 + 0.4 * 0.4 + 0.866 * 0.866);
  const double light[3] = { -0.3 / norm, 0.4 / norm, 0.866 / norm };
  for (double strength : { 1.0, 0.5, 0.0 })
  {
    for (const char* shading : { "phong", "gouraud" })
    {
      const std::string text = std::string(R"({"image": {"width": 64, "height": 64},
        "camera": {"position": [0, 0, 5], "projection": "parallel", "parallel_scale": 2},
        "lighting": {"global_ambient": 0},
        "lights": [{"type": "directional", "direction": [0.3, -0.4, -0.866]}],
        "objects": [{"source": {"type": "plane", "width": 4, "height": 4}, "shading": ")") +
        shading + R"(", "reflection": "lambert", "material": {"ambient": 0, "diffuse": 1,
        "normal_map": {"file": ")" +
        path + R"(", "filter": "nearest", "strength": )" + std::to_string(strength) + "}}}]}";
      vtkSmartPointer<vtkImageData> rendered = RenderText(text, SHADEKIT_TEST_TEMP_DIR, true);
      ASSERT_NE(rendered, nullptr);
      vtkDataArray* rgba = rendered->GetPointData()->GetScalars();
      int close = 0;
      double worst = 0;
      for (int y = 0; y < size; ++y)
      {
        for (int x = 0; x < size; ++x)
        {
          const auto& t = decoded[(y * texels / size) * texels + x * texels / size];
          std::array<double, 3> n = { { t[0] * strength, t[1] * strength, t[2] } };
          const double length = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
          const double expected = std::max(0.0, (n[0] * light[0] + n[1] * light[1] + n[2] * light[2]) / length);
          const double difference = std::fabs(rgba->GetComponent(y * size + x, 0) - expected);
          worst = std::max(worst, difference);
          close += difference <= 2.0 / 255 ? 1 : 0;
        }
      }
      std::cout << shading << ", strength " << strength << ": " << close << " of " << size * size
                << " pixels within 2/255, worst " << worst * 255 << "/255\n";
      EXPECT_GE(close, size * size * 999 / 1000) << shading << " " << strength;
    }
  }
  std::remove(path.c_str());
}

// A multi-resolution file's own MIP levels are the texture's mipmaps: level 0 green, every level
// below it red. Minified 32 times, a trilinear texture shows the file's red levels; generated
// mipmaps (from the green level 0) and a bilinear texture would show green.
TEST(TextureFiltering, AFilesOwnMipLevelsAreItsMipmaps)
{
  const std::string folder = SHADEKIT_TEST_TEMP_DIR;
  const std::string file = "own-mip-levels-" + std::to_string(getpid()) + ".exr";
  {
    auto out = OIIO::ImageOutput::create(folder + "/" + file);
    ASSERT_TRUE(out);
    OIIO::ImageSpec spec(256, 256, 3, OIIO::TypeDesc::FLOAT);
    spec.tile_width = spec.tile_height = 64;
    spec.attribute("textureformat", "Plain Texture"); // what makes the writer keep MIP levels
    spec.attribute("openexr:levelmode", 1);           // MIPMAP_LEVELS
    spec.attribute("oiio:ColorSpace", "linear");
    ASSERT_TRUE(out->open(folder + "/" + file, spec, OIIO::ImageOutput::Create)) << out->geterror();
    for (int level = 0; level < 9; ++level)
    {
      if (level > 0)
      {
        spec.width = spec.full_width = std::max(1, spec.width / 2);
        spec.height = spec.full_height = std::max(1, spec.height / 2);
        ASSERT_TRUE(out->open(folder + "/" + file, spec, OIIO::ImageOutput::AppendMIPLevel)) << out->geterror();
      }
      std::vector<float> pixels(static_cast<size_t>(spec.width) * spec.height * 3, 0.0f);
      for (size_t i = 0; i < pixels.size(); i += 3)
      {
        pixels[i + (level == 0 ? 1 : 0)] = 1.0f; // green, then red
      }
      ASSERT_TRUE(out->write_image(OIIO::TypeDesc::FLOAT, pixels.data())) << out->geterror();
    }
    out->close();
  }
  const auto centre = [&](const std::string& filter)
  {
    // 256 texels over 8 pixels: about level 5.
    const std::string text = R"({"image": {"width": 8, "height": 8, "background": [0, 0, 0]},
      "camera": {"position": [0, 0, 5], "projection": "parallel", "parallel_scale": 1},
      "objects": [{"source": {"type": "plane", "width": 2, "height": 2}, "shading": "constant",
        "material": {"ambient": 0, "diffuse": 1, "texture": {"file": ")" +
      file + R"(", "filter": ")" + filter + R"(", "mode": "replace"}}}]})";
    vtkSmartPointer<vtkImageData> image = RenderText(text, folder);
    std::array<double, 3> c{ { -1, -1, -1 } };
    if (image)
    {
      for (int k = 0; k < 3; ++k)
      {
        c[k] = image->GetPointData()->GetScalars()->GetComponent(4 * 8 + 4, k);
      }
    }
    return c;
  };
  const auto trilinear = centre("mipmap");
  EXPECT_NEAR(trilinear[0], 1.0, 1e-3) << "the file's own red levels";
  EXPECT_NEAR(trilinear[1], 0.0, 1e-3);
  const auto bilinear = centre("linear");
  EXPECT_NEAR(bilinear[0], 0.0, 1e-3) << "level 0 only";
  EXPECT_NEAR(bilinear[1], 1.0, 1e-3);
  std::remove((folder + "/" + file).c_str());
}
