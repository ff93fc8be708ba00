/**
 * @file vtkShadeKitLight.h
 * @brief One light source, as OpenGL's GL_LIGHTi defines it, in world coordinates.
 */
#ifndef vtkShadeKitLight_h
#define vtkShadeKitLight_h

#include "vtkShadeKitGLSLMath.h"

struct vtkShadeKitLight
{
  enum class Type
  {
    Directional, // at infinity: every point sees it along -Direction
    Point,       // at Position, in every direction
    Spot         // at Position, in a cone about Direction
  };
  using vec3 = vtkShadeKitGLSL::vec3;

  Type Kind = Type::Directional;
  vec3 Position{ 0.0, 0.0, 1.0 };
  vec3 Direction{ 0.0, 0.0, -1.0 };  // the direction the light travels (need not be unit length)
  vec3 Ambient{ 0.0, 0.0, 0.0 };     // GL_AMBIENT
  vec3 Diffuse{ 1.0, 1.0, 1.0 };     // GL_DIFFUSE
  vec3 Specular{ 1.0, 1.0, 1.0 };    // GL_SPECULAR
  vec3 Attenuation{ 1.0, 0.0, 0.0 }; // (c0, c1, c2): 1 / (c0 + c1 d + c2 d^2); positional only
  double SpotCutoff = 180.0;         // degrees, 0 to 90, or 180 for no cone
  double SpotExponent = 0.0;         // GL_SPOT_EXPONENT, >= 0

  bool IsPositional() const { return this->Kind != Type::Directional; }
};

#endif
