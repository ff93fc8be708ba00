/**
 * @file vtkShadeKitVector3.h
 * @brief A 3-vector of doubles with the arithmetic the normals need (no VTK types), for
 * ShadeKit::Geometry's VTK-free formulas (vtkShadeKitNormalFormulas.h).
 *
 * Geometry's own: the lighting core's vec3 (vtkShadeKitGLSLMath.h) mirrors GLSL for the shaders,
 * and geometry should not depend on shading.
 */
#ifndef vtkShadeKitVector3_h
#define vtkShadeKitVector3_h

#include <cmath>

namespace vtkShadeKitGeometry
{
struct vec3
{
  double x = 0, y = 0, z = 0;
  vec3() = default;
  constexpr vec3(double a, double b, double c)
    : x(a)
    , y(b)
    , z(c)
  {
  }
  constexpr explicit vec3(double a)
    : x(a)
    , y(a)
    , z(a)
  {
  }
  double& operator[](int i) { return i == 0 ? x : (i == 1 ? y : z); }
  double operator[](int i) const { return i == 0 ? x : (i == 1 ? y : z); }
};

inline vec3 operator+(vec3 a, vec3 b)
{
  return { a.x + b.x, a.y + b.y, a.z + b.z };
}
inline vec3 operator-(vec3 a, vec3 b)
{
  return { a.x - b.x, a.y - b.y, a.z - b.z };
}
inline vec3 operator*(vec3 a, double s)
{
  return { a.x * s, a.y * s, a.z * s };
}
inline vec3 operator*(double s, vec3 a)
{
  return a * s;
}
inline vec3 operator-(vec3 a)
{
  return { -a.x, -a.y, -a.z };
}
inline vec3& operator+=(vec3& a, vec3 b)
{
  return a = a + b;
}

inline double dot(vec3 a, vec3 b)
{
  return a.x * b.x + a.y * b.y + a.z * b.z;
}
inline vec3 cross(vec3 a, vec3 b)
{
  return { a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x };
}
inline double length(vec3 a)
{
  return std::sqrt(dot(a, a));
}
inline vec3 normalize(vec3 a)
{
  return a * (1.0 / length(a));
}
} // namespace vtkShadeKitGeometry

#endif
