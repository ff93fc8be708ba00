// The shared formulas (glsl/shadekit_lighting.glsl as C++): the numbers of docs/lighting.md
// section 6, and every formula defined on its whole domain.
#include "ShadeKitTestText.h"
#include "vtkShadeKitLightingEquation.h"
#include "vtkShadeKitLightingFormulas.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

using namespace vtkShadeKitGLSL;

namespace
{
double Radians(double degrees)
{
  return degrees * SK_PI / 180.0;
}

struct Worst
{
  double Absolute = 0, AbsoluteAt = 0, Relative = 0, RelativeAt = 0;
};

// Schlick against the exact Fresnel reflectance, every 0.01 degree from 0 to 90.
Worst SchlickError(double eta)
{
  Worst w;
  for (int i = 0; i <= 9000; ++i)
  {
    const double degrees = i / 100.0;
    const double c = std::cos(Radians(degrees));
    const double exact = sk_fresnel_exact(c, eta);
    const double error = std::fabs(sk_fresnel_schlick(c, eta) - exact);
    if (error > w.Absolute)
    {
      w.Absolute = error;
      w.AbsoluteAt = degrees;
    }
    if (exact > 0 && error / exact > w.Relative)
    {
      w.Relative = error / exact;
      w.RelativeAt = degrees;
    }
  }
  return w;
}
} // namespace

TEST(LightingFormulas, PowerHasNoUndefinedCases)
{
  EXPECT_EQ(sk_power(0.0, 0.0), 1.0); // Mesa's shininess-0 path: never pow(0, 0)
  EXPECT_EQ(sk_power(-0.5, 0.0), 1.0);
  EXPECT_EQ(sk_power(-0.5, 2.0), 0.0); // never pow(negative, y)
  EXPECT_EQ(sk_power(0.0, 1e6), 0.0);
  EXPECT_EQ(sk_power(1.0 + 1e-9, 1e6), 1.0); // interpolated dot products slightly above 1
  EXPECT_DOUBLE_EQ(sk_power(0.5, 2.0), 0.25);
}

TEST(LightingFormulas, AttenuationIsOpenGLsAndFinite)
{
  EXPECT_DOUBLE_EQ(sk_attenuation(vec3(1, 0, 0), 10.0), 1.0);
  EXPECT_DOUBLE_EQ(sk_attenuation(vec3(1, 0.5, 0.25), 2.0), 1.0 / 3.0);
  EXPECT_DOUBLE_EQ(sk_attenuation(vec3(0, 0, 1), 4.0), 1.0 / 16.0); // 1/d^2
  const double atZero = sk_attenuation(vec3(0, 0, 1), 0.0);         // light on the surface
  EXPECT_TRUE(std::isfinite(atZero));
  EXPECT_EQ(atZero * 0.0, 0.0); // a zero term stays zero: no inf * 0
}

TEST(LightingFormulas, SpotConeBoundaryBelongsToTheCone)
{
  const vec3 axis(0, 0, -1);
  const double cutoff = std::cos(Radians(30));
  const vec3 onBoundary(-std::sin(Radians(30)), 0, std::cos(Radians(30))); // L: surface to light
  EXPECT_GT(sk_spot(normalize(onBoundary), axis, std::cos(Radians(30)) - 1e-15, 0.0), 0.0);
  EXPECT_EQ(sk_spot(vec3(0, 0, 1), axis, cutoff, 0.0), 1.0);
  const vec3 outside = normalize(vec3(-std::sin(Radians(31)), 0, std::cos(Radians(31))));
  EXPECT_EQ(sk_spot(outside, axis, cutoff, 0.0), 0.0);
  const vec3 inside = normalize(vec3(-std::sin(Radians(20)), 0, std::cos(Radians(20))));
  EXPECT_NEAR(sk_spot(inside, axis, cutoff, 8.0), std::pow(std::cos(Radians(20)), 8.0), 1e-12);
  // 180 degrees: no cone, and the exponent is not applied (OpenGL).
  EXPECT_EQ(sk_spot(vec3(1, 0, 0), axis, -1.0, 50.0), 1.0);
}

