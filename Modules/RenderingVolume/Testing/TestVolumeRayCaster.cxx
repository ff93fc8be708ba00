// The VTK-free ray caster against analytic volumes and against the lighting core.
#include "vtkShadeKitLightingEquation.h"
#include "vtkShadeKitVolumeRayCaster.h"

#include <vtkSMPTools.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <functional>
#include <limits>
#include <random>

namespace rc = vtkShadeKitVolumeRayCaster;
using vec3 = vtkShadeKitGLSL::vec3;
using Mat4 = std::array<double, 16>;

namespace
{
// Gauss-Jordan inverse, for the test's camera matrices.
Mat4 Inverse(const Mat4& m)
{
  double a[4][8];
  for (int r = 0; r < 4; ++r)
  {
    for (int c = 0; c < 4; ++c)
    {
      a[r][c] = m[4 * r + c];
      a[r][c + 4] = r == c ? 1.0 : 0.0;
    }
  }
  for (int c = 0; c < 4; ++c)
  {
    int pivot = c;
    for (int r = c + 1; r < 4; ++r)
    {
      if (std::fabs(a[r][c]) > std::fabs(a[pivot][c]))
      {
        pivot = r;
      }
    }
    std::swap(a[c], a[pivot]);
    const double p = a[c][c];
    for (double& v : a[c])
    {
      v /= p;
    }
    for (int r = 0; r < 4; ++r)
    {
      if (r != c)
      {
        const double f = a[r][c];
        for (int k = 0; k < 8; ++k)
        {
          a[r][k] -= f * a[c][k];
        }
      }
    }
  }
  Mat4 out;
  for (int r = 0; r < 4; ++r)
  {
    for (int c = 0; c < 4; ++c)
    {
      out[4 * r + c] = a[r][c + 4];
    }
  }
  return out;
}

vec3 Project(const Mat4& m, const vec3& p)
{
  const double w = m[12] * p.x + m[13] * p.y + m[14] * p.z + m[15];
  return vec3(m[0] * p.x + m[1] * p.y + m[2] * p.z + m[3], m[4] * p.x + m[5] * p.y + m[6] * p.z + m[7],
              m[8] * p.x + m[9] * p.y + m[10] * p.z + m[11]) *
    (1.0 / w);
}

// An orthographic camera looking down -z over [-half, half]^2, depth from near to far.
rc::View Ortho(int size, double half, double nearZ, double farZ)
{
  rc::View view;
  view.Width = view.Height = size;
  view.DeviceToFrame = { { half, 0, 0, 0, 0, half, 0, 0, 0, 0, -(farZ - nearZ) / 2, -(farZ + nearZ) / 2, 0, 0, 0, 1 } };
  return view;
}

// A perspective camera (gluPerspective) of vertical field `fovy` degrees.
Mat4 Perspective(double fovy, double nearZ, double farZ)
{
  const double f = 1.0 / std::tan(fovy * M_PI / 360.0);
  return { { f, 0, 0, 0, 0, f, 0, 0, 0, 0, (farZ + nearZ) / (nearZ - farZ), 2 * farZ * nearZ / (nearZ - farZ), 0, 0, -1,
             0 } };
}

// The pixel centre's frame point at NDC depth z.
vec3 PixelPoint(const rc::View& view, int x, int y, double z)
{
  return Project(view.DeviceToFrame, vec3(2.0 * (x + 0.5) / view.Width - 1.0, 2.0 * (y + 0.5) / view.Height - 1.0, z));
}

// A grid of n^3 voxels of spacing h centred at `centre`, sampling f(frame point).
struct TestGrid
{
  std::vector<float> Scalars;
  rc::Grid Grid;
  vec3 Point(int i, int j, int k) const
  {
    const Mat4& m = this->Grid.IndexToFrame;
    return Project(m, vec3(i, j, k));
  }
};

TestGrid MakeGrid(std::array<int, 3> dims, const Mat4& indexToFrame, const std::function<double(const vec3&)>& f)
{
  TestGrid g;
  g.Grid.Dimensions = dims;
  g.Grid.IndexToFrame = indexToFrame;
  g.Scalars.resize(static_cast<std::size_t>(dims[0]) * dims[1] * dims[2]);
  std::size_t id = 0;
  for (int k = 0; k < dims[2]; ++k)
  {
    for (int j = 0; j < dims[1]; ++j)
    {
      for (int i = 0; i < dims[0]; ++i)
      {
        g.Scalars[id++] = static_cast<float>(f(g.Point(i, j, k)));
      }
    }
  }
  g.Grid.Scalars = g.Scalars.data();
  return g;
}

// Spacing h, isotropic, the grid of n points centred at c.
Mat4 Centred(int n, double h, const vec3& c)
{
  const double o = -0.5 * (n - 1) * h;
  return { { h, 0, 0, c.x + o, 0, h, 0, c.y + o, 0, 0, h, c.z + o, 0, 0, 0, 1 } };
}

rc::TransferFunction Ramp(double lo, double hi, float opacityLo, float opacityHi)
{
  rc::TransferFunction tf;
  tf.Range = { { lo, hi } };
  tf.Colour = { { { 1.0f, 0.5f, 0.25f } }, { { 0.25f, 0.5f, 1.0f } } };
  tf.Opacity = { opacityLo, opacityHi };
  return tf;
}

rc::Image RenderChecked(const rc::Grid& grid, const rc::TransferFunction& tf, const rc::Settings& settings,
                        const rc::View& view, const rc::Lighting& lighting = rc::Lighting(),
                        rc::Counts* counts = nullptr)
{
  const std::string problem = rc::Check(grid, tf, settings, view);
  EXPECT_EQ(problem, "");
  return rc::Render(grid, tf, settings, view, lighting, counts);
}

double MaxDifference(const std::vector<float>& a, const std::vector<float>& b)
{
  EXPECT_EQ(a.size(), b.size());
  double d = 0.0;
  for (std::size_t i = 0; i < a.size() && i < b.size(); ++i)
  {
    if (std::isnan(a[i]) != std::isnan(b[i]))
    {
      return std::numeric_limits<double>::infinity();
    }
    if (!std::isnan(a[i]))
    {
      d = std::max(d, static_cast<double>(std::fabs(a[i] - b[i])));
    }
  }
  return d;
}

bool BitwiseEqual(const rc::Image& a, const rc::Image& b)
{
  auto same = [](const std::vector<float>& x, const std::vector<float>& y)
  { return x.size() == y.size() && std::memcmp(x.data(), y.data(), x.size() * sizeof(float)) == 0; };
  return same(a.RGBA, b.RGBA) && same(a.Value, b.Value) && same(a.Depth, b.Depth);
}

// A ball of radius r about c: `density` inside, 0 outside, with a ramp one voxel wide (value
// half-way at r) so that the trilinear field's iso-level 0.5 density is the sphere.
std::function<double(const vec3&)> Ball(const vec3& c, double r, double h, double density)
{
  return [=](const vec3& p)
  {
    const double d = vtkShadeKitGLSL::length(p - c);
    return density * std::min(std::max((r - d) / h + 0.5, 0.0), 1.0);
  };
}

// A CT-like test volume: a ball in empty space, a denser core, noise.
TestGrid Phantom(int n)
{
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> noise(0.0, 0.05);
  const vec3 c(0, 0, -100);
  auto outer = Ball(c, 0.35 * n, 1.0, 0.5);
  auto inner = Ball(c + vec3(3, 2, 1), 0.15 * n, 1.0, 0.5);
  return MakeGrid({ { n, n, n } }, Centred(n, 1.0, c),
                  [&](const vec3& p)
                  {
                    const double v = outer(p) + inner(p);
                    return v > 0.0 ? v + noise(rng) : 0.0;
                  });
}

rc::TransferFunction PhantomTF()
{
  rc::TransferFunction tf;
  tf.Range = { { 0.0, 1.0 } };
  for (int i = 0; i < 64; ++i)
  {
    const double v = i / 63.0;
    tf.Colour.push_back({ { static_cast<float>(v), 0.6f, static_cast<float>(1.0 - v) } });
    tf.Opacity.push_back(v < 0.3 ? 0.0f : static_cast<float>(0.05 + 0.3 * (v - 0.3)));
  }
  return tf;
}

rc::Lighting OneLight()
{
  rc::Lighting lighting;
  vtkShadeKitLight light;
  light.Direction = vec3(-0.3, -0.4, -1.0);
  lighting.Lights.push_back(light);
  lighting.Material.Specular = vec3(0.5, 0.5, 0.5);
  lighting.Material.Shininess = 20.0;
  return lighting;
}
} // namespace

