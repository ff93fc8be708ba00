/**
 * @file vtkShadeKitNormalFormulas.h
 * @brief The lecture's normals in double precision, with no VTK types: a polygon's normal by
 * three methods, and the weight a face gives a vertex normal.
 *
 * Orientation: a polygon's normal points to the side from which its vertices are seen
 * counter-clockwise (OpenGL's front face). For a triangle this is (B - A) x (C - A), the
 * lecture's normalize((A - B) x (C - A)) turned to that side. The vectors returned are not
 * normalised: their length is twice the polygon's area (the three-vertex one: twice the area of
 * its first three vertices' triangle), which the area weighting uses.
 */
#ifndef vtkShadeKitNormalFormulas_h
#define vtkShadeKitNormalFormulas_h

#include "vtkShadeKitVector3.h"

#include <cmath>
#include <cstddef>

namespace vtkShadeKitNormals
{
using vec3 = vtkShadeKitGeometry::vec3;

enum class FaceMethod
{
  Triangle,   // the triangle formula; a polygon: summed over its fan of triangles
  Newell,     // the plane equation's (a, b, c) by Newell's method: every edge contributes
  ThreeVertex // the triangle formula on the first three vertices only (the lecture's warning)
};

enum class Weighting
{
  Uniform, // each adjacent face counts once
  Area,    // by its area
  Angle    // by the angle of its corner at the vertex
};

/** The triangle formula: (B - A) x (C - A). */
inline vec3 TriangleNormal(const vec3& a, const vec3& b, const vec3& c)
{
  return vtkShadeKitGeometry::cross(b - a, c - a);
}

/** The normal of the polygon p[0..n-1] (n >= 3) by `method`, not normalised. */
inline vec3 PolygonNormal(const vec3* p, std::size_t n, FaceMethod method)
{
  if (method == FaceMethod::ThreeVertex || n == 3)
  {
    return TriangleNormal(p[0], p[1], p[2]);
  }
  vec3 sum(0.0);
  if (method == FaceMethod::Triangle)
  {
    for (std::size_t i = 1; i + 1 < n; ++i)
    {
      sum += TriangleNormal(p[0], p[i], p[i + 1]);
    }
    return sum;
  }
  // Newell: a = sum (y_i - y_j)(z_i + z_j), cyclically, and so on; relative to p[0], so that a
  // polygon far from the origin loses no precision.
  for (std::size_t i = 0; i < n; ++i)
  {
    const vec3 u = p[i] - p[0], v = p[(i + 1) % n] - p[0];
    sum += vec3((u.y - v.y) * (u.z + v.z), (u.z - v.z) * (u.x + v.x), (u.x - v.x) * (u.y + v.y));
  }
  return sum;
}

/** The angle (radians) between two vectors: atan2 of |u x v| and u.v, accurate for small and for
 * nearly straight angles, unlike acos. */
inline double Angle(const vec3& u, const vec3& v)
{
  return std::atan2(vtkShadeKitGeometry::length(vtkShadeKitGeometry::cross(u, v)), vtkShadeKitGeometry::dot(u, v));
}

/** The angle (radians) of the corner at `at` between the edges to `previous` and `next`. */
inline double CornerAngle(const vec3& previous, const vec3& at, const vec3& next)
{
  return Angle(previous - at, next - at);
}

/** The weight of a face in a vertex normal: `normal` is the face's (length twice its area). */
inline double FaceWeight(Weighting weighting, const vec3& normal, double cornerAngle)
{
  switch (weighting)
  {
    case Weighting::Area:
      return 0.5 * vtkShadeKitGeometry::length(normal);
    case Weighting::Angle:
      return cornerAngle;
    case Weighting::Uniform:
    default:
      return 1.0;
  }
}

/** The angle (degrees) between two unit vectors, accurate near 0 and 180. */
inline double AngleBetween(const vec3& a, const vec3& b)
{
  return Angle(a, b) * (180.0 / 3.14159265358979323846);
}
} // namespace vtkShadeKitNormals

#endif
