// vtkShadeKitSheppLoganPhantom against brute force and closed forms: densities at known points,
// line integrals against fine numerical integration and sphere chords, extrema and iso depths
// against fine sampling, Carlson's integrals and ellipsoid areas against published values and
// spheroid formulas, point-to-ellipsoid distances against dense surface sampling; and the
// extremes (tangent, axis-aligned, zero-length, missing and empty rays; centres, axes, far points).
#include "vtkShadeKitSheppLoganPhantom.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <random>
#include <stdexcept>
#include <vector>

using Phantom = vtkShadeKitSheppLoganPhantom;
using Vec3 = Phantom::Vec3;

namespace
{
constexpr double Pi = 3.14159265358979323846;

Vec3 At(const Phantom::Ray& ray, double t)
{
  return { { ray.Origin[0] + t * ray.Direction[0], ray.Origin[1] + t * ray.Direction[1],
             ray.Origin[2] + t * ray.Direction[2] } };
}

double Norm(const Vec3& v)
{
  return std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
}

// A single ellipsoid of amplitude 1 (unit coordinates).
Phantom Single(const Vec3& axes, const Vec3& centre = { { 0, 0, 0 } }, const Vec3& angles = { { 0, 0, 0 } },
               double halfSize = 1.0)
{
  Phantom::Ellipsoid e;
  e.Density = 1.0;
  e.SemiAxes = axes;
  e.Centre = centre;
  e.Angles = angles;
  return Phantom({ e }, halfSize, { { 0, 0, 0 } });
}

// Random rays through the head: from a point on a sphere of radius 1.8 h around the centre
// towards a random point of the box (0.4, 0.5, 0.45) h, which lies inside the head.
std::vector<Phantom::Ray> RandomRays(const Phantom& phantom, int count, unsigned seed)
{
  std::mt19937 random(seed);
  std::uniform_real_distribution<double> uniform(-1.0, 1.0);
  std::vector<Phantom::Ray> rays;
  const double h = phantom.GetHalfSize();
  const Vec3& c = phantom.GetCentre();
  while (static_cast<int>(rays.size()) < count)
  {
    Vec3 from{ { uniform(random), uniform(random), uniform(random) } };
    const double length = Norm(from);
    if (!(length > 0.1 && length < 1.0))
    {
      continue;
    }
    Vec3 to{ { 0.4 * uniform(random), 0.5 * uniform(random), 0.45 * uniform(random) } };
    Phantom::Ray ray;
    Vec3 d;
    for (int k = 0; k < 3; ++k)
    {
      ray.Origin[k] = c[k] + h * 1.8 * from[k] / length;
      d[k] = c[k] + h * to[k] - ray.Origin[k];
    }
    const double dl = Norm(d);
    for (int k = 0; k < 3; ++k)
    {
      ray.Direction[k] = d[k] / dl;
    }
    ray.T0 = 0.0;
    ray.T1 = 3.6 * h;
    rays.push_back(ray);
  }
  return rays;
}
} // namespace

TEST(SheppLoganPhantom, DensitiesAtKnownPoints)
{
  const Phantom modified;
  EXPECT_EQ(modified.Density({ { 0, 0, 0 } }), 0.2);        // head + brain: 1 - 0.8
  EXPECT_EQ(modified.Density({ { 0, 0.9, 0 } }), 1.0);      // skull only
  EXPECT_EQ(modified.Density({ { 0.95, 0, 0 } }), 0.0);     // outside
  EXPECT_EQ(modified.Density({ { 0.22, 0, 0 } }), 0.0);     // right ventricle: 1 - 0.8 - 0.2, exactly 0
  EXPECT_EQ(modified.Density({ { -0.22, 0, 0 } }), 0.0);    // left ventricle
  EXPECT_EQ(modified.Density({ { 0, 0.35, -0.15 } }), 0.3); // feature 5
  EXPECT_EQ(modified.Density({ { 0, -0.606, 0 } }), 0.3);   // feature 9
  EXPECT_EQ(modified.Density({ { 0, 0.1, 0.25 } }), 0.3);   // feature 6
  const Phantom kak(Phantom::Amplitudes::KakSlaney);
  EXPECT_EQ(kak.Density({ { 0, 0, 0 } }), 1.02);
  EXPECT_EQ(kak.Density({ { 0, 0.9, 0 } }), 2.0);
  EXPECT_EQ(kak.Density({ { 0.22, 0, 0 } }), 1.0);
  EXPECT_EQ(kak.Density({ { 0, 0.35, -0.15 } }), 1.03);

  // The physical box: [-1, 1]^3 to centre +- 100.
  const Phantom physical(Phantom::Amplitudes::Modified, 100.0, { { 10, 20, 30 } });
  EXPECT_EQ(physical.Density({ { 10, 20, 30 } }), 0.2);
  EXPECT_EQ(physical.Density({ { 10, 110, 30 } }), 1.0);
  EXPECT_EQ(physical.Density({ { 10 + 22, 20, 30 } }), 0.0);
  EXPECT_EQ(physical.Density({ { 10 + 95, 20, 30 } }), 0.0);
  const Phantom::Box box = physical.GetBounds();
  EXPECT_EQ(box.Min[0], -90.0);
  EXPECT_EQ(box.Max[2], 130.0);
}