//------------------------------------------------------------------------------
// Maximum and minimum intensity of a ball of constant density: the density inside its disc,
// the background outside, NaN where the ray misses the grid.
TEST(VolumeRayCaster, MaximumOfBallIsItsDensityInsideTheDisc)
{
  const int n = 47; // pixel centres fall at half-integers, never on the grid's faces
  const double r = 15.0, density = 0.8;
  const vec3 c(0, 0, -50);
  const TestGrid g = MakeGrid({ { n, n, n } }, Centred(n, 1.0, c), Ball(c, r, 1.0, density));
  const rc::View view = Ortho(64, 32.0, 1.0, 200.0);
  const rc::TransferFunction tf = Ramp(0.0, 1.0, 0.0f, 1.0f);
  for (rc::Mode mode : { rc::Mode::Maximum, rc::Mode::Minimum })
  {
    rc::Settings settings;
    settings.Mode = mode;
    settings.SampleDistance = 0.5;
    const rc::Image image = RenderChecked(g.Grid, tf, settings, view);
    int inside = 0, outside = 0, missed = 0;
    for (int y = 0; y < view.Height; ++y)
    {
      for (int x = 0; x < view.Width; ++x)
      {
        const vec3 p = PixelPoint(view, x, y, -1.0);
        const double d = std::hypot(p.x, p.y);
        const float v = image.Value[y * view.Width + x];
        const bool inGrid = std::fabs(p.x) < 0.5 * (n - 1) && std::fabs(p.y) < 0.5 * (n - 1);
        if (!inGrid)
        {
          EXPECT_TRUE(std::isnan(v)) << x << " " << y;
          ++missed;
        }
        else if (mode == rc::Mode::Maximum && d < r - 1.5) // clear of the ramp and its cells
        {
          EXPECT_NEAR(v, density, 1e-6) << x << " " << y;
          ++inside;
        }
        else if (d > r + 1.5)
        {
          EXPECT_EQ(v, 0.0f) << x << " " << y;
          ++outside;
        }
      }
    }
    EXPECT_GT(outside, 100);
    EXPECT_GT(missed, 100);
    if (mode == rc::Mode::Maximum)
    {
      EXPECT_GT(inside, 100);
      // RGBA is the transfer function at the maximum: opacity 0.8, premultiplied colour.
      const std::size_t centre = (view.Height / 2) * view.Width + view.Width / 2;
      EXPECT_NEAR(image.RGBA[4 * centre + 3], density, 1e-6);
      EXPECT_NEAR(image.RGBA[4 * centre + 0], density * (1.0 + density * (0.25 - 1.0)), 1e-5);
    }
  }
}

//------------------------------------------------------------------------------
// The line integral of a ball of constant density is density times the chord, 2 sqrt(r^2 - d^2);
// the error shrinks with the voxel size (the ramp at the surface is one voxel wide).
TEST(VolumeRayCaster, AverageIsTheLineIntegralOfTheBall)
{
  const double R = 12.0, density = 0.7;
  const vec3 c(0.1, -0.2, -40);
  double errors[2] = { 0, 0 };
  for (int level = 0; level < 2; ++level)
  {
    const double h = level == 0 ? 1.0 : 0.5;
    const int n = static_cast<int>(std::lround(2 * (R + 3) / h)) + 1;
    const TestGrid g = MakeGrid({ { n, n, n } }, Centred(n, h, c), Ball(c, R, h, density));
    const rc::View view = Ortho(32, R + 2, 1.0, 100.0);
    rc::Settings settings;
    settings.Mode = rc::Mode::Average;
    settings.SampleDistance = 0.3 * h;
    const rc::Image image = RenderChecked(g.Grid, Ramp(0.0, 1.0, 0.0f, 1.0f), settings, view);
    for (int y = 0; y < view.Height; ++y)
    {
      for (int x = 0; x < view.Width; ++x)
      {
        const vec3 p = PixelPoint(view, x, y, -1.0);
        const double d = std::hypot(p.x - c.x, p.y - c.y);
        if (d < R - 2.0)
        {
          const double expected = density * 2.0 * std::sqrt(R * R - d * d);
          const double v = image.Value[y * view.Width + x];
          errors[level] = std::max(errors[level], std::fabs(v - expected) / expected);
        }
      }
    }
  }
  // Measured: 1.5% and 0.5%: the error falls faster than the voxel size.
  EXPECT_LT(errors[0], 0.02);
  EXPECT_LT(errors[1], 0.45 * errors[0]);
}

//------------------------------------------------------------------------------
// A slab of constant opacity a, L thick: alpha = 1 - (1 - a)^(L / UnitDistance) whatever the
// sample distance (the opacity correction), and the colour is the transfer function's times it.
TEST(VolumeRayCaster, SlabOpacityIsIndependentOfTheSampleDistance)
{
  // Index k lies at z = -11.3 - k: the rays (from z = -1) enter at t = 10.3 and leave at 18.3.
  const Mat4 m = { { 1, 0, 0, -1.5, 0, 1, 0, -1.5, 0, 0, -1, -11.3, 0, 0, 0, 1 } };
  const TestGrid g = MakeGrid({ { 4, 4, 9 } }, m, [](const vec3&) { return 0.5; });
  const rc::View view = Ortho(4, 1.0, 1.0, 30.0);
  for (double unit : { 1.0, 2.5 })
  {
    rc::TransferFunction tf = Ramp(0.0, 1.0, 0.3f, 0.3f);
    tf.UnitDistance = unit;
    const double expected = 1.0 - std::pow(1.0 - 0.3, 8.0 / unit);
    for (double dt : { 1.0, 0.5, 0.25, 0.2 })
    {
      rc::Settings settings;
      settings.SampleDistance = dt;
      settings.EarlyTermination = false;
      const rc::Image image = RenderChecked(g.Grid, tf, settings, view);
      for (int p = 0; p < 16; ++p)
      {
        EXPECT_NEAR(image.RGBA[4 * p + 3], expected, 2e-5) << "dt " << dt;
        EXPECT_NEAR(image.RGBA[4 * p + 1], 0.5 * expected, 2e-5) << "dt " << dt;
      }
    }
  }
}

//------------------------------------------------------------------------------
// Opaque geometry half-way through the slab: the rays end there (window depth -> NDC z -> frame
// point -> t), so the slab is 4 thick instead of 8.
TEST(VolumeRayCaster, DepthBufferEndsTheRays)
{
  const Mat4 m = { { 1, 0, 0, -1.5, 0, 1, 0, -1.5, 0, 0, -1, -11.3, 0, 0, 0, 1 } };
  const TestGrid g = MakeGrid({ { 4, 4, 9 } }, m, [](const vec3&) { return 0.5; });
  rc::View view = Ortho(4, 1.0, 1.0, 30.0);
  // Frame z = -15.3 (t = 14.3 from the near plane at z = -1) as a window depth.
  const double ndc = (2.0 * 15.3 - 31.0) / 29.0;
  std::vector<float> depth(16, static_cast<float>(0.5 * (ndc + 1.0)));
  view.Depth = depth.data();
  const rc::TransferFunction tf = Ramp(0.0, 1.0, 0.3f, 0.3f);
  const double expected = 1.0 - std::pow(1.0 - 0.3, 4.0);
  for (double dt : { 1.0, 0.5, 0.25, 0.2 })
  {
    rc::Settings settings;
    settings.SampleDistance = dt;
    const rc::Image image = RenderChecked(g.Grid, tf, settings, view);
    for (int p = 0; p < 16; ++p)
    {
      EXPECT_NEAR(image.RGBA[4 * p + 3], expected, 2e-5) << "dt " << dt;
    }
  }
}

