// vtkShadeKitShaderBuilder: a feature absent from a scene is absent from the code its shader
// compiles (what the GLSL preprocessor keeps of the chunks, with the variant's #defines).
#include "ShadeKitGLSLActiveCode.h"
#include "ShaderTestScenes.h"
#include "vtkShadeKitLightingFormulas.h"
#include "vtkShadeKitShaderBuilder.h"
#include "vtkShadeKitShaderChunks.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace ShaderTest;
using Shading = vtkShadeKitShaderFeatures::Shading;
using Reflection = vtkShadeKitMaterial::Reflection;

namespace
{
// Whether the code the preprocessor keeps contains `what`, outside the shared formulas (every
// variant holds them all; the compiler drops those it does not call).
bool Has(const std::string& source, const std::string& what)
{
  std::string text = source;
  const std::string formulas = vtkShadeKitLightingFormulas::GLSLSource();
  const size_t at = text.find(formulas);
  EXPECT_NE(at, std::string::npos) << "the formulas are in every variant";
  if (at != std::string::npos)
  {
    text.erase(at, formulas.size());
  }
  return ShadeKitGLSLActiveCode(text).find(what) != std::string::npos;
}

// Whether the variant's preamble defines `macro` as `value`.
bool Defines(const std::string& source, const std::string& macro, int value)
{
  return source.find("#define " + macro + " " + std::to_string(value) + "\n") != std::string::npos;
}

std::string Source(const std::vector<vtkShadeKitLight>& lights, const vtkShadeKitMaterial& m,
                   Shading shading = Shading::Phong, vtkShadeKitLightingModel model = vtkShadeKitLightingModel())
{
  return vtkShadeKitShaderBuilder::LightingSource(vtkShadeKitShaderFeatures::FromScene(model, lights, m, shading));
}
} // namespace

TEST(ShaderBuilder, OneDirectionalLightWithoutSpecular)
{
  const std::string s = Source({ Directional(vec3(0, 0, -1)) }, vtkShadeKitMaterial());
  EXPECT_TRUE(Has(s, "sk_lambert(N, L)"));
  EXPECT_TRUE(Defines(s, "SK_DIRECTIONAL_LIGHTS", 1));
  EXPECT_TRUE(Defines(s, "SK_POINT_LIGHTS", 0));
  EXPECT_TRUE(Defines(s, "SK_SPOT_LIGHTS", 0));
  for (const char* absent : { "skSpecular", "Specular[", "_specular(", "sk_attenuation(", "sk_spot(", "skPoint",
                              "skSpot", "skEmission", "Ambient[" })
  {
    EXPECT_FALSE(Has(s, absent)) << absent;
  }
}

TEST(ShaderBuilder, EachReflectionModelBringsOnlyItsFormula)
{
  const std::vector<vtkShadeKitLight> lights = { Directional(vec3(0, 0, -1)) };
  const std::string phong = Source(lights, Material(Reflection::Phong, vec3(0.5), 10));
  EXPECT_TRUE(Has(phong, "sk_phong_specular("));
  EXPECT_FALSE(Has(phong, "sk_blinn_specular("));
  EXPECT_FALSE(Has(phong, "fresnel"));
  const std::string blinn = Source(lights, Material(Reflection::Blinn, vec3(0.5), 10));
  EXPECT_TRUE(Has(blinn, "sk_blinn_specular_half("));
  EXPECT_FALSE(Has(blinn, "sk_phong_specular("));
  vtkShadeKitMaterial ct = Material(Reflection::CookTorrance, vec3(1), 0);
  ct.FresnelModel = vtkShadeKitMaterial::Fresnel::Schlick;
  const std::string cook = Source(lights, ct);
  EXPECT_TRUE(Has(cook, "sk_fresnel_schlick(cosH"));
  EXPECT_FALSE(Has(cook, "sk_fresnel_exact("));
  EXPECT_FALSE(Has(cook, "skShininess"));
  EXPECT_TRUE(Has(cook, "sk_cook_torrance_specular("));
  const std::string lambert = Source(lights, Material(Reflection::Lambert, vec3(0.5), 10));
  EXPECT_FALSE(Has(lambert, "_specular("));
  EXPECT_FALSE(Has(lambert, "skSpecular"));
}

