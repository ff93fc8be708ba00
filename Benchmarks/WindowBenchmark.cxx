// Frames per second with read-back: ShadeKit's headless EGL window against VTK's stock
// vtkXOpenGLRenderWindow (under Xvfb), on the same scene, at 512x512 and 2048x2048.
//
// Same scene, same stock mapper, no multisampling (VTK's default 8x costs 3-5x on llvmpipe and
// would hide the window's own cost). One iteration = Render() + reading the RGB pixels back,
// which also waits for the GPU to finish. Run with DISPLAY set (scripts/bench-window.sh starts
// Xvfb); without a display only the EGL rows run.
#include "vtkShadeKitEGLRenderWindow.h"

#include "vtkActor.h"
#include "vtkNew.h"
#include "vtkPolyDataMapper.h"
#include "vtkProperty.h"
#include "vtkRenderer.h"
#include "vtkSmartPointer.h"
#include "vtkSphereSource.h"
#include "vtkUnsignedCharArray.h"
#include "vtkXOpenGLRenderWindow.h"

#include <benchmark/benchmark.h>

#include <cstdlib>

namespace
{
template <typename Window>
void RenderAndReadBack(benchmark::State& state)
{
  const int size = static_cast<int>(state.range(0));
  const int resolution = static_cast<int>(state.range(1)); // sphere: 2 (r - 1) r triangles
  if (std::is_same<Window, vtkXOpenGLRenderWindow>::value)
  {
    const char* display = std::getenv("DISPLAY");
    if (!display || !*display)
    {
      state.SkipWithError("no DISPLAY: run under Xvfb (scripts/bench-window.sh)");
      return;
    }
  }
  vtkNew<vtkSphereSource> sphere;
  sphere->SetThetaResolution(resolution);
  sphere->SetPhiResolution(resolution);
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputConnection(sphere->GetOutputPort());
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  actor->GetProperty()->SetSpecular(0.4);
  actor->GetProperty()->SetSpecularPower(30);
  vtkNew<vtkRenderer> renderer;
  renderer->AddActor(actor);
  auto window = vtkSmartPointer<Window>::New();
  window->SetOffScreenRendering(1);
  window->SetMultiSamples(0);
  window->SetSize(size, size);
  window->AddRenderer(renderer);
  vtkNew<vtkUnsignedCharArray> pixels;
  // Warm-up: context, shaders and buffers are built on the first frames.
  for (int i = 0; i < 3; ++i)
  {
    window->Render();
    window->GetPixelData(0, 0, size - 1, size - 1, 1, pixels, 0);
  }
  for (auto _ : state)
  {
    actor->RotateY(1.0); // a new frame each time, as an animation would
    window->Render();
    window->GetPixelData(0, 0, size - 1, size - 1, 1, pixels, 0);
    benchmark::DoNotOptimize(pixels->GetPointer(0));
  }
  state.counters["fps"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  state.counters["triangles"] = 2.0 * (resolution - 1) * resolution;
}

void Sizes(benchmark::internal::Benchmark* b)
{
  for (int size : { 512, 2048 })
  {
    b->Args({ size, 32 });   // 1.98e3 triangles
    b->Args({ size, 1000 }); // 2.0e6 triangles
  }
  b->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(1.0);
}
} // namespace

BENCHMARK_TEMPLATE(RenderAndReadBack, vtkShadeKitEGLRenderWindow)->Apply(Sizes);
BENCHMARK_TEMPLATE(RenderAndReadBack, vtkXOpenGLRenderWindow)->Apply(Sizes);
BENCHMARK_MAIN();
