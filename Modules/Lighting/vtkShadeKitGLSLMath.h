/**
 * @file vtkShadeKitGLSLMath.h
 * @brief The part of GLSL that glsl/shadekit_lighting.glsl uses, in C++ and double precision.
 *
 * `vtkShadeKitGLSL::vec3` and the functions beside it behave as GLSL's do (component-wise
 * arithmetic, dot, normalize, reflect, clamp...), so that the same source compiles as C++ here
 * and as GLSL in the shaders. Nothing else belongs here: a function the shaders lack would let
 * the two drift apart.
 */
#ifndef vtkShadeKitGLSLMath_h
#define vtkShadeKitGLSLMath_h

#include <cmath>

namespace vtkShadeKitGLSL
{
using real = double;

struct vec3
{
  real x = 0, y = 0, z = 0;
  vec3() = default;
  constexpr vec3(real a, real b, real c)
    : x(a)
    , y(b)
    , z(c)
  {
  }
  constexpr explicit vec3(real a)
    : x(a)
    , y(a)
    , z(a)
  {
  }
  real& operator[](int i) { return i == 0 ? x : (i == 1 ? y : z); }
  real operator[](int i) const { return i == 0 ? x : (i == 1 ? y : z); }
};

inline vec3 operator+(vec3 a, vec3 b)
{
  return { a.x + b.x, a.y + b.y, a.z + b.z };
}
inline vec3 operator-(vec3 a, vec3 b)
{
  return { a.x - b.x, a.y - b.y, a.z - b.z };
}
inline vec3 operator*(vec3 a, vec3 b)
{
  return { a.x * b.x, a.y * b.y, a.z * b.z };
}
inline vec3 operator*(vec3 a, real s)
{
  return { a.x * s, a.y * s, a.z * s };
}
inline vec3 operator*(real s, vec3 a)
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

inline real dot(vec3 a, vec3 b)
{
  return a.x * b.x + a.y * b.y + a.z * b.z;
}
inline vec3 cross(vec3 a, vec3 b)
{
  return { a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x };
}
inline real length(vec3 a)
{
  return std::sqrt(dot(a, a));
}
// As GLSL: undefined (here NaN) for the zero vector; the shared code never calls it on one.
inline vec3 normalize(vec3 a)
{
  return a * (1.0 / length(a));
}
inline vec3 reflect(vec3 i, vec3 n)
{
  return i - 2.0 * dot(n, i) * n;
}
inline real max(real a, real b)
{
  return a > b ? a : b;
}
inline real min(real a, real b)
{
  return a < b ? a : b;
}
inline real clamp(real x, real lo, real hi)
{
  return min(max(x, lo), hi);
}
inline real pow(real x, real e)
{
  return std::pow(x, e);
}
inline real sqrt(real x)
{
  return std::sqrt(x);
}
inline real inversesqrt(real x)
{
  return 1.0 / std::sqrt(x);
}
inline real abs(real x)
{
  return std::fabs(x);
}
inline real mix(real a, real b, real t)
{
  return a * (1.0 - t) + b * t;
}
inline vec3 mix(vec3 a, vec3 b, real t)
{
  return a * (1.0 - t) + b * t;
}
} // namespace vtkShadeKitGLSL

#endif