//------------------------------------------------------------------------------
// The same physical field on an isotropic grid and on an anisotropic one, both rotated: the same
// image, shading included (a linear field is exact under trilinear interpolation and its
// central differences, so any difference is a wrong spacing or a wrong gradient transform).
TEST(VolumeRayCaster, AnisotropicRotatedGridMatchesIsotropicEquivalent)
{
  const double ca = std::cos(0.4), sa = std::sin(0.4), cb = std::cos(0.7), sb = std::sin(0.7);
  // R = Rz(0.4) Rx(0.7)
  const double R[9] = { ca, -sa * cb, sa * sb, sa, ca * cb, -ca * sb, 0, sb, cb };
  const vec3 origin(-6, -5, -30);
  auto matrix = [&](double hx, double hy, double hz)
  {
    return Mat4{ { R[0] * hx, R[1] * hy, R[2] * hz, origin.x, R[3] * hx, R[4] * hy, R[5] * hz, origin.y, R[6] * hx,
                   R[7] * hy, R[8] * hz, origin.z, 0, 0, 0, 1 } };
  };
  auto field = [](const vec3& p) { return 0.5 + 0.03 * p.x - 0.02 * p.y + 0.025 * (p.z + 30.0); };
  const TestGrid iso = MakeGrid({ { 13, 13, 13 } }, matrix(1, 1, 1), field);
  const TestGrid aniso = MakeGrid({ { 13, 25, 7 } }, matrix(1, 0.5, 2), field);
  rc::TransferFunction tf = Ramp(0.0, 1.0, 0.0f, 0.4f);
  const rc::View view = Ortho(48, 12.0, 1.0, 100.0);
  rc::Settings settings;
  settings.SampleDistance = 0.37;
  settings.Shade = true;
  const rc::Lighting lighting = OneLight();
  rc::Counts ci, ca2;
  const rc::Image a = RenderChecked(iso.Grid, tf, settings, view, lighting, &ci);
  const rc::Image b = RenderChecked(aniso.Grid, tf, settings, view, lighting, &ca2);
  EXPECT_GT(ci.Rays, 400);
  EXPECT_EQ(ci.Rays, ca2.Rays);
  EXPECT_LT(MaxDifference(a.RGBA, b.RGBA), 1e-5);
  double alpha = 0.0;
  for (std::size_t p = 0; p < a.RGBA.size(); p += 4)
  {
    alpha = std::max(alpha, static_cast<double>(a.RGBA[p + 3]));
  }
  EXPECT_GT(alpha, 0.2);
}

//------------------------------------------------------------------------------
// The isosurface of a ball through a perspective camera: the hit lies on the analytic sphere,
// and the silhouette is the analytic one.
TEST(VolumeRayCaster, IsosurfaceOfSphereLiesOnTheSphere)
{
  const int n = 40;
  const double r = 13.0;
  const vec3 c(1.0, -0.5, -60);
  const TestGrid g = MakeGrid({ { n, n, n } }, Centred(n, 1.0, c),
                              [&](const vec3& p) { return r - vtkShadeKitGLSL::length(p - c); }); // > 0 inside
  rc::View view;
  view.Width = view.Height = 64;
  const Mat4 projection = Perspective(30.0, 10.0, 200.0);
  view.DeviceToFrame = Inverse(projection);
  for (rc::Interpolation interpolation :
       { rc::Interpolation::Trilinear, rc::Interpolation::Tricubic, rc::Interpolation::Nearest })
  {
    rc::Settings settings;
    settings.Mode = rc::Mode::Isosurface;
    settings.Interpolation = interpolation;
    settings.IsoValue = 0.0;
    settings.SampleDistance = 0.7;
    const rc::Image image = RenderChecked(g.Grid, Ramp(-20, 20, 1.0f, 1.0f), settings, view);
    const double tolerance = interpolation == rc::Interpolation::Nearest ? 0.9 : 0.02;
    int hits = 0;
    for (int y = 0; y < view.Height; ++y)
    {
      for (int x = 0; x < view.Width; ++x)
      {
        const std::size_t id = y * view.Width + x;
        // The analytic ray-sphere intersection.
        const vec3 o = PixelPoint(view, x, y, -1.0);
        const vec3 dir = vtkShadeKitGLSL::normalize(PixelPoint(view, x, y, 1.0) - o);
        const double b = vtkShadeKitGLSL::dot(o - c, dir);
        const double disc = b * b - (vtkShadeKitGLSL::dot(o - c, o - c) - r * r);
        const double miss = std::sqrt(std::max(vtkShadeKitGLSL::dot(o - c, o - c) - b * b, 0.0)); // ray-centre distance
        if (miss < r - 1.0)
        {
          ASSERT_GT(disc, 0.0);
          ASSERT_EQ(image.RGBA[4 * id + 3], 1.0f) << x << " " << y;
          const vec3 hit = PixelPoint(view, x, y, 2.0 * image.Depth[id] - 1.0);
          EXPECT_NEAR(vtkShadeKitGLSL::length(hit - c), r, tolerance) << x << " " << y;
          EXPECT_NEAR(vtkShadeKitGLSL::length(hit - o), -b - std::sqrt(disc), tolerance * 3) << x << " " << y;
          EXPECT_NEAR(image.Value[id], 0.0, interpolation == rc::Interpolation::Nearest ? 1.0 : 1e-5);
          ++hits;
        }
        else if (miss > r + 1.0)
        {
          EXPECT_EQ(image.RGBA[4 * id + 3], 0.0f) << x << " " << y;
          EXPECT_EQ(image.Depth[id], 1.0f);
        }
      }
    }
    EXPECT_GT(hits, 300);
  }
}

//------------------------------------------------------------------------------
// Empty-space skipping gives the same image with fewer samples, in every mode and
// interpolation; early termination changes it by less than 1 - TerminationOpacity.
TEST(VolumeRayCaster, AccelerationsAreExact)
{
  const TestGrid g = Phantom(48);
  const rc::TransferFunction tf = PhantomTF();
  const rc::View view = Ortho(48, 26.0, 1.0, 200.0);
  const rc::Lighting lighting = OneLight();
  for (rc::Interpolation interpolation :
       { rc::Interpolation::Trilinear, rc::Interpolation::Tricubic, rc::Interpolation::Nearest })
  {
    for (rc::Mode mode : { rc::Mode::Composite, rc::Mode::Maximum, rc::Mode::Minimum, rc::Mode::Isosurface })
    {
      for (bool pre : { false, true })
      {
        if (pre && mode != rc::Mode::Composite)
        {
          continue;
        }
        rc::Settings settings;
        settings.Mode = mode;
        settings.Interpolation = interpolation;
        settings.PreIntegrated = pre;
        settings.Shade = true;
        settings.IsoValue = 0.7;
        settings.SampleDistance = 0.6;
        settings.EarlyTermination = false;
        settings.EmptySpaceSkipping = false;
        rc::Counts plain, skipped;
        const rc::Image a = RenderChecked(g.Grid, tf, settings, view, lighting, &plain);
        settings.EmptySpaceSkipping = true;
        const rc::Image b = RenderChecked(g.Grid, tf, settings, view, lighting, &skipped);
        const std::string what = "mode " + std::to_string(static_cast<int>(mode)) + " interpolation " +
          std::to_string(static_cast<int>(interpolation)) + (pre ? " pre-integrated" : "");
        EXPECT_TRUE(BitwiseEqual(a, b)) << what << ": " << MaxDifference(a.RGBA, b.RGBA);
        EXPECT_GT(skipped.SkippedSamples, 0) << what;
        EXPECT_LT(skipped.Samples, plain.Samples) << what;
        if (mode != rc::Mode::Minimum)
        {
          EXPECT_LT(skipped.Samples, 0.8 * plain.Samples) << what;
        }
        EXPECT_EQ(plain.SkippedSamples, 0);
        if (mode == rc::Mode::Composite || mode == rc::Mode::Isosurface)
        {
          // Shadow rays skip the empty blocks too.
          rc::Settings shadowed = settings;
          shadowed.Shadows = true;
          shadowed.ShadowSampleDistance = 1.3;
          rc::Counts withSkip, without;
          const rc::Image c = RenderChecked(g.Grid, tf, shadowed, view, lighting, &withSkip);
          shadowed.EmptySpaceSkipping = false;
          const rc::Image d = RenderChecked(g.Grid, tf, shadowed, view, lighting, &without);
          EXPECT_TRUE(BitwiseEqual(c, d)) << what << " shadows: " << MaxDifference(c.RGBA, d.RGBA);
          EXPECT_LT(withSkip.ShadowSamples, without.ShadowSamples) << what;
        }
        if (mode == rc::Mode::Composite)
        {
          settings.EarlyTermination = true;
          settings.TerminationOpacity = 0.95;
          rc::Counts terminated;
          const rc::Image t = RenderChecked(g.Grid, tf, settings, view, lighting, &terminated);
          EXPECT_LE(MaxDifference(a.RGBA, t.RGBA), 1.0 - settings.TerminationOpacity) << what;
          EXPECT_GT(terminated.TerminatedRays, 0) << what;
          EXPECT_LT(terminated.Samples, skipped.Samples) << what;
        }
      }
    }
  }
}

