// Fuzz target: the scene parser on any text. It either fills a description whose every number is
// finite and fits a float, or returns an error naming the file.
#include "ShadeKitFuzzTarget.h"

#include "vtkShadeKitSceneParser.h"

#include <cfloat>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>

namespace
{
void Check(double v)
{
  if (!std::isfinite(v) || std::fabs(v) > FLT_MAX)
  {
    std::fprintf(stderr, "a number beyond a float got through: %g\n", v);
    std::abort();
  }
}
} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, size_t size)
{
  static const std::string folder = shadekit_fuzz::ScratchFolder();
  vtkShadeKitSceneDescription scene;
  std::string error;
  const std::string text(reinterpret_cast<const char*>(data), size);
  if (vtkShadeKitSceneParser::ParseText(text, "fuzz.json", folder, scene, error))
  {
    for (double v : scene.Output.Background)
      Check(v);
    for (const auto& light : scene.Lights)
    {
      for (double v : light.Diffuse)
        Check(v);
      for (double v : light.Specular)
        Check(v);
      for (double v : light.Position)
        Check(v);
    }
    for (const auto& object : scene.Objects)
    {
      for (double v : object.Surface.Diffuse)
        Check(v);
      Check(object.Surface.Shininess);
      Check(object.Surface.IndexOfRefraction);
      for (const auto& parameter : object.SourceParameters)
      {
        for (double v : parameter.second)
          Check(v);
      }
    }
    if (scene.Output.Width < 1 || scene.Output.Height < 1 ||
        static_cast<long long>(scene.Output.Width) * scene.Output.Height > vtkShadeKitSceneParser::MaximumImagePixels)
    {
      std::abort();
    }
  }
  else if (error.rfind("fuzz.json", 0) != 0)
  {
    std::fprintf(stderr, "error without the file name: %s\n", error.c_str());
    std::abort();
  }
  return 0;
}