TEST(SheppLoganPhantom, RotationConvention)
{
  // R = Rz(phi) Ry(theta) Rz(psi); with theta = 0 it is Rz(phi + psi): the right ventricle
  // (phi -18, psi 10) is turned by -8 degrees about z, its b axis is R's second column.
  const Phantom phantom;
  const auto& R = phantom.GetRotation(2);
  const double w = -8.0 * Pi / 180.0;
  const double expected[9] = { std::cos(w), -std::sin(w), 0, std::sin(w), std::cos(w), 0, 0, 0, 1 };
  for (int k = 0; k < 9; ++k)
  {
    EXPECT_NEAR(R[k], expected[k], 1e-15) << k;
  }
  // A general (phi, theta, psi): the product, orthonormal, and the a axis end on the surface.
  const Phantom tilted = Single({ { 0.3, 0.2, 0.1 } }, { { 0.1, -0.2, 0.05 } }, { { 30, 40, 50 } }, 2.0);
  const auto& T = tilted.GetRotation(0);
  for (int r = 0; r < 3; ++r)
  {
    for (int c = 0; c < 3; ++c)
    {
      const double dot = T[r] * T[c] + T[3 + r] * T[3 + c] + T[6 + r] * T[6 + c];
      EXPECT_NEAR(dot, r == c ? 1.0 : 0.0, 1e-15);
    }
  }
  const double p = 30 * Pi / 180, t = 40 * Pi / 180, s = 50 * Pi / 180;
  // Third column of Rz(p) Ry(t) Rz(s) = Rz(p) (sin t, 0, cos t).
  EXPECT_NEAR(T[2], std::cos(p) * std::sin(t), 1e-15);
  EXPECT_NEAR(T[5], std::sin(p) * std::sin(t), 1e-15);
  EXPECT_NEAR(T[8], std::cos(t), 1e-15);
  // Third row of the product: (-sin t cos s, sin t sin s, cos t).
  EXPECT_NEAR(T[6], -std::sin(t) * std::cos(s), 1e-15);
  EXPECT_NEAR(T[7], std::sin(t) * std::sin(s), 1e-15);
  const Vec3 c = tilted.GetPhysicalCentre(0);
  EXPECT_EQ(c[1], -0.4);
  for (double scale : { 0.999999, 1.000001 })
  {
    const Vec3 end{ { c[0] + scale * 0.6 * T[0], c[1] + scale * 0.6 * T[3], c[2] + scale * 0.6 * T[6] } };
    EXPECT_EQ(tilted.Inside(0, end), scale < 1.0);
  }
}

TEST(SheppLoganPhantom, BadTablesAreRejected)
{
  EXPECT_THROW(Phantom(Phantom::Amplitudes::Modified, 0.0), std::invalid_argument);
  EXPECT_THROW(Phantom(Phantom::Amplitudes::Modified, -1.0), std::invalid_argument);
  EXPECT_THROW(Phantom(Phantom::Amplitudes::Modified, std::nan("")), std::invalid_argument);
  EXPECT_THROW(Phantom(Phantom::Amplitudes::Modified, 1.0, { { 0, std::nan(""), 0 } }), std::invalid_argument);
  EXPECT_THROW(Single({ { 1, 0, 1 } }), std::invalid_argument);
  EXPECT_NE(
    Phantom::Check(Phantom::Table(), std::numeric_limits<double>::infinity(), { { 0, 0, 0 } }).find("half-size"),
    std::string::npos);
  EXPECT_TRUE(Phantom::Check(Phantom::Table(), 100.0, { { 0, 0, 0 } }).empty());
}

TEST(SheppLoganPhantom, LineIntegralAgainstNumericalIntegration)
{
  const Phantom phantom(Phantom::Amplitudes::Modified, 1.0, { { 0.1, -0.2, 0.3 } });
  const std::vector<Phantom::Ray> rays = RandomRays(phantom, 12, 7);
  const double step = 2e-6;
  for (const Phantom::Ray& ray : rays)
  {
    // Midpoint rule: exact on every step but those holding a jump (at most 20 of them, each
    // off by at most step times the largest jump, 1).
    double sum = 0.0;
    const long steps = static_cast<long>(std::ceil((ray.T1 - ray.T0) / step));
    const double h = (ray.T1 - ray.T0) / steps;
    for (long s = 0; s < steps; ++s)
    {
      sum += phantom.Density(At(ray, ray.T0 + (s + 0.5) * h));
    }
    sum *= h;
    const double exact = phantom.LineIntegral(ray);
    EXPECT_GT(exact, 0.0);
    EXPECT_NEAR(exact, sum, 20 * h);
    // The profile's pieces integrate to the same.
    double pieces = 0.0;
    for (const auto& segment : phantom.Profile(ray))
    {
      pieces += (segment.T1 - segment.T0) * segment.Density;
    }
    EXPECT_NEAR(exact, pieces, 1e-13);
    EXPECT_NEAR(phantom.Mean(ray), exact / (ray.T1 - ray.T0), 1e-15);
  }
}

