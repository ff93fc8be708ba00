#include "vtkShadeKitCheckerboard.h"

#include <cmath>

namespace
{
using Vec3 = vtkShadeKitCheckerboard::Vec3;

Vec3 Sub(const Vec3& a, const Vec3& b)
{
  return { { a[0] - b[0], a[1] - b[1], a[2] - b[2] } };
}
Vec3 Add(const Vec3& a, const Vec3& b)
{
  return { { a[0] + b[0], a[1] + b[1], a[2] + b[2] } };
}
Vec3 Scale(const Vec3& a, double s)
{
  return { { a[0] * s, a[1] * s, a[2] * s } };
}
double Dot(const Vec3& a, const Vec3& b)
{
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}
Vec3 Cross(const Vec3& a, const Vec3& b)
{
  return { { a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0] } };
}
Vec3 Normalized(const Vec3& a)
{
  const double l = std::sqrt(Dot(a, a));
  return l > 0 ? Scale(a, 1.0 / l) : a;
}
} // namespace

//------------------------------------------------------------------------------
double vtkShadeKitCheckerboard::Value(const Plane& plane, double s, double t)
{
  const double checks = plane.Repeats * plane.ChecksPerTexture;
  const long long i = static_cast<long long>(std::floor(s * checks));
  const long long j = static_cast<long long>(std::floor(t * checks));
  return ((i + j) % 2 + 2) % 2 == 1 ? 1.0 : 0.0;
}

//------------------------------------------------------------------------------
vtkShadeKitCheckerboard::vtkShadeKitCheckerboard(const Camera& camera, const Plane& plane, int width, int height,
                                                 int samples)
  : Width(width)
  , Height(height)
  , Image(static_cast<size_t>(width) * height, 0.0)
  , Whole(static_cast<size_t>(width) * height, 0)
{
  // VTK's camera frame: forward, right, and the view-up made orthogonal.
  const Vec3 forward = Normalized(Sub(camera.FocalPoint, camera.Position));
  const Vec3 right = Normalized(Cross(forward, camera.ViewUp));
  const Vec3 up = Cross(right, forward);
  const double halfHeight = std::tan(camera.ViewAngle * 3.14159265358979323846 / 360.0);
  const double halfWidth = halfHeight * width / height;
  // The plane's frame: (s, t) from a point by solving with its normal.
  const Vec3 normal = Cross(plane.U, plane.V);
  const double uu = Dot(plane.U, plane.U), uv = Dot(plane.U, plane.V), vv = Dot(plane.V, plane.V);
  const double determinant = uu * vv - uv * uv;
  for (int y = 0; y < height; ++y)
  {
    for (int x = 0; x < width; ++x)
    {
      double sum = 0;
      bool whole = true;
      for (int b = 0; b < samples && whole; ++b)
      {
        for (int a = 0; a < samples && whole; ++a)
        {
          const double px = (x + (a + 0.5) / samples) / width * 2.0 - 1.0;
          const double py = (y + (b + 0.5) / samples) / height * 2.0 - 1.0;
          const Vec3 direction = Add(forward, Add(Scale(right, px * halfWidth), Scale(up, py * halfHeight)));
          const double along = Dot(direction, normal);
          const double distance = along != 0 ? Dot(Sub(plane.Origin, camera.Position), normal) / along : -1;
          if (!(distance > 0))
          {
            whole = false;
            break;
          }
          const Vec3 offset = Sub(Add(camera.Position, Scale(direction, distance)), plane.Origin);
          const double du = Dot(offset, plane.U), dv = Dot(offset, plane.V);
          const double s = (du * vv - dv * uv) / determinant, t = (dv * uu - du * uv) / determinant;
          if (s < 0 || s > 1 || t < 0 || t > 1)
          {
            whole = false;
            break;
          }
          sum += Value(plane, s, t);
        }
      }
      const size_t at = static_cast<size_t>(y) * width + x;
      this->Whole[at] = whole ? 1 : 0;
      this->Image[at] = whole ? sum / (samples * samples) : 0.0;
    }
  }
}

//------------------------------------------------------------------------------
int vtkShadeKitCheckerboard::CoveredPixels() const
{
  int count = 0;
  for (char c : this->Whole)
  {
    count += c;
  }
  return count;
}
