#include "vtkShadeKitShaderFeatures.h"

#include <algorithm>
#include <iterator>
#include <sstream>

namespace
{
bool NonZero(const vtkShadeKitGLSL::vec3& v)
{
  return v.x != 0.0 || v.y != 0.0 || v.z != 0.0;
}
} // namespace

static_assert(vtkShadeKitShaderFeatures::ShadingBits + vtkShadeKitShaderFeatures::ReflectionBits +
                  vtkShadeKitShaderFeatures::FresnelBits + 3 * vtkShadeKitShaderFeatures::LightCountBits +
                  std::size(vtkShadeKitShaderFeatureFlags) <=
                64,
              "the feature key has outgrown 64 bits");
static_assert(static_cast<int>(vtkShadeKitShaderFeatures::Shading::Phong) <
                  (1 << vtkShadeKitShaderFeatures::ShadingBits) &&
                static_cast<int>(vtkShadeKitMaterial::Reflection::CookTorrance) <
                  (1 << vtkShadeKitShaderFeatures::ReflectionBits) &&
                static_cast<int>(vtkShadeKitMaterial::Fresnel::Schlick) < (1 << vtkShadeKitShaderFeatures::FresnelBits),
              "an enumeration has outgrown its field of the feature key");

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
int vtkShadeKitShaderFeatures::LoopOf(const vtkShadeKitLight& light) const
{
  return !light.IsPositional() ? 0 : (this->DrawsAsSpot(light) ? 2 : 1);
}

//------------------------------------------------------------------------------
const char* vtkShadeKitShaderFeatures::LoopPrefix(int loop)
{
  static const char* const prefixes[] = { "skDirectional", "skPoint", "skSpot" };
  return prefixes[loop];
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
                                                               const std::vector<vtkShadeKitLight>& lights,
                                                               const vtkShadeKitMaterial& material, Shading shading)
{
  vtkShadeKitShaderFeatures f;
  f.ShadingModel = shading;
  if (shading == Shading::Constant)
  {
    return f; // unlit: nothing else matters
  }
  f.Reflection = material.Model;
  f.Fresnel = material.Model == vtkShadeKitMaterial::Reflection::CookTorrance ? material.FresnelModel
                                                                              : vtkShadeKitMaterial::Fresnel::Exact;
  // Cook-Torrance always needs its chunk: its Fresnel term also takes energy from diffuse.
  f.Specular = material.Model == vtkShadeKitMaterial::Reflection::CookTorrance ||
    (material.Model != vtkShadeKitMaterial::Reflection::Lambert && NonZero(material.Specular));
  f.Emission = NonZero(material.Emission);
  f.GlobalAmbient = NonZero(material.Ambient * model.GlobalAmbient);
  f.LocalViewer = model.LocalViewer;
  f.LectureAttenuation = model.AttenuationConvention == vtkShadeKitLightingModel::Attenuation::Lecture;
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
  std::uint64_t key = 0;
  int at = 0;
  const auto pack = [&](std::uint64_t value, int bits)
  {
    key |= value << at;
    at += bits;
  };
  pack(static_cast<std::uint64_t>(this->ShadingModel), ShadingBits);
  pack(static_cast<std::uint64_t>(this->Reflection), ReflectionBits);
  pack(static_cast<std::uint64_t>(this->Fresnel), FresnelBits);
  for (int count : { this->DirectionalLights, this->PointLights, this->SpotLights })
  {
    // Past the field's range a draw would exceed every driver's uniform limits (a light takes
    // up to 21 floats): the shader then fails to compile whatever the key, and says so.
    pack(static_cast<std::uint64_t>(std::min(std::max(count, 0), MaxLightsPerType)), LightCountBits);
  }
  for (const Flag& flag : vtkShadeKitShaderFeatureFlags)
  {
    pack(this->*flag.Member ? 1 : 0, 1);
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
  out << " directional=" << this->DirectionalLights << " point=" << this->PointLights << " spot=" << this->SpotLights;
  for (const Flag& flag : vtkShadeKitShaderFeatureFlags)
  {
    if (this->*flag.Member)
    {
      out << " " << flag.Name;
    }
  }
  return out.str();
}