TEST(SheppLoganPhantom, LineIntegralThroughASphere)
{
  // A sphere of radius 0.4 (unit) in a box of half-size 50: radius 20. Chord 2 sqrt(r^2 - d^2).
  const Phantom sphere = Single({ { 0.4, 0.4, 0.4 } }, { { 0.2, 0, 0 } }, { { 0, 0, 0 } }, 50.0);
  const double r = 20.0;
  for (double d : { 0.0, 1.0, 7.5, 13.0, 19.0, 19.999 })
  {
    Phantom::Ray ray;
    ray.Origin = { { 10.0 - 100.0, d, 0.0 } };
    ray.Direction = { { 1.0, 0.0, 0.0 } };
    ray.T1 = 200.0;
    EXPECT_NEAR(sphere.LineIntegral(ray), 2.0 * std::sqrt(r * r - d * d), 1e-12 * r) << d;
    // The same along an oblique direction, and with a direction of length 3 (t is then a third).
    const double w = 0.7;
    Phantom::Ray oblique;
    oblique.Direction = { { 0.0, std::cos(w), std::sin(w) } };
    oblique.Origin = { { 10.0 + d, -100 * std::cos(w), -100 * std::sin(w) } };
    oblique.T1 = 200.0;
    EXPECT_NEAR(sphere.LineIntegral(oblique), 2.0 * std::sqrt(r * r - d * d), 1e-12 * r) << d;
    oblique.Direction = { { 0.0, 3 * std::cos(w), 3 * std::sin(w) } };
    oblique.T1 = 200.0 / 3.0;
    EXPECT_NEAR(sphere.LineIntegral(oblique), 2.0 * std::sqrt(r * r - d * d), 1e-12 * r) << d;
  }
}

TEST(SheppLoganPhantom, ExtremaAgainstFineSampling)
{
  const Phantom phantom(Phantom::Amplitudes::KakSlaney, 10.0, { { 0, 0, 0 } });
  const Phantom::Box head{ { { -7, -9.2, -8.1 } }, { { 7, 9.2, 8.1 } } };
  for (const Phantom::Ray& whole : RandomRays(phantom, 30, 11))
  {
    for (const Phantom::Ray& ray : { whole, Phantom::Clip(whole, head) })
    {
      if (ray.T1 < ray.T0)
      {
        continue;
      }
      const double step = 1e-4;
      double sampledMax = -1e300, sampledMin = 1e300;
      for (double t = ray.T0 + 0.5 * step; t < ray.T1; t += step)
      {
        const double f = phantom.Density(At(ray, t));
        sampledMax = std::max(sampledMax, f);
        sampledMin = std::min(sampledMin, f);
      }
      const double maximum = phantom.Maximum(ray), minimum = phantom.Minimum(ray);
      EXPECT_GE(maximum, sampledMax);
      EXPECT_LE(minimum, sampledMin);
      // Every piece longer than two steps is sampled: its value is then seen exactly.
      for (const auto& segment : phantom.Profile(ray))
      {
        if (segment.T1 - segment.T0 > 2 * step)
        {
          EXPECT_LE(segment.Density, sampledMax);
          EXPECT_GE(segment.Density, sampledMin);
        }
      }
    }
  }
}

TEST(SheppLoganPhantom, ExtremaInsideABox)
{
  const Phantom phantom;
  // Along y through the centre: skull (1), brain (0.2), features 5 and 9 (0.3), outside (0).
  Phantom::Ray ray;
  ray.Origin = { { 0, -2, 0 } };
  ray.Direction = { { 0, 1, 0 } };
  ray.T1 = 4.0;
  const Phantom::Box cube{ { { -1, -1, -1 } }, { { 1, 1, 1 } } };
  EXPECT_EQ(phantom.Maximum(ray, cube), 1.0);
  EXPECT_EQ(phantom.Minimum(ray, cube), 0.0); // the part outside the head
  const Phantom::Box brain{ { { -0.7, -0.7, -0.7 } }, { { 0.7, 0.7, 0.7 } } };
  EXPECT_EQ(phantom.Maximum(ray, brain), 0.3);
  // The left ventricle, turned by phi + psi = 28 degrees, reaches the y axis near y = -0.3.
  EXPECT_EQ(phantom.Minimum(ray, brain), 0.0);
  EXPECT_EQ(phantom.Density({ { 0, -0.3, 0 } }), 0.0);
  const Phantom::Box away{ { { 2, 2, 2 } }, { { 3, 3, 3 } } };
  // Along z through the centre: the brain alone inside that box.
  Phantom::Ray alongZ;
  alongZ.Origin = { { 0, 0, -2 } };
  alongZ.T1 = 4.0;
  EXPECT_EQ(phantom.Maximum(alongZ, brain), 0.2);
  EXPECT_EQ(phantom.Minimum(alongZ, brain), 0.2);
  EXPECT_EQ(phantom.Maximum(alongZ, cube), 1.0);
  EXPECT_EQ(phantom.Minimum(alongZ, cube), 0.0);
  EXPECT_NEAR(phantom.LineIntegral(alongZ, brain), 0.2 * 1.4, 1e-15);
  EXPECT_NEAR(phantom.Mean(alongZ, brain), 0.2, 1e-15);
  EXPECT_EQ(phantom.LineIntegral(alongZ, away), 0.0);
  EXPECT_TRUE(std::isnan(phantom.Mean(alongZ, away)));
  EXPECT_TRUE(std::isnan(phantom.Maximum(ray, away)));
  EXPECT_TRUE(std::isnan(phantom.Minimum(ray, away)));
  const Phantom::Ray clipped = Phantom::Clip(ray, brain);
  EXPECT_DOUBLE_EQ(clipped.T0, 1.3);
  EXPECT_DOUBLE_EQ(clipped.T1, 2.7);
  EXPECT_NEAR(phantom.Mean(clipped), phantom.LineIntegral(clipped) / 1.4, 1e-15);
}

