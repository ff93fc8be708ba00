#include "vtkShadeKitShaderFeatures.h"

#include "vtkShadeKitLightingEquation.h"
#include "vtkShadeKitLightingFormulas.h"

#include <algorithm>
#include <cctype>
#include <iterator>
#include <sstream>

namespace
{
bool NonZero(const vtkShadeKitGLSL::vec3& v)
{
  return v.x != 0.0 || v.y != 0.0 || v.z != 0.0;
}
} // namespace

//------------------------------------------------------------------------------
const std::vector<vtkShadeKitShaderFeatures::Uniform>& vtkShadeKitShaderFeatures::UniformTable()
{
  using F = vtkShadeKitShaderFeatures;
  using vtkShadeKitGLSL::vec3;
  using Reflection = vtkShadeKitMaterial::Reflection;
  using Condition = bool (*)(const F&);
  // Lit once per vertex or face, where point scalars are scaled by the property's coefficients.
  const Condition litOnce = [](const F& f)
  { return !f.LitPerFragment && (f.ShadingModel == Shading::Flat || f.ShadingModel == Shading::Gouraud); };
  const Condition cookTorrance = [](const F& f) { return f.Reflection == Reflection::CookTorrance; };
  // The material's colours are VTK's per-vertex or per-fragment ones, or the uniforms' own.
  const Condition external = [](const F& f) { return f.ExternalColours; };
  const Condition own = [](const F& f) { return !f.ExternalColours; };
  constexpr int directional = 1, point = 2, spot = 4, positional = point | spot, all = 7;
  // One row per uniform: name, components, light loops, owning feature, further condition, value.
  static const std::vector<Uniform> table = {
    // The material's colours. Where they are the material's own (not VTK's per-vertex or
    // per-fragment colours: scalars, textures), the lights' uniforms hold their products with
    // them, as OpenGL's gl_FrontLightProduct: the shader multiplies nothing a draw has the same
    // everywhere. Else the calling code sets skDiffuse and skAmbient (vtk-colours).
    // Constant shading's one colour, ambient plus diffuse.
    { "skUnlitColour", 3, 0, nullptr,
      +[](const F& f) { return f.ShadingModel == Shading::Constant && !f.ExternalColours; },
      +[](const Inputs& in, const vtkShadeKitLight&) { return in.Material.Ambient + in.Material.Diffuse; } },
    { "skDiffuse", 3, 0, nullptr,
      +[](const F& f)
      { return !f.ExternalColours && f.Specular && f.Reflection == Reflection::CookTorrance; }, // a metal's F0
      +[](const Inputs& in, const vtkShadeKitLight&) { return in.Material.Diffuse; } },
    { "skDiffuse", 3, 0, &F::ExternalColours, nullptr, nullptr },
    { "skAmbient", 3, 0, &F::ExternalColours, nullptr, nullptr },
    // Point scalars lit per vertex or per face scale by the property's coefficients.
    { "skAmbientCoefficient", 1, 0, &F::ExternalColours, litOnce,
      +[](const Inputs& in, const vtkShadeKitLight&) { return vec3(in.AmbientCoefficient); } },
    { "skDiffuseCoefficient", 1, 0, &F::ExternalColours, litOnce,
      +[](const Inputs& in, const vtkShadeKitLight&) { return vec3(in.DiffuseCoefficient); } },
    // The light model's ambient, times the material's where that is a uniform.
    { "skGlobalAmbient", 3, 0, &F::GlobalAmbient, external,
      +[](const Inputs& in, const vtkShadeKitLight&) { return in.Model.GlobalAmbient; } },
    { "skGlobalAmbient", 3, 0, &F::GlobalAmbient, own,
      +[](const Inputs& in, const vtkShadeKitLight&) { return in.Material.Ambient * in.Model.GlobalAmbient; } },
    { "skEmission", 3, 0, &F::Emission, nullptr,
      +[](const Inputs& in, const vtkShadeKitLight&) { return in.Material.Emission; } },
    { "skRoughness", 1, 0, &F::Specular, cookTorrance,
      +[](const Inputs& in, const vtkShadeKitLight&) { return vec3(in.Material.Roughness); } },
    { "skIndexOfRefraction", 1, 0, &F::Specular, cookTorrance,
      +[](const Inputs& in, const vtkShadeKitLight&) { return vec3(in.Material.IndexOfRefraction); } },
    { "skMetallic", 1, 0, &F::Specular, cookTorrance,
      +[](const Inputs& in, const vtkShadeKitLight&) { return vec3(in.Material.Metallic); } },
    { "skShininess", 1, 0, &F::Specular, +[](const F& f) { return f.Reflection != Reflection::CookTorrance; },
      +[](const Inputs& in, const vtkShadeKitLight&) { return vec3(in.Material.Shininess); } },
    // Thin shells: the opacity at the silhouette and the exponent of the angle.
    { "skEdgeOpacity", 1, 0, &F::ThinShell, nullptr,
      +[](const Inputs& in, const vtkShadeKitLight&) { return vec3(in.Material.EdgeOpacity); } },
    { "skShellExponent", 1, 0, &F::ThinShell, nullptr,
      +[](const Inputs& in, const vtkShadeKitLight&) { return vec3(in.Material.ShellExponent); } },
    // Each light, in eye coordinates: towards a directional light, minus its travel direction.
    { "ToLight", 3, directional, nullptr, nullptr,
      +[](const Inputs&, const vtkShadeKitLight& light)
      { return vtkShadeKitGLSL::sk_normalize_or(-light.Direction, vec3(0.0, 0.0, 1.0)); } },
    // Blinn's half vector of a directional light seen from infinity: the same at every point.
    { "Half", 3, directional, &F::Specular,
      +[](const F& f) { return f.Reflection == Reflection::Blinn && !f.LocalViewer; },
      +[](const Inputs&, const vtkShadeKitLight& light)
      {
        const vec3 toLight = vtkShadeKitGLSL::sk_normalize_or(-light.Direction, vec3(0.0, 0.0, 1.0));
        return vtkShadeKitGLSL::sk_half_vector(toLight, vec3(0.0, 0.0, 1.0));
      } },
    { "Position", 3, positional, nullptr, nullptr,
      +[](const Inputs&, const vtkShadeKitLight& light) { return light.Position; } },
    // A light's colours, times the material's where that is a uniform; the specular colour
    // always is.
    { "Diffuse", 3, all, nullptr, external,
      +[](const Inputs&, const vtkShadeKitLight& light) { return light.Diffuse; } },
    { "Diffuse", 3, all, nullptr, own,
      +[](const Inputs& in, const vtkShadeKitLight& light) { return in.Material.Diffuse * light.Diffuse; } },
    { "Specular", 3, all, &F::Specular, nullptr,
      +[](const Inputs& in, const vtkShadeKitLight& light) { return in.Material.Specular * light.Specular; } },
    { "Ambient", 3, all, &F::LightAmbient, external,
      +[](const Inputs&, const vtkShadeKitLight& light) { return light.Ambient; } },
    { "Ambient", 3, all, &F::LightAmbient, own,
      +[](const Inputs& in, const vtkShadeKitLight& light) { return in.Material.Ambient * light.Ambient; } },
    { "Attenuation", 3, positional, &F::Attenuation, nullptr,
      +[](const Inputs&, const vtkShadeKitLight& light) { return light.Attenuation; } },
    // vtkShadowMapPass's factor of each light, set by the fragment shader before sk_shade.
    { "Shadow", 1, all, &F::Shadows, nullptr, nullptr },
    { "Axis", 3, spot, nullptr, nullptr,
      +[](const Inputs&, const vtkShadeKitLight& light)
      { return vtkShadeKitGLSL::sk_normalize_or(light.Direction, vec3(0.0, 0.0, -1.0)); } },
    { "CosCutoff", 1, spot, nullptr, nullptr,
      +[](const Inputs&, const vtkShadeKitLight& light)
      { return vec3(vtkShadeKitLightingEquation::CosCutoff(light)); } },
    { "Exponent", 1, spot, nullptr, nullptr,
      +[](const Inputs&, const vtkShadeKitLight& light) { return vec3(light.SpotExponent); } },
  };
  return table;
}

