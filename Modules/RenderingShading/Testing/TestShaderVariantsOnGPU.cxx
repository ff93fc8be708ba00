// Each generated lighting variant, compiled by the OpenGL driver and evaluated per pixel on a
// sphere of normals, against vtkShadeKitLightingEquation (double) at the same points. The
// differences left are float rounding.
#include "ShadeKitGPUGrid.h"
#include "ShaderTestScenes.h"
#include "vtkShadeKitLightingEquation.h"
#include "vtkShadeKitLightingFormulas.h"
#include "vtkShadeKitShaderBuilder.h"
#include "vtkShadeKitShaderChunks.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

using namespace ShaderTest;
using Shading = vtkShadeKitShaderFeatures::Shading;
using Reflection = vtkShadeKitMaterial::Reflection;

namespace
{
const int Size = 32;

// Cell (i, j): a normal on the sphere (polar angle up to 171 degrees, so back faces too), the
// point on a sphere of radius 0.5 at (0.3, -0.2, -3) with that normal, and the view direction.
// The cell's normal N, point P and view direction V.
const char* const CellGeometry = R"(
  float theta = (float(int(gl_FragCoord.x)) + 0.5) / 32.0 * 0.95 * 3.14159265358979;
  float phi = (float(int(gl_FragCoord.y)) + 0.5) / 32.0 * 2.0 * 3.14159265358979;
  vec3 N = vec3(sin(theta) * cos(phi), sin(theta) * sin(phi), cos(theta));
  vec3 P = vec3(0.3, -0.2, -3.0) + 0.5 * N;
#ifdef SK_TEST_LOCAL_VIEWER
  vec3 V = normalize(-P);
#else
  vec3 V = vec3(0.0, 0.0, 1.0);
#endif
)";

const std::string Main =
  std::string("out vec4 colour;\nvoid main()\n{\n") + CellGeometry + "  colour = vec4(sk_shade(P, N, V), 1.0);\n}\n";

// The same cell in double precision.
void CellGeometryOf(int i, int j, vec3& N, vec3& P)
{
  const double theta = (i + 0.5) / 32.0 * 0.95 * 3.14159265358979;
  const double phi = (j + 0.5) / 32.0 * 2.0 * 3.14159265358979;
  N = vec3(std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi), std::cos(theta));
  P = vec3(0.3, -0.2, -3.0) + 0.5 * N;
}

struct Case
{
  std::string Name;
  vtkShadeKitLightingModel Model;
  std::vector<vtkShadeKitLight> Lights;
  vtkShadeKitMaterial Material;
  Shading ShadingModel = Shading::Phong;
};

std::vector<Case> Cases()
{
  std::vector<Case> cases;
  vtkShadeKitLight point = Point(vec3(1, 1, -1), vec3(1, 0.2, 0.05));
  point.Ambient = vec3(0.2, 0.1, 0.0);
  point.Diffuse = vec3(0.9, 0.7, 0.3);
  vtkShadeKitLight spot = Spot(vec3(-1, 0.5, 0), vec3(0.3, -0.2, -3) - vec3(-1, 0.5, 0), 25, 4);
  spot.Diffuse = vec3(0.2, 0.4, 1.0);
  const std::vector<vtkShadeKitLight> three = { Directional(vec3(-1, -1, -1), vec3(0.8)), point, spot };

  vtkShadeKitMaterial shiny = Material(Reflection::Blinn, vec3(0.6, 0.6, 0.5), 40);
  shiny.Emission = vec3(0.05, 0.0, 0.02);
  shiny.Ambient = vec3(0.3, 0.2, 0.1);
  cases.push_back({ "blinn three lights", {}, three, shiny });

  Case lecture{ "phong lecture local viewer", {}, three, shiny };
  lecture.Material.Model = Reflection::Phong;
  lecture.Model.AttenuationConvention = vtkShadeKitLightingModel::Attenuation::Lecture;
  lecture.Model.LocalViewer = true;
  cases.push_back(lecture);

  std::vector<vtkShadeKitLight> sixteen;
  for (int k = 0; k < 16; ++k)
  {
    const double a = k * 2 * vtkShadeKitGLSL::SK_PI / 16;
    sixteen.push_back(k % 2 ? Directional(vec3(std::cos(a), std::sin(a), -1), vec3(0.1))
                            : Point(vec3(std::cos(a), std::sin(a), -2.0), vec3(0.5, 0.1, 0.1)));
  }
  cases.push_back({ "lambert sixteen lights", {}, sixteen, Material(Reflection::Lambert, vec3(1), 10) });

  vtkShadeKitMaterial glass = Material(Reflection::CookTorrance, vec3(1.0), 0);
  glass.Roughness = 0.3;
  cases.push_back({ "cook-torrance exact", {}, three, glass });
  vtkShadeKitMaterial gold = glass;
  gold.FresnelModel = vtkShadeKitMaterial::Fresnel::Schlick;
  gold.Metallic = 1.0;
  gold.Diffuse = vec3(1.0, 0.78, 0.34);
  gold.Roughness = 0.1;
  cases.push_back({ "cook-torrance schlick metal", {}, three, gold });

  cases.push_back({ "blinn shininess 0", {}, three, Material(Reflection::Blinn, vec3(0.5), 0) });
  cases.push_back({ "blinn shininess 1000", {}, three, Material(Reflection::Blinn, vec3(0.5), 1000) });
  cases.push_back({ "constant", {}, three, shiny, Shading::Constant });
  return cases;
}