TEST(SheppLoganPhantom, ClipToAnOrientedBox)
{
  // A box turned by 30 degrees about z and shifted: frame = R^T (p - c). A ray along x through
  // its centre leaves it where the frame's coordinates reach the box.
  const double w = 30 * Pi / 180, c = std::cos(w), s = std::sin(w);
  const Vec3 centre{ { 5, -2, 1 } };
  std::array<double, 12> toFrame{ { c, s, 0, 0, -s, c, 0, 0, 0, 0, 1, 0 } };
  for (int r = 0; r < 3; ++r)
  {
    toFrame[4 * r + 3] =
      -(toFrame[4 * r] * centre[0] + toFrame[4 * r + 1] * centre[1] + toFrame[4 * r + 2] * centre[2]);
  }
  const Phantom::Box box{ { { -4, -1, -1 } }, { { 4, 1, 1 } } };
  Phantom::Ray ray;
  ray.Origin = { { -15, -2, 1 } };
  ray.Direction = { { 1, 0, 0 } };
  ray.T1 = 40;
  const Phantom::Ray clipped = Phantom::Clip(ray, box, toFrame);
  // Along x the frame point moves by (c, -s): the y slab |-s t'| <= 1 binds, t' = 1 / s = 2.
  EXPECT_NEAR(clipped.T0, 20 - 2, 1e-12);
  EXPECT_NEAR(clipped.T1, 20 + 2, 1e-12);
  EXPECT_EQ(clipped.Origin[0], -15.0); // the physical ray, clipped
  // Random rays: the clipped ends lie on the box's faces in the frame, the middle inside.
  std::mt19937 random(29);
  std::uniform_real_distribution<double> uniform(-1.0, 1.0);
  int hits = 0;
  for (int k = 0; k < 200; ++k)
  {
    Phantom::Ray r;
    r.Origin = { { centre[0] + 10 * uniform(random), centre[1] + 10 * uniform(random),
                   centre[2] + 3 * uniform(random) } };
    r.Direction = { { uniform(random), uniform(random), uniform(random) } };
    r.T0 = -50;
    r.T1 = 50;
    const Phantom::Ray q = Phantom::Clip(r, box, toFrame);
    if (q.T1 < q.T0)
    {
      continue;
    }
    ++hits;
    const auto frame = [&](double t)
    {
      const Vec3 p = At(r, t);
      Vec3 f;
      for (int i = 0; i < 3; ++i)
      {
        f[i] = toFrame[4 * i] * p[0] + toFrame[4 * i + 1] * p[1] + toFrame[4 * i + 2] * p[2] + toFrame[4 * i + 3];
      }
      return f;
    };
    for (double t : { q.T0, q.T1 })
    {
      const Vec3 f = frame(t);
      double outside = -1e300; // the largest signed distance to a face: 0 on the surface
      for (int i = 0; i < 3; ++i)
      {
        outside = std::max({ outside, f[i] - box.Max[i], box.Min[i] - f[i] });
      }
      EXPECT_NEAR(outside, 0.0, 1e-12);
    }
    const Vec3 m = frame(0.5 * (q.T0 + q.T1));
    for (int i = 0; i < 3; ++i)
    {
      EXPECT_LE(m[i], box.Max[i] + 1e-12);
      EXPECT_GE(m[i], box.Min[i] - 1e-12);
    }
  }
  EXPECT_GT(hits, 20);
}

TEST(SheppLoganPhantom, FirstCrossing)
{
  const Phantom phantom(Phantom::Amplitudes::Modified, 100.0, { { 0, 0, 0 } });
  Phantom::Ray ray;
  ray.Origin = { { -100, 0, 0 } };
  ray.Direction = { { 1, 0, 0 } };
  ray.T1 = 200.0;
  // The head's surface at x = -69; the inner skull (centred at y = -1.84) at
  // x = -66.24 sqrt(1 - (1.84 / 87.4)^2) on the x axis.
  EXPECT_NEAR(phantom.FirstCrossing(ray, 0.5), 31.0, 1e-12);
  EXPECT_NEAR(phantom.FirstCrossing(ray, 0.1), 31.0, 1e-12);
  EXPECT_TRUE(std::isnan(phantom.FirstCrossing(ray, 1.5)));
  EXPECT_EQ(phantom.FirstCrossing(ray, 0.5, Phantom::Sense::Falling), 0.0); // starts below
  Phantom::Ray inSkull = ray;
  inSkull.Origin = { { -68, 0, 0 } };
  EXPECT_EQ(phantom.FirstCrossing(inSkull, 0.5), 0.0); // starts at the level
  const double inner = 66.24 * std::sqrt(1 - (1.84 / 87.4) * (1.84 / 87.4));
  EXPECT_NEAR(phantom.FirstCrossing(inSkull, 0.5, Phantom::Sense::Falling), 68 - inner, 1e-12);
  // Against fine sampling on random rays: the first sample at the level is within a step after it.
  for (const Phantom::Ray& r : RandomRays(phantom, 20, 3))
  {
    for (double iso : { 0.1, 0.25, 0.5 })
    {
      const double exact = phantom.FirstCrossing(r, iso);
      const double step = 1e-3;
      double sampled = std::nan("");
      for (double t = r.T0; t <= r.T1; t += step)
      {
        if (phantom.Density(At(r, t)) >= iso)
        {
          sampled = t;
          break;
        }
      }
      if (std::isnan(exact))
      {
        EXPECT_TRUE(std::isnan(sampled));
        continue;
      }
      ASSERT_FALSE(std::isnan(sampled));
      EXPECT_GE(sampled, exact - 1e-9);
      EXPECT_LE(sampled, exact + step + 1e-9);
      EXPECT_GE(phantom.Density(At(r, exact + 1e-9)), iso);
    }
  }
}

