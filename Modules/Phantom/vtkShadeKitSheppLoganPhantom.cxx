#include "vtkShadeKitSheppLoganPhantom.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <sstream>
#include <stdexcept>
#include <utility>

using Phantom = vtkShadeKitSheppLoganPhantom;
using Vec3 = Phantom::Vec3;

namespace
{
constexpr double Pi = 3.14159265358979323846;
const double NaN = std::numeric_limits<double>::quiet_NaN();
const double Inf = std::numeric_limits<double>::infinity();

double Dot(const Vec3& a, const Vec3& b)
{
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

Vec3 Cross(const Vec3& a, const Vec3& b)
{
  return { { a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0] } };
}

// Row-major 3x3 products.
std::array<double, 9> Multiply(const std::array<double, 9>& a, const std::array<double, 9>& b)
{
  std::array<double, 9> m{};
  for (int r = 0; r < 3; ++r)
  {
    for (int c = 0; c < 3; ++c)
    {
      m[3 * r + c] = a[3 * r] * b[c] + a[3 * r + 1] * b[3 + c] + a[3 * r + 2] * b[6 + c];
    }
  }
  return m;
}

std::array<double, 9> RotationZ(double degrees)
{
  const double w = degrees * Pi / 180.0, c = std::cos(w), s = std::sin(w);
  return { { c, -s, 0, s, c, 0, 0, 0, 1 } };
}

std::array<double, 9> RotationY(double degrees)
{
  const double w = degrees * Pi / 180.0, c = std::cos(w), s = std::sin(w);
  return { { c, 0, s, 0, 1, 0, -s, 0, c } };
}

bool Finite(const Vec3& v)
{
  return std::isfinite(v[0]) && std::isfinite(v[1]) && std::isfinite(v[2]);
}

// Lagrange's multiplier t of the closest point, shifted: u = t + e_min^2 > 0, the root of the
// decreasing F(u) = sum_i (e_i y_i / (u + d_i))^2 - 1 with d_i = e_i^2 - e_min^2 >= 0, by
// bisection down to adjacent doubles (F(lo) >= 0 >= F(hi)). Solving for u rather than t keeps
// its relative precision where it is tiny (a point near the plane of the larger axes, inside),
// and x_i = e_i^2 y_i / (u + d_i) with it.
double ShiftedMultiplier(const double* e, const double* y, const double* d, int n, double lo, double hi)
{
  for (int iteration = 0; iteration < 2200; ++iteration)
  {
    const double mid = 0.5 * (lo + hi);
    if (!(mid > lo && mid < hi))
    {
      break;
    }
    double f = -1.0;
    for (int i = 0; i < n; ++i)
    {
      const double r = e[i] * y[i] / (mid + d[i]);
      f += r * r;
    }
    (f > 0.0 ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

// e_i^2 - e_j^2 without the cancellation of the squares.
double SquareGap(double ei, double ej)
{
  return (ei - ej) * (ei + ej);
}

// The closest point of the ellipse with semi-axes e0 >= e1 > 0 to (y0, y1) >= 0.
void ClosestOnEllipse(double e0, double e1, double y0, double y1, double& x0, double& x1)
{
  // (e1 y1 underflowing to 0 is on the axis, to rounding.)
  if (y1 > 0.0 && e1 * y1 > 0.0)
  {
    if (y0 > 0.0)
    {
      const double e[2] = { e0, e1 }, y[2] = { y0, y1 }, d[2] = { SquareGap(e0, e1), 0.0 };
      const double u = ShiftedMultiplier(e, y, d, 2, e1 * y1, e0 * std::hypot(y0, y1));
      x0 = e0 * e0 * y0 / (u + d[0]);
      x1 = e1 * e1 * y1 / u;
    }
    else
    {
      // On the minor axis: its vertex (the minor axis' centre of curvature lies beyond the centre).
      x0 = 0.0;
      x1 = e1;
    }
    return;
  }
  // On the major axis: inside the evolute the closest points are off the axis.
  const double gap = SquareGap(e0, e1);
  if (gap > 0.0 && y0 < gap / e0)
  {
    x0 = e0 * e0 * y0 / gap;
    const double r = x0 / e0;
    x1 = e1 * std::sqrt(std::max(0.0, 1.0 - r * r));
  }
  else
  {
    x0 = e0;
    x1 = 0.0;
  }
}

// The closest point of the ellipsoid with semi-axes e0 >= e1 >= e2 > 0 to y >= 0 (Eberly's cases).
void ClosestOnEllipsoid(const double e[3], const double y[3], double x[3])
{
  if (y[2] > 0.0 && e[2] * y[2] > 0.0)
  {
    // Components that are 0 stay 0 (their multiplier would have to be -e_i^2 < -e2^2).
    double ee[3], yy[3], dd[3];
    int n = 0;
    for (int i = 0; i < 3; ++i)
    {
      if (y[i] > 0.0)
      {
        ee[n] = e[i];
        yy[n] = y[i];
        dd[n] = SquareGap(e[i], e[2]);
        ++n;
      }
    }
    const double u =
      ShiftedMultiplier(ee, yy, dd, n, e[2] * y[2], e[0] * std::sqrt(y[0] * y[0] + y[1] * y[1] + y[2] * y[2]));
    for (int i = 0; i < 3; ++i)
    {
      x[i] = y[i] > 0.0 ? e[i] * e[i] * y[i] / (u + SquareGap(e[i], e[2])) : 0.0;
    }
    return;
  }
  // In the plane of the two larger axes: the multiplier -e2^2 gives a point off the plane when
  // it lies on the ellipsoid's side of it.
  bool offPlane = true;
  double sum = 0.0, candidate[2] = { 0.0, 0.0 };
  for (int i = 0; i < 2; ++i)
  {
    if (y[i] > 0.0)
    {
      const double d = SquareGap(e[i], e[2]);
      if (!(d > 0.0))
      {
        offPlane = false;
        break;
      }
      candidate[i] = e[i] * e[i] * y[i] / d;
      sum += (candidate[i] / e[i]) * (candidate[i] / e[i]);
    }
  }
  if (offPlane && sum < 1.0)
  {
    x[0] = candidate[0];
    x[1] = candidate[1];
    x[2] = e[2] * std::sqrt(1.0 - sum);
    return;
  }
  x[2] = 0.0;
  ClosestOnEllipse(e[0], e[1], y[0], y[1], x[0], x[1]);
}
} // namespace

std::vector<Phantom::Ellipsoid> Phantom::Table(Amplitudes amplitudes)
{
  // Toft's modified ellipsoids: A, a, b, c, x0, y0, z0, phi, theta, psi.
  static const double rows[10][10] = {
    { 1, .6900, .920, .810, 0, 0, 0, 0, 0, 0 },        { -.8, .6624, .874, .780, 0, -.0184, 0, 0, 0, 0 },
    { -.2, .1100, .310, .220, .22, 0, 0, -18, 0, 10 }, { -.2, .1600, .410, .280, -.22, 0, 0, 18, 0, 10 },
    { .1, .2100, .250, .410, 0, .35, -.15, 0, 0, 0 },  { .1, .0460, .046, .050, 0, .1, .25, 0, 0, 0 },
    { .1, .0460, .046, .050, 0, -.1, .25, 0, 0, 0 },   { .1, .0460, .023, .050, -.08, -.605, 0, 0, 0, 0 },
    { .1, .0230, .023, .020, 0, -.606, 0, 0, 0, 0 },   { .1, .0230, .046, .020, .06, -.605, 0, 0, 0, 0 },
  };
  static const double kakSlaney[10] = { 2, -.98, -.02, -.02, .01, .01, .01, .01, .01, .01 };
  std::vector<Ellipsoid> table;
  for (int r = 0; r < 10; ++r)
  {
    Ellipsoid e;
    e.Density = amplitudes == Amplitudes::Modified ? rows[r][0] : kakSlaney[r];
    e.SemiAxes = { { rows[r][1], rows[r][2], rows[r][3] } };
    e.Centre = { { rows[r][4], rows[r][5], rows[r][6] } };
    e.Angles = { { rows[r][7], rows[r][8], rows[r][9] } };
    table.push_back(e);
  }
  return table;
}

std::string Phantom::Check(const std::vector<Ellipsoid>& table, double halfSize, const Vec3& centre)
{
  if (!(halfSize > 0.0) || !std::isfinite(halfSize))
  {
    return "the half-size " + std::to_string(halfSize) + " is not a positive finite number";
  }
  if (!Finite(centre))
  {
    return "the centre is not finite";
  }
  for (std::size_t i = 0; i < table.size(); ++i)
  {
    const Ellipsoid& e = table[i];
    const std::string row = "ellipsoid " + std::to_string(i) + ": ";
    if (!std::isfinite(e.Density) || !Finite(e.Centre) || !Finite(e.Angles))
    {
      return row + "its amplitude, centre or angles are not finite";
    }
    for (double a : e.SemiAxes)
    {
      if (!(a > 0.0) || !std::isfinite(a * halfSize) || !(a * halfSize > 0.0))
      {
        return row + "a semi-axis (" + std::to_string(a) + ") is not a positive finite number";
      }
    }
  }
  return {};
}

Phantom::vtkShadeKitSheppLoganPhantom(Amplitudes amplitudes, double halfSize, const Vec3& centre)
  : vtkShadeKitSheppLoganPhantom(Table(amplitudes), halfSize, centre)
{
}

Phantom::vtkShadeKitSheppLoganPhantom(std::vector<Ellipsoid> table, double halfSize, const Vec3& centre)
  : Unit(std::move(table))
  , HalfSize(halfSize)
  , Centre(centre)
{
  const std::string problem = Check(this->Unit, halfSize, centre);
  if (!problem.empty())
  {
    throw std::invalid_argument("vtkShadeKitSheppLoganPhantom: " + problem);
  }
  this->ExactSums = true;
  for (const Ellipsoid& e : this->Unit)
  {
    Placed p;
    p.Density = e.Density;
    const double hundredths = std::round(e.Density * 100.0);
    this->ExactSums = this->ExactSums && std::abs(hundredths) < 1e15 && hundredths / 100.0 == e.Density;
    p.Hundredths = static_cast<std::int64_t>(std::abs(hundredths) < 1e15 ? hundredths : 0.0);
    for (int k = 0; k < 3; ++k)
    {
      p.Centre[k] = centre[k] + halfSize * e.Centre[k];
      p.SemiAxes[k] = halfSize * e.SemiAxes[k];
    }
    const double longest = std::max({ p.SemiAxes[0], p.SemiAxes[1], p.SemiAxes[2] });
    p.Reach = longest * longest * (1.0 + 1e-12);
    p.Rotation = Multiply(Multiply(RotationZ(e.Angles[0]), RotationY(e.Angles[1])), RotationZ(e.Angles[2]));
    this->Physical.push_back(p);
  }
}

Phantom::Box Phantom::GetBounds() const
{
  Box box;
  for (int k = 0; k < 3; ++k)
  {
    box.Min[k] = this->Centre[k] - this->HalfSize;
    box.Max[k] = this->Centre[k] + this->HalfSize;
  }
  return box;
}

Vec3 Phantom::Local(int i, const Vec3& p) const
{
  const Placed& e = this->Physical[i];
  const Vec3 d{ { p[0] - e.Centre[0], p[1] - e.Centre[1], p[2] - e.Centre[2] } };
  const auto& R = e.Rotation;
  return { { R[0] * d[0] + R[3] * d[1] + R[6] * d[2], R[1] * d[0] + R[4] * d[1] + R[7] * d[2],
             R[2] * d[0] + R[5] * d[1] + R[8] * d[2] } };
}

bool Phantom::Inside(int i, const Vec3& p) const
{
  // Beyond the longest semi-axis is outside: most points leave most ellipsoids here. Every
  // caller (Density(), the level sets, the source) goes through this one test, so they agree.
  const Placed& e = this->Physical[i];
  const Vec3 d{ { p[0] - e.Centre[0], p[1] - e.Centre[1], p[2] - e.Centre[2] } };
  if (Dot(d, d) > e.Reach)
  {
    return false;
  }
  const Vec3 q = this->Local(i, p);
  const Vec3& a = e.SemiAxes;
  const double u = q[0] / a[0], v = q[1] / a[1], w = q[2] / a[2];
  return u * u + v * v + w * w <= 1.0;
}

double Phantom::Sum(const std::vector<char>& inside) const
{
  if (this->ExactSums)
  {
    std::int64_t sum = 0;
    for (std::size_t i = 0; i < inside.size(); ++i)
    {
      sum += inside[i] ? this->Physical[i].Hundredths : 0;
    }
    return static_cast<double>(sum) / 100.0;
  }
  double sum = 0.0;
  for (std::size_t i = 0; i < inside.size(); ++i)
  {
    sum += inside[i] ? this->Physical[i].Density : 0.0;
  }
  return sum;
}

double Phantom::Density(const Vec3& p) const
{
  // Sum()'s arithmetic without its flags (no allocation per sample: the source calls this for
  // every voxel).
  std::int64_t hundredths = 0;
  double sum = 0.0;
  for (int i = 0; i < this->GetNumberOfEllipsoids(); ++i)
  {
    if (this->Inside(i, p))
    {
      hundredths += this->Physical[i].Hundredths;
      sum += this->Physical[i].Density;
    }
  }
  return this->ExactSums ? static_cast<double>(hundredths) / 100.0 : sum;
}

bool Phantom::Interval(int i, const Ray& ray, double& tIn, double& tOut) const
{
  const Vec3& a = this->Physical[i].SemiAxes;
  const auto& R = this->Physical[i].Rotation;
  const Vec3 o = this->Local(i, ray.Origin);
  const Vec3& d = ray.Direction;
  // In the ellipsoid's unit-sphere frame: m + t n, |m + t n| = 1.
  const Vec3 m{ { o[0] / a[0], o[1] / a[1], o[2] / a[2] } };
  const Vec3 n{ { (R[0] * d[0] + R[3] * d[1] + R[6] * d[2]) / a[0], (R[1] * d[0] + R[4] * d[1] + R[7] * d[2]) / a[1],
                  (R[2] * d[0] + R[5] * d[1] + R[8] * d[2]) / a[2] } };
  const double nn = Dot(n, n), mm = Dot(m, m);
  if (!(nn > 0.0))
  {
    if (mm <= 1.0)
    {
      tIn = -Inf;
      tOut = Inf;
      return true;
    }
    return false;
  }
  // A quarter of the discriminant, (m.n)^2 - |n|^2 (|m|^2 - 1) = |n|^2 - |m x n|^2 (Lagrange's
  // identity): |m x n| does not grow with the origin's distance along the ray, as (m.n)^2 and
  // |n|^2 |m|^2 do, so a far origin loses no digits near a tangent.
  const Vec3 mxn = Cross(m, n);
  const double quarter = nn - Dot(mxn, mxn);
  if (!(quarter > 0.0))
  {
    return false;
  }
  const double h = Dot(m, n), s = std::sqrt(quarter);
  // The root of larger magnitude first, the other from the product of the roots (mm - 1) / nn.
  const double q = h >= 0.0 ? -(h + s) : -(h - s);
  const double r0 = q / nn, r1 = (mm - 1.0) / q;
  tIn = std::min(r0, r1);
  tOut = std::max(r0, r1);
  return true;
}

Phantom::Ray Phantom::Clip(const Ray& ray, const Box& box)
{
  Ray clipped = ray;
  for (int k = 0; k < 3; ++k)
  {
    const double o = ray.Origin[k], d = ray.Direction[k];
    if (d == 0.0)
    {
      if (o < box.Min[k] || o > box.Max[k])
      {
        clipped.T1 = clipped.T0 - 1.0;
        return clipped;
      }
      continue;
    }
    double t0 = (box.Min[k] - o) / d, t1 = (box.Max[k] - o) / d;
    if (t0 > t1)
    {
      std::swap(t0, t1);
    }
    clipped.T0 = std::max(clipped.T0, t0);
    clipped.T1 = std::min(clipped.T1, t1);
  }
  if (!(clipped.T0 <= clipped.T1))
  {
    clipped.T1 = clipped.T0 - 1.0;
    if (!std::isfinite(clipped.T1))
    {
      clipped.T0 = 1.0;
      clipped.T1 = 0.0;
    }
  }
  return clipped;
}

Phantom::Ray Phantom::Clip(const Ray& ray, const Box& box, const std::array<double, 12>& toFrame)
{
  Ray framed = ray;
  for (int r = 0; r < 3; ++r)
  {
    const double* m = &toFrame[4 * r];
    framed.Origin[r] = m[0] * ray.Origin[0] + m[1] * ray.Origin[1] + m[2] * ray.Origin[2] + m[3];
    framed.Direction[r] = m[0] * ray.Direction[0] + m[1] * ray.Direction[1] + m[2] * ray.Direction[2];
  }
  const Ray clipped = Clip(framed, box);
  Ray result = ray;
  result.T0 = clipped.T0;
  result.T1 = clipped.T1;
  return result;
}

std::vector<Phantom::Crossing> Phantom::Crossings(const Ray& ray) const
{
  std::vector<Crossing> crossings;
  if (!(ray.T0 <= ray.T1))
  {
    return crossings;
  }
  for (int i = 0; i < this->GetNumberOfEllipsoids(); ++i)
  {
    double tIn, tOut;
    if (!this->Interval(i, ray, tIn, tOut))
    {
      continue;
    }
    if (tIn >= ray.T0 && tIn <= ray.T1)
    {
      crossings.push_back({ tIn, i, true });
    }
    if (tOut >= ray.T0 && tOut <= ray.T1)
    {
      crossings.push_back({ tOut, i, false });
    }
  }
  std::sort(crossings.begin(), crossings.end(),
            [](const Crossing& a, const Crossing& b)
            {
              if (a.T != b.T)
              {
                return a.T < b.T;
              }
              if (a.Entering != b.Entering)
              {
                return !a.Entering;
              }
              return a.Ellipsoid < b.Ellipsoid;
            });
  return crossings;
}

std::vector<Phantom::Segment> Phantom::Profile(const Ray& ray) const
{
  std::vector<Segment> profile;
  if (!(ray.T0 <= ray.T1))
  {
    return profile;
  }
  if (ray.T0 == ray.T1)
  {
    const double t = ray.T0;
    const Vec3 p{ { ray.Origin[0] + t * ray.Direction[0], ray.Origin[1] + t * ray.Direction[1],
                    ray.Origin[2] + t * ray.Direction[2] } };
    profile.push_back({ t, t, this->Density(p) });
    return profile;
  }
  const int count = this->GetNumberOfEllipsoids();
  std::vector<double> tIn(count, Inf), tOut(count, -Inf);
  std::vector<double> breaks{ ray.T0, ray.T1 };
  for (int i = 0; i < count; ++i)
  {
    if (!this->Interval(i, ray, tIn[i], tOut[i]))
    {
      tIn[i] = Inf;
      tOut[i] = -Inf;
      continue;
    }
    for (double t : { tIn[i], tOut[i] })
    {
      if (t > ray.T0 && t < ray.T1)
      {
        breaks.push_back(t);
      }
    }
  }
  std::sort(breaks.begin(), breaks.end());
  breaks.erase(std::unique(breaks.begin(), breaks.end()), breaks.end());
  std::vector<char> inside(count);
  for (std::size_t b = 0; b + 1 < breaks.size(); ++b)
  {
    const double s0 = breaks[b], s1 = breaks[b + 1];
    // Exactly the ellipsoids whose chord covers the piece: no point test near a surface.
    for (int i = 0; i < count; ++i)
    {
      inside[i] = tIn[i] <= s0 && tOut[i] >= s1;
    }
    const double density = this->Sum(inside);
    if (!profile.empty() && profile.back().Density == density)
    {
      profile.back().T1 = s1;
    }
    else
    {
      profile.push_back({ s0, s1, density });
    }
  }
  return profile;
}

double Phantom::LineIntegral(const Ray& ray) const
{
  if (!(ray.T0 < ray.T1))
  {
    return 0.0;
  }
  double sum = 0.0;
  for (int i = 0; i < this->GetNumberOfEllipsoids(); ++i)
  {
    double tIn, tOut;
    if (this->Interval(i, ray, tIn, tOut))
    {
      const double chord = std::min(tOut, ray.T1) - std::max(tIn, ray.T0);
      sum += chord > 0.0 ? this->Physical[i].Density * chord : 0.0;
    }
  }
  return sum * std::sqrt(Dot(ray.Direction, ray.Direction));
}

double Phantom::Maximum(const Ray& ray) const
{
  const std::vector<Segment> profile = this->Profile(ray);
  double value = NaN;
  for (const Segment& s : profile)
  {
    value = std::isnan(value) ? s.Density : std::max(value, s.Density);
  }
  return value;
}

double Phantom::Minimum(const Ray& ray) const
{
  const std::vector<Segment> profile = this->Profile(ray);
  double value = NaN;
  for (const Segment& s : profile)
  {
    value = std::isnan(value) ? s.Density : std::min(value, s.Density);
  }
  return value;
}

double Phantom::Mean(const Ray& ray) const
{
  if (!(ray.T0 <= ray.T1))
  {
    return NaN;
  }
  const double length = (ray.T1 - ray.T0) * std::sqrt(Dot(ray.Direction, ray.Direction));
  if (!(length > 0.0))
  {
    return this->Profile(ray).front().Density;
  }
  return this->LineIntegral(ray) / length;
}

double Phantom::FirstCrossing(const Ray& ray, double iso, Sense sense) const
{
  for (const Segment& s : this->Profile(ray))
  {
    if (sense == Sense::Rising ? s.Density >= iso : s.Density <= iso)
    {
      return s.T0;
    }
  }
  return NaN;
}

double Phantom::Volume(int i) const
{
  const Vec3& a = this->Physical[i].SemiAxes;
  return EllipsoidVolume(a[0], a[1], a[2]);
}

double Phantom::SurfaceArea(int i) const
{
  const Vec3& a = this->Physical[i].SemiAxes;
  return EllipsoidArea(a[0], a[1], a[2]);
}

double Phantom::SignedDistance(int i, const Vec3& p, Vec3* closest) const
{
  const Vec3 q = this->Local(i, p);
  Vec3 local;
  const double distance = DistanceToAxisEllipsoid(this->Physical[i].SemiAxes, q, &local);
  if (closest)
  {
    const Placed& e = this->Physical[i];
    const auto& R = e.Rotation;
    for (int r = 0; r < 3; ++r)
    {
      (*closest)[r] = e.Centre[r] + R[3 * r] * local[0] + R[3 * r + 1] * local[1] + R[3 * r + 2] * local[2];
    }
  }
  return this->Inside(i, p) ? -distance : distance;
}

Vec3 Phantom::SurfaceNormal(int i, const Vec3& p) const
{
  const Vec3 q = this->Local(i, p);
  const Placed& e = this->Physical[i];
  const Vec3 g{ { q[0] / (e.SemiAxes[0] * e.SemiAxes[0]), q[1] / (e.SemiAxes[1] * e.SemiAxes[1]),
                  q[2] / (e.SemiAxes[2] * e.SemiAxes[2]) } };
  const auto& R = e.Rotation;
  Vec3 n{ { R[0] * g[0] + R[1] * g[1] + R[2] * g[2], R[3] * g[0] + R[4] * g[1] + R[5] * g[2],
            R[6] * g[0] + R[7] * g[1] + R[8] * g[2] } };
  const double length = std::sqrt(Dot(n, n));
  if (!(length > 0.0))
  {
    return { { 0.0, 0.0, 0.0 } };
  }
  for (double& c : n)
  {
    c /= length;
  }
  return n;
}

std::vector<Vec3> Phantom::SurfaceSamples(int i, int samples) const
{
  samples = std::max(samples, 1);
  const Placed& e = this->Physical[i];
  const auto& R = e.Rotation;
  std::vector<Vec3> points;
  points.reserve(static_cast<std::size_t>(samples + 1) * 2 * samples);
  for (int u = 0; u <= samples; ++u)
  {
    const double polar = Pi * u / samples;
    for (int v = 0; v < 2 * samples; ++v)
    {
      const double azimuth = Pi * v / samples;
      const Vec3 l{ { e.SemiAxes[0] * std::sin(polar) * std::cos(azimuth),
                      e.SemiAxes[1] * std::sin(polar) * std::sin(azimuth), e.SemiAxes[2] * std::cos(polar) } };
      Vec3 p;
      for (int r = 0; r < 3; ++r)
      {
        p[r] = e.Centre[r] + R[3 * r] * l[0] + R[3 * r + 1] * l[1] + R[3 * r + 2] * l[2];
      }
      points.push_back(p);
    }
  }
  return points;
}

bool Phantom::NestedOrDisjoint(int samples) const
{
  const int count = this->GetNumberOfEllipsoids();
  for (int i = 0; i < count; ++i)
  {
    const std::vector<Vec3> surface = this->SurfaceSamples(i, std::max(samples, 4));
    for (int j = 0; j < count; ++j)
    {
      if (j == i)
      {
        continue;
      }
      bool in = false, out = false;
      for (const Vec3& p : surface)
      {
        (this->Inside(j, p) ? in : out) = true;
        if (in && out)
        {
          return false;
        }
      }
    }
  }
  return true;
}

std::vector<char> Phantom::OthersAtSurface(int i) const
{
  const Placed& e = this->Physical[i];
  Vec3 p;
  for (int r = 0; r < 3; ++r)
  {
    p[r] = e.Centre[r] + e.Rotation[3 * r] * e.SemiAxes[0];
  }
  std::vector<char> inside(this->Physical.size());
  for (int j = 0; j < this->GetNumberOfEllipsoids(); ++j)
  {
    inside[j] = j != i && this->Inside(j, p);
  }
  return inside;
}

double Phantom::DensityOutside(int i) const
{
  return this->Sum(this->OthersAtSurface(i));
}

std::vector<int> Phantom::LevelSetSurfaces(double iso) const
{
  std::vector<int> rows;
  for (int i = 0; i < this->GetNumberOfEllipsoids(); ++i)
  {
    // The levels on both sides, summed as Density() sums (no rounding of outside + A).
    std::vector<char> inside = this->OthersAtSurface(i);
    const double outside = this->Sum(inside);
    inside[i] = 1;
    const double within = this->Sum(inside);
    if ((outside >= iso) != (within >= iso))
    {
      rows.push_back(i);
    }
  }
  return rows;
}

double Phantom::IsoSurfaceDistance(const Vec3& p, double iso) const
{
  double distance = Inf;
  for (int i : this->LevelSetSurfaces(iso))
  {
    distance = std::min(distance, std::abs(this->SignedDistance(i, p)));
  }
  return distance;
}

double Phantom::EllipsoidVolume(double a, double b, double c)
{
  return 4.0 / 3.0 * Pi * a * b * c;
}

double Phantom::EllipsoidArea(double a, double b, double c)
{
  return 4.0 * Pi * a * b * c * CarlsonRG(1.0 / (a * a), 1.0 / (b * b), 1.0 / (c * c));
}

double Phantom::CarlsonRF(double x, double y, double z)
{
  // Duplication: R_F(x, y, z) = R_F((x + l) / 4, (y + l) / 4, (z + l) / 4) with
  // l = sqrt(x y) + sqrt(y z) + sqrt(z x), until the three agree to 1e-8; then R_F = A^(-1/2) up
  // to a relative 1e-17 (the first-order term vanishes about A, the mean).
  for (int iteration = 0; iteration < 200; ++iteration)
  {
    const double mean = (x + y + z) / 3.0;
    const double deviation = std::max({ std::abs(mean - x), std::abs(mean - y), std::abs(mean - z) }) / mean;
    if (deviation < 1e-8)
    {
      break;
    }
    const double sx = std::sqrt(x), sy = std::sqrt(y), sz = std::sqrt(z);
    const double l = sx * sy + sy * sz + sz * sx;
    x = 0.25 * (x + l);
    y = 0.25 * (y + l);
    z = 0.25 * (z + l);
  }
  return 1.0 / std::sqrt((x + y + z) / 3.0);
}

double Phantom::CarlsonRD(double x, double y, double z)
{
  // R_D(x, y, z) = R_D(x', y', z') / 4 + 3 / (sqrt(z) (z + l)), the same duplication; the
  // remainder is A^(-3/2) about A = (x + y + 3 z) / 5.
  double sum = 0.0, factor = 1.0;
  for (int iteration = 0; iteration < 200; ++iteration)
  {
    const double mean = (x + y + 3.0 * z) / 5.0;
    const double deviation = std::max({ std::abs(mean - x), std::abs(mean - y), std::abs(mean - z) }) / mean;
    if (deviation < 1e-8)
    {
      break;
    }
    const double sx = std::sqrt(x), sy = std::sqrt(y), sz = std::sqrt(z);
    const double l = sx * sy + sy * sz + sz * sx;
    sum += factor * 3.0 / (sz * (z + l));
    factor *= 0.25;
    x = 0.25 * (x + l);
    y = 0.25 * (y + l);
    z = 0.25 * (z + l);
  }
  const double mean = (x + y + 3.0 * z) / 5.0;
  return sum + factor / (mean * std::sqrt(mean));
}

double Phantom::CarlsonRG(double x, double y, double z)
{
  // 2 R_G = z R_F - (x - z)(y - z) R_D / 3 + sqrt(x y / z), with z the middle argument so that
  // every term is >= 0 (no cancellation).
  double v[3] = { x, y, z };
  std::sort(v, v + 3);
  x = v[0];
  z = v[1];
  y = v[2];
  if (!(z > 0.0))
  {
    // Two zeros: R_G(0, 0, y) = sqrt(y) / 2.
    return 0.5 * std::sqrt(y);
  }
  return 0.5 * (z * CarlsonRF(x, y, z) - (x - z) * (y - z) * CarlsonRD(x, y, z) / 3.0 + std::sqrt(x * y / z));
}

double Phantom::DistanceToAxisEllipsoid(const Vec3& axes, const Vec3& q, Vec3* closest)
{
  // Sort the axes from largest to smallest, fold q into the first octant.
  int order[3] = { 0, 1, 2 };
  std::sort(order, order + 3, [&](int a, int b) { return axes[a] > axes[b]; });
  double e[3], y[3], x[3];
  for (int k = 0; k < 3; ++k)
  {
    e[k] = axes[order[k]];
    y[k] = std::abs(q[order[k]]);
  }
  ClosestOnEllipsoid(e, y, x);
  Vec3 point;
  double squared = 0.0;
  for (int k = 0; k < 3; ++k)
  {
    point[order[k]] = std::copysign(x[k], q[order[k]]);
    squared += (x[k] - y[k]) * (x[k] - y[k]);
  }
  if (closest)
  {
    *closest = point;
  }
  return std::sqrt(squared);
}
