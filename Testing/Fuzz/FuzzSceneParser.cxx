// Fuzz target: the scene parser on any text. It either fills a description whose every number is
// finite and fits a float, or returns an error naming the file.
#include "ShadeKitFuzzTarget.h"

#include "vtkShadeKitSceneParser.h"

#include <cfloat>
#include <cmath>
#include <cstdint>

namespace
{
void Check(double v)
{
  if (!std::isfinite(v) || std::fabs(v) > FLT_MAX)
  {
    shadekit_fuzz::Fail("a number beyond a float got through: " + std::to_string(v));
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
      // An area light has a size the ray tracers can sample: positive and finite.
      if (light.Type == vtkShadeKitSceneDescription::LightType::Area && !(light.Size[0] > 0 && light.Size[1] > 0))
      {
        shadekit_fuzz::Fail("an area light without a positive size got through");
      }
      for (double v : light.Size)
        Check(v);
    }
    // The CPU renderers' settings are within the tracer's own limits.
    const auto& global = scene.Global;
    if (global.SamplesPerPixel < 0 || global.SamplesPerPixel > 65536 || global.MaxDepth < 1 || global.MaxDepth > 64)
    {
      shadekit_fuzz::Fail("samples per pixel or depth beyond the tracer's limits got through");
    }
    for (const auto& object : scene.Objects)
    {
      for (double v : object.Surface.Diffuse)
        Check(v);
      Check(object.Surface.Shininess);
      Check(object.Surface.IndexOfRefraction);
      for (int c = 0; c < 3; ++c)
      {
        // Shares of light in [0, 1] that add up to at most 1, and a finite absorption.
        const double r = object.Surface.Reflectivity[c], t = object.Surface.Transmission[c];
        if (!(r >= 0 && t >= 0 && r + t <= 1))
        {
          shadekit_fuzz::Fail("reflectivity and transmission that are not shares of light got through");
        }
        Check(object.Surface.Absorption[c]);
      }
      for (const auto& parameter : object.SourceParameters)
      {
        for (double v : parameter.second)
          Check(v);
      }
    }
    if (scene.Output.Width < 1 || scene.Output.Height < 1 ||
        static_cast<long long>(scene.Output.Width) * scene.Output.Height > vtkShadeKitSceneParser::MaximumImagePixels)
    {
      shadekit_fuzz::Fail("an image size beyond the limits got through");
    }
  }
  else if (error.rfind("fuzz.json", 0) != 0)
  {
    shadekit_fuzz::Fail("error without the file name: " + error);
  }
  return 0;
}