TEST(SheppLoganPhantom, CrossingsAreSortedAndPaired)
{
  const Phantom phantom;
  for (const Phantom::Ray& ray : RandomRays(phantom, 20, 5))
  {
    const auto crossings = phantom.Crossings(ray);
    // Each ray starts and ends outside everything: entries and exits pair up.
    ASSERT_EQ(crossings.size() % 2, 0u);
    std::vector<int> depth(phantom.GetNumberOfEllipsoids(), 0);
    for (std::size_t k = 0; k < crossings.size(); ++k)
    {
      if (k > 0)
      {
        EXPECT_LE(crossings[k - 1].T, crossings[k].T);
      }
      depth[crossings[k].Ellipsoid] += crossings[k].Entering ? 1 : -1;
      EXPECT_GE(depth[crossings[k].Ellipsoid], 0);
      EXPECT_LE(depth[crossings[k].Ellipsoid], 1);
      // Each crossing is on its ellipsoid's surface.
      EXPECT_NEAR(phantom.SignedDistance(crossings[k].Ellipsoid, At(ray, crossings[k].T)), 0.0, 1e-12);
    }
    for (int d : depth)
    {
      EXPECT_EQ(d, 0);
    }
    // The profile covers [T0, T1] without gaps, and each piece's density is Density() inside it.
    const auto profile = phantom.Profile(ray);
    ASSERT_FALSE(profile.empty());
    EXPECT_EQ(profile.front().T0, ray.T0);
    EXPECT_EQ(profile.back().T1, ray.T1);
    for (std::size_t k = 0; k < profile.size(); ++k)
    {
      if (k > 0)
      {
        EXPECT_EQ(profile[k - 1].T1, profile[k].T0);
      }
      EXPECT_EQ(phantom.Density(At(ray, 0.5 * (profile[k].T0 + profile[k].T1))), profile[k].Density);
    }
  }
}

TEST(SheppLoganPhantom, RayExtremes)
{
  const Phantom sphere = Single({ { 0.5, 0.5, 0.5 } });
  Phantom::Ray ray;
  ray.Direction = { { 1, 0, 0 } };
  ray.T0 = -2;
  ray.T1 = 2;
  // Tangent: touches on one point, a set of zero length.
  ray.Origin = { { 0, 0.5, 0 } };
  double tIn, tOut;
  EXPECT_FALSE(sphere.Interval(0, ray, tIn, tOut));
  EXPECT_TRUE(sphere.Crossings(ray).empty());
  EXPECT_EQ(sphere.LineIntegral(ray), 0.0);
  EXPECT_EQ(sphere.Maximum(ray), 0.0);
  // Nearly tangent, from an origin far along the ray: the chord 2 sqrt((r - y)(r + y)) to a
  // relative 1e-3 at a gap of 1e-12 (the discriminant by Lagrange's identity; the textbook form
  // (m.n)^2 - |n|^2 (|m|^2 - 1) cancels 1e10-sized terms here and loses every digit).
  for (double gap : { 1e-6, 1e-9, 1e-12 })
  {
    Phantom::Ray far = ray;
    far.Origin = { { -1e5, 0.5 - gap, 0 } };
    far.T0 = 0;
    far.T1 = 2e5;
    const double chord = 2.0 * std::sqrt(gap * (1.0 - gap));
    EXPECT_NEAR(sphere.LineIntegral(far), chord, 1e-3 * chord) << gap;
  }
  // Along an axis, through the centre.
  ray.Origin = { { 0, 0, -1 } };
  ray.Direction = { { 0, 0, 1 } };
  ray.T0 = 0;
  ray.T1 = 2;
  EXPECT_EQ(sphere.LineIntegral(ray), 1.0);
  const auto crossings = sphere.Crossings(ray);
  ASSERT_EQ(crossings.size(), 2u);
  EXPECT_EQ(crossings[0].T, 0.5);
  EXPECT_TRUE(crossings[0].Entering);
  EXPECT_EQ(crossings[1].T, 1.5);
  // A zero-length range: no integral; extrema and mean are the point's density.
  ray.T0 = ray.T1 = 1.0;
  EXPECT_EQ(sphere.LineIntegral(ray), 0.0);
  EXPECT_EQ(sphere.Maximum(ray), 1.0);
  EXPECT_EQ(sphere.Minimum(ray), 1.0);
  EXPECT_EQ(sphere.Mean(ray), 1.0);
  EXPECT_EQ(sphere.FirstCrossing(ray, 0.5), 1.0);
  ASSERT_EQ(sphere.Profile(ray).size(), 1u);
  // An empty range (T1 < T0): nothing.
  ray.T1 = 0.5;
  EXPECT_TRUE(sphere.Profile(ray).empty());
  EXPECT_EQ(sphere.LineIntegral(ray), 0.0);
  EXPECT_TRUE(std::isnan(sphere.Maximum(ray)));
  EXPECT_TRUE(std::isnan(sphere.Mean(ray)));
  EXPECT_TRUE(std::isnan(sphere.FirstCrossing(ray, 0.5)));
  // A ray that misses everything.
  const Phantom phantom;
  Phantom::Ray miss;
  miss.Origin = { { -3, 2, 0 } };
  miss.Direction = { { 1, 0, 0 } };
  miss.T1 = 6;
  EXPECT_EQ(phantom.LineIntegral(miss), 0.0);
  EXPECT_EQ(phantom.Maximum(miss), 0.0);
  EXPECT_EQ(phantom.Minimum(miss), 0.0);
  EXPECT_TRUE(phantom.Crossings(miss).empty());
  EXPECT_TRUE(std::isnan(phantom.FirstCrossing(miss, 0.1)));
  EXPECT_EQ(phantom.Profile(miss).size(), 1u);
  // A zero direction: the whole line is the origin.
  Phantom::Ray still;
  still.Direction = { { 0, 0, 0 } };
  still.T1 = 1;
  EXPECT_TRUE(sphere.Interval(0, still, tIn, tOut));
  EXPECT_EQ(sphere.LineIntegral(still), 0.0);
  EXPECT_EQ(sphere.Maximum(still), 1.0);
}