TEST(ShaderBuilder, AttenuationAndSpotCodeOnlyWhenUsed)
{
  const std::string plain = Source({ Point(vec3(0, 0, 1)) }, vtkShadeKitMaterial());
  EXPECT_TRUE(Defines(plain, "SK_POINT_LIGHTS", 1));
  EXPECT_FALSE(Has(plain, "sk_attenuation"));
  EXPECT_FALSE(Has(plain, "sk_spot"));
  const std::string attenuated = Source({ Point(vec3(0, 0, 1), vec3(0, 0, 1)) }, vtkShadeKitMaterial());
  EXPECT_TRUE(Has(attenuated, "sk_to_light(P, N, skPointPosition[i], skPointAttenuation[i], scale)"));
  EXPECT_TRUE(Has(attenuated, "sk_attenuation(k, length(toLight))"));
  const std::string spot = Source({ Spot(vec3(0, 0, 1), vec3(0, 0, -1), 30, 2) }, vtkShadeKitMaterial());
  EXPECT_TRUE(Has(spot, "sk_spot(L, skSpotAxis[i]"));
  EXPECT_FALSE(Has(spot, "skPoint"));
  EXPECT_FALSE(Has(spot, "skDirectional"));
}

TEST(ShaderBuilder, AmbientConventions)
{
  vtkShadeKitLight light = Point(vec3(0, 0, 1), vec3(1, 1, 0));
  light.Ambient = vec3(0.5);
  vtkShadeKitLightingModel lecture;
  lecture.AttenuationConvention = vtkShadeKitLightingModel::Attenuation::Lecture;
  const std::string opengl = Source({ light }, vtkShadeKitMaterial());
  EXPECT_TRUE(Has(opengl, "return scale * (lightAmbient);"));
  EXPECT_TRUE(Has(opengl, "skPointAmbient[i]"));
  const std::string unattenuated = Source({ light }, vtkShadeKitMaterial(), Shading::Phong, lecture);
  EXPECT_TRUE(Has(unattenuated, "return (lightAmbient);"));
  EXPECT_FALSE(Has(unattenuated, "scale * (lightAmbient)"));
  vtkShadeKitLightingModel dark;
  dark.GlobalAmbient = vec3(0.0);
  EXPECT_FALSE(
    Has(Source({ Directional(vec3(0, 0, -1)) }, vtkShadeKitMaterial(), Shading::Phong, dark), "skGlobalAmbient"));
}

TEST(ShaderBuilder, TheMaterialsOwnColoursAreMultipliedIntoTheLights)
{
  // Where the colours are the material's, the lights' uniforms hold the products (OpenGL's
  // gl_FrontLightProduct) and the shader multiplies by no material colour; VTK's colours, set per
  // vertex or fragment, multiply the lights' own.
  vtkShadeKitLight point = Point(vec3(0, 0, 1));
  point.Ambient = vec3(0.5);
  const vtkShadeKitMaterial shiny = Material(Reflection::Blinn, vec3(0.5), 10);
  auto f = vtkShadeKitShaderFeatures::FromScene(vtkShadeKitLightingModel(), { point }, shiny, Shading::Phong);
  const std::string own = vtkShadeKitShaderBuilder::LightingSource(f);
  for (const char* absent : { "skDiffuse", "skAmbient", "skSpecular" })
  {
    EXPECT_FALSE(Has(own, absent)) << absent;
  }
  EXPECT_TRUE(Has(own, "vec3 diffuse = (lightDiffuse) * sk_lambert(N, L);"));
  EXPECT_TRUE(Has(own, "colour += (skGlobalAmbient);"));
  f.ExternalColours = true;
  const std::string vtk = vtkShadeKitShaderBuilder::LightingSource(f);
  EXPECT_TRUE(Has(vtk, "vec3 diffuse = (skDiffuse * (lightDiffuse)) * sk_lambert(N, L);"));
  EXPECT_TRUE(Has(vtk, "return scale * (skAmbient * (lightAmbient));"));
  EXPECT_FALSE(Has(vtk, "skSpecular")) << "the specular colour is always the material's";
  // The values: products where the colours are the material's.
  vtkShadeKitMaterial m = shiny;
  m.Diffuse = vec3(0.5, 0.25, 1.0);
  point.Diffuse = vec3(0.5);
  for (bool external : { false, true })
  {
    f.ExternalColours = external;
    for (const auto& u : vtkShadeKitShaderBuilder::Uniforms(f, vtkShadeKitLightingModel(), { point }, m))
    {
      if (u.Name == "skPointDiffuse")
      {
        ASSERT_EQ(u.Values.size(), 3u);
        EXPECT_FLOAT_EQ(u.Values[1], external ? 0.5f : 0.125f);
      }
    }
  }
}