TEST(LightingFormulas, BlinnNeedsAboutFourTimesPhongsExponent)
{
  // docs/lighting.md, section 6: n = 10 -> 40.7, 50 -> 200.7, 100 -> 400.7.
  EXPECT_NEAR(vtkShadeKitLightingEquation::BlinnExponentForPhong(10), 40.7, 0.05);
  EXPECT_NEAR(vtkShadeKitLightingEquation::BlinnExponentForPhong(50), 200.7, 0.05);
  EXPECT_NEAR(vtkShadeKitLightingEquation::BlinnExponentForPhong(100), 400.7, 0.05);
  // And the two highlights then really are equally wide: both fall to one half together.
  const double n = 50, m = vtkShadeKitLightingEquation::BlinnExponentForPhong(n);
  const vec3 N(0, 0, 1), L = normalize(vec3(1, 0, 1));
  const double halfAngle = std::acos(std::pow(0.5, 1.0 / n));
  const vec3 R = reflect(-L, N);
  const double c = std::cos(halfAngle), s = std::sin(halfAngle);
  const vec3 turned(R.x * c - R.z * s, 0, R.x * s + R.z * c); // R turned in the plane of incidence
  EXPECT_NEAR(sk_phong_specular(N, L, turned, n), 0.5, 1e-9);
  EXPECT_NEAR(sk_blinn_specular(N, L, turned, m), 0.5, 1e-9);
}

TEST(LightingFormulas, SchlickAgainstExactFresnelForGlass)
{
  EXPECT_NEAR(sk_fresnel_exact(1.0, 1.5), 0.04, 1e-12); // F0 for n = 1.5
  EXPECT_NEAR(sk_fresnel_schlick(1.0, 1.5), 0.04, 1e-12);
  const Worst glass = SchlickError(1.5);
  EXPECT_NEAR(glass.Absolute, 0.036, 0.0005);
  EXPECT_NEAR(glass.AbsoluteAt, 85.0, 0.5);
  EXPECT_NEAR(glass.Relative, 0.232, 0.0005);
  EXPECT_NEAR(glass.RelativeAt, 55.0, 1.0);
}

TEST(LightingFormulas, ExactFresnelIsFresnelsSineAndTangentLaws)
{
  // An independent form of the same equations: Rs = sin^2(i - t) / sin^2(i + t) and
  // Rp = tan^2(i - t) / tan^2(i + t), the refracted angle t from Snell's law, into glass and out
  // of it (below the critical angle).
  for (double eta : { 1.5, 1.0 / 1.5, 1.33, 2.4 })
  {
    for (double degrees : { 5.0, 20.0, 30.0, 41.0, 60.0, 75.0, 85.0 })
    {
      const double i = Radians(degrees);
      const double sinT = std::sin(i) / eta;
      if (sinT >= 1.0)
      {
        continue;
      }
      const double t = std::asin(sinT);
      const double rs = std::pow(std::sin(i - t) / std::sin(i + t), 2.0);
      const double rp = std::pow(std::tan(i - t) / std::tan(i + t), 2.0);
      EXPECT_NEAR(sk_fresnel_exact(std::cos(i), eta), 0.5 * (rs + rp), 1e-12) << eta << " at " << degrees;
    }
  }
  // Glass at 45 degrees (Rs 0.0920, Rp 0.0085 in the textbooks' tables), and at Brewster's angle,
  // where the p-polarised part vanishes and what is left is half of Rs = cos^2(2 atan n).
  EXPECT_NEAR(sk_fresnel_exact(std::cos(Radians(45.0)), 1.5), 0.5 * (0.0920 + 0.0085), 5e-5);
  const double brewster = std::atan(1.5);
  EXPECT_NEAR(sk_fresnel_exact(std::cos(brewster), 1.5), 0.5 * std::pow(std::cos(2.0 * brewster), 2.0), 1e-12);
}

TEST(LightingFormulas, SchlickAgainstExactFresnelForWater)
{
  const Worst water = SchlickError(1.33);
  EXPECT_NEAR(water.Absolute, 0.060, 0.0005);
  EXPECT_NEAR(water.Relative, 0.227, 0.0005);
}