//------------------------------------------------------------------------------
// The image does not depend on the number of threads.
TEST(VolumeRayCaster, ThreadsDoNotChangeTheImage)
{
  const TestGrid g = Phantom(40);
  const rc::View view = Ortho(40, 22.0, 1.0, 200.0);
  rc::Settings settings;
  settings.Shade = true;
  settings.Jitter = true;
  settings.Shadows = true;
  settings.ShadowSampleDistance = 2.0;
  vtkSMPTools::Initialize(1);
  rc::Counts one, many;
  const rc::Image a = RenderChecked(g.Grid, PhantomTF(), settings, view, OneLight(), &one);
  vtkSMPTools::Initialize(0);
  const rc::Image b = RenderChecked(g.Grid, PhantomTF(), settings, view, OneLight(), &many);
  EXPECT_TRUE(BitwiseEqual(a, b));
  EXPECT_EQ(one.Samples, many.Samples);
  EXPECT_EQ(one.ShadowSamples, many.ShadowSamples);
  EXPECT_GT(one.ShadowSamples, 0);
}

//------------------------------------------------------------------------------
// Jitter is a function of pixel and seed: the same seed gives the same image, another seed
// another one, and no jitter a third.
TEST(VolumeRayCaster, JitterIsDeterministic)
{
  const TestGrid g = Phantom(32);
  const rc::View view = Ortho(32, 18.0, 1.0, 200.0);
  rc::Settings settings;
  settings.SampleDistance = 1.5;
  settings.Jitter = true;
  settings.Seed = 5;
  const rc::Image a = RenderChecked(g.Grid, PhantomTF(), settings, view);
  const rc::Image b = RenderChecked(g.Grid, PhantomTF(), settings, view);
  settings.Seed = 6;
  const rc::Image c = RenderChecked(g.Grid, PhantomTF(), settings, view);
  settings.Jitter = false;
  const rc::Image d = RenderChecked(g.Grid, PhantomTF(), settings, view);
  EXPECT_TRUE(BitwiseEqual(a, b));
  EXPECT_GT(MaxDifference(a.RGBA, c.RGBA), 1e-4);
  EXPECT_GT(MaxDifference(a.RGBA, d.RGBA), 1e-4);
}

//------------------------------------------------------------------------------
// The hoisted shading equals the lighting core's Evaluate on random normals, for every
// reflection model, light kind, viewer and attenuation convention.
TEST(VolumeRayCaster, ShadingEqualsTheLightingCore)
{
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  auto random3 = [&]() { return vec3(u(rng), u(rng), u(rng)); };
  vtkShadeKitLight sun;
  sun.Direction = vec3(0.2, -0.5, -1.0);
  sun.Ambient = vec3(0.1, 0.05, 0.0);
  vtkShadeKitLight point;
  point.Kind = vtkShadeKitLight::Type::Point;
  point.Position = vec3(3, 4, 2);
  point.Attenuation = vec3(1.0, 0.05, 0.01);
  vtkShadeKitLight spot;
  spot.Kind = vtkShadeKitLight::Type::Spot;
  spot.Position = vec3(-2, 1, 0);
  spot.Direction = vec3(0.3, -0.2, -1.0);
  spot.SpotCutoff = 40.0;
  spot.SpotExponent = 3.0;
  spot.Ambient = vec3(0.2, 0.2, 0.2);
  vtkShadeKitLight headlight; // along the view: the half vector with V
  headlight.Direction = vec3(0, 0, -1);
  int compared = 0;
  // Every kind of light, then directional lights only (the shader's shorter path for them).
  for (int lightSet = 0; lightSet < 2; ++lightSet)
  {
    for (auto reflection : { vtkShadeKitMaterial::Reflection::Lambert, vtkShadeKitMaterial::Reflection::Phong,
                             vtkShadeKitMaterial::Reflection::Blinn, vtkShadeKitMaterial::Reflection::CookTorrance })
    {
      for (int variant = 0; variant < 4; ++variant)
      {
        rc::Lighting lighting;
        lighting.Lights = lightSet == 0 ? std::vector<vtkShadeKitLight>{ sun, point, spot, headlight }
                                        : std::vector<vtkShadeKitLight>{ sun, headlight };
        lighting.Model.LocalViewer = variant & 1;
        lighting.Model.TwoSided = variant & 2;
        lighting.Model.AttenuationConvention =
          variant == 3 ? vtkShadeKitLightingModel::Attenuation::Lecture : vtkShadeKitLightingModel::Attenuation::OpenGL;
        lighting.Material.Model = reflection;
        lighting.Material.Specular = vec3(0.6, 0.5, 0.4);
        lighting.Material.Emission = vec3(0.05, 0.0, 0.02);
        lighting.Material.Shininess = 17.0;
        lighting.Material.Metallic = variant == 2 ? 0.7 : 0.0;
        lighting.Material.FresnelModel =
          variant == 1 ? vtkShadeKitMaterial::Fresnel::Schlick : vtkShadeKitMaterial::Fresnel::Exact;
        const rc::Settings settings;
        for (int trial = 0; trial < 200; ++trial)
        {
          const vec3 colour(0.5 + 0.5 * u(rng), 0.5 + 0.5 * u(rng), 0.5 + 0.5 * u(rng));
          const vec3 p = random3() * 5.0 + vec3(0, 0, -8);
          const vec3 gradient = trial == 0 ? vec3() : random3();
          const std::array<double, 3> got =
            rc::ShadeSample(lighting, settings, { { colour.x, colour.y, colour.z } }, { { p.x, p.y, p.z } },
                            { { gradient.x, gradient.y, gradient.z } });
          vtkShadeKitMaterial coloured = lighting.Material;
          coloured.Ambient = coloured.Ambient * colour;
          coloured.Diffuse = coloured.Diffuse * colour;
          const vec3 expected = vtkShadeKitLightingEquation::Colour(lighting.Model, lighting.Lights, coloured, p,
                                                                    -gradient, lighting.Viewer);
          for (int ch = 0; ch < 3; ++ch)
          {
            ASSERT_NEAR(got[ch], expected[ch], 1e-9 * std::max(1.0, std::fabs(expected[ch])))
              << "reflection " << static_cast<int>(reflection) << " variant " << variant << " trial " << trial;
          }
          ++compared;
        }
      }
    }
  }
  EXPECT_EQ(compared, 2 * 4 * 4 * 200);
}

