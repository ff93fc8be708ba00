// vtkShadeKitLightingEquation: OpenGL's equation term by term, both attenuation conventions,
// every reflection model, and the numerical extremes of the shading issue.
#include "vtkShadeKitLightingEquation.h"
#include "vtkShadeKitLightingFormulas.h"
#include "vtkShadeKitTextureEnvironment.h"

#include <gtest/gtest.h>

#include <cmath>

using vtkShadeKitGLSL::vec3;
using Equation = vtkShadeKitLightingEquation;

namespace
{
void ExpectNear(const vec3& actual, const vec3& expected, double tolerance = 1e-12)
{
  for (int i = 0; i < 3; ++i)
  {
    EXPECT_NEAR(actual[i], expected[i], tolerance) << "component " << i;
  }
}

bool Finite(const vec3& v)
{
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

vtkShadeKitLight Directional(vec3 direction)
{
  vtkShadeKitLight light;
  light.Kind = vtkShadeKitLight::Type::Directional;
  light.Direction = direction;
  return light;
}

vtkShadeKitLight Point(vec3 position, vec3 attenuation = vec3(1, 0, 0))
{
  vtkShadeKitLight light;
  light.Kind = vtkShadeKitLight::Type::Point;
  light.Position = position;
  light.Attenuation = attenuation;
  return light;
}

vtkShadeKitMaterial Shiny(double shininess,
                          vtkShadeKitMaterial::Reflection model = vtkShadeKitMaterial::Reflection::Blinn)
{
  vtkShadeKitMaterial m;
  m.Ambient = vec3(0.1, 0.2, 0.3);
  m.Diffuse = vec3(0.5, 0.4, 0.3);
  m.Specular = vec3(0.25, 0.25, 0.25);
  m.Emission = vec3(0.01, 0.02, 0.03);
  m.Shininess = shininess;
  m.Model = model;
  return m;
}

const Equation::Viewer Front; // infinite viewer along +z
const double Degree = vtkShadeKitGLSL::SK_PI / 180.0;
const vec3 Origin(0, 0, 0), Up(0, 0, 1);
} // namespace

TEST(LightingEquation, HeadOnIsTheSumOfOpenGLsTerms)
{
  vtkShadeKitLightingModel model;
  vtkShadeKitLight light = Directional(vec3(0, 0, -1));
  light.Ambient = vec3(0.5, 0.5, 0.5);
  const vtkShadeKitMaterial m = Shiny(10);
  const auto t = Equation::Evaluate(model, { light }, m, Origin, Up, Front);
  // N.L = 1 and H = N: every term at full strength.
  ExpectNear(t.Emission, m.Emission);
  ExpectNear(t.Ambient, m.Ambient * model.GlobalAmbient + m.Ambient * light.Ambient);
  ExpectNear(t.Diffuse, m.Diffuse);
  ExpectNear(t.Specular, m.Specular);
}

TEST(LightingEquation, SumsSeveralLights)
{
  vtkShadeKitLightingModel model;
  vtkShadeKitMaterial m = Shiny(1, vtkShadeKitMaterial::Reflection::Lambert);
  vtkShadeKitLight red = Directional(vec3(0, 0, -1)), blue = Directional(vec3(0, 0, -1));
  red.Diffuse = vec3(1, 0, 0);
  blue.Diffuse = vec3(0, 0, 1);
  const auto both = Equation::Evaluate(model, { red, blue }, m, Origin, Up, Front);
  ExpectNear(both.Diffuse, vec3(m.Diffuse.x, 0, m.Diffuse.z));
}

TEST(LightingEquation, AttenuationConventionsDifferOnlyInTheLightsAmbient)
{
  vtkShadeKitLight light = Point(vec3(0, 0, 2), vec3(1, 0.5, 0.25)); // att = 1/3 at d = 2
  light.Ambient = vec3(0.3, 0.3, 0.3);
  const vtkShadeKitMaterial m = Shiny(10);
  vtkShadeKitLightingModel opengl, lecture;
  lecture.AttenuationConvention = vtkShadeKitLightingModel::Attenuation::Lecture;
  const auto a = Equation::Evaluate(opengl, { light }, m, Origin, Up, Front);
  const auto b = Equation::Evaluate(lecture, { light }, m, Origin, Up, Front);
  ExpectNear(a.Diffuse, m.Diffuse * (1.0 / 3.0));
  ExpectNear(a.Diffuse, b.Diffuse);
  ExpectNear(a.Specular, b.Specular);
  ExpectNear(a.Ambient, m.Ambient * opengl.GlobalAmbient + m.Ambient * light.Ambient * (1.0 / 3.0));
  ExpectNear(b.Ambient, m.Ambient * lecture.GlobalAmbient + m.Ambient * light.Ambient);
}

TEST(LightingEquation, SpotLightsOnlyInsideTheirCone)
{
  vtkShadeKitLightingModel model;
  vtkShadeKitLight spot = Point(vec3(0, 0, 1));
  spot.Kind = vtkShadeKitLight::Type::Spot;
  spot.Direction = vec3(0, 0, -1);
  spot.SpotCutoff = 30;
  spot.SpotExponent = 2;
  const vtkShadeKitMaterial m = Shiny(0, vtkShadeKitMaterial::Reflection::Lambert);
  const vec3 inside(std::tan(20 * Degree), 0, 0), outside(std::tan(40 * Degree), 0, 0);
  const auto in = Equation::Evaluate(model, { spot }, m, inside, Up, Front);
  const auto out = Equation::Evaluate(model, { spot }, m, outside, Up, Front);
  const double c = std::cos(20 * Degree);
  EXPECT_NEAR(in.Diffuse.x, m.Diffuse.x * c * c * c, 1e-12); // N.L * spot^2
  ExpectNear(out.Diffuse, vec3(0, 0, 0));
  spot.SpotCutoff = 180; // no cone: OpenGL ignores the exponent
  EXPECT_NEAR(Equation::Evaluate(model, { spot }, m, outside, Up, Front).Diffuse.x, m.Diffuse.x * std::cos(40 * Degree),
              1e-12);
}

TEST(LightingEquation, PhongAndBlinnAgreeAtTheMirrorDirection)
{
  vtkShadeKitLightingModel model;
  const vtkShadeKitLight light = Directional(vec3(-1, 0, -1)); // arrives at 45 degrees
  Equation::Viewer mirror;
  mirror.Direction = vtkShadeKitGLSL::normalize(vec3(-1, 0, 1));
  const auto phong =
    Equation::Evaluate(model, { light }, Shiny(80, vtkShadeKitMaterial::Reflection::Phong), Origin, Up, mirror);
  const auto blinn =
    Equation::Evaluate(model, { light }, Shiny(80, vtkShadeKitMaterial::Reflection::Blinn), Origin, Up, mirror);
  ExpectNear(phong.Specular, vec3(0.25, 0.25, 0.25), 1e-12);
  ExpectNear(blinn.Specular, vec3(0.25, 0.25, 0.25), 1e-12);
  const auto lambert =
    Equation::Evaluate(model, { light }, Shiny(80, vtkShadeKitMaterial::Reflection::Lambert), Origin, Up, mirror);
  ExpectNear(lambert.Specular, vec3(0, 0, 0));
}

TEST(LightingEquation, LocalViewerUsesTheEyePosition)
{
  vtkShadeKitLightingModel model;
  model.LocalViewer = true;
  const vtkShadeKitLight light = Directional(vec3(0, 0, -1));
  Equation::Viewer eye;
  eye.Position = vec3(1, 0, 1); // 45 degrees off the normal, seen from the origin
  eye.Direction = vec3(0, 0, 1);
  const auto local = Equation::Evaluate(model, { light }, Shiny(10), Origin, Up, eye);
  const double nh = std::cos(22.5 * Degree);
  EXPECT_NEAR(local.Specular.x, 0.25 * std::pow(nh, 10), 1e-12);
  model.LocalViewer = false; // then the eye's direction, straight above: full highlight
  EXPECT_NEAR(Equation::Evaluate(model, { light }, Shiny(10), Origin, Up, eye).Specular.x, 0.25, 1e-12);
}

TEST(LightingEquation, ShininessZeroIsKsTimesIlWhereLit)
{
  vtkShadeKitLightingModel model;
  const vtkShadeKitMaterial m = Shiny(0);
  for (double degrees : { 0.0, 45.0, 89.0 })
  {
    const vtkShadeKitLight light = Directional(vec3(-std::sin(degrees * Degree), 0, -std::cos(degrees * Degree)));
    ExpectNear(Equation::Evaluate(model, { light }, m, Origin, Up, Front).Specular, m.Specular);
  }
  const vtkShadeKitLight behind = Directional(vec3(0, 0, 1)); // N.L < 0: f_i = 0
  ExpectNear(Equation::Evaluate(model, { behind }, m, Origin, Up, Front).Specular, vec3(0, 0, 0));
}

TEST(LightingEquation, HugeShininessShrinksTheHighlightButNeverBreaks)
{
  vtkShadeKitLightingModel model;
  const vtkShadeKitLight light = Directional(vec3(0, 0, -1));
  Equation::Viewer slightly;
  slightly.Direction = vtkShadeKitGLSL::normalize(vec3(0.05, 0, 1)); // 2.9 degrees off
  double previous = 1.0;
  for (double n : { 1.0, 10.0, 1e3, 1e6 })
  {
    for (auto reflection : { vtkShadeKitMaterial::Reflection::Phong, vtkShadeKitMaterial::Reflection::Blinn })
    {
      const vtkShadeKitMaterial m = Shiny(n, reflection);
      const vec3 peak = Equation::Evaluate(model, { light }, m, Origin, Up, Front).Specular;
      ExpectNear(peak, m.Specular); // at the mirror direction the highlight is always Ks
      const vec3 off = Equation::Evaluate(model, { light }, m, Origin, Up, slightly).Specular;
      EXPECT_TRUE(Finite(off));
      EXPECT_GE(off.x, 0.0);
      if (reflection == vtkShadeKitMaterial::Reflection::Blinn)
      {
        EXPECT_LT(off.x, previous) << n;
        previous = off.x;
      }
    }
  }
  EXPECT_LT(previous, 1e-100); // n = 1e6: gone 2.9 degrees away
}

TEST(LightingEquation, GrazingLightIsSmallAndFinite)
{
  vtkShadeKitLightingModel model;
  const vtkShadeKitLight light = Directional(vec3(-1, 0, -1e-7)); // N.L about 1e-7
  for (auto reflection : { vtkShadeKitMaterial::Reflection::Phong, vtkShadeKitMaterial::Reflection::Blinn,
                           vtkShadeKitMaterial::Reflection::CookTorrance })
  {
    const auto t = Equation::Evaluate(model, { light }, Shiny(30, reflection), Origin, Up, Front);
    EXPECT_TRUE(Finite(t.Total()));
    if (reflection == vtkShadeKitMaterial::Reflection::CookTorrance)
    {
      EXPECT_GT(t.Diffuse.x, 0.0); // less the Fresnel reflectance
      EXPECT_LT(t.Diffuse.x, 0.5 * 1e-7);
    }
    else
    {
      EXPECT_NEAR(t.Diffuse.x, 0.5 * 1e-7, 1e-15);
    }
  }
}

TEST(LightingEquation, PointLightOnTheSurfaceIsFinite)
{
  vtkShadeKitLightingModel model;
  vtkShadeKitMaterial m = Shiny(20);
  const vtkShadeKitLight onSurface = Point(Origin, vec3(0, 0, 1)); // d = 0 and c0 = 0
  const vec3 c = Equation::Colour(model, { onSurface }, m, Origin, Up, Front);
  EXPECT_TRUE(Finite(c));
  ExpectNear(Equation::Clamp(c), vec3(1, 1, 1));
  m.Specular = vec3(0, 0, 0);
  EXPECT_EQ(Equation::Evaluate(model, { onSurface }, m, Origin, Up, Front).Specular.x, 0.0);
}

TEST(LightingEquation, HighDynamicRangeIsClampedOnOutput)
{
  vtkShadeKitLightingModel model;
  vtkShadeKitLight light = Directional(vec3(0, 0, -1));
  light.Diffuse = light.Specular = vec3(1e4, 1e4, 1e4);
  const vec3 c = Equation::Colour(model, { light }, Shiny(10), Origin, Up, Front);
  EXPECT_GT(c.x, 1000.0);
  ExpectNear(Equation::Clamp(c), vec3(1, 1, 1));
  EXPECT_TRUE(std::isnan(Equation::Clamp(vec3(std::nan(""), 0, 0)).x)); // NaN stays visible
}

TEST(LightingEquation, ZeroNormalIsLitAsFacingTheViewer)
{
  vtkShadeKitLightingModel model;
  const vtkShadeKitLight light = Directional(vec3(0, 0, -1));
  const vec3 c = Equation::Colour(model, { light }, Shiny(10), Origin, vec3(0, 0, 0), Front);
  EXPECT_TRUE(Finite(c));
  ExpectNear(c, Equation::Colour(model, { light }, Shiny(10), Origin, Up, Front));
}

TEST(LightingEquation, TwoSidedLightingFlipsTheNormalAndUsesTheBackMaterial)
{
  vtkShadeKitLightingModel model;
  const vtkShadeKitLight light = Directional(vec3(0, 0, -1));
  vtkShadeKitMaterial front = Shiny(10), back = Shiny(10);
  back.Diffuse = vec3(0, 1, 0);
  const vec3 away(0, 0, -1);
  EXPECT_EQ(Equation::Evaluate(model, { light }, front, Origin, away, Front, &back).Diffuse.y, 0.0);
  model.TwoSided = true;
  ExpectNear(Equation::Evaluate(model, { light }, front, Origin, away, Front, &back).Diffuse, vec3(0, 1, 0));
}

TEST(LightingEquation, CookTorranceIsItsFormulaAtTheMirrorDirection)
{
  using namespace vtkShadeKitGLSL;
  vtkShadeKitLightingModel model;
  vtkShadeKitMaterial m = Shiny(0, vtkShadeKitMaterial::Reflection::CookTorrance);
  m.Specular = vec3(1, 1, 1);
  m.Roughness = 0.3;
  for (double degrees : { 0.0, 60.0, 80.0 })
  {
    const vtkShadeKitLight light = Directional(vec3(-std::sin(degrees * Degree), 0, -std::cos(degrees * Degree)));
    Equation::Viewer mirror;
    mirror.Direction = vec3(-std::sin(degrees * Degree), 0, std::cos(degrees * Degree));
    const double c = std::cos(degrees * Degree);
    const double alpha = m.Roughness * m.Roughness;
    const double expected =
      sk_fresnel_exact(c, 1.5) * SK_PI * sk_ggx_distribution(Up, Up, alpha) * sk_smith_ggx(c, c, alpha) / (4.0 * c);
    const auto t = Equation::Evaluate(model, { light }, m, Origin, Up, mirror);
    EXPECT_NEAR(t.Specular.x, expected, 1e-9 * expected) << degrees;
    // Energy the Fresnel term reflects is taken from the diffuse term.
    EXPECT_NEAR(t.Diffuse.x, m.Diffuse.x * c * (1.0 - sk_fresnel_exact(c, 1.5)), 1e-12) << degrees;
    m.FresnelModel = vtkShadeKitMaterial::Fresnel::Schlick;
    const auto schlick = Equation::Evaluate(model, { light }, m, Origin, Up, mirror);
    EXPECT_NEAR(schlick.Specular.x / t.Specular.x, sk_fresnel_schlick(c, 1.5) / sk_fresnel_exact(c, 1.5), 1e-9);
    m.FresnelModel = vtkShadeKitMaterial::Fresnel::Exact;
  }
}

TEST(LightingEquation, CookTorranceMetalHasNoDiffuseAndItsColourAsF0)
{
  vtkShadeKitLightingModel model;
  vtkShadeKitMaterial gold = Shiny(0, vtkShadeKitMaterial::Reflection::CookTorrance);
  gold.Diffuse = vec3(1.0, 0.78, 0.34);
  gold.Specular = vec3(1, 1, 1);
  gold.Metallic = 1.0;
  const vtkShadeKitLight light = Directional(vec3(0, 0, -1));
  const auto t = Equation::Evaluate(model, { light }, gold, Origin, Up, Front);
  ExpectNear(t.Diffuse, vec3(0, 0, 0));
  // Head-on, Schlick's F is F0 = the metal's colour: the highlight is tinted by it.
  EXPECT_NEAR(t.Specular.y / t.Specular.x, 0.78, 1e-12);
  EXPECT_NEAR(t.Specular.z / t.Specular.x, 0.34, 1e-12);
}

//------------------------------------------------------------------------------
// OpenGL 2.1's table 3.22 and colour sum, entry by entry.
TEST(TextureEnvironment, EachModeIsOpenGLsTableWithTheSpecularAddedAfter)
{
  using Env = vtkShadeKitTextureEnvironment;
  const Env::Colour primary{ vec3(0.5, 0.4, 0.2), 0.8 };
  const vec3 secondary(0.1, 0.2, 0.3);
  const Env::Texel rgb{ vec3(0.2, 0.6, 1.0), 1.0, false };
  const Env::Texel rgba{ vec3(0.2, 0.6, 1.0), 0.25, true };
  const auto expect = [](const Env::Colour& c, vec3 rgbExpected, double alpha)
  {
    EXPECT_NEAR(c.RGB.x, rgbExpected.x, 1e-15);
    EXPECT_NEAR(c.RGB.y, rgbExpected.y, 1e-15);
    EXPECT_NEAR(c.RGB.z, rgbExpected.z, 1e-15);
    EXPECT_NEAR(c.Alpha, alpha, 1e-15);
  };
  expect(Env::Apply(Env::Mode::Modulate, primary, rgb, secondary), vec3(0.1, 0.24, 0.2) + secondary, 0.8);
  expect(Env::Apply(Env::Mode::Modulate, primary, rgba, secondary), vec3(0.1, 0.24, 0.2) + secondary, 0.2);
  expect(Env::Apply(Env::Mode::Replace, primary, rgb, secondary), rgb.Colour + secondary, 0.8);
  expect(Env::Apply(Env::Mode::Replace, primary, rgba, secondary), rgba.Colour + secondary, 0.25);
  expect(Env::Apply(Env::Mode::Decal, primary, rgb, secondary), rgb.Colour + secondary, 0.8);
  expect(Env::Apply(Env::Mode::Decal, primary, rgba, secondary), primary.RGB * 0.75 + rgba.Colour * 0.25 + secondary,
         0.8);
  // A highlight keeps the light's colour on a black texel, and the sum is not clamped.
  const Env::Texel black{ vec3(0.0), 1.0, false };
  expect(Env::Apply(Env::Mode::Modulate, primary, black, vec3(1.5)), vec3(1.5), 0.8);
}

TEST(TextureEnvironment, ModesAreFoundByName)
{
  vtkShadeKitTextureEnvironment::Mode mode = vtkShadeKitTextureEnvironment::Mode::Modulate;
  EXPECT_TRUE(vtkShadeKitTextureEnvironment::ModeFromName("decal", mode));
  EXPECT_EQ(mode, vtkShadeKitTextureEnvironment::Mode::Decal);
  EXPECT_TRUE(vtkShadeKitTextureEnvironment::ModeFromName("replace", mode));
  EXPECT_EQ(mode, vtkShadeKitTextureEnvironment::Mode::Replace);
  EXPECT_FALSE(vtkShadeKitTextureEnvironment::ModeFromName("blend", mode));
  EXPECT_FALSE(vtkShadeKitTextureEnvironment::ModeFromName(nullptr, mode));
  EXPECT_EQ(mode, vtkShadeKitTextureEnvironment::Mode::Replace);
}
