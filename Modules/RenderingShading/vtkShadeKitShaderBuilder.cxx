#include "vtkShadeKitShaderBuilder.h"

#include "vtkShadeKitLightingFormulas.h"
#include "vtkShadeKitShaderChunks.h"

#include <map>
#include <mutex>
#include <sstream>

namespace
{
using Features = vtkShadeKitShaderFeatures;

// Each uniform of the table the variant reads, with its GLSL name: one per draw, or one array per
// light loop that reads it (skPoint + Diffuse).
template <typename Visit>
void ForEachUniformRead(const Features& f, Visit visit)
{
  for (const Features::Uniform& u : Features::UniformTable())
  {
    if (u.Loops == 0)
    {
      if (f.Reads(u))
      {
        visit(u, std::string(u.Name), -1);
      }
      continue;
    }
    for (int loop = 0; loop < 3; ++loop)
    {
      if (f.Reads(u, loop))
      {
        visit(u, std::string(Features::LoopPrefix(loop)) + u.Name, loop);
      }
    }
  }
}

std::string Build(const Features& f)
{
  std::string source = vtkShadeKitShaderBuilder::Preamble(f);
  for (const char* chunk : vtkShadeKitShaderBuilder::LightingChunks())
  {
    source += vtkShadeKitShaderChunk(chunk);
  }
  return source;
}

std::mutex CacheMutex;
std::map<std::uint64_t, std::string>& Cache()
{
  static std::map<std::uint64_t, std::string> cache;
  return cache;
}
} // namespace

//------------------------------------------------------------------------------
std::string vtkShadeKitShaderBuilder::Preamble(const vtkShadeKitShaderFeatures& features)
{
  return "// ShadeKit lighting variant: " + features.Describe() + "\n" + features.Defines() +
    vtkShadeKitLightingFormulas::GLSLSource() + Declarations(features);
}

//------------------------------------------------------------------------------
std::string vtkShadeKitShaderBuilder::Declarations(const vtkShadeKitShaderFeatures& f)
{
  std::ostringstream out;
  ForEachUniformRead(f,
                     [&](const Features::Uniform& u, const std::string& name, int loop)
                     {
                       // A uniform, or a plain global the calling code sets before sk_shade.
                       out << (u.Value ? "uniform " : "") << (u.Components == 3 ? "vec3 " : "real ") << name;
                       if (loop >= 0)
                       {
                         out << "[" << Features::LoopCountDefine(loop) << "]";
                       }
                       out << ";\n";
                     });
  return out.str();
}

//------------------------------------------------------------------------------
const std::vector<const char*>& vtkShadeKitShaderBuilder::LightingChunks()
{
  // Each chunk uses only what comes before it.
  static const std::vector<const char*> chunks = {
    "light_terms",    "light_directional", "light_point",     "light_spot",          "shade",
    "vertex_colours", "face_colours",      "fragment_colour", "texture_environment", "thin_shell"
  };
  return chunks;
}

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
  const std::vector<vtkShadeKitLight>& lights, const vtkShadeKitMaterial& material, double ambientCoefficient,
  double diffuseCoefficient)
{
  const Features::Inputs inputs{ model, material, ambientCoefficient, diffuseCoefficient };
  std::vector<Uniform> uniforms;
  ForEachUniformRead(f,
                     [&](const Features::Uniform& row, const std::string& name, int loop)
                     {
                       if (!row.Value)
                       {
                         return; // set by the shader itself
                       }
                       Uniform u{ name, row.Components, {} };
                       const auto add = [&](const vtkShadeKitGLSL::vec3& v)
                       {
                         const double xyz[] = { v.x, v.y, v.z };
                         for (int c = 0; c < row.Components; ++c)
                         {
                           u.Values.push_back(static_cast<float>(xyz[c]));
                         }
                       };
                       if (loop < 0)
                       {
                         add(row.Value(inputs, vtkShadeKitLight()));
                       }
                       for (const vtkShadeKitLight& light : lights)
                       {
                         if (loop >= 0 && f.LoopOf(light) == loop)
                         {
                           add(row.Value(inputs, light));
                         }
                       }
                       uniforms.push_back(std::move(u));
                     });
  return uniforms;
}
