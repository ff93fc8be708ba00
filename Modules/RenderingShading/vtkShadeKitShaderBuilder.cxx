#include "vtkShadeKitShaderBuilder.h"

#include "vtkShadeKitLightingEquation.h"
#include "vtkShadeKitLightingFormulas.h"
#include "vtkShadeKitShaderChunks.h"

#include <cmath>
#include <map>
#include <mutex>
#include <sstream>

namespace
{
using Features = vtkShadeKitShaderFeatures;
using Reflection = vtkShadeKitMaterial::Reflection;

std::string Replace(std::string text, const std::string& what, const std::string& with)
{
  for (size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + with.size()))
  {
    text.replace(at, what.size(), with);
  }
  return text;
}

// The per-light terms for one light type, whose uniforms start with `prefix` (skPoint...).
std::string LightTerms(const Features& f, const std::string& prefix)
{
  std::string terms = vtkShadeKitShaderChunk("lambert");
  std::string specularSum;
  if (f.Specular)
  {
    if (f.Reflection == Reflection::Phong)
    {
      terms += vtkShadeKitShaderChunk("phong_specular");
    }
    else if (f.Reflection == Reflection::Blinn)
    {
      terms += vtkShadeKitShaderChunk("blinn_specular");
    }
    else
    {
      terms += Replace(vtkShadeKitShaderChunk("cook_torrance"), "@FRESNEL@",
                       f.Fresnel == vtkShadeKitMaterial::Fresnel::Exact ? "sk_fresnel_exact" : "sk_fresnel_schlick");
    }
    specularSum = " + specular";
  }
  if (f.LightAmbient)
  {
    terms += Replace(vtkShadeKitShaderChunk("ambient_light"), "@SCALE@", f.LectureAttenuation ? "" : "scale * ");
  }
  terms += Replace(Replace(vtkShadeKitShaderChunk("light_sum"), "@SPECULAR@", specularSum), "@SHADOW@",
                   f.Shadows ? " * @LIGHT@Shadow[i]" : "");
  return Replace(terms, "@LIGHT@", prefix);
}

std::string LightLoop(const Features& f, const char* chunk, const std::string& prefix)
{
  std::string loop = vtkShadeKitShaderChunk(chunk);
  loop = Replace(loop, "//SK::Attenuation\n",
                 f.Attenuation ? Replace(vtkShadeKitShaderChunk("attenuation"), "@LIGHT@", prefix) : "");
  return Replace(loop, "//SK::LightTerms\n", LightTerms(f, prefix));
}

// Uniform declarations of one light type.
void DeclareLights(std::ostringstream& out, const Features& f, int count, const char* define, const std::string& prefix,
                   bool positional, bool spot)
{
  out << "#define " << define << " " << count << "\n";
  const auto declare = [&](const char* type, const std::string& name)
  { out << "uniform " << type << " " << prefix << name << "[" << define << "];\n"; };
  declare("vec3", positional ? "Position" : "ToLight");
  declare("vec3", "Diffuse");
  if (f.Specular)
  {
    declare("vec3", "Specular");
  }
  if (f.LightAmbient)
  {
    declare("vec3", "Ambient");
  }
  if (positional && f.Attenuation)
  {
    declare("vec3", "Attenuation");
  }
  if (f.Shadows)
  {
    // Not uniforms: the caller sets them from vtkShadowMapPass's factors before sk_shade.
    out << "float " << prefix << "Shadow[" << define << "];\n";
  }
  if (spot)
  {
    declare("vec3", "Axis");
    declare("float", "CosCutoff");
    declare("float", "Exponent");
  }
}

