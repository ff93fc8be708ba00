// Frame time of each ShadeKit shading model against VTK's stock vtkOpenGLPolyDataMapper, on the
// same scene (a sphere, one directional light, Blinn specular), window (headless EGL, no MSAA)
// and machine. One iteration = Render() + reading the pixels back (which waits for the GPU).
#include "vtkHeadlessEGLRenderWindow.h"
#include "vtkShadingPolyDataMapper.h"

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

#include <benchmark/benchmark.h>

namespace
{
// range(0): 0 stock VTK, 1 constant, 2 flat, 3 Gouraud, 4 Phong; range(1): image size;
// range(2): sphere resolution r (2 r (r - 1) triangles).
void ShadingModel(benchmark::State& state)
{
  const int model = static_cast<int>(state.range(0));
  const int size = static_cast<int>(state.range(1));
  const int resolution = static_cast<int>(state.range(2));
  vtkNew<vtkSphereSource> sphere;
  sphere->SetThetaResolution(resolution);
  sphere->SetPhiResolution(resolution);
  vtkSmartPointer<vtkOpenGLPolyDataMapper> mapper;
  if (model == 0)
  {
    mapper = vtkSmartPointer<vtkOpenGLPolyDataMapper>::New();
  }
  else
  {
    auto shading = vtkSmartPointer<vtkShadingPolyDataMapper>::New();
    const vtkShadingPolyDataMapper::Shading models[] = { vtkShadingPolyDataMapper::Shading::Constant,
      vtkShadingPolyDataMapper::Shading::Flat, vtkShadingPolyDataMapper::Shading::Gouraud,
      vtkShadingPolyDataMapper::Shading::Phong };
    shading->SetShadingModel(models[model - 1]);
    mapper = shading;
  }
  mapper->SetInputConnection(sphere->GetOutputPort());
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  actor->GetProperty()->SetSpecular(0.5);
  actor->GetProperty()->SetSpecularPower(30);
  actor->GetProperty()->SetInterpolation(model == 2 ? VTK_FLAT : (model == 3 ? VTK_GOURAUD : VTK_PHONG));
  vtkNew<vtkRenderer> renderer;
  renderer->AddActor(actor);
  renderer->AutomaticLightCreationOff();
  vtkNew<vtkLight> light;
  light->SetLightTypeToSceneLight();
  light->PositionalOff();
  light->SetPosition(-1, 1, 1);
  renderer->AddLight(light);
  vtkNew<vtkHeadlessEGLRenderWindow> window;
  window->SetMultiSamples(0);
  window->SetSize(size, size);
  window->AddRenderer(renderer);
  vtkNew<vtkUnsignedCharArray> pixels;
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
} // namespace

BENCHMARK(ShadingModel)->Apply(Matrix);
BENCHMARK_MAIN();