//------------------------------------------------------------------------------
bool vtkShadeKitShaderFeatures::Reads(const Uniform& uniform, int loop) const
{
  if (uniform.Loops != 0 && (loop < 0 || !(uniform.Loops & (1 << loop)) || this->LightsIn(loop) == 0))
  {
    return false;
  }
  return (!uniform.Owner || this->*uniform.Owner) && (!uniform.Also || uniform.Also(*this));
}

//------------------------------------------------------------------------------
int vtkShadeKitShaderFeatures::LightsIn(int loop) const
{
  const int counts[] = { this->DirectionalLights, this->PointLights, this->SpotLights };
  return counts[loop];
}

//------------------------------------------------------------------------------
std::string vtkShadeKitShaderFeatures::Defines() const
{
  std::ostringstream out;
  const auto enumeration = [&out](const char* what, const char* const* names, int count, int value)
  {
    for (int i = 0; i < count; ++i)
    {
      std::string name = names[i];
      std::transform(name.begin(), name.end(), name.begin(),
                     [](char c)
                     { return c == '-' ? '_' : static_cast<char>(std::toupper(static_cast<unsigned char>(c))); });
      out << "#define " << what << "_" << name << " " << i << "\n";
    }
    out << "#define " << what << " " << value << "\n";
  };
  enumeration("SK_SHADING", ShadingNames, static_cast<int>(std::size(ShadingNames)),
              static_cast<int>(this->ShadingModel));
  enumeration("SK_REFLECTION", ReflectionNames, static_cast<int>(std::size(ReflectionNames)),
              static_cast<int>(this->Reflection));
  enumeration("SK_FRESNEL", FresnelNames, static_cast<int>(std::size(FresnelNames)), static_cast<int>(this->Fresnel));
  enumeration("SK_TEXTURE_MODE", TextureModeNames, static_cast<int>(std::size(TextureModeNames)),
              static_cast<int>(this->TextureMode));
  for (const Flag& flag : vtkShadeKitShaderFeatureFlags)
  {
    out << "#define " << flag.Define << " " << (this->*flag.Member ? 1 : 0) << "\n";
  }
  for (int loop = 0; loop < 3; ++loop)
  {
    out << "#define " << LoopCountDefine(loop) << " " << this->LightsIn(loop) << "\n";
  }
  return out.str();
}

