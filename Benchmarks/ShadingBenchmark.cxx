// Frame time of each ShadeKit shading model against VTK's stock vtkOpenGLPolyDataMapper, on the
// same scene (a sphere, one directional light, Blinn specular), window (headless EGL, no MSAA)
// and machine; and of ShadeKit's specialised shaders against its all-features variant (the
// same image); and what keeping the light counts in the feature key costs and saves. One
// iteration = Render() + reading the pixels back (which waits for the GPU); first_frame_ms is
// the first frame of a new window, shader compilation included.
#include "vtkShadeKitEGLRenderWindow.h"
#include "vtkShadeKitPolyDataMapper.h"

#include "vtkActor.h"
#include "vtkLight.h"
#include "vtkNew.h"
#include "vtkOpenGLPolyDataMapper.h"
#include "vtkPolyDataNormals.h"
#include "vtkProperty.h"
#include "vtkRenderer.h"
#include "vtkSmartPointer.h"
#include "vtkSphereSource.h"
#include "vtkUnsignedCharArray.h"
#include "vtkVector.h"

#include <benchmark/benchmark.h>

#include <chrono>

namespace
{
const vtkShadeKitPolyDataMapper::Shading Models[] = { vtkShadeKitPolyDataMapper::Shading::Constant,
                                                      vtkShadeKitPolyDataMapper::Shading::Flat,
                                                      vtkShadeKitPolyDataMapper::Shading::Gouraud,
                                                      vtkShadeKitPolyDataMapper::Shading::Phong };

vtkSmartPointer<vtkLight> Light(bool positional)
{
  auto light = vtkSmartPointer<vtkLight>::New();
  light->SetLightTypeToSceneLight();
  light->SetPositional(positional);
  light->SetPosition(positional ? 2 : -1, 1, positional ? 3 : 1);
  light->SetConeAngle(180);
  return light;
}

// Renders a sphere of resolution r (2 r (r - 1) triangles) drawn by `mapper` in a size x size
// window, one frame per iteration.
void Measure(benchmark::State& state, vtkOpenGLPolyDataMapper* mapper, int interpolation,
             const std::vector<vtkSmartPointer<vtkLight>>& lights, int size, int resolution)
{
  vtkNew<vtkSphereSource> sphere;
  sphere->SetThetaResolution(resolution);
  sphere->SetPhiResolution(resolution);
  mapper->SetInputConnection(sphere->GetOutputPort());
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  actor->GetProperty()->SetSpecular(0.5);
  actor->GetProperty()->SetSpecularPower(30);
  actor->GetProperty()->SetInterpolation(interpolation);
  vtkNew<vtkRenderer> renderer;
  renderer->AddActor(actor);
  renderer->AutomaticLightCreationOff();
  for (const auto& light : lights)
  {
    renderer->AddLight(light);
  }
  vtkNew<vtkShadeKitEGLRenderWindow> window;
  window->SetMultiSamples(0);
  window->SetSize(size, size);
  window->AddRenderer(renderer);
  vtkNew<vtkUnsignedCharArray> pixels;
  const auto start = std::chrono::steady_clock::now();
  window->Render();
  window->GetPixelData(0, 0, size - 1, size - 1, 1, pixels, 0);
  state.counters["first_frame_ms"] =
    std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  for (int i = 0; i < 3; ++i) // warm-up: shaders, buffers
  {
    window->Render();
    window->GetPixelData(0, 0, size - 1, size - 1, 1, pixels, 0);
  }
  for (auto _ : state)
  {
    actor->RotateY(1.0);
    window->Render();
    window->GetPixelData(0, 0, size - 1, size - 1, 1, pixels, 0);
    benchmark::DoNotOptimize(pixels->GetPointer(0));
  }
  state.counters["triangles"] = 2.0 * resolution * (resolution - 1);
}

// range(0): 0 stock VTK, 1 constant, 2 flat, 3 Gouraud, 4 Phong; range(1): image size;
// range(2): sphere resolution.
void ShadingModel(benchmark::State& state)
{
  const int model = static_cast<int>(state.range(0));
  vtkSmartPointer<vtkOpenGLPolyDataMapper> mapper;
  if (model == 0)
  {
    mapper = vtkSmartPointer<vtkOpenGLPolyDataMapper>::New();
  }
  else
  {
    auto shading = vtkSmartPointer<vtkShadeKitPolyDataMapper>::New();
    shading->SetShadingModel(Models[model - 1]);
    mapper = shading;
  }
  Measure(state, mapper, model == 2 ? VTK_FLAT : (model == 3 ? VTK_GOURAUD : VTK_PHONG), { Light(false) },
          static_cast<int>(state.range(1)), static_cast<int>(state.range(2)));
}

void Matrix(benchmark::internal::Benchmark* b)
{
  for (int size : { 512, 2048 })
  {
    for (int resolution : { 32, 320, 1000 }) // 2e3, 2e5, 2e6 triangles
    {
      for (int model = 0; model <= 4; ++model)
      {
        b->Args({ model, size, resolution });
      }
    }
  }
  b->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(0.3);
}

// range(0): 2 flat, 3 Gouraud, 4 Phong; range(1): 1 specialised, 0 all-features; range(2): image
// size; range(3): sphere resolution. A directional and a point light with Blinn specular: the
// all-features variant adds attenuation, the spot cone, emission and the ambient terms.
void Specialisation(benchmark::State& state)
{
  vtkNew<vtkShadeKitPolyDataMapper> mapper;
  const int model = static_cast<int>(state.range(0));
  mapper->SetShadingModel(Models[model - 1]);
  mapper->SetShaderSpecialization(state.range(1) != 0);
  Measure(state, mapper, model == 2 ? VTK_FLAT : (model == 3 ? VTK_GOURAUD : VTK_PHONG), { Light(false), Light(true) },
          static_cast<int>(state.range(2)), static_cast<int>(state.range(3)));
}

void SpecialisationMatrix(benchmark::internal::Benchmark* b)
{
  for (int size : { 512, 2048 })
  {
    for (int resolution : { 32, 1000 }) // 2e3 (fill-bound), 2e6 triangles (vertex-bound)
    {
      for (int model = 2; model <= 4; ++model)
      {
        for (int specialised : { 1, 0 })
        {
          b->Args({ model, specialised, size, resolution });
        }
      }
    }
  }
  b->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(0.3);
}
// Light counts in the key (a program per count, loops of exactly N) against one program for
// every count: range(0) N point lights, lit; range(1) 0: N in the key, 1: always 16 lights, the
// 16 - N others black, the cost of fixed arrays looped over in full (a count uniform would stop
// the loop at N but keep it dynamic). Phong, 512x512, 2e3 triangles: fill-bound, where the
// per-fragment loop is the frame.
void LightCount(benchmark::State& state)
{
  const int lit = static_cast<int>(state.range(0));
  std::vector<vtkSmartPointer<vtkLight>> lights;
  for (int i = 0; i < (state.range(1) != 0 ? 16 : lit); ++i)
  {
    auto light = Light(true);
    light->SetPosition(2 - 0.25 * i, 1, 3);
    light->SetDiffuseColor(i < lit ? vtkVector3d(0.1, 0.1, 0.1).GetData() : vtkVector3d(0, 0, 0).GetData());
    light->SetSpecularColor(i < lit ? vtkVector3d(0.1, 0.1, 0.1).GetData() : vtkVector3d(0, 0, 0).GetData());
    lights.push_back(light);
  }
  vtkNew<vtkShadeKitPolyDataMapper> mapper;
  mapper->SetShadingModel(vtkShadeKitPolyDataMapper::Shading::Phong);
  Measure(state, mapper, VTK_PHONG, lights, 512, 32);
}

void LightCountMatrix(benchmark::internal::Benchmark* b)
{
  for (int fixed : { 0, 1 })
  {
    for (int lit : { 1, 2, 4, 8, 16 })
    {
      b->Args({ lit, fixed });
    }
  }
  b->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(0.3);
}
} // namespace

BENCHMARK(ShadingModel)->Apply(Matrix);
BENCHMARK(Specialisation)->Apply(SpecialisationMatrix);
BENCHMARK(LightCount)->Apply(LightCountMatrix);
BENCHMARK_MAIN();
