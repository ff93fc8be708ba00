// glsl/shadekit_lighting.glsl compiled by the OpenGL driver and evaluated per pixel into a float
// target, compared with the same file compiled as C++ (double). Differences are float rounding.
#include "ShadeKitGPUGrid.h"
#include "vtkShadeKitLightingFormulas.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

using namespace vtkShadeKitGLSL;

namespace
{
const int Size = 64; // a 64 x 64 grid of parameter values

// Parameters of grid cell (i, j), in [0, 1], the same on both sides (cell centres).
const char* const Parameters = R"(
real sk_u(int i) { return (real(i) + 0.5) / 64.0; }
)";

// What each pixel computes: 4 formulas at parameters from its cell.
//   r: Fresnel exact,   cos = u,   eta = 1 + 2 v
//   g: Fresnel Schlick, cos = u,   eta = 0.5 + 2 v (TIR below 1)
//   b: Blinn specular,  L at angle 80 u degrees in xz, V at -80 v degrees, n = 1 + 200 v
//   a: Cook-Torrance,   L at angle 80 u, V at -60 v, roughness 0.05 + 0.95 v
const char* const Body = R"(
out vec4 colour;
void main()
{
  int i = int(gl_FragCoord.x);
  int j = int(gl_FragCoord.y);
  real u = sk_u(i);
  real v = sk_u(j);
  vec3 N = vec3(0.0, 0.0, 1.0);
  real a = radians(80.0 * u);
  vec3 L = vec3(sin(a), 0.0, cos(a));
  real b = radians(-80.0 * v);
  vec3 V = vec3(sin(b), 0.0, cos(b));
  real c = radians(-60.0 * v);
  vec3 W = vec3(sin(c), 0.0, cos(c));
  colour = vec4(sk_fresnel_exact(u, 1.0 + 2.0 * v), sk_fresnel_schlick(u, 0.5 + 2.0 * v),
    sk_blinn_specular(N, L, V, 1.0 + 200.0 * v), sk_cook_torrance_specular(N, L, W, 0.05 + 0.95 * v));
}
)";

std::array<double, 4> Reference(int i, int j)
{
  const double u = (i + 0.5) / 64.0, v = (j + 0.5) / 64.0;
  const vec3 N(0, 0, 1);
  const double a = 80.0 * u * SK_PI / 180.0, b = -80.0 * v * SK_PI / 180.0, c = -60.0 * v * SK_PI / 180.0;
  const vec3 L(std::sin(a), 0, std::cos(a)), V(std::sin(b), 0, std::cos(b)), W(std::sin(c), 0, std::cos(c));
  return { { sk_fresnel_exact(u, 1.0 + 2.0 * v), sk_fresnel_schlick(u, 0.5 + 2.0 * v),
             sk_blinn_specular(N, L, V, 1.0 + 200.0 * v), sk_cook_torrance_specular(N, L, W, 0.05 + 0.95 * v) } };
}

} // namespace

TEST(LightingFormulasOnGPU, CompileAndMatchTheCppReference)
{
  ShadeKitGPUGrid grid(Size);
  ASSERT_TRUE(grid.Ready()) << grid.GetError();
  const std::vector<float> pixels =
    grid.Run(std::string("#version 150\n") + vtkShadeKitLightingFormulas::GLSLSource() + Parameters + Body);
  ASSERT_FALSE(pixels.empty()) << "the shared formulas are not valid GLSL:\n" << grid.GetError();

  double worst[4] = { 0, 0, 0, 0 };
  for (int j = 0; j < Size; ++j)
  {
    for (int i = 0; i < Size; ++i)
    {
      const auto expected = Reference(i, j);
      for (int c = 0; c < 4; ++c)
      {
        const double gpu = pixels[(j * Size + i) * 4 + c];
        ASSERT_TRUE(std::isfinite(gpu) && gpu >= 0.0) << "cell " << i << ", " << j << ", formula " << c << ": " << gpu;
        // float rounding: relative to the value, absolute near 0
        worst[c] = std::max(worst[c], std::fabs(gpu - expected[c]) / std::max(1.0, std::fabs(expected[c])));
      }
    }
  }
  EXPECT_LT(worst[0], 1e-5) << "exact Fresnel";
  EXPECT_LT(worst[1], 1e-5) << "Schlick Fresnel";
  EXPECT_LT(worst[2], 1e-4) << "Blinn specular (exponents up to 201)";
  EXPECT_LT(worst[3], 1e-4) << "Cook-Torrance";
}