// Runs a variant's source on the grid with the uniforms of case `c`; the names of those the
// program does not use are added to `unused`.
std::vector<float> RunCase(ShadeKitGPUGrid& grid, const std::string& source, const vtkShadeKitShaderFeatures& features,
                           const Case& c, std::string& unused)
{
  return grid.Run(source,
                  [&](GLuint program)
                  {
                    for (const auto& u : vtkShadeKitShaderBuilder::Uniforms(features, c.Model, c.Lights, c.Material))
                    {
                      const GLint location = glGetUniformLocation(program, u.Name.c_str());
                      if (location == -1)
                      {
                        unused += u.Name + " ";
                      }
                      const GLsizei count = static_cast<GLsizei>(u.Values.size() / u.Components);
                      (u.Components == 3 ? glUniform3fv : glUniform1fv)(location, count, u.Values.data());
                    }
                  });
}

} // namespace

TEST(ShaderVariantsOnGPU, EveryVariantMatchesTheReference)
{
  ShadeKitGPUGrid grid(Size);
  ASSERT_TRUE(grid.Ready()) << grid.GetError();
  for (const Case& c : Cases())
  {
    SCOPED_TRACE(c.Name);
    const auto features = vtkShadeKitShaderFeatures::FromScene(c.Model, c.Lights, c.Material, c.ShadingModel);
    const std::string source = std::string("#version 150\n") +
      (c.Model.LocalViewer ? "#define SK_TEST_LOCAL_VIEWER\n" : "") +
      vtkShadeKitShaderBuilder::LightingSource(features) + Main;
    std::string unused;
    const std::vector<float> pixels = RunCase(grid, source, features, c, unused);
    ASSERT_FALSE(pixels.empty()) << features.Describe() << " does not compile:\n" << grid.GetError();
    EXPECT_TRUE(unused.empty()) << "declared but unused in " << features.Describe() << ": " << unused;

    vtkShadeKitLightingEquation::Viewer viewer;
    viewer.Position = vec3(0.0);
    viewer.Direction = vec3(0, 0, 1);
    double worst = 0;
    for (int j = 0; j < Size; ++j)
    {
      for (int i = 0; i < Size; ++i)
      {
        vec3 N, P;
        CellGeometryOf(i, j, N, P);
        const vec3 expected = c.ShadingModel == Shading::Constant
          ? c.Material.Ambient + c.Material.Diffuse
          : vtkShadeKitLightingEquation::Colour(c.Model, c.Lights, c.Material, P, N, viewer);
        for (int k = 0; k < 3; ++k)
        {
          const double gpu = pixels[(j * Size + i) * 4 + k];
          ASSERT_TRUE(std::isfinite(gpu)) << "cell " << i << ", " << j;
          worst = std::max(worst, std::fabs(gpu - expected[k]) / std::max(1.0, std::fabs(expected[k])));
        }
      }
    }
    EXPECT_LT(worst, 2e-4) << features.Describe();
  }
}

