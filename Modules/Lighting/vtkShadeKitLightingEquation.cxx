#include "vtkShadeKitLightingEquation.h"

#include "vtkShadeKitLightingFormulas.h"

#include <cmath>

using namespace vtkShadeKitGLSL;

namespace
{
// Where the light is seen from `point`: the unit vector towards it, and its distance (0 for a
// directional light). A light at the point itself shines along the normal.
vec3 DirectionToLight(const vtkShadeKitLight& light, const vec3& point, const vec3& N, real& distance)
{
  if (!light.IsPositional())
  {
    distance = 0.0;
    return sk_normalize_or(-light.Direction, N);
  }
  const vec3 toLight = light.Position - point;
  distance = length(toLight);
  return sk_normalize_or(toLight, N);
}
} // namespace

//------------------------------------------------------------------------------
vtkShadeKitLightingEquation::Terms vtkShadeKitLightingEquation::Evaluate(
  const vtkShadeKitLightingModel& model, const std::vector<vtkShadeKitLight>& lights, const vtkShadeKitMaterial& front,
  const vec3& point, const vec3& normal, const Viewer& viewer, const vtkShadeKitMaterial* back)
{
  const vec3 towardsViewer = sk_normalize_or(viewer.Direction, vec3(0.0, 0.0, 1.0));
  const vec3 V = model.LocalViewer ? sk_normalize_or(viewer.Position - point, towardsViewer) : towardsViewer;
  // A zero normal (zero-area triangle, zero gradient) is lit as if it faced the viewer.
  vec3 N = sk_normalize_or(normal, V);
  const vtkShadeKitMaterial* m = &front;
  if (model.TwoSided && dot(N, V) < 0.0)
  {
    N = -N;
    m = back ? back : &front;
  }

  Terms terms;
  terms.Emission = m->Emission;
  terms.Ambient = m->Ambient * model.GlobalAmbient;
  for (const vtkShadeKitLight& light : lights)
  {
    real distance = 0.0;
    const vec3 L = DirectionToLight(light, point, N, distance);
    real scale = 1.0; // attenuation times spot factor
    if (light.IsPositional())
    {
      scale = sk_attenuation(light.Attenuation, distance);
    }
    if (light.Kind == vtkShadeKitLight::Type::Spot)
    {
      scale *= sk_spot(L, sk_normalize_or(light.Direction, -L), CosCutoff(light), light.SpotExponent);
    }

    vec3 diffuse = m->Diffuse * light.Diffuse * sk_lambert(N, L);
    vec3 specular;
    const vec3 highlight = m->Specular * light.Specular;
    switch (m->Model)
    {
      case vtkShadeKitMaterial::Reflection::Lambert:
        break;
      case vtkShadeKitMaterial::Reflection::Phong:
        specular = highlight * sk_phong_specular(N, L, V, m->Shininess);
        break;
      case vtkShadeKitMaterial::Reflection::Blinn:
        specular = highlight * sk_blinn_specular(N, L, V, m->Shininess);
        break;
      case vtkShadeKitMaterial::Reflection::CookTorrance:
      {
        // Fresnel at the microfacet: the angle between the half vector and the viewer.
        const real cosH = dot(sk_normalize_or(L + V, N), V);
        const real dielectric = m->FresnelModel == vtkShadeKitMaterial::Fresnel::Exact
          ? sk_fresnel_exact(cosH, m->IndexOfRefraction)
          : sk_fresnel_schlick(cosH, m->IndexOfRefraction);
        // A metal's F0 is its colour.
        const vec3 metal = sk_fresnel_schlick_f0(cosH, m->Diffuse);
        const vec3 F = mix(vec3(dielectric), metal, m->Metallic);
        specular = highlight * F * sk_cook_torrance_specular(N, L, V, m->Roughness);
        diffuse = diffuse * (vec3(1.0) - F) * (1.0 - m->Metallic);
        break;
      }
    }
    const vec3 ambient = m->Ambient * light.Ambient;
    const bool attenuateAmbient = model.AttenuationConvention == vtkShadeKitLightingModel::Attenuation::OpenGL;
    terms.Ambient += attenuateAmbient ? ambient * scale : ambient;
    terms.Diffuse += diffuse * scale;
    terms.Specular += specular * scale;
  }
  return terms;
}

//------------------------------------------------------------------------------
vtkShadeKitLightingEquation::vec3 vtkShadeKitLightingEquation::Colour(const vtkShadeKitLightingModel& model,
                                                                      const std::vector<vtkShadeKitLight>& lights,
                                                                      const vtkShadeKitMaterial& material,
                                                                      const vec3& point, const vec3& normal,
                                                                      const Viewer& viewer)
{
  return Evaluate(model, lights, material, point, normal, viewer).Total();
}

//------------------------------------------------------------------------------
vtkShadeKitLightingEquation::vec3 vtkShadeKitLightingEquation::Clamp(const vec3& colour)
{
  vec3 out;
  for (int i = 0; i < 3; ++i)
  {
    out[i] = std::isnan(colour[i]) ? colour[i] : clamp(colour[i], 0.0, 1.0);
  }
  return out;
}

//------------------------------------------------------------------------------
double vtkShadeKitLightingEquation::BlinnExponentForPhong(double n)
{
  if (!(n > 0.0))
  {
    return 0.0;
  }
  // Phong falls to half at the angle a between R and V where cos(a)^n = 1/2; the half vector
  // is then a/2 away from N, and Blinn's exponent m makes cos(a/2)^m = 1/2.
  const double halfAngle = std::acos(std::pow(0.5, 1.0 / n));
  return std::log(0.5) / std::log(std::cos(0.5 * halfAngle));
}

//------------------------------------------------------------------------------
double vtkShadeKitLightingEquation::CosCutoff(const vtkShadeKitLight& light)
{
  return light.SpotCutoff >= 180.0 ? -1.0 : std::cos(light.SpotCutoff * SK_PI / 180.0);
}
