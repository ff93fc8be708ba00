// Lights and materials shared by the shader tests.
#ifndef ShaderTestScenes_h
#define ShaderTestScenes_h

#include "vtkShadeKitShaderFeatures.h"

#include <vector>

namespace ShaderTest
{
using vtkShadeKitGLSL::vec3;

inline vtkShadeKitLight Directional(vec3 direction, vec3 colour = vec3(1.0))
{
  vtkShadeKitLight l;
  l.Kind = vtkShadeKitLight::Type::Directional;
  l.Direction = direction;
  l.Diffuse = l.Specular = colour;
  return l;
}

inline vtkShadeKitLight Point(vec3 position, vec3 attenuation = vec3(1.0, 0.0, 0.0))
{
  vtkShadeKitLight l;
  l.Kind = vtkShadeKitLight::Type::Point;
  l.Position = position;
  l.Attenuation = attenuation;
  return l;
}

inline vtkShadeKitLight Spot(vec3 position, vec3 axis, double cutoff, double exponent)
{
  vtkShadeKitLight l = Point(position);
  l.Kind = vtkShadeKitLight::Type::Spot;
  l.Direction = axis;
  l.SpotCutoff = cutoff;
  l.SpotExponent = exponent;
  return l;
}

inline vtkShadeKitMaterial Material(vtkShadeKitMaterial::Reflection model, vec3 specular, double shininess)
{
  vtkShadeKitMaterial m;
  m.Model = model;
  m.Specular = specular;
  m.Shininess = shininess;
  return m;
}
} // namespace ShaderTest

#endif