TEST(ShaderVariantsOnGPU, TwoSidedColoursLitOncePerVertexMatchTheReferenceOnEachSide)
{
  // Gouraud (and flat, by the same function) light both sides at once under two-sided lighting:
  // a light reaches the side its N.L is positive on. Each side against the reference lit with N
  // and with -N; with a texture, the primary and secondary sums apart, added, where neither was
  // clamped (the reference's sum under 1).
  ShadeKitGPUGrid grid(Size);
  ASSERT_TRUE(grid.Ready()) << grid.GetError();
  for (const Case& c : Cases())
  {
    if (c.ShadingModel == Shading::Constant)
    {
      continue;
    }
    vtkShadeKitLightingModel twoSided = c.Model;
    twoSided.TwoSided = true;
    for (bool texture : { false, true })
    {
      for (bool back : { false, true })
      {
        SCOPED_TRACE(c.Name + (texture ? ", textured" : "") + (back ? ", back" : ", front"));
        auto features = vtkShadeKitShaderFeatures::FromScene(twoSided, c.Lights, c.Material, Shading::Gouraud);
        features.Texture = texture;
        ASSERT_TRUE(features.TwoSided);
        const std::string source = std::string("#version 150\n") +
          (c.Model.LocalViewer ? "#define SK_TEST_LOCAL_VIEWER\n" : "") +
          vtkShadeKitShaderBuilder::LightingSource(features) + "out vec4 colour;\nvoid main()\n{\n" + CellGeometry +
          "  vec3 front, back;\n  sk_front_and_back(P, N, V, vec3(0.0), front, back);\n" +
          (texture ? "  front += skFrontSecondary;\n  back += skBackSecondary;\n" : "") + "  colour = vec4(" +
          (back ? "back" : "front") + ", 1.0);\n}\n";
        std::string unused;
        const std::vector<float> pixels = RunCase(grid, source, features, c, unused);
        ASSERT_FALSE(pixels.empty()) << features.Describe() << " does not compile:\n" << grid.GetError();
        vtkShadeKitLightingEquation::Viewer viewer;
        viewer.Position = vec3(0.0);
        viewer.Direction = vec3(0, 0, 1);
        double worst = 0;
        int compared = 0;
        for (int j = 0; j < Size; ++j)
        {
          for (int i = 0; i < Size; ++i)
          {
            vec3 N, P;
            CellGeometryOf(i, j, N, P);
            const vec3 expected =
              vtkShadeKitLightingEquation::Colour(c.Model, c.Lights, c.Material, P, back ? -N : N, viewer);
            if (texture && std::max({ expected.x, expected.y, expected.z }) >= 0.999)
            {
              continue;
            }
            ++compared;
            for (int k = 0; k < 3; ++k)
            {
              const double gpu = pixels[(j * Size + i) * 4 + k];
              ASSERT_TRUE(std::isfinite(gpu)) << "cell " << i << ", " << j;
              worst = std::max(worst, std::fabs(gpu - std::clamp(expected[k], 0.0, 1.0)));
            }
          }
        }
        EXPECT_GT(compared, Size * Size / 4);
        EXPECT_LT(worst, 2e-4) << features.Describe();
      }
    }
  }
}

TEST(ShaderVariantsOnGPU, EveryChunkCompilesWithWhatComesBeforeIt)
{
  // Each chunk, in variants that take each of its branches, compiled by the driver after the
  // variant's preamble and the chunks before it only: none depends on text that follows it.
  ShadeKitGPUGrid grid(4);
  ASSERT_TRUE(grid.Ready()) << grid.GetError();
  const vtkShadeKitLightingModel model;
  vtkShadeKitLight spot = Spot(vec3(-1, 0.5, 0), vec3(0, 0, -1), 25, 4);
  spot.Ambient = vec3(0.1);
  spot.Attenuation = vec3(1, 0.1, 0);
  const std::vector<vtkShadeKitLight> lights = { Directional(vec3(-1, -1, -1)), Point(vec3(1, 1, -1)), spot };
  std::vector<vtkShadeKitShaderFeatures> variants;
  for (auto reflection : { Reflection::Lambert, Reflection::Phong, Reflection::Blinn, Reflection::CookTorrance })
  {
    for (auto shading : { Shading::Constant, Shading::Flat, Shading::Gouraud, Shading::Phong })
    {
      vtkShadeKitMaterial m = Material(reflection, vec3(0.5), 20);
      m.Emission = vec3(0.1);
      auto f = vtkShadeKitShaderFeatures::FromScene(model, lights, m, shading);
      variants.push_back(f);
      // The other branches: VTK's colours, per-fragment lighting, GL_FLAT, two-sided lighting, a
      // local viewer, the lecture's attenuation, shadows, Schlick's Fresnel, all features.
      f.ExternalColours = true;
      f.ProvokingVertex = shading == Shading::Flat;
      f.TwoSided = true;
      f.LocalViewer = true;
      f.LectureAttenuation = true;
      f.Fresnel = vtkShadeKitMaterial::Fresnel::Schlick;
      variants.push_back(f);
      f.LitPerFragment = shading != Shading::Constant;
      f.Shadows = true;
      variants.push_back(vtkShadeKitShaderFeatures::AllFeaturesOf(f));
    }
  }
  for (const auto& features : variants)
  {
    std::string source = "#version 150\n" + vtkShadeKitShaderBuilder::Preamble(features);
    for (const char* chunk : vtkShadeKitShaderBuilder::LightingChunks())
    {
      source += vtkShadeKitShaderChunk(chunk);
      const std::vector<float> pixels = grid.Run(source + "out vec4 colour;\nvoid main() { colour = vec4(0.0); }\n");
      ASSERT_FALSE(pixels.empty()) << chunk << " in " << features.Describe() << ":\n" << grid.GetError();
    }
  }
}