TEST(SheppLoganPhantom, CarlsonIntegralsAgainstPublishedValues)
{
  // Carlson's test values (Numerical computation of real or complex elliptic integrals, 1995).
  EXPECT_NEAR(Phantom::CarlsonRF(1, 2, 0), 1.3110287771460599, 1e-15);
  EXPECT_NEAR(Phantom::CarlsonRF(2, 3, 4), 0.58408284167715171, 1e-15);
  EXPECT_NEAR(Phantom::CarlsonRD(0, 2, 1), 1.7972103521033883, 1e-15);
  EXPECT_NEAR(Phantom::CarlsonRD(2, 3, 4), 0.16510527294261053, 1e-15);
  EXPECT_NEAR(Phantom::CarlsonRG(0, 16, 16), Pi, 1e-14);
  EXPECT_NEAR(Phantom::CarlsonRG(2, 3, 4), 1.7255030280692278, 1e-14);
  EXPECT_NEAR(Phantom::CarlsonRG(0, 0, 4), 1.0, 1e-15);
}

TEST(SheppLoganPhantom, AreasAndVolumesAgainstClosedForms)
{
  for (double r : { 1e-3, 0.5, 3.0, 1e4 })
  {
    EXPECT_NEAR(Phantom::EllipsoidArea(r, r, r), 4 * Pi * r * r, 1e-12 * r * r);
    EXPECT_NEAR(Phantom::EllipsoidVolume(r, r, r), 4.0 / 3.0 * Pi * r * r * r, 1e-12 * r * r * r);
  }
  for (double ratio : { 0.999, 0.9, 0.5, 0.1, 1e-3 })
  {
    // Oblate: a = b = 1 > c.
    const double a = 1.0, c = ratio;
    const double e = std::sqrt(1 - c * c);
    const double oblate = 2 * Pi * a * a * (1 + (1 - e * e) / e * std::atanh(e));
    EXPECT_NEAR(Phantom::EllipsoidArea(a, a, c) / oblate, 1.0, 1e-10) << ratio;
    EXPECT_NEAR(Phantom::EllipsoidArea(c, a, a) / oblate, 1.0, 1e-10) << ratio; // any axis order
    // Prolate: a = b = ratio < c = 1.
    const double p = 2 * Pi * ratio * ratio * (1 + 1.0 / (ratio * e) * std::asin(e));
    EXPECT_NEAR(Phantom::EllipsoidArea(ratio, ratio, 1.0) / p, 1.0, 1e-10) << ratio;
    EXPECT_NEAR(Phantom::EllipsoidArea(1.0, ratio, ratio) / p, 1.0, 1e-10) << ratio;
  }
  // Triaxial: Thomsen's approximation holds within 1.061 %.
  const double a = 0.69, b = 0.92, c = 0.81, q = 1.6075;
  const double thomsen =
    4 * Pi * std::pow((std::pow(a * b, q) + std::pow(a * c, q) + std::pow(b * c, q)) / 3.0, 1.0 / q);
  EXPECT_NEAR(Phantom::EllipsoidArea(a, b, c) / thomsen, 1.0, 0.01061);
  // And a midpoint quadrature of the area element over (polar, azimuth), to 1e-6.
  const int n = 2000;
  double quadrature = 0.0;
  for (int i = 0; i < n; ++i)
  {
    const double u = Pi * (i + 0.5) / n;
    for (int j = 0; j < 2 * n; ++j)
    {
      const double v = Pi * (j + 0.5) / n;
      const double su = std::sin(u), cu = std::cos(u), sv = std::sin(v), cv = std::cos(v);
      // |dP/du x dP/dv| for P = (a su cv, b su sv, c cu).
      const double x = b * c * su * su * cv, y = a * c * su * su * sv, z = a * b * su * cu;
      quadrature += std::sqrt(x * x + y * y + z * z);
    }
  }
  quadrature *= (Pi / n) * (Pi / n);
  EXPECT_NEAR(Phantom::EllipsoidArea(a, b, c) / quadrature, 1.0, 1e-6);
  // The phantom's own, in physical units (half-size 100: areas times 1e4, volumes times 1e6).
  const Phantom phantom(Phantom::Amplitudes::Modified, 100.0);
  EXPECT_NEAR(phantom.SurfaceArea(0) / (1e4 * Phantom::EllipsoidArea(a, b, c)), 1.0, 1e-14);
  EXPECT_NEAR(phantom.Volume(0), 1e6 * 4.0 / 3.0 * Pi * a * b * c, 1e-8);
}