// The shared formulas a body of code needs: the constants, and each SK_INLINE function it calls,
// directly or through another, in the file's order. A variant then holds no formula it does not
// use (no sk_blinn_specular in a shader without specular).
std::string FormulasFor(const std::string& body)
{
  const std::string all = vtkShadeKitLightingFormulas::GLSLSource();
  struct Function
  {
    std::string Name, Text;
    bool Needed = false;
  };
  std::vector<Function> functions;
  const size_t firstFunction = all.find("SK_INLINE ", all.find("#define SK_INLINE") + 17);
  std::string preamble = all.substr(0, firstFunction);
  for (size_t at = firstFunction; at != std::string::npos;)
  {
    // `at` may be at the function's comment: look for the next function after its own SK_INLINE.
    const size_t next = all.find("\nSK_INLINE ", all.find("SK_INLINE ", at) + 1);
    // A function's comment belongs to it: cut at the blank line before the next function.
    const size_t end = next == std::string::npos ? all.size() : all.rfind("\n\n", next) + 2;
    const std::string text = all.substr(at, end - at);
    const size_t open = text.find('(', text.find("SK_INLINE ")); // past the comment
    const size_t nameStart = text.rfind(' ', open) + 1;
    functions.push_back({ text.substr(nameStart, open - nameStart), text });
    at = next == std::string::npos ? next : end;
  }
  std::string needed = body;
  for (bool changed = true; changed;)
  {
    changed = false;
    for (auto& function : functions)
    {
      if (!function.Needed && needed.find(function.Name + "(") != std::string::npos)
      {
        function.Needed = true;
        needed += function.Text;
        changed = true;
      }
    }
  }
  std::string out = preamble;
  for (const auto& function : functions)
  {
    if (function.Needed)
    {
      out += function.Text;
    }
  }
  return out;
}

std::string Build(const Features& f)
{
  std::ostringstream out;
  out << "// ShadeKit lighting variant: " << f.Describe() << "\n";
  if (f.ShadingModel == Features::Shading::Constant)
  {
    out << "uniform vec3 skAmbient;\nuniform vec3 skDiffuse;\n"
           "// Constant shading: ambient plus diffuse colour, unlit (VTK's colour with lighting off).\n"
           "vec3 sk_shade(vec3 P, vec3 N, vec3 V) { return skAmbient + skDiffuse; }\n";
    return out.str();
  }
  if (f.ExternalColours)
  {
    out << "vec3 skDiffuse; // set by the caller before sk_shade\nvec3 skAmbient;\n";
  }
  else
  {
    out << "uniform vec3 skDiffuse;\n";
    if (f.GlobalAmbient || f.LightAmbient)
    {
      out << "uniform vec3 skAmbient;\n";
    }
  }
  if (f.GlobalAmbient)
  {
    out << "uniform vec3 skGlobalAmbient;\n";
  }
  if (f.Emission)
  {
    out << "uniform vec3 skEmission;\n";
  }
  if (f.Specular)
  {
    out << "uniform vec3 skSpecular;\n";
    if (f.Reflection == Reflection::CookTorrance)
    {
      out << "uniform float skRoughness;\nuniform float skIndexOfRefraction;\nuniform float skMetallic;\n";
    }
    else
    {
      out << "uniform float skShininess;\n";
    }
  }
  std::string terms;
  if (f.Emission)
  {
    terms += vtkShadeKitShaderChunk("emission");
  }
  if (f.GlobalAmbient)
  {
    terms += vtkShadeKitShaderChunk("ambient_global");
  }
  if (f.DirectionalLights > 0)
  {
    DeclareLights(out, f, f.DirectionalLights, "SK_DIRECTIONAL_LIGHTS", "skDirectional", false, false);
    terms += LightLoop(f, "light_directional", "skDirectional");
  }
  if (f.PointLights > 0)
  {
    DeclareLights(out, f, f.PointLights, "SK_POINT_LIGHTS", "skPoint", true, false);
    terms += LightLoop(f, "light_point", "skPoint");
  }
  if (f.SpotLights > 0)
  {
    DeclareLights(out, f, f.SpotLights, "SK_SPOT_LIGHTS", "skSpot", true, true);
    terms += LightLoop(f, "light_spot", "skSpot");
  }
  const std::string shade = Replace(vtkShadeKitShaderChunk("shade_function"), "//SK::Terms\n", terms);
  return FormulasFor(shade) + out.str() + shade;
}

std::mutex CacheMutex;
std::map<std::uint64_t, std::string>& Cache()
{
  static std::map<std::uint64_t, std::string> cache;
  return cache;
}

void Add(std::vector<vtkShadeKitShaderBuilder::Uniform>& uniforms, const std::string& name,
         const std::vector<vtkShadeKitGLSL::vec3>& values)
{
  vtkShadeKitShaderBuilder::Uniform u{ name, 3, {} };
  for (const auto& v : values)
  {
    u.Values.insert(u.Values.end(), { static_cast<float>(v.x), static_cast<float>(v.y), static_cast<float>(v.z) });
  }
  uniforms.push_back(u);
}

void Add(std::vector<vtkShadeKitShaderBuilder::Uniform>& uniforms, const std::string& name,
         const std::vector<double>& values)
{
  vtkShadeKitShaderBuilder::Uniform u{ name, 1, {} };
  for (double v : values)
  {
    u.Values.push_back(static_cast<float>(v));
  }
  uniforms.push_back(u);
}
} // namespace

