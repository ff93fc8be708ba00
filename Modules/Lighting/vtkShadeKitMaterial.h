/**
 * @file vtkShadeKitMaterial.h
 * @brief A surface's material: OpenGL's glMaterial colours plus the reflection model and, for
 * Cook-Torrance, the physical parameters.
 */
#ifndef vtkShadeKitMaterial_h
#define vtkShadeKitMaterial_h

#include "vtkShadeKitGLSLMath.h"

struct vtkShadeKitMaterial
{
  enum class Reflection
  {
    Lambert,     // no specular term
    Phong,       // the lecture's Ks (R.V)^n
    Blinn,       // OpenGL's Ks (N.H)^n
    CookTorrance // GGX distribution, Smith masking, Fresnel (exact or Schlick)
  };
  enum class Fresnel
  {
    Exact,  // unpolarised Fresnel equations for the index of refraction
    Schlick // F0 + (1 - F0)(1 - cos)^5
  };
  using vec3 = vtkShadeKitGLSL::vec3;

  vec3 Ambient{ 0.2, 0.2, 0.2 }; // OpenGL's defaults
  vec3 Diffuse{ 0.8, 0.8, 0.8 };
  vec3 Specular{ 0.0, 0.0, 0.0 };
  vec3 Emission{ 0.0, 0.0, 0.0 };
  double Shininess = 0.0; // >= 0, no upper limit
  double Opacity = 1.0;   // the alpha of the result, as OpenGL's diffuse alpha
  // Thin shells (Kay and Greenberg): the opacity at grazing angles, Opacity where the surface
  // faces the viewer, between them by sk_thin_shell_opacity() with ShellExponent; < 0: none.
  double EdgeOpacity = -1.0;
  double ShellExponent = 2.0;

  Reflection Model = Reflection::Blinn;
  // Cook-Torrance only:
  Fresnel FresnelModel = Fresnel::Exact;
  double IndexOfRefraction = 1.5; // relative to the medium the light comes from; gives F0
  double Roughness = 0.5;         // GGX alpha = Roughness^2
  double Metallic = 0.0;          // 0 dielectric; 1 metal: F0 is the diffuse colour, no diffuse

  /**
   * The index of refraction whose normal-incidence reflectance is `f0` (0 <= f0 < 1), for a
   * dielectric given by its F0: n = (1 + sqrt(F0)) / (1 - sqrt(F0)). Both Fresnel models then
   * reflect exactly F0 at normal incidence.
   */
  static double IndexOfRefractionForF0(double f0)
  {
    const double r = vtkShadeKitGLSL::sqrt(f0);
    return (1.0 + r) / (1.0 - r);
  }
};

#endif