TEST(ShaderBuilder, BlinnSeenFromInfinityTakesEachDirectionalLightsHalfVectorFromAUniform)
{
  const std::vector<vtkShadeKitLight> lights = { Directional(vec3(0, 0, -1)) };
  const vtkShadeKitMaterial m = Material(Reflection::Blinn, vec3(0.5), 10);
  const std::string infinite = Source(lights, m);
  EXPECT_TRUE(Has(infinite, "uniform vec3 skDirectionalHalf[SK_DIRECTIONAL_LIGHTS];"));
  EXPECT_FALSE(Has(infinite, "sk_half_vector("));
  vtkShadeKitLightingModel local;
  local.LocalViewer = true;
  const std::string near = Source(lights, m, Shading::Phong, local);
  EXPECT_FALSE(Has(near, "skDirectionalHalf"));
  EXPECT_TRUE(Has(near, "sk_half_vector(skDirectionalToLight[i], V)"));
  // The value: normalize(L + V) with V = +z, in double on the CPU.
  auto f = vtkShadeKitShaderFeatures::FromScene(vtkShadeKitLightingModel(), { Directional(vec3(-1, 0, 0)) }, m,
                                                Shading::Phong);
  bool found = false;
  for (const auto& u :
       vtkShadeKitShaderBuilder::Uniforms(f, vtkShadeKitLightingModel(), { Directional(vec3(-1, 0, 0)) }, m))
  {
    if (u.Name == "skDirectionalHalf")
    {
      found = true;
      ASSERT_EQ(u.Values.size(), 3u);
      EXPECT_FLOAT_EQ(u.Values[0], static_cast<float>(std::sqrt(0.5)));
      EXPECT_FLOAT_EQ(u.Values[1], 0.0f);
      EXPECT_FLOAT_EQ(u.Values[2], static_cast<float>(std::sqrt(0.5)));
    }
  }
  EXPECT_TRUE(found);
}

TEST(ShaderBuilder, ConstantShadingHasNoLighting)
{
  const std::string s =
    Source({ Point(vec3(0, 0, 1), vec3(0, 0, 1)) }, Material(Reflection::Blinn, vec3(1), 30), Shading::Constant);
  EXPECT_TRUE(Has(s, "return skUnlitColour;"));
  EXPECT_EQ(vtkShadeKitShaderBuilder::Declarations(vtkShadeKitShaderFeatures::FromScene(
              vtkShadeKitLightingModel(), {}, vtkShadeKitMaterial(), Shading::Constant)),
            "uniform vec3 skUnlitColour;\n");
  EXPECT_FALSE(Has(s, "sk_lambert("));
  EXPECT_FALSE(Has(s, "skPoint"));
  EXPECT_TRUE(Defines(s, "SK_POINT_LIGHTS", 0));
}

