// vtkShadeKitShaderBuilder: a feature absent from a scene is absent from its shader text.
#include "ShadeKitTestText.h"
#include "ShaderTestScenes.h"
#include "vtkShadeKitShaderBuilder.h"
#include "vtkShadeKitShaderChunks.h"

#include <gtest/gtest.h>

using namespace ShaderTest;
using Shading = vtkShadeKitShaderFeatures::Shading;
using Reflection = vtkShadeKitMaterial::Reflection;

namespace
{
// Whether the code (comments left out: they may name any feature) contains `what`.
bool Has(const std::string& text, const std::string& what)
{
  return ShadeKitWithoutComments(text).find(what) != std::string::npos;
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
  EXPECT_TRUE(Has(s, "SK_DIRECTIONAL_LIGHTS 1"));
  for (const char* absent : { "specular", "Specular", "sk_power", "sk_attenuation", "sk_spot", "SK_POINT_LIGHTS",
                              "SK_SPOT_LIGHTS", "skEmission", "Ambient[" })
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
  EXPECT_TRUE(Has(blinn, "sk_blinn_specular("));
  EXPECT_FALSE(Has(blinn, "sk_phong_specular("));
  vtkShadeKitMaterial ct = Material(Reflection::CookTorrance, vec3(1), 0);
  ct.FresnelModel = vtkShadeKitMaterial::Fresnel::Schlick;
  const std::string cook = Source(lights, ct);
  EXPECT_TRUE(Has(cook, "sk_fresnel_schlick(cosH"));
  EXPECT_FALSE(Has(cook, "sk_fresnel_exact("));
  EXPECT_FALSE(Has(cook, "skShininess"));
  EXPECT_TRUE(Has(cook, "sk_ggx_distribution("));
  const std::string lambert = Source(lights, Material(Reflection::Lambert, vec3(0.5), 10));
  EXPECT_FALSE(Has(lambert, "specular"));
}

TEST(ShaderBuilder, AttenuationAndSpotCodeOnlyWhenUsed)
{
  const std::string plain = Source({ Point(vec3(0, 0, 1)) }, vtkShadeKitMaterial());
  EXPECT_TRUE(Has(plain, "SK_POINT_LIGHTS 1"));
  EXPECT_FALSE(Has(plain, "sk_attenuation"));
  EXPECT_FALSE(Has(plain, "sk_spot"));
  const std::string attenuated = Source({ Point(vec3(0, 0, 1), vec3(0, 0, 1)) }, vtkShadeKitMaterial());
  EXPECT_TRUE(Has(attenuated, "sk_attenuation(skPointAttenuation[i]"));
  const std::string spot = Source({ Spot(vec3(0, 0, 1), vec3(0, 0, -1), 30, 2) }, vtkShadeKitMaterial());
  EXPECT_TRUE(Has(spot, "sk_spot(L, skSpotAxis[i]"));
  EXPECT_FALSE(Has(spot, "SK_POINT_LIGHTS"));
  EXPECT_FALSE(Has(spot, "SK_DIRECTIONAL_LIGHTS"));
}

TEST(ShaderBuilder, AmbientConventions)
{
  vtkShadeKitLight light = Point(vec3(0, 0, 1), vec3(1, 1, 0));
  light.Ambient = vec3(0.5);
  vtkShadeKitLightingModel lecture;
  lecture.AttenuationConvention = vtkShadeKitLightingModel::Attenuation::Lecture;
  EXPECT_TRUE(Has(Source({ light }, vtkShadeKitMaterial()), "colour += scale * skAmbient * skPointAmbient[i];"));
  EXPECT_TRUE(
    Has(Source({ light }, vtkShadeKitMaterial(), Shading::Phong, lecture), "colour += skAmbient * skPointAmbient[i];"));
  vtkShadeKitLightingModel dark;
  dark.GlobalAmbient = vec3(0.0);
  EXPECT_FALSE(
    Has(Source({ Directional(vec3(0, 0, -1)) }, vtkShadeKitMaterial(), Shading::Phong, dark), "skGlobalAmbient"));
}

TEST(ShaderBuilder, ConstantShadingHasNoLighting)
{
  const std::string s =
    Source({ Point(vec3(0, 0, 1), vec3(0, 0, 1)) }, Material(Reflection::Blinn, vec3(1), 30), Shading::Constant);
  EXPECT_TRUE(Has(s, "return skAmbient + skDiffuse;"));
  EXPECT_FALSE(Has(s,
                   "sk_"
                   "lambert"));
  EXPECT_FALSE(Has(s, "SK_POINT_LIGHTS"));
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