TEST(LightingFormulas, TotalInternalReflectionInsideGlass)
{
  const double eta = 1.0 / 1.5; // from glass into air
  const double critical = std::asin(eta) * 180.0 / SK_PI;
  EXPECT_NEAR(critical, 41.8, 0.05); // docs/lighting.md gives it to 0.1 degree
  for (double degrees : { critical + 0.01, 50.0, 70.0, 89.9 })
  {
    EXPECT_EQ(sk_fresnel_exact(std::cos(Radians(degrees)), eta), 1.0) << degrees;
    EXPECT_EQ(sk_fresnel_schlick(std::cos(Radians(degrees)), eta), 1.0) << degrees;
  }
  EXPECT_LT(sk_fresnel_exact(std::cos(Radians(critical - 1.0)), eta), 1.0);
  EXPECT_NEAR(sk_fresnel_exact(1.0, eta), 0.04, 1e-12); // reciprocity at normal incidence
}

TEST(LightingFormulas, HalfVectorOfOppositeDirectionsIsNotNaN)
{
  const vec3 N(0, 0, 1), L = normalize(vec3(0.3, 0, 1));
  const vec3 V = -L; // the viewer exactly opposite the light
  EXPECT_EQ(sk_blinn_specular(N, L, V, 20.0), 0.0);
  EXPECT_EQ(sk_blinn_specular(N, L, V, 0.0), 1.0);
  EXPECT_TRUE(std::isfinite(sk_cook_torrance_specular(N, L, V, 0.5)));
}

TEST(LightingFormulas, CookTorranceIsFiniteAtTheExtremes)
{
  const vec3 N(0, 0, 1);
  for (double roughness : { 0.0, 1e-6, 0.5, 1.0 })
  {
    for (double degrees : { 0.0, 45.0, 89.9999 })
    {
      const vec3 L(std::sin(Radians(degrees)), 0, std::cos(Radians(degrees)));
      const vec3 V(-L.x, 0, L.z);
      const double s = sk_cook_torrance_specular(N, L, V, roughness);
      EXPECT_TRUE(std::isfinite(s) && s >= 0) << roughness << " " << degrees;
    }
  }
}

TEST(LightingFormulas, GLSLSourceIsTheSameFile)
{
  const std::string glsl = vtkShadeKitLightingFormulas::GLSLSource();
  EXPECT_EQ(glsl.rfind("#define real float\n", 0), 0u);
  for (const char* name : { "real sk_power(", "real sk_attenuation(", "real sk_spot(", "real sk_blinn_specular(",
                            "real sk_phong_specular(", "real sk_fresnel_exact(", "real sk_cook_torrance_specular(" })
  {
    EXPECT_NE(glsl.find(name), std::string::npos) << name;
  }
  // The code, without its comments, uses nothing GLSL lacks and no C++ precision of its own.
  const std::string code = ShadeKitWithoutComments(glsl);
  for (const char* word : { "std::", "double", "float ", "inline", "static", "template", "::" })
  {
    EXPECT_EQ(code.find(word), std::string::npos) << word;
  }
}

TEST(LightingFormulas, FresnelFromAGivenF0)
{
  // A dielectric given by its reflectance at normal incidence: both models reflect exactly F0
  // there, and glass's 0.04 is n = 1.5.
  EXPECT_NEAR(vtkShadeKitMaterial::IndexOfRefractionForF0(0.04), 1.5, 1e-12);
  for (double f0 : { 0.0, 0.02, 0.04, 0.5, 0.9 })
  {
    const double eta = vtkShadeKitMaterial::IndexOfRefractionForF0(f0);
    EXPECT_NEAR(vtkShadeKitGLSL::sk_fresnel_f0(eta), f0, 1e-12) << f0;
    EXPECT_NEAR(vtkShadeKitGLSL::sk_fresnel_exact(1.0, eta), f0, 1e-12) << f0;
    EXPECT_NEAR(vtkShadeKitGLSL::sk_fresnel_schlick(1.0, eta), f0, 1e-12) << f0;
  }
}