//------------------------------------------------------------------------------
// At an isosurface hit the colour is the lighting core's at the sphere's normal.
TEST(VolumeRayCaster, IsosurfaceShadingMatchesEvaluateAtTheHit)
{
  const int n = 48;
  const double r = 16.0;
  const vec3 c(0, 0, -60);
  const TestGrid g =
    MakeGrid({ { n, n, n } }, Centred(n, 1.0, c), [&](const vec3& p) { return r - vtkShadeKitGLSL::length(p - c); });
  const rc::View view = Ortho(32, 20.0, 1.0, 200.0);
  rc::Settings settings;
  settings.Mode = rc::Mode::Isosurface;
  settings.Shade = true;
  settings.SampleDistance = 0.5;
  rc::TransferFunction tf = Ramp(-1.0, 1.0, 1.0f, 1.0f);
  const rc::Lighting lighting = OneLight();
  const rc::Image image = RenderChecked(g.Grid, tf, settings, view, lighting);
  int checked = 0;
  for (int y = 0; y < view.Height; ++y)
  {
    for (int x = 0; x < view.Width; ++x)
    {
      const std::size_t id = y * view.Width + x;
      const vec3 hit = PixelPoint(view, x, y, 2.0 * image.Depth[id] - 1.0);
      if (image.RGBA[4 * id + 3] != 1.0f || vtkShadeKitGLSL::length(vec3(hit.x, hit.y, 0)) > r - 3.0)
      {
        continue;
      }
      vtkShadeKitMaterial coloured = lighting.Material;
      const vec3 tfColour(0.625, 0.5, 0.625); // the ramp's colour at the middle (iso 0)
      coloured.Ambient = coloured.Ambient * tfColour;
      coloured.Diffuse = coloured.Diffuse * tfColour;
      const vec3 expected =
        vtkShadeKitLightingEquation::Colour(lighting.Model, lighting.Lights, coloured, hit, hit - c, lighting.Viewer);
      for (int ch = 0; ch < 3; ++ch)
      {
        EXPECT_NEAR(image.RGBA[4 * id + ch], expected[ch], 5e-3) << x << " " << y;
      }
      ++checked;
    }
  }
  EXPECT_GT(checked, 200);
}

//------------------------------------------------------------------------------
// A constant field has a zero gradient: lit as facing the viewer, never NaN.
TEST(VolumeRayCaster, ZeroGradientIsLitFacingTheViewer)
{
  const TestGrid g = MakeGrid({ { 8, 8, 8 } }, Centred(8, 1.0, vec3(0, 0, -20)), [](const vec3&) { return 0.5; });
  const rc::View view = Ortho(8, 5.0, 1.0, 50.0);
  rc::Settings settings;
  settings.Shade = true;
  settings.EarlyTermination = false;
  const rc::TransferFunction tf = Ramp(0.0, 1.0, 0.2f, 0.2f);
  const rc::Lighting lighting = OneLight();
  const rc::Image image = RenderChecked(g.Grid, tf, settings, view, lighting);
  vtkShadeKitMaterial coloured = lighting.Material;
  coloured.Ambient = coloured.Ambient * vec3(0.625, 0.5, 0.625);
  coloured.Diffuse = coloured.Diffuse * vec3(0.625, 0.5, 0.625);
  const vec3 lit = vtkShadeKitLightingEquation::Colour(lighting.Model, lighting.Lights, coloured, vec3(0, 0, -20),
                                                       vec3(0, 0, 1), lighting.Viewer);
  int inside = 0;
  for (std::size_t p = 0; p < image.RGBA.size(); p += 4)
  {
    for (int ch = 0; ch < 4; ++ch)
    {
      ASSERT_FALSE(std::isnan(image.RGBA[p + ch]));
    }
    const float a = image.RGBA[p + 3];
    if (a > 0.5f)
    {
      EXPECT_NEAR(image.RGBA[p] / a, lit.x, 1e-5);
      EXPECT_NEAR(image.RGBA[p + 2] / a, lit.z, 1e-5);
      ++inside;
    }
  }
  EXPECT_GT(inside, 10);
}

//------------------------------------------------------------------------------
// Pre-integration: with a sharp peak in the transfer function and a field that crosses it, the
// plain sampler misses the peak at large steps and the pre-integrated one does not; both agree
// as the step shrinks.
TEST(VolumeRayCaster, PreIntegrationIsCloserAtLargeSteps)
{
  // Along z the field rises by 0.08 per unit: a step of 1.7 jumps over the peak's 0.02 width.
  const int n = 24;
  const vec3 c(0, 0, -40);
  const TestGrid g = MakeGrid({ { 4, 4, n } }, Mat4{ { 1, 0, 0, -1.5, 0, 1, 0, -1.5, 0, 0, -1, -30.0, 0, 0, 0, 1 } },
                              [&](const vec3& p) { return 0.08 * (-30.0 - p.z); });
  rc::TransferFunction tf;
  tf.Range = { { 0.0, 2.0 } };
  for (int i = 0; i < 201; ++i)
  {
    const double v = i / 100.0;
    tf.Colour.push_back({ { 1.0f, static_cast<float>(v / 2), 0.2f } });
    tf.Opacity.push_back(std::fabs(v - 1.01) < 0.011 ? 0.9f : 0.0f);
  }
  const rc::View view = Ortho(4, 1.0, 1.0, 80.0);
  auto alphaAt = [&](double dt, bool pre)
  {
    rc::Settings settings;
    settings.SampleDistance = dt;
    settings.PreIntegrated = pre;
    settings.EarlyTermination = false;
    settings.Jitter = true; // different lattices per pixel: the mean over the image is fair
    const rc::Image image = RenderChecked(g.Grid, tf, settings, view);
    double sum = 0.0;
    for (std::size_t p = 3; p < image.RGBA.size(); p += 4)
    {
      sum += image.RGBA[p];
    }
    return sum / 16.0;
  };
  const double reference = alphaAt(0.005, false);
  EXPECT_GT(reference, 0.3);
  EXPECT_NEAR(alphaAt(0.005, true), reference, 0.01);
  const double plainError = std::fabs(alphaAt(1.7, false) - reference);
  const double preError = std::fabs(alphaAt(1.7, true) - reference);
  EXPECT_LT(preError, 0.05);
  EXPECT_LT(preError, 0.5 * plainError);
}

//------------------------------------------------------------------------------
// The phase function integrates to 1 over the sphere and its mean cosine is g.
TEST(VolumeRayCaster, HenyeyGreensteinIsNormalisedWithMeanCosineG)
{
  for (double g : { 0.0, 0.3, -0.5, 0.8 })
  {
    // Over the sphere: 2 pi times the integral over cos in [-1, 1] (Simpson).
    const int n = 20000;
    double total = 0.0, mean = 0.0;
    for (int i = 0; i <= n; ++i)
    {
      const double x = -1.0 + 2.0 * i / n;
      const double w = (i == 0 || i == n) ? 1.0 : (i % 2 ? 4.0 : 2.0);
      const double p = rc::HenyeyGreenstein(x, g);
      total += w * p;
      mean += w * p * x;
    }
    total *= 2.0 * M_PI * (2.0 / n) / 3.0;
    mean *= 2.0 * M_PI * (2.0 / n) / 3.0;
    EXPECT_NEAR(total, 1.0, 1e-6) << g;
    EXPECT_NEAR(mean, g, 1e-6) << g;
  }
  EXPECT_NEAR(rc::HenyeyGreenstein(0.3, 0.0), 1.0 / (4.0 * M_PI), 1e-15);
}