TEST(SheppLoganPhantom, DistanceAgainstSurfaceSampling)
{
  const Vec3 axes{ { 0.9, 0.5, 0.3 } };
  std::mt19937 random(17);
  std::uniform_real_distribution<double> uniform(-1.2, 1.2);
  std::vector<Vec3> queries;
  for (int k = 0; k < 24; ++k)
  {
    queries.push_back({ { uniform(random), uniform(random), uniform(random) } });
  }
  // The cases Eberly's method treats apart: on coordinate planes and axes, inside and out.
  for (const Vec3& q : std::vector<Vec3>{ { { 0.3, 0.2, 0 } },
                                          { { 0.5, 0, 0.1 } },
                                          { { 0, 0.2, 0.1 } },
                                          { { 0.4, 0, 0 } },
                                          { { 0.85, 0, 0 } },
                                          { { 0, 0.1, 0 } },
                                          { { 0, 0, 0.1 } },
                                          { { 0.1, 0.05, 0 } },
                                          { { 1.5, 0.7, 0 } } })
  {
    queries.push_back(q);
  }
  const int n = 700;
  std::vector<Vec3> surface;
  for (int i = 0; i <= n; ++i)
  {
    const double u = Pi * i / n;
    for (int j = 0; j < 2 * n; ++j)
    {
      const double v = Pi * j / n;
      surface.push_back(
        { { axes[0] * std::sin(u) * std::cos(v), axes[1] * std::sin(u) * std::sin(v), axes[2] * std::cos(u) } });
    }
  }
  for (const Vec3& q : queries)
  {
    Vec3 closest;
    const double exact = Phantom::DistanceToAxisEllipsoid(axes, q, &closest);
    double brute = 1e300;
    for (const Vec3& s : surface)
    {
      const Vec3 d{ { s[0] - q[0], s[1] - q[1], s[2] - q[2] } };
      brute = std::min(brute, Norm(d));
    }
    EXPECT_LE(exact, brute + 1e-12) << q[0] << " " << q[1] << " " << q[2];
    EXPECT_LE(brute - exact, 2e-5) << q[0] << " " << q[1] << " " << q[2];
    // The closest point is on the surface, at that distance.
    const double level =
      std::pow(closest[0] / axes[0], 2) + std::pow(closest[1] / axes[1], 2) + std::pow(closest[2] / axes[2], 2);
    EXPECT_NEAR(level, 1.0, 1e-13);
    const Vec3 d{ { closest[0] - q[0], closest[1] - q[1], closest[2] - q[2] } };
    EXPECT_NEAR(Norm(d), exact, 1e-14);
  }
}

TEST(SheppLoganPhantom, DistanceExtremes)
{
  const Vec3 axes{ { 0.9, 0.5, 0.3 } };
  // The centre: the end of the smallest axis.
  Vec3 closest;
  EXPECT_EQ(Phantom::DistanceToAxisEllipsoid(axes, { { 0, 0, 0 } }, &closest), 0.3);
  EXPECT_EQ(std::abs(closest[2]), 0.3);
  // Far away along the major axis; on the surface.
  EXPECT_NEAR(Phantom::DistanceToAxisEllipsoid(axes, { { 1e6, 0, 0 } }), 1e6 - 0.9, 1e-9);
  EXPECT_NEAR(Phantom::DistanceToAxisEllipsoid(axes, { { 0, -1e6, 0 } }), 1e6 - 0.5, 1e-9);
  EXPECT_NEAR(Phantom::DistanceToAxisEllipsoid(axes, { { 0.9 * 0.6, 0.5 * 0.8, 0 } }), 0.0, 1e-15);
  EXPECT_NEAR(Phantom::DistanceToAxisEllipsoid(axes, { { 0, 0, -0.3 } }), 0.0, 1e-15);
  // On the minor axis inside, on the major axis beyond the evolute.
  EXPECT_NEAR(Phantom::DistanceToAxisEllipsoid(axes, { { 0, 0, 0.2 } }), 0.1, 1e-15);
  EXPECT_NEAR(Phantom::DistanceToAxisEllipsoid(axes, { { 0.85, 0, 0 } }), 0.05, 1e-15);
  // Near a coordinate plane or an axis, inside: the distance is 1-Lipschitz, so it is within
  // the nudge of the in-plane one, and the closest point stays on the surface (the multiplier is
  // solved for t + e_min^2, which keeps its digits when tiny).
  for (const Vec3& q : std::vector<Vec3>{ { { 0.3, 0.1, 0 } }, { { 0.3, 0, 0 } }, { { 0, 0.2, 0 } } })
  {
    const double inPlane = Phantom::DistanceToAxisEllipsoid(axes, q);
    for (double nudge : { 1e-300, 1e-200, 1e-30, 1e-16, 1e-12, 1e-8, 1e-4 })
    {
      for (int k = 0; k < 3; ++k)
      {
        if (q[k] != 0.0)
        {
          continue;
        }
        Vec3 nudged = q;
        nudged[k] = nudge;
        Vec3 at;
        const double d = Phantom::DistanceToAxisEllipsoid(axes, nudged, &at);
        EXPECT_NEAR(d, inPlane, nudge + 1e-15) << q[0] << " " << q[1] << " " << q[2] << " " << k << " " << nudge;
        const double level = std::pow(at[0] / axes[0], 2) + std::pow(at[1] / axes[1], 2) + std::pow(at[2] / axes[2], 2);
        EXPECT_NEAR(level, 1.0, 1e-14) << k << " " << nudge;
      }
    }
  }
  // A sphere and a spheroid on its axis of symmetry.
  EXPECT_NEAR(Phantom::DistanceToAxisEllipsoid({ { 2, 2, 2 } }, { { 0.3, -0.4, 1.2 } }), 2 - 1.3, 1e-15);
  EXPECT_NEAR(Phantom::DistanceToAxisEllipsoid({ { 2, 2, 2 } }, { { 0, 0, 0 } }), 2.0, 1e-15);
  EXPECT_NEAR(Phantom::DistanceToAxisEllipsoid({ { 1, 1, 3 } }, { { 0, 0, 5 } }), 2.0, 1e-15);
  // The phantom's rotated ventricle in physical units: signed, and the closest point's normal
  // points back to the query.
  const Phantom phantom(Phantom::Amplitudes::Modified, 100.0, { { 5, 6, 7 } });
  const Vec3 c = phantom.GetPhysicalCentre(2);
  EXPECT_LT(phantom.SignedDistance(2, c), 0.0);
  EXPECT_NEAR(phantom.SignedDistance(2, c), -phantom.GetPhysicalSemiAxes(2)[0], 1e-12);
  const Vec3 q{ { c[0] + 30, c[1] - 10, c[2] + 5 } };
  const double distance = phantom.SignedDistance(2, q, &closest);
  EXPECT_GT(distance, 0.0);
  const Vec3 normal = phantom.SurfaceNormal(2, closest);
  const Vec3 back{ { (q[0] - closest[0]) / distance, (q[1] - closest[1]) / distance, (q[2] - closest[2]) / distance } };
  for (int k = 0; k < 3; ++k)
  {
    EXPECT_NEAR(normal[k], back[k], 1e-9);
  }
}