TEST(ShaderBuilder, VariantsAreBuiltOncePerKey)
{
  const vtkShadeKitMaterial m = Material(Reflection::Phong, vec3(0.3), 7);
  const vtkShadeKitLightingModel model;
  const auto before = vtkShadeKitShaderBuilder::CachedVariants();
  const std::string& first = vtkShadeKitShaderBuilder::LightingSource(vtkShadeKitShaderFeatures::FromScene(
    model, { Directional(vec3(0, 0, -1)), Directional(vec3(0, 1, -1)), Directional(vec3(1, 0, -1)) }, m,
    Shading::Phong));
  const auto after = vtkShadeKitShaderBuilder::CachedVariants();
  const std::string& again = vtkShadeKitShaderBuilder::LightingSource(vtkShadeKitShaderFeatures::FromScene(
    model, { Directional(vec3(0, 1, -1)), Directional(vec3(0, 0, -1)), Directional(vec3(2, 0, -1)) }, m,
    Shading::Phong));
  EXPECT_EQ(after, before + 1);
  EXPECT_EQ(vtkShadeKitShaderBuilder::CachedVariants(), after);
  EXPECT_EQ(&first, &again);
}

TEST(ShaderBuilder, UniformsMatchTheDeclarations)
{
  vtkShadeKitLight light = Spot(vec3(0, 0, 1), vec3(0, 0, -2), 30, 2);
  light.Attenuation = vec3(1, 0.5, 0);
  light.Ambient = vec3(0.1);
  vtkShadeKitMaterial m = Material(Reflection::Blinn, vec3(0.5), 10);
  m.Emission = vec3(0.2);
  const vtkShadeKitLightingModel model;
  const auto f = vtkShadeKitShaderFeatures::FromScene(model, { light, Directional(vec3(0, 0, -1)) }, m, Shading::Phong);
  const std::string& s = vtkShadeKitShaderBuilder::LightingSource(f);
  const auto uniforms = vtkShadeKitShaderBuilder::Uniforms(f, model, { light, Directional(vec3(0, 0, -1)) }, m);
  size_t declared = 0;
  for (size_t at = s.find("\nuniform "); at != std::string::npos; at = s.find("\nuniform ", at + 1))
  {
    ++declared;
  }
  EXPECT_EQ(uniforms.size(), declared);
  for (const auto& u : uniforms)
  {
    EXPECT_TRUE(Has(s, " " + u.Name + ";") || Has(s, " " + u.Name + "[")) << u.Name << " is not declared";
    if (u.Name == "skSpotAxis")
    {
      ASSERT_EQ(u.Values.size(), 3u);
      EXPECT_FLOAT_EQ(u.Values[2], -1.0f) << "axes are normalised";
    }
    if (u.Name == "skDirectionalToLight")
    {
      EXPECT_FLOAT_EQ(u.Values[2], 1.0f) << "towards the light: minus the travel direction";
    }
  }
}

TEST(ShaderBuilder, ActiveCodeKeepsOnlyTheBranchesTaken)
{
  // The test's own preprocessor, on which the tests above rely.
  const std::string code = ShadeKitGLSLActiveCode("#define A 1\n#define B 0\n#define F(x) g(x)\n"
                                                  "#if A && !B\none F(2)\n#elif A\ntwo\n#else\nthree\n#endif\n"
                                                  "#if B || (A == 2)\nfour\n#endif\n#ifdef A\nfive\n#endif\n");
  EXPECT_EQ(code, "one g(2)\nfive\n");
}

TEST(ShaderBuilder, EveryChunkIsGuardedAndBalanced)
{
  // A chunk is a whole file of GLSL: its #if and #endif pair up, and no placeholder is left for
  // text substitution.
  for (const char* chunk : vtkShadeKitShaderBuilder::LightingChunks())
  {
    const std::string& text = vtkShadeKitShaderChunk(chunk);
    EXPECT_NO_THROW(ShadeKitGLSLActiveCode(text)) << chunk;
    EXPECT_EQ(text.find("//SK::"), std::string::npos) << chunk;
    EXPECT_EQ(text.find('@'), std::string::npos) << chunk;
  }
}
