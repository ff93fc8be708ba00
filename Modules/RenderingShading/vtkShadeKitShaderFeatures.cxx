#include "vtkShadeKitShaderFeatures.h"

#include <sstream>

namespace
{
bool NonZero(const vtkShadeKitGLSL::vec3& v)
{
  return v.x != 0.0 || v.y != 0.0 || v.z != 0.0;
}
} // namespace

//------------------------------------------------------------------------------
bool vtkShadeKitShaderFeatures::IsSpot(const vtkShadeKitLight& light)
{
  return light.Kind == vtkShadeKitLight::Type::Spot && light.SpotCutoff < 180.0;
}

//------------------------------------------------------------------------------
bool vtkShadeKitShaderFeatures::DrawsAsSpot(const vtkShadeKitLight& light) const
{
  return this->AllFeatures ? light.IsPositional() : IsSpot(light);
}

//------------------------------------------------------------------------------
vtkShadeKitShaderFeatures vtkShadeKitShaderFeatures::AllFeaturesOf(const vtkShadeKitShaderFeatures& specialised)
{
  vtkShadeKitShaderFeatures f = specialised;
  if (f.ShadingModel == Shading::Constant)
  {
    return f; // nothing is lit
  }
  f.AllFeatures = true;
  f.Attenuation = true;
  f.Emission = true;
  f.Specular = f.Reflection != vtkShadeKitMaterial::Reflection::Lambert;
  f.LightAmbient = true;
  f.GlobalAmbient = true;
  f.SpotLights += f.PointLights;
  f.PointLights = 0;
  return f;
}

//------------------------------------------------------------------------------
vtkShadeKitShaderFeatures vtkShadeKitShaderFeatures::FromScene(const vtkShadeKitLightingModel& model,
  const std::vector<vtkShadeKitLight>& lights, const vtkShadeKitMaterial& material, Shading shading)
{
  vtkShadeKitShaderFeatures f;
  f.ShadingModel = shading;
  if (shading == Shading::Constant)
  {
    return f; // unlit: nothing else matters
  }
  f.Reflection = material.Model;
  f.Fresnel = material.Model == vtkShadeKitMaterial::Reflection::CookTorrance
    ? material.FresnelModel
    : vtkShadeKitMaterial::Fresnel::Exact;
  // Cook-Torrance always needs its chunk: its Fresnel term also takes energy from diffuse.
  f.Specular = material.Model == vtkShadeKitMaterial::Reflection::CookTorrance ||
    (material.Model != vtkShadeKitMaterial::Reflection::Lambert && NonZero(material.Specular));
  f.Emission = NonZero(material.Emission);
  f.GlobalAmbient = NonZero(material.Ambient * model.GlobalAmbient);
  f.LocalViewer = model.LocalViewer;
  f.LectureAttenuation =
    model.AttenuationConvention == vtkShadeKitLightingModel::Attenuation::Lecture;
  f.TwoSided = model.TwoSided;
  const vtkShadeKitGLSL::vec3 unattenuated(1.0, 0.0, 0.0);
  for (const vtkShadeKitLight& light : lights)
  {
    if (!light.IsPositional())
    {
      ++f.DirectionalLights;
    }
    else
    {
      ++(IsSpot(light) ? f.SpotLights : f.PointLights);
      const auto& k = light.Attenuation;
      f.Attenuation = f.Attenuation || k.x != unattenuated.x || k.y != 0.0 || k.z != 0.0;
    }
    f.LightAmbient = f.LightAmbient || NonZero(light.Ambient * material.Ambient);
  }
  return f;
}

//------------------------------------------------------------------------------
std::uint64_t vtkShadeKitShaderFeatures::Key() const
{
  // 2 bits shading, 2 reflection, 1 Fresnel, 8 per light count, 14 flags.
  std::uint64_t key = static_cast<std::uint64_t>(this->ShadingModel);
  key |= static_cast<std::uint64_t>(this->Reflection) << 2;
  key |= static_cast<std::uint64_t>(this->Fresnel) << 4;
  key |= static_cast<std::uint64_t>(this->DirectionalLights & 0xff) << 5;
  key |= static_cast<std::uint64_t>(this->PointLights & 0xff) << 13;
  key |= static_cast<std::uint64_t>(this->SpotLights & 0xff) << 21;
  const bool flags[] = { this->Attenuation, this->Emission, this->Specular, this->LightAmbient,
    this->GlobalAmbient, this->LocalViewer, this->LectureAttenuation, this->TwoSided,
    this->ExternalColours, this->LitPerFragment, this->ProvokingVertex,
    this->ScreenSpaceInterpolation, this->AllFeatures, this->Shadows };
  for (int i = 0; i < 14; ++i)
  {
    key |= static_cast<std::uint64_t>(flags[i]) << (29 + i);
  }
  return key;
}

//------------------------------------------------------------------------------
std::string vtkShadeKitShaderFeatures::Describe() const
{
  static const char* const shadings[] = { "constant", "flat", "gouraud", "phong" };
  static const char* const reflections[] = { "lambert", "phong", "blinn", "cook-torrance" };
  std::ostringstream out;
  out << shadings[static_cast<int>(this->ShadingModel)];
  if (this->ShadingModel == Shading::Constant)
  {
    return out.str();
  }
  out << " " << reflections[static_cast<int>(this->Reflection)];
  if (this->Reflection == vtkShadeKitMaterial::Reflection::CookTorrance)
  {
    out << (this->Fresnel == vtkShadeKitMaterial::Fresnel::Exact ? " fresnel-exact" : " fresnel-schlick");
  }
  out << " directional=" << this->DirectionalLights << " point=" << this->PointLights
      << " spot=" << this->SpotLights;
  const std::pair<bool, const char*> flags[] = { { this->Attenuation, "attenuation" },
    { this->Emission, "emission" }, { this->Specular, "specular" },
    { this->LightAmbient, "light-ambient" }, { this->GlobalAmbient, "global-ambient" },
    { this->LocalViewer, "local-viewer" }, { this->LectureAttenuation, "lecture" },
    { this->TwoSided, "two-sided" }, { this->ExternalColours, "vtk-colours" },
    { this->LitPerFragment, "per-fragment" }, { this->ProvokingVertex, "provoking-vertex" },
    { this->ScreenSpaceInterpolation, "noperspective" }, { this->AllFeatures, "all-features" },
    { this->Shadows, "shadows" } };
  for (const auto& [on, name] : flags)
  {
    if (on)
    {
      out << " " << name;
    }
  }
  return out.str();
}