TEST(SheppLoganPhantom, LevelSets)
{
  const Phantom modified, kak(Phantom::Amplitudes::KakSlaney);
  EXPECT_TRUE(modified.NestedOrDisjoint(200));
  // Two crossing spheres are found out.
  Phantom::Ellipsoid a, b;
  a.Density = b.Density = 1;
  a.SemiAxes = b.SemiAxes = { { 0.3, 0.3, 0.3 } };
  b.Centre = { { 0.4, 0, 0 } };
  EXPECT_FALSE(Phantom({ a, b }, 1.0, { { 0, 0, 0 } }).NestedOrDisjoint(50));
  // Kak-Slaney: everything inside the head is >= 1, so at 0.5 the head's surface alone.
  EXPECT_EQ(kak.LevelSetSurfaces(0.5), std::vector<int>{ 0 });
  // Modified: the head and the ventricles up to 0.2, then the features, then the skull.
  EXPECT_EQ(modified.LevelSetSurfaces(0.1), (std::vector<int>{ 0, 2, 3 }));
  EXPECT_EQ(modified.LevelSetSurfaces(0.25), (std::vector<int>{ 0, 1, 4, 5, 6, 7, 8, 9 }));
  EXPECT_EQ(modified.LevelSetSurfaces(0.5), (std::vector<int>{ 0, 1 }));
  EXPECT_TRUE(modified.LevelSetSurfaces(1.5).empty());
  EXPECT_TRUE(modified.LevelSetSurfaces(0.0).empty());
  EXPECT_EQ(kak.LevelSetSurfaces(1.0), std::vector<int>{ 0 });
  EXPECT_EQ(kak.LevelSetSurfaces(1.01), (std::vector<int>{ 0, 2, 3 }));
  EXPECT_EQ(kak.LevelSetSurfaces(1.025), (std::vector<int>{ 0, 1, 4, 5, 6, 7, 8, 9 }));
  EXPECT_EQ(kak.LevelSetSurfaces(2.0), (std::vector<int>{ 0, 1 }));
  // The levels just outside each surface: nothing, the skull, the brain.
  EXPECT_EQ(modified.DensityOutside(0), 0.0);
  EXPECT_EQ(modified.DensityOutside(1), 1.0);
  for (int i = 2; i < 10; ++i)
  {
    EXPECT_EQ(modified.DensityOutside(i), 0.2) << i;
  }
  // Surface samples lie on their surface, and the head's surface is at distance 0.
  for (const Vec3& q : modified.SurfaceSamples(3, 20))
  {
    EXPECT_NEAR(modified.SignedDistance(3, q), 0.0, 1e-13);
    EXPECT_NEAR(modified.IsoSurfaceDistance(q, 0.1), 0.0, 1e-13);
  }
  for (double iso : { 0.05, 0.1, 0.2, 0.25, 0.3, 0.35, 0.5, 1.0 })
  {
    std::cout << "Modified iso " << iso << ":";
    for (int i : modified.LevelSetSurfaces(iso))
    {
      std::cout << " " << i;
    }
    std::cout << "\n";
  }
  // The distance to the level set: the nearest of its surfaces, and zero on them.
  const Vec3 p{ { 0.2, 0.1, 0.05 } };
  EXPECT_EQ(modified.IsoSurfaceDistance(p, 0.5),
            std::min(std::abs(modified.SignedDistance(0, p)), std::abs(modified.SignedDistance(1, p))));
  EXPECT_NEAR(kak.IsoSurfaceDistance({ { 0.69, 0, 0 } }, 0.5), 0.0, 1e-15);
  EXPECT_TRUE(std::isinf(modified.IsoSurfaceDistance(p, 2.0)));
  // Along random rays the first crossing at 0.5 lies on the level set.
  for (const Phantom::Ray& ray : RandomRays(kak, 10, 23))
  {
    const double t = kak.FirstCrossing(ray, 0.5);
    ASSERT_FALSE(std::isnan(t));
    EXPECT_NEAR(kak.IsoSurfaceDistance(At(ray, t), 0.5), 0.0, 1e-12);
  }
  // The gradient's direction on a surface: SurfaceNormal, outward and unit.
  const Vec3 top{ { 0, 0.92, 0 } };
  const Vec3 n = modified.SurfaceNormal(0, top);
  EXPECT_NEAR(n[1], 1.0, 1e-15);
  EXPECT_EQ(modified.SurfaceNormal(0, { { 0, 0, 0 } })[0], 0.0);
}
