#include "shadekitBenchMatrix.h"

namespace shadekit::bench
{
namespace
{
// The sphere and the torus: segments around, shininess, light counts, image sizes.
const std::vector<int> QuickSegments = { 16, 64 };
const std::vector<int> Segments = { 12, 48, 192 };
const std::vector<double> QuickShininess = { 10, 200 };
const std::vector<double> Shininess = { 1, 10, 100, 1000 };
const std::vector<int> QuickLightCounts = { 1, 4 };
const std::vector<int> LightCounts = { 1, 4, 16 };
const std::vector<Reflection> QuickReflections = { Reflection::Blinn };
const std::vector<Reflection> Reflections = { Reflection::Blinn, Reflection::Phong, Reflection::CookTorrance };
constexpr int QuickSize = 256;
constexpr int Size = 512;

// The real meshes, as given and Loop-subdivided once and twice.
const char* const RealMeshes[] = { "fandisk", "elephant" };
constexpr int RealMeshLoopLevels[] = { 0, 1, 2 };
constexpr double RealMeshShininess[] = { 10.0, 200.0 };

// A few scenes large, and a few multisampled: silhouettes are part of the error.
constexpr int LargeSize = 2048;
constexpr int LargeSegments[] = { 48, 192 };
constexpr int MultisampledSegments[] = { 48, 192 };
constexpr int SampleCounts[] = { 4, 8 };
// What those scenes, and the real meshes', have in common.
constexpr double OneShininess = 100;
constexpr int OneLightCount = 4;

constexpr int QuickWarmFrames = 5;
constexpr int FullWarmFrames = 9;
} // namespace

std::vector<SceneSpec> Matrix(bool quick)
{
  std::vector<SceneSpec> scenes;
  const int size = quick ? QuickSize : Size;
  for (const char* shape : { SphereShape, TorusShape })
    for (int segments : quick ? QuickSegments : Segments)
      for (double shininess : quick ? QuickShininess : Shininess)
        for (int lights : quick ? QuickLightCounts : LightCounts)
          for (Reflection model : quick ? QuickReflections : Reflections)
            scenes.push_back({ shape, segments, shininess, lights, model, size, 0 });
  if (quick)
  {
    return scenes;
  }
  for (const char* mesh : RealMeshes)
    for (int levels : RealMeshLoopLevels)
      for (double shininess : RealMeshShininess)
        scenes.push_back({ mesh, levels, shininess, OneLightCount, Reflection::Blinn, Size, 0 });
  for (int segments : LargeSegments)
  {
    scenes.push_back({ SphereShape, segments, OneShininess, OneLightCount, Reflection::Blinn, LargeSize, 0 });
    scenes.push_back({ TorusShape, segments, OneShininess, OneLightCount, Reflection::Blinn, LargeSize, 0 });
  }
  for (int samples : SampleCounts)
    for (int segments : MultisampledSegments)
      scenes.push_back({ SphereShape, segments, OneShininess, OneLightCount, Reflection::Blinn, Size, samples });
  return scenes;
}

int WarmFrames(bool quick)
{
  return quick ? QuickWarmFrames : FullWarmFrames;
}
} // namespace shadekit::bench