//------------------------------------------------------------------------------
// Scattering at g = 0 and blend 1 is as bright as a Lambertian surface lit head-on; blend 0
// changes nothing.
TEST(VolumeRayCaster, ScatteringBlendAtIsotropicPhase)
{
  rc::Lighting lighting = OneLight();
  lighting.Material.Specular = vec3(0, 0, 0);
  const std::array<double, 3> colour{ { 0.9, 0.6, 0.3 } }, p{ { 0.5, 0.2, -10 } }, grad{ { 0.3, -0.8, 0.2 } };
  rc::Settings settings;
  settings.ScatteringBlend = 1.0;
  settings.Anisotropy = 0.0;
  const std::array<double, 3> scattered = rc::ShadeSample(lighting, settings, colour, p, grad);
  vtkShadeKitMaterial coloured = lighting.Material;
  coloured.Ambient = coloured.Ambient * vec3(colour[0], colour[1], colour[2]);
  coloured.Diffuse = coloured.Diffuse * vec3(colour[0], colour[1], colour[2]);
  const vec3 headOn = vtkShadeKitLightingEquation::Colour(
    lighting.Model, lighting.Lights, coloured, vec3(p[0], p[1], p[2]), -lighting.Lights[0].Direction, lighting.Viewer);
  for (int ch = 0; ch < 3; ++ch)
  {
    EXPECT_NEAR(scattered[ch], headOn[ch], 1e-12);
  }
  settings.ScatteringBlend = 0.0;
  settings.Anisotropy = 0.7;
  const std::array<double, 3> plain = rc::ShadeSample(lighting, settings, colour, p, grad);
  const vec3 expected =
    vtkShadeKitLightingEquation::Colour(lighting.Model, lighting.Lights, coloured, vec3(p[0], p[1], p[2]),
                                        -vec3(grad[0], grad[1], grad[2]), lighting.Viewer);
  for (int ch = 0; ch < 3; ++ch)
  {
    EXPECT_NEAR(plain[ch], expected[ch], 1e-12);
  }
  // Forward scattering is brighter looking into the light than away from it.
  settings.ScatteringBlend = 1.0;
  settings.Anisotropy = 0.6;
  rc::Lighting facing = lighting;
  facing.Lights[0].Direction = vec3(0, 0, 1); // travels towards the viewer
  const double towards = rc::ShadeSample(facing, settings, colour, p, grad)[0];
  facing.Lights[0].Direction = vec3(0, 0, -1);
  const double away = rc::ShadeSample(facing, settings, colour, p, grad)[0];
  EXPECT_GT(towards, 5.0 * away);
}

//------------------------------------------------------------------------------
// Shadows: an opaque slab between the light and the point leaves no light, empty space all of
// it, a slab of known opacity exp(-sigma L); a transmittance of 1 is no change to the shading.
TEST(VolumeRayCaster, ShadowTransmittance)
{
  // The slab occupies z in [-14, -10] (index k from 0 to 4); x, y in [-8, 8].
  const Mat4 m = { { 1, 0, 0, -8, 0, 1, 0, -8, 0, 0, 1, -14, 0, 0, 0, 1 } };
  const TestGrid slab = MakeGrid({ { 17, 17, 5 } }, m, [](const vec3&) { return 1.0; });
  rc::Settings settings;
  settings.ShadowSampleDistance = 0.05;
  vtkShadeKitLight above; // shines down -z onto points below the slab
  above.Direction = vec3(0, 0, -1);
  vtkShadeKitLight side;
  side.Kind = vtkShadeKitLight::Type::Point;
  side.Position = vec3(0, 0, -16); // below the slab: the point sees it through nothing
  const std::array<double, 3> below{ { 0.5, -0.3, -15.0 } };

  rc::TransferFunction opaque = Ramp(0.0, 1.0, 0.0f, 1.0f);
  EXPECT_LT(rc::Transmittance(slab.Grid, opaque, settings, above, below), 1e-9);
  EXPECT_EQ(rc::Transmittance(slab.Grid, opaque, settings, side, below), 1.0);
  rc::TransferFunction clear = Ramp(0.0, 1.0, 0.0f, 0.0f);
  EXPECT_EQ(rc::Transmittance(slab.Grid, clear, settings, above, below), 1.0);
  rc::TransferFunction half = Ramp(0.0, 1.0, 0.5f, 0.5f);
  half.UnitDistance = 2.0;
  // sigma = -ln(0.5) / 2 over 4 units: 0.25; the sampled length is 4 within a step.
  const double t = rc::Transmittance(slab.Grid, half, settings, above, below);
  EXPECT_NEAR(t, 0.25, 0.25 * (1.0 - std::exp(-std::log(2.0) / 2 * 0.05)) + 1e-9);

  rc::Lighting lighting = OneLight();
  const double ones[1] = { 1.0 };
  const double zeros[1] = { 0.0 };
  const std::array<double, 3> colour{ { 0.8, 0.8, 0.8 } }, grad{ { 0, 0, -1 } };
  const auto lit = rc::ShadeSample(lighting, settings, colour, below, grad, ones);
  const auto plain = rc::ShadeSample(lighting, settings, colour, below, grad);
  const auto dark = rc::ShadeSample(lighting, settings, colour, below, grad, zeros);
  for (int ch = 0; ch < 3; ++ch)
  {
    EXPECT_EQ(lit[ch], plain[ch]);
    // In full shadow only the emission and the ambient terms remain.
    EXPECT_NEAR(dark[ch], 0.2 * 0.2 * 0.8, 1e-12); // global ambient, material ambient, colour
  }
}

//------------------------------------------------------------------------------
// Shadows in a render: an opaque slab between the light and the lit material leaves it black
// (no ambient light here); a transparent one dims it only by the material's own opacity.
TEST(VolumeRayCaster, ShadowsInARender)
{
  // Lower half (k < 6): a faint lit material (value 0.5); upper half (k >= 6): value 1, opaque
  // or not by the transfer function. The light shines down -z from above.
  const Mat4 m = { { 1, 0, 0, -6, 0, 1, 0, -6, 0, 0, 1, -30, 0, 0, 0, 1 } };
  const TestGrid g = MakeGrid({ { 13, 13, 12 } }, m, [](const vec3& p) { return p.z < -24.5 ? 0.5 : 1.0; });
  rc::TransferFunction tf;
  tf.Range = { { 0.0, 1.0 } };
  tf.Colour = { { { 1, 1, 1 } }, { { 1, 1, 1 } }, { { 1, 1, 1 } } };
  tf.Opacity = { 0.0f, 0.1f, 0.0f };
  rc::Lighting lighting;
  vtkShadeKitLight light;
  light.Direction = vec3(0, 0, -1);
  lighting.Lights = { light };
  lighting.Model.GlobalAmbient = vec3(0, 0, 0);
  // Looking along +x (sideways) so that the view rays miss the slab: the camera at x = -20.
  rc::View view;
  view.Width = view.Height = 8;
  // The rays run along +x from x = -20 to 0 (NDC z from -1 to 1 adds 20 x); y, z from NDC x, y.
  view.DeviceToFrame = { { 0, 0, 10, -10, 5, 0, 0, 0, 0, 2.5, 0, -27.5, 0, 0, 0, 1 } };
  rc::Settings settings;
  settings.Shade = true;
  settings.EarlyTermination = false;
  settings.EmptySpaceSkipping = false;
  const rc::Image noShadow = RenderChecked(g.Grid, tf, settings, view, lighting);
  settings.Shadows = true;
  const rc::Image clearShadow = RenderChecked(g.Grid, tf, settings, view, lighting);
  tf.Opacity = { 0.0f, 0.1f, 1.0f };
  rc::Counts counts;
  const rc::Image shadowed = RenderChecked(g.Grid, tf, settings, view, lighting, &counts);
  EXPECT_GT(counts.ShadowSamples, 0);
  // The lower half's pixels (frame z < -25.5, clear of the interface): black in the shadow.
  int checked = 0;
  for (int y = 0; y < view.Height; ++y)
  {
    for (int x = 0; x < view.Width; ++x)
    {
      const vec3 p = PixelPoint(view, x, y, -1.0);
      const std::size_t id = y * view.Width + x;
      if (p.z < -26.0 && std::fabs(p.y) < 5.0)
      {
        EXPECT_GT(noShadow.RGBA[4 * id], 0.05);
        EXPECT_LT(clearShadow.RGBA[4 * id], noShadow.RGBA[4 * id]);
        EXPECT_GT(clearShadow.RGBA[4 * id], 0.1 * noShadow.RGBA[4 * id]);
        EXPECT_LT(shadowed.RGBA[4 * id], 1e-6);
        ++checked;
      }
    }
  }
  EXPECT_GT(checked, 8);
}