static_assert(vtkShadeKitShaderFeatures::ShadingBits + vtkShadeKitShaderFeatures::ReflectionBits +
                  vtkShadeKitShaderFeatures::FresnelBits + vtkShadeKitShaderFeatures::TextureModeBits +
                  3 * vtkShadeKitShaderFeatures::LightCountBits + std::size(vtkShadeKitShaderFeatureFlags) <=
                64,
              "the feature key has outgrown 64 bits");
static_assert(
  static_cast<int>(vtkShadeKitShaderFeatures::Shading::Phong) < (1 << vtkShadeKitShaderFeatures::ShadingBits) &&
    static_cast<int>(vtkShadeKitMaterial::Reflection::CookTorrance) <
      (1 << vtkShadeKitShaderFeatures::ReflectionBits) &&
    static_cast<int>(vtkShadeKitMaterial::Fresnel::Schlick) < (1 << vtkShadeKitShaderFeatures::FresnelBits) &&
    static_cast<int>(vtkShadeKitTextureEnvironment::Mode::Decal) < (1 << vtkShadeKitShaderFeatures::TextureModeBits),
  "an enumeration has outgrown its field of the feature key");
static_assert(std::size(vtkShadeKitShaderFeatures::ShadingNames) ==
                  static_cast<size_t>(vtkShadeKitShaderFeatures::Shading::Phong) + 1 &&
                std::size(vtkShadeKitShaderFeatures::ReflectionNames) ==
                  static_cast<size_t>(vtkShadeKitMaterial::Reflection::CookTorrance) + 1 &&
                std::size(vtkShadeKitShaderFeatures::FresnelNames) ==
                  static_cast<size_t>(vtkShadeKitMaterial::Fresnel::Schlick) + 1 &&
                std::size(vtkShadeKitShaderFeatures::TextureModeNames) ==
                  static_cast<size_t>(vtkShadeKitTextureEnvironment::Mode::Decal) + 1,
              "an enumeration's values and names differ");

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
const char* vtkShadeKitShaderFeatures::LoopCountDefine(int loop)
{
  static const char* const defines[] = { "SK_DIRECTIONAL_LIGHTS", "SK_POINT_LIGHTS", "SK_SPOT_LIGHTS" };
  return defines[loop];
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
  f.ThinShell = material.EdgeOpacity >= 0.0;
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
  pack(static_cast<std::uint64_t>(this->TextureMode), TextureModeBits);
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
  std::ostringstream out;
  out << ShadingNames[static_cast<int>(this->ShadingModel)];
  // Constant shading is unlit: only its texture and interpolation are part of its variant.
  const bool lit = this->ShadingModel != Shading::Constant;
  if (lit)
  {
    out << " " << ReflectionNames[static_cast<int>(this->Reflection)];
    if (this->Reflection == vtkShadeKitMaterial::Reflection::CookTorrance)
    {
      out << " fresnel-" << FresnelNames[static_cast<int>(this->Fresnel)];
    }
    out << " directional=" << this->DirectionalLights << " point=" << this->PointLights << " spot=" << this->SpotLights;
  }
  for (const Flag& flag : vtkShadeKitShaderFeatureFlags)
  {
    if (this->*flag.Member)
    {
      out << " " << flag.Name;
    }
  }
  if (this->Texture)
  {
    out << " texture-mode=" << TextureModeNames[static_cast<int>(this->TextureMode)];
  }
  return out.str();
}
