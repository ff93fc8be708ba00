// The numerical extremes of the shading issue, through the whole scene path (parser, mapper,
// float target): no NaN, no Inf, and the expected image where one is known.
#include "vtkShadeKitScene.h"
#include "vtkShadeKitSceneParser.h"
#include "vtkShadeKitSceneRenderer.h"

#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPointData.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <string>

namespace
{
struct Counts
{
  long NaN = 0, Inf = 0, Lit = 0; // Lit: pixels brighter than the background
  double Max = 0;
};

// Renders `text` (a scene, with "@OBJECT@" and "@LIGHT@" to fill) and counts what came out.
Counts Render(const std::string& text, vtkSmartPointer<vtkImageData>* keep = nullptr)
{
  Counts counts;
  vtkShadeKitSceneDescription description;
  std::string error;
  if (!vtkShadeKitSceneParser::ParseText(text, "extreme.json", SHADEKIT_TEST_TEMP_DIR, description, error))
  {
    ADD_FAILURE() << error;
    return counts;
  }
  vtkNew<vtkShadeKitScene> scene;
  scene->SetDescription(description);
  vtkNew<vtkShadeKitSceneRenderer> renderer;
  if (!renderer->Render(scene))
  {
    ADD_FAILURE() << renderer->GetErrorMessage();
    return counts;
  }
  EXPECT_TRUE(renderer->IsFloatImage());
  vtkDataArray* rgba = renderer->GetImage()->GetPointData()->GetScalars();
  for (vtkIdType i = 0; i < rgba->GetNumberOfTuples(); ++i)
  {
    bool lit = false;
    for (int c = 0; c < 3; ++c)
    {
      const double v = rgba->GetComponent(i, c);
      counts.NaN += std::isnan(v) ? 1 : 0;
      counts.Inf += std::isinf(v) ? 1 : 0;
      if (std::isfinite(v))
      {
        counts.Max = std::max(counts.Max, v);
        lit = lit || v > 0.01;
      }
    }
    counts.Lit += lit ? 1 : 0;
  }
  if (keep)
  {
    *keep = renderer->GetImage();
  }
  return counts;
}

std::string Scene(const std::string& material, const std::string& light, const std::string& extra = "")
{
  return R"({"image": {"width": 64, "height": 64},
    "camera": {"position": [0, 0, 4], "focal_point": [0, 0, 0]},
    "lighting": {"global_ambient": 0},
    "lights": [)" +
    light + R"(],
    "objects": [{"source": {"type": "sphere", "radius": 1, "theta_resolution": 32, "phi_resolution": 32},
                 "shading": "phong", "material": )" +
    material + "}" + extra + "]}";
}

const std::string Sun = R"({"type": "directional", "direction": [0, 0, -1]})";
} // namespace

TEST(ShadingExtremes, ShininessFromZeroToAMillion)
{
  double previous = 1e300;
  for (double n : { 0.0, 1.0, 1e3, 1e6 })
  {
    const std::string shininess = std::to_string(n);
    // The highlight alone (no diffuse): it shrinks as n grows, and is never NaN or Inf.
    const Counts highlight =
      Render(Scene(R"({"ambient": 0, "diffuse": 0, "specular": 1, "shininess": )" + shininess + "}", Sun));
    EXPECT_EQ(highlight.NaN + highlight.Inf, 0) << n;
    EXPECT_LE(highlight.Lit, previous) << "the highlight shrinks as n grows";
    previous = highlight.Lit;
    if (n == 0.0)
    {
      EXPECT_GT(highlight.Lit, 2500) << "n = 0: Ks Il wherever N.L > 0, the whole lit half";
    }
    else if (n <= 1e3)
    {
      EXPECT_GT(highlight.Lit, 0) << n;
    } // (at n = 1e6 the highlight is 0.07 degrees wide: narrower than a pixel here)
    // With a diffuse colour the surface is never black, whatever n.
    const Counts surface = Render(Scene(R"({"specular": 1, "shininess": )" + shininess + "}", Sun));
    EXPECT_EQ(surface.NaN + surface.Inf, 0) << n;
    EXPECT_GT(surface.Lit, 2500) << n;
  }
}

TEST(ShadingExtremes, GrazingLightAndViewerOppositeTheLight)
{
  // Light along the image plane: N.L is about 0 over the visible disc's rim and exactly 0 at
  // the centre. Then light from behind the sphere, opposite the viewer: L = -V at the centre.
  for (const char* direction : { "[1, 0, -1e-7]", "[0, 0, 1]" })
  {
    const Counts c = Render(Scene(R"({"specular": 1, "shininess": 20})",
                                  std::string(R"({"type": "directional", "direction": )") + direction + "}"));
    EXPECT_EQ(c.NaN + c.Inf, 0) << direction;
  }
}

TEST(ShadingExtremes, PointLightOnTheSurface)
{
  // At the sphere's nearest point, distance 0 and c0 = 0: the attenuation is capped, not infinite.
  const Counts c = Render(Scene(R"({"specular": 0.5, "shininess": 10})",
                                R"({"type": "point", "position": [0, 0, 1], "attenuation": [0, 0, 1]})"));
  EXPECT_EQ(c.NaN + c.Inf, 0);
  EXPECT_GT(c.Max, 1.0) << "very bright near the light (HDR, kept in the float target)";
}

TEST(ShadingExtremes, HighDynamicRangeLight)
{
  const Counts c =
    Render(Scene(R"({"specular": 1, "shininess": 10})",
                 R"({"type": "directional", "direction": [0, 0, -1], "diffuse": 1e4, "specular": 1e4})"));
  EXPECT_EQ(c.NaN + c.Inf, 0);
  EXPECT_GT(c.Max, 1e3);
}

TEST(ShadingExtremes, FarFromTheOriginLooksTheSame)
{
  // The same scene translated by 1e6 and 1e8 (object, light and camera): VTK's vertex-buffer
  // shift keeps float precision, ShadeKit lights in eye coordinates.
  vtkSmartPointer<vtkImageData> reference;
  Render(Scene(R"({"specular": 0.5, "shininess": 30})", R"({"type": "point", "position": [2, 2, 3]})"), &reference);
  for (double offset : { 1e6, 1e8 })
  {
    const std::string o = std::to_string(offset);
    const std::string text = R"({"image": {"width": 64, "height": 64},
      "camera": {"position": [)" +
      o + ", 0, 4], \"focal_point\": [" + o + R"(, 0, 0]},
      "lighting": {"global_ambient": 0},
      "lights": [{"type": "point", "position": [)" +
      std::to_string(offset + 2) + R"(, 2, 3]}],
      "objects": [{"source": {"type": "sphere", "radius": 1, "theta_resolution": 32, "phi_resolution": 32},
                   "shading": "phong", "material": {"specular": 0.5, "shininess": 30},
                   "transform": {"translate": [)" +
      o + ", 0, 0]}}]}";
    vtkSmartPointer<vtkImageData> moved;
    const Counts c = Render(text, &moved);
    EXPECT_EQ(c.NaN + c.Inf, 0);
    vtkDataArray* a = reference->GetPointData()->GetScalars();
    vtkDataArray* b = moved->GetPointData()->GetScalars();
    long differing = 0;
    for (vtkIdType i = 0; i < a->GetNumberOfTuples(); ++i)
    {
      for (int k = 0; k < 3; ++k)
      {
        differing += std::fabs(a->GetComponent(i, k) - b->GetComponent(i, k)) > 2.0 / 255 ? 1 : 0;
      }
    }
    // Stated tolerance: at most 1% of the samples (silhouette pixels) more than 2/255 apart.
    EXPECT_LE(differing, 64 * 64 * 3 / 100) << "offset " << offset;
  }
}

TEST(ShadingExtremes, ZeroAreaTrianglesAndZeroLengthNormals)
{
  // A square of two triangles facing the viewer, one with the normal (0, 0, 1) at its vertices,
  // one with zero-length normals; plus a zero-area triangle (collinear corners) and one with a
  // repeated corner. No NaN or Inf in any shading, and the documented fallback: a zero normal
  // is lit as if it faced the viewer, so both halves have the same colour.
  const std::string path = std::string(SHADEKIT_TEST_TEMP_DIR) + "/degenerate.obj";
  {
    std::ofstream obj(path);
    obj << "v -1 -1 0\nv 1 -1 0\nv 1 1 0\nv -1 1 0\nv 0 0 0\nv 0.5 0.5 0\n"
           "vn 0 0 0\nvn 0 0 1\n"
           "f 1//1 2//1 3//1\nf 1//2 3//2 4//2\nf 5//1 6//1 3//1\nf 5//2 5//2 6//2\n";
  }
  for (const char* shading : { "constant", "flat", "gouraud", "phong" })
  {
    const std::string text = R"({"image": {"width": 64, "height": 64},
      "camera": {"position": [0, 0, 4], "focal_point": [0, 0, 0]},
      "lights": [{"type": "directional", "direction": [0, 0, -1]}],
      "objects": [{"mesh": ")" +
      path + R"(", "shading": ")" + shading +
      R"(", "material": {"diffuse": [0.8, 0.5, 0.3], "specular": 0.5, "shininess": 20}}]})";
    vtkSmartPointer<vtkImageData> image;
    const Counts c = Render(text, &image);
    EXPECT_EQ(c.NaN + c.Inf, 0) << shading;
    vtkDataArray* rgba = image->GetPointData()->GetScalars();
    // (0.5, -0.5) lies in the zero-normal triangle, (-0.5, 0.5) in the other: pixels (47, 17), (17, 47).
    for (int k = 0; k < 3; ++k)
    {
      const double zeroNormals = rgba->GetComponent(17 * 64 + 47, k), realNormals = rgba->GetComponent(47 * 64 + 17, k);
      EXPECT_GT(realNormals, 0.05) << shading;
      EXPECT_NEAR(zeroNormals, realNormals, 2.0 / 255) << shading << " channel " << k;
    }
  }
}

TEST(ShadingExtremes, DegenerateMeshWithComputedNormals)
{
  // A mesh file without normals, with a zero-area face, a repeated vertex and a non-manifold
  // fin: ShadeKit's normals skip what has no normal, say so, and the EXR has no NaN or Inf.
  const std::string path = std::string(SHADEKIT_TEST_TEMP_DIR) + "/degenerate_nonormals.obj";
  {
    std::ofstream obj(path);
    obj << "v -1 -1 0\nv 1 -1 0\nv 1 1 0\nv -1 1 0\nv 2 2 0\nv 0 0 1\n"
           "f 1 2 3\nf 1 3 4\nf 1 3 5\nf 2 2 3\nf 1 3 6\n";
  }
  for (const char* shading : { "flat", "gouraud", "phong" })
  {
    const std::string text = R"({"image": {"width": 64, "height": 64},
      "camera": {"position": [0, 0, 4], "focal_point": [0, 0, 0]},
      "lights": [{"type": "directional", "direction": [0, 0, -1]}],
      "objects": [{"mesh": ")" +
      path + R"(", "shading": ")" + shading + R"(",
                   "normals": {"method": "newell", "weighting": "area", "feature_angle": 60}}]})";
    vtkShadeKitSceneDescription description;
    std::string error;
    ASSERT_TRUE(vtkShadeKitSceneParser::ParseText(text, "degenerate.json", SHADEKIT_TEST_TEMP_DIR, description, error))
      << error;
    vtkNew<vtkShadeKitScene> scene;
    scene->SetDescription(description);
    vtkNew<vtkShadeKitSceneRenderer> renderer;
    ASSERT_TRUE(renderer->Render(scene)) << renderer->GetErrorMessage();
    ASSERT_EQ(scene->GetWarnings().size(), 1u);
    const std::string& warning = scene->GetWarnings()[0];
    EXPECT_NE(
      warning.find("degenerate.json: objects[0] (degenerate_nonormals.obj): normals: 2 zero-area faces skipped"),
      std::string::npos)
      << warning;
    EXPECT_NE(warning.find("1 non-manifold edges"), std::string::npos) << warning;
    vtkDataArray* rgba = renderer->GetImage()->GetPointData()->GetScalars();
    long bad = 0, lit = 0;
    for (vtkIdType i = 0; i < rgba->GetNumberOfTuples(); ++i)
    {
      for (int c = 0; c < 4; ++c)
      {
        bad += std::isfinite(rgba->GetComponent(i, c)) ? 0 : 1;
      }
      lit += rgba->GetComponent(i, 0) > 0.1 ? 1 : 0;
    }
    EXPECT_EQ(bad, 0) << shading;
    EXPECT_GT(lit, 500) << shading;
  }
}