//------------------------------------------------------------------------------
// Bad input is named, not rendered.
TEST(VolumeRayCaster, CheckNamesBadInput)
{
  const TestGrid good = MakeGrid({ { 4, 4, 4 } }, Centred(4, 1.0, vec3(0, 0, -10)), [](const vec3&) { return 0.5; });
  const rc::TransferFunction tf = Ramp(0.0, 1.0, 0.0f, 1.0f);
  const rc::Settings settings;
  const rc::View view = Ortho(8, 3.0, 1.0, 20.0);
  EXPECT_EQ(rc::Check(good.Grid, tf, settings, view), "");
  auto expectProblem = [&](const rc::Grid& g, const rc::TransferFunction& t, const rc::Settings& s, const rc::View& v,
                           const std::string& word)
  {
    const std::string problem = rc::Check(g, t, s, v);
    EXPECT_NE(problem.find(word), std::string::npos) << "'" << problem << "' lacks '" << word << "'";
  };
  rc::Grid g = good.Grid;
  g.Dimensions = { { 4, 0, 4 } };
  expectProblem(g, tf, settings, view, "dimensions");
  g.Dimensions = { { 1 << 21, 4, 4 } };
  expectProblem(g, tf, settings, view, "absurd");
  g = good.Grid;
  g.Scalars = nullptr;
  expectProblem(g, tf, settings, view, "no scalars");
  g = good.Grid;
  g.IndexToFrame[5] = 0.0; // zero spacing along j
  expectProblem(g, tf, settings, view, "singular");
  g = good.Grid;
  g.IndexToFrame[3] = std::nan("");
  expectProblem(g, tf, settings, view, "NaN");
  g = good.Grid;
  g.IndexToFrame[14] = 0.5;
  expectProblem(g, tf, settings, view, "affine");

  rc::TransferFunction t = tf;
  t.Range = { { 1.0, 1.0 } };
  expectProblem(good.Grid, t, settings, view, "increasing");
  t = tf;
  t.Opacity.resize(1);
  expectProblem(good.Grid, t, settings, view, "at least 2");
  t = tf;
  t.Colour.resize(1);
  expectProblem(good.Grid, t, settings, view, "at least 2");
  t = tf;
  t.Colour[1][2] = std::nanf("");
  expectProblem(good.Grid, t, settings, view, "colour entry 1");
  t = tf;
  t.Opacity[0] = std::nanf("");
  expectProblem(good.Grid, t, settings, view, "opacity entry 0");
  t = tf;
  t.Opacity[1] = 1.5f;
  expectProblem(good.Grid, t, settings, view, "not in [0, 1]");
  t = tf;
  t.UnitDistance = 0.0;
  expectProblem(good.Grid, t, settings, view, "unit distance");

  for (double dt : { 0.0, -1.0, std::nan(""), std::numeric_limits<double>::infinity() })
  {
    rc::Settings s;
    s.SampleDistance = dt;
    expectProblem(good.Grid, tf, s, view, "sample distance");
  }
  rc::Settings s;
  s.SampleDistance = 1e-9;
  expectProblem(good.Grid, tf, s, view, "absurdly small");
  s = settings;
  s.TerminationOpacity = 0.0;
  expectProblem(good.Grid, tf, s, view, "termination");
  s = settings;
  s.ScatteringBlend = 2.0;
  expectProblem(good.Grid, tf, s, view, "blend");
  s = settings;
  s.Anisotropy = 1.0;
  expectProblem(good.Grid, tf, s, view, "anisotropy");
  s = settings;
  s.IsoValue = std::nan("");
  expectProblem(good.Grid, tf, s, view, "iso value");

  rc::View v = view;
  v.Width = 0;
  expectProblem(good.Grid, tf, settings, v, "empty");
  v = view;
  v.Height = 1 << 20;
  expectProblem(good.Grid, tf, settings, v, "absurdly large");
  v = view;
  v.DeviceToFrame = Mat4{};
  expectProblem(good.Grid, tf, settings, v, "singular");
  v = view;
  v.DeviceToFrame[0] = std::nan("");
  expectProblem(good.Grid, tf, settings, v, "NaN");
}

//------------------------------------------------------------------------------
// A grid one voxel thick, a depth buffer in front of everything, extreme opacities: no NaN.
TEST(VolumeRayCaster, DegenerateGridsAndDepthBuffer)
{
  const TestGrid flat = MakeGrid({ { 6, 6, 1 } }, Centred(6, 1.0, vec3(0, 0, -10)), [](const vec3&) { return 1.0; });
  const rc::View view = Ortho(8, 4.0, 1.0, 20.0);
  rc::Settings settings;
  settings.Shade = true;
  for (rc::Mode mode : { rc::Mode::Composite, rc::Mode::Maximum, rc::Mode::Average, rc::Mode::Isosurface })
  {
    settings.Mode = mode;
    const rc::Image image = RenderChecked(flat.Grid, Ramp(0.0, 1.0, 1.0f, 1.0f), settings, view, OneLight());
    for (float v : image.RGBA)
    {
      ASSERT_FALSE(std::isnan(v));
    }
  }
  // Opaque geometry in front of the grid: nothing of the grid is drawn.
  const TestGrid cube = Phantom(24);
  const rc::View far = Ortho(16, 14.0, 1.0, 200.0);
  rc::View occluded = far;
  std::vector<float> depth(16 * 16, 0.2f); // frame z about -40.8, in front of the grid at -100
  occluded.Depth = depth.data();
  settings.Mode = rc::Mode::Composite;
  rc::Counts counts;
  const rc::Image hidden = RenderChecked(cube.Grid, PhantomTF(), settings, occluded, OneLight(), &counts);
  EXPECT_EQ(counts.Rays, 0);
  EXPECT_EQ(*std::max_element(hidden.RGBA.begin(), hidden.RGBA.end()), 0.0f);
  const rc::Image shown = RenderChecked(cube.Grid, PhantomTF(), settings, far, OneLight());
  EXPECT_GT(*std::max_element(shown.RGBA.begin(), shown.RGBA.end()), 0.1f);
}

//------------------------------------------------------------------------------
// A grid with a Version reuses its block ranges: the same image as without, and a new Version
// after the values change gives the image of the new values.
TEST(VolumeRayCaster, VersionedGridReusesBlocksExactly)
{
  TestGrid g = Phantom(32);
  const rc::View view = Ortho(32, 18.0, 1.0, 200.0);
  rc::Settings settings;
  settings.EarlyTermination = false;
  const rc::Image fresh = RenderChecked(g.Grid, PhantomTF(), settings, view);
  g.Grid.Version = 7;
  rc::Counts first, second;
  const rc::Image a = RenderChecked(g.Grid, PhantomTF(), settings, view, rc::Lighting(), &first);
  const rc::Image b = RenderChecked(g.Grid, PhantomTF(), settings, view, rc::Lighting(), &second);
  EXPECT_TRUE(BitwiseEqual(fresh, a));
  EXPECT_TRUE(BitwiseEqual(a, b));
  EXPECT_GT(second.SkippedSamples, 0);
  // New values where the blocks were empty: a new Version, the new image.
  for (std::size_t i = 0; i < g.Scalars.size(); i += 97)
  {
    g.Scalars[i] = 0.9f;
  }
  g.Grid.Version = 8;
  const rc::Image changed = RenderChecked(g.Grid, PhantomTF(), settings, view);
  g.Grid.Version = 0;
  const rc::Image changedFresh = RenderChecked(g.Grid, PhantomTF(), settings, view);
  EXPECT_TRUE(BitwiseEqual(changed, changedFresh));
  EXPECT_FALSE(BitwiseEqual(changed, a));
}