//------------------------------------------------------------------------------
const std::string& vtkShadeKitShaderBuilder::LightingSource(const vtkShadeKitShaderFeatures& features)
{
  std::lock_guard<std::mutex> lock(CacheMutex);
  auto& cache = Cache();
  auto it = cache.find(features.Key());
  if (it == cache.end())
  {
    it = cache.emplace(features.Key(), Build(features)).first;
  }
  return it->second;
}

//------------------------------------------------------------------------------
std::size_t vtkShadeKitShaderBuilder::CachedVariants()
{
  std::lock_guard<std::mutex> lock(CacheMutex);
  return Cache().size();
}

//------------------------------------------------------------------------------
std::vector<vtkShadeKitShaderBuilder::Uniform> vtkShadeKitShaderBuilder::Uniforms(
  const vtkShadeKitShaderFeatures& f, const vtkShadeKitLightingModel& model,
  const std::vector<vtkShadeKitLight>& lights, const vtkShadeKitMaterial& m)
{
  using vtkShadeKitGLSL::vec3;
  std::vector<Uniform> u;
  if (!f.ExternalColours || f.ShadingModel == Features::Shading::Constant)
  {
    Add(u, "skDiffuse", std::vector<vec3>{ m.Diffuse });
  }
  if (f.ShadingModel == Features::Shading::Constant)
  {
    Add(u, "skAmbient", std::vector<vec3>{ m.Ambient });
    return u;
  }
  if (!f.ExternalColours && (f.GlobalAmbient || f.LightAmbient))
  {
    Add(u, "skAmbient", std::vector<vec3>{ m.Ambient });
  }
  if (f.GlobalAmbient)
  {
    Add(u, "skGlobalAmbient", std::vector<vec3>{ model.GlobalAmbient });
  }
  if (f.Emission)
  {
    Add(u, "skEmission", std::vector<vec3>{ m.Emission });
  }
  if (f.Specular)
  {
    Add(u, "skSpecular", std::vector<vec3>{ m.Specular });
    if (f.Reflection == Reflection::CookTorrance)
    {
      Add(u, "skRoughness", std::vector<double>{ m.Roughness });
      Add(u, "skIndexOfRefraction", std::vector<double>{ m.IndexOfRefraction });
      Add(u, "skMetallic", std::vector<double>{ m.Metallic });
    }
    else
    {
      Add(u, "skShininess", std::vector<double>{ m.Shininess });
    }
  }
  struct Group
  {
    std::vector<vec3> Place, Diffuse, Specular, Ambient, Attenuation, Axis;
    std::vector<double> CosCutoff, Exponent;
  } groups[3]; // directional, point, spot
  for (const vtkShadeKitLight& light : lights)
  {
    const int g = f.LoopOf(light);
    Group& group = groups[g];
    group.Place.push_back(g == 0 ? vtkShadeKitGLSL::sk_normalize_or(-light.Direction, vec3(0.0, 0.0, 1.0))
                                 : light.Position);
    group.Diffuse.push_back(light.Diffuse);
    group.Specular.push_back(light.Specular);
    group.Ambient.push_back(light.Ambient);
    group.Attenuation.push_back(light.Attenuation);
    group.Axis.push_back(vtkShadeKitGLSL::sk_normalize_or(light.Direction, vec3(0.0, 0.0, -1.0)));
    group.CosCutoff.push_back(vtkShadeKitLightingEquation::CosCutoff(light));
    group.Exponent.push_back(light.SpotExponent);
  }
  for (int g = 0; g < 3; ++g)
  {
    const Group& group = groups[g];
    if (group.Place.empty())
    {
      continue;
    }
    const std::string p = Features::LoopPrefix(g);
    Add(u, p + (g == 0 ? "ToLight" : "Position"), group.Place);
    Add(u, p + "Diffuse", group.Diffuse);
    if (f.Specular)
    {
      Add(u, p + "Specular", group.Specular);
    }
    if (f.LightAmbient)
    {
      Add(u, p + "Ambient", group.Ambient);
    }
    if (g > 0 && f.Attenuation)
    {
      Add(u, p + "Attenuation", group.Attenuation);
    }
    if (g == 2)
    {
      Add(u, p + "Axis", group.Axis);
      Add(u, p + "CosCutoff", group.CosCutoff);
      Add(u, p + "Exponent", group.Exponent);
    }
  }
  return u;
}
