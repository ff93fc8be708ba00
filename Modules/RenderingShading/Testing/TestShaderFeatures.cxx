// vtkShadeKitShaderFeatures: what a scene uses, and nothing more, in its key.
#include "ShaderTestScenes.h"

#include <gtest/gtest.h>

#include <set>

using namespace ShaderTest;
using Shading = vtkShadeKitShaderFeatures::Shading;
using Reflection = vtkShadeKitMaterial::Reflection;

TEST(ShaderFeatures, DefaultSceneNeedsLittle)
{
  // OpenGL's defaults: specular 0, emission 0, one directional light without attenuation.
  const auto f = vtkShadeKitShaderFeatures::FromScene(vtkShadeKitLightingModel(), { Directional(vec3(0, 0, -1)) },
                                                      vtkShadeKitMaterial(), Shading::Gouraud);
  EXPECT_EQ(f.DirectionalLights, 1);
  EXPECT_EQ(f.PointLights + f.SpotLights, 0);
  EXPECT_FALSE(f.Specular);
  EXPECT_FALSE(f.Emission);
  EXPECT_FALSE(f.Attenuation);
  EXPECT_FALSE(f.LightAmbient);
  EXPECT_TRUE(f.GlobalAmbient);
  EXPECT_EQ(f.Describe(), "gouraud blinn directional=1 point=0 spot=0 global-ambient");
}

TEST(ShaderFeatures, SpecularOnlyWithAColourAndAModel)
{
  const vtkShadeKitLightingModel model;
  const std::vector<vtkShadeKitLight> lights = { Directional(vec3(0, 0, -1)) };
  EXPECT_TRUE(
    vtkShadeKitShaderFeatures::FromScene(model, lights, Material(Reflection::Phong, vec3(0.5), 10), Shading::Phong)
      .Specular);
  EXPECT_FALSE(
    vtkShadeKitShaderFeatures::FromScene(model, lights, Material(Reflection::Phong, vec3(0.0), 10), Shading::Phong)
      .Specular);
  EXPECT_FALSE(
    vtkShadeKitShaderFeatures::FromScene(model, lights, Material(Reflection::Lambert, vec3(0.5), 10), Shading::Phong)
      .Specular);
  // Cook-Torrance keeps its Fresnel term even without a specular colour: it also dims diffuse.
  EXPECT_TRUE(vtkShadeKitShaderFeatures::FromScene(model, lights, Material(Reflection::CookTorrance, vec3(0.0), 10),
                                                   Shading::Phong)
                .Specular);
}

TEST(ShaderFeatures, LightTypesAttenuationAndSpots)
{
  const auto f = vtkShadeKitShaderFeatures::FromScene(
    vtkShadeKitLightingModel(),
    { Point(vec3(0, 0, 1)), Spot(vec3(0, 0, 1), vec3(0, 0, -1), 180, 5), Spot(vec3(1, 0, 1), vec3(0, 0, -1), 30, 5) },
    vtkShadeKitMaterial(), Shading::Phong);
  EXPECT_EQ(f.PointLights, 2) << "a 180 degree spot is a point light";
  EXPECT_EQ(f.SpotLights, 1);
  EXPECT_FALSE(f.Attenuation) << "all at (1, 0, 0)";
  const auto g = vtkShadeKitShaderFeatures::FromScene(
    vtkShadeKitLightingModel(), { Point(vec3(0, 0, 1), vec3(1, 0, 0.1)) }, vtkShadeKitMaterial(), Shading::Phong);
  EXPECT_TRUE(g.Attenuation);
}

TEST(ShaderFeatures, KeysTellVariantsApart)
{
  std::set<std::uint64_t> keys;
  const vtkShadeKitLightingModel model;
  for (auto shading : { Shading::Flat, Shading::Gouraud, Shading::Phong })
  {
    for (auto reflection : { Reflection::Lambert, Reflection::Phong, Reflection::Blinn, Reflection::CookTorrance })
    {
      for (int lights = 1; lights <= 16; lights *= 2)
      {
        std::vector<vtkShadeKitLight> many(lights, Directional(vec3(0, 0, -1)));
        keys.insert(
          vtkShadeKitShaderFeatures::FromScene(model, many, Material(reflection, vec3(0.5), 20), shading).Key());
      }
    }
  }
  EXPECT_EQ(keys.size(), 3u * 4u * 5u);
  const auto a =
    vtkShadeKitShaderFeatures::FromScene(model, { Directional(vec3(0, 0, -1)) }, vtkShadeKitMaterial(), Shading::Phong);
  const auto b = vtkShadeKitShaderFeatures::FromScene(model, { Directional(vec3(1, 0, -1), vec3(0.3)) },
                                                      vtkShadeKitMaterial(), Shading::Phong);
  EXPECT_EQ(a.Key(), b.Key()) << "values are uniforms, not part of the key";
}

TEST(ShaderFeatures, ConstantShadingNeedsNoLights)
{
  const auto f =
    vtkShadeKitShaderFeatures::FromScene(vtkShadeKitLightingModel(), { Point(vec3(0, 0, 1), vec3(0, 0, 1)) },
                                         Material(Reflection::Blinn, vec3(1), 10), Shading::Constant);
  EXPECT_EQ(f.PointLights, 0);
  EXPECT_FALSE(f.Specular);
  EXPECT_EQ(f.Describe(), "constant");
}

TEST(ShaderFeatures, EveryFlagOfTheTableHasItsOwnBitAndName)
{
  std::set<std::uint64_t> keys;
  const vtkShadeKitShaderFeatures none;
  keys.insert(none.Key());
  for (const auto& flag : vtkShadeKitShaderFeatureFlags)
  {
    vtkShadeKitShaderFeatures f;
    f.*flag.Member = true;
    EXPECT_TRUE(keys.insert(f.Key()).second) << flag.Name << " shares a key";
    EXPECT_NE(f.Describe().find(std::string(" ") + flag.Name), std::string::npos) << f.Describe();
    EXPECT_EQ(none.Describe().find(std::string(" ") + flag.Name), std::string::npos) << flag.Name;
  }
}

TEST(ShaderFeatures, LightCountsBeyondAByteStayApart)
{
  // A count was once packed in 8 bits: 256 lights took the key of none.
  std::set<std::uint64_t> keys;
  for (int count : { 0, 1, 255, 256, 257, 1000 })
  {
    vtkShadeKitShaderFeatures f;
    f.SpotLights = count;
    EXPECT_TRUE(keys.insert(f.Key()).second) << count;
    f.SpotLights = 0;
    f.PointLights = count;
    if (count > 0)
    {
      EXPECT_TRUE(keys.insert(f.Key()).second) << count;
    }
  }
}