//------------------------------------------------------------------------------
// A fine grid far from the eye (CGAL's liver: 0.6 mm voxels, a view matrix offset of a metre) is
// invertible: singularity is judged against the matrix's own scale, not its largest entry; a
// zero spacing there is still refused.
TEST(VolumeRayCaster, FineGridFarFromTheEyeIsAccepted)
{
  std::vector<float> scalars(4 * 4 * 4, 0.5f);
  rc::Grid grid;
  grid.Dimensions = { { 4, 4, 4 } };
  grid.Scalars = scalars.data();
  grid.IndexToFrame = { { 0.617, 0, 0, -500.0, 0, 0.617, 0, 300.0, 0, 0, 1.333, -1200.0, 0, 0, 0, 1 } };
  const rc::TransferFunction tf = Ramp(0.0, 1.0, 0.0f, 1.0f);
  const rc::View view = Ortho(8, 3.0, 1.0, 20.0);
  EXPECT_EQ(rc::Check(grid, tf, rc::Settings(), view), "");
  grid.IndexToFrame[5] = 0.0;
  EXPECT_NE(rc::Check(grid, tf, rc::Settings(), view).find("singular"), std::string::npos);
  // Two parallel axes (a degenerate direction matrix) far from the eye: refused too.
  grid.IndexToFrame[5] = 0.617;
  grid.IndexToFrame[4] = 0.617 * (1.0 + 1e-15);
  grid.IndexToFrame[0] = 0.617;
  grid.IndexToFrame[1] = 0.617;
  EXPECT_NE(rc::Check(grid, tf, rc::Settings(), view).find("singular"), std::string::npos);
}

//------------------------------------------------------------------------------
// Shaded trilinear gradients from the voxels' differences kept per grid version (a grid of over
// a million voxels keeps them only with a Version) are the gradients formed at each sample: the
// same image bit for bit; new values under a new Version are not lit by the old differences.
TEST(VolumeRayCaster, KeptDifferencesGiveTheSameShading)
{
  TestGrid g = Phantom(102);
  const rc::View view = Ortho(40, 57.0, 1.0, 400.0);
  rc::Settings settings;
  settings.Shade = true;
  rc::Counts counts;
  const rc::Image formed = RenderChecked(g.Grid, PhantomTF(), settings, view, OneLight(), &counts);
  g.Grid.Version = 11;
  const rc::Image kept = RenderChecked(g.Grid, PhantomTF(), settings, view, OneLight());
  EXPECT_GT(counts.Samples, 0);
  EXPECT_GT(MaxDifference(formed.RGBA, std::vector<float>(formed.RGBA.size(), 0.0f)), 0.01);
  EXPECT_TRUE(BitwiseEqual(formed, kept));
  for (std::size_t i = 0; i < g.Scalars.size(); i += 89)
  {
    g.Scalars[i] = 0.8f;
  }
  g.Grid.Version = 12;
  const rc::Image changed = RenderChecked(g.Grid, PhantomTF(), settings, view, OneLight());
  g.Grid.Version = 0;
  const rc::Image changedFormed = RenderChecked(g.Grid, PhantomTF(), settings, view, OneLight());
  EXPECT_TRUE(BitwiseEqual(changed, changedFormed));
  EXPECT_FALSE(BitwiseEqual(changed, kept));
}

//------------------------------------------------------------------------------
// A label map: two small blobs in a large empty grid, whole numbers 0 .. 255, seen in
// perspective from oblique directions, so that rays cross cubes of empty blocks of every size
// and leave them through every face. Skipping them changes no bit, and the march over the
// grid's bytes gives the image of the march over its floats; so does stopping maximum and
// minimum intensity rays at the grid's extreme.
TEST(VolumeRayCaster, EmptyCubesAndBytesAreExactOnObliqueRays)
{
  const int n = 100;
  rc::TransferFunction tf;
  tf.Range = { { 0.0, 255.0 } };
  for (int i = 0; i < 256; ++i)
  {
    tf.Colour.push_back({ { i / 255.0f, 0.5f, 1.0f - i / 255.0f } });
    tf.Opacity.push_back(i < 60 ? 0.0f : (i < 200 ? 0.3f : 0.05f));
  }
  rc::View view;
  view.Width = view.Height = 40;
  view.DeviceToFrame = Inverse(Perspective(40.0, 50.0, 400.0));
  const auto blobs = [](const vec3& p)
  {
    const double a = vtkShadeKitGLSL::length(p - vec3(20, 25, 30)), b = vtkShadeKitGLSL::length(p - vec3(75, 70, 62));
    return a < 9.0 ? 255.0 : (b < 12.0 ? 128.0 : (b < 14.0 ? 70.0 : 0.0));
  };
  for (int turn = 0; turn < 4; ++turn)
  {
    // The grid rotated about an oblique axis by Rodrigues' formula, its centre at z = -220.
    const vec3 axis = vtkShadeKitGLSL::normalize(vec3(1.0, 2.0 + turn, 3.0 - turn));
    const double angle = 0.4 + 0.9 * turn, c = std::cos(angle), s = std::sin(angle);
    double r[3][3];
    for (int i = 0; i < 3; ++i)
    {
      for (int j = 0; j < 3; ++j)
      {
        r[i][j] = (i == j ? c : 0.0) + (1.0 - c) * axis[i] * axis[j];
      }
    }
    r[0][1] -= s * axis.z;
    r[0][2] += s * axis.y;
    r[1][0] += s * axis.z;
    r[1][2] -= s * axis.x;
    r[2][0] -= s * axis.y;
    r[2][1] += s * axis.x;
    const double h = 1.3, half = 0.5 * (n - 1) * h;
    Mat4 m{};
    for (int i = 0; i < 3; ++i)
    {
      for (int j = 0; j < 3; ++j)
      {
        m[4 * i + j] = r[i][j] * h;
      }
      m[4 * i + 3] = -(r[i][0] + r[i][1] + r[i][2]) * half + (i == 2 ? -220.0 : 0.0);
    }
    m[15] = 1.0;
    // The blobs in index space: the grid sampled with an identity matrix, then turned.
    TestGrid g = MakeGrid({ { n, n, n } }, Mat4{ { 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1 } }, blobs);
    g.Grid.IndexToFrame = m;
    std::vector<std::uint8_t> bytes(g.Scalars.begin(), g.Scalars.end());
    // The image with `knob` off, and (returned) with it on, which must be the same bit for bit.
    const auto onEqualsOff = [&](rc::Settings settings, bool rc::Settings::*knob, rc::Counts* counts)
    {
      settings.*knob = false;
      const rc::Image off = RenderChecked(g.Grid, tf, settings, view);
      settings.*knob = true;
      const rc::Image on = RenderChecked(g.Grid, tf, settings, view, rc::Lighting(), counts);
      EXPECT_TRUE(BitwiseEqual(off, on)) << "turn " << turn << " mode " << static_cast<int>(settings.Mode) << ": "
                                         << MaxDifference(off.RGBA, on.RGBA);
      return on;
    };
    rc::Settings settings;
    settings.SampleDistance = 0.7;
    settings.EarlyTermination = false;
    rc::Counts counts;
    const rc::Image skipped = onEqualsOff(settings, &rc::Settings::EmptySpaceSkipping, &counts);
    EXPECT_GT(counts.SkippedSamples, 4 * counts.Samples) << "turn " << turn;
    EXPECT_GT(MaxDifference(skipped.RGBA, std::vector<float>(skipped.RGBA.size(), 0.0f)), 0.1) << "turn " << turn;
    g.Grid.Bytes = bytes.data();
    const rc::Image fromBytes = RenderChecked(g.Grid, tf, settings, view);
    EXPECT_TRUE(BitwiseEqual(skipped, fromBytes)) << "turn " << turn;
    // Maximum and minimum intensity stop where a ray reaches the grid's own extreme (the blobs'
    // flat 255, the background's 0): the image of the rays that go on.
    for (rc::Mode mode : { rc::Mode::Maximum, rc::Mode::Minimum })
    {
      rc::Settings extreme = settings;
      extreme.Mode = mode;
      rc::Counts stopped;
      onEqualsOff(extreme, &rc::Settings::EarlyTermination, &stopped);
      EXPECT_GT(stopped.TerminatedRays, 0) << "turn " << turn << " mode " << static_cast<int>(mode);
    }
  }
}
