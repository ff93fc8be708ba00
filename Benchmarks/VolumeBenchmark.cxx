// Frame time of ShadeKit's volume ray caster against VTK's vtkFixedPointVolumeRayCastMapper on
// the same grid, transfer function, sample distance (one voxel), light and 512x512 EGL window:
// CGAL's skull (shaded) and liver labels (unshaded), the speed goal. One iteration =
// Render() + reading the pixels back. `ray_cast_ms` is ShadeKit's ray casting alone (the rest of
// its frame is reading the depth and drawing the image). `shadekit bench` has the same rows with
// their errors; this one is for profiling (`perf record` it with --benchmark_filter).
#include "vtkShadeKitEGLRenderWindow.h"
#include "vtkShadeKitVolumeFileReader.h"
#include "vtkShadeKitVolumeRayCastMapper.h"

#include "vtkCamera.h"
#include "vtkColorTransferFunction.h"
#include "vtkFixedPointVolumeRayCastMapper.h"
#include "vtkImageData.h"
#include "vtkLight.h"
#include "vtkNew.h"
#include "vtkPiecewiseFunction.h"
#include "vtkRenderer.h"
#include "vtkSmartPointer.h"
#include "vtkUnsignedCharArray.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"

#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <string>

namespace
{
// range(0): 0 skull, 1 liver. The looks are the study's.
void Look(int which, vtkVolumeProperty* property)
{
  vtkNew<vtkColorTransferFunction> colour;
  vtkNew<vtkPiecewiseFunction> opacity;
  if (which == 0)
  {
    colour->AddRGBPoint(0.0, 0.8, 0.5, 0.3);
    colour->AddRGBPoint(3.0, 0.95, 0.9, 0.8);
    colour->AddRGBPoint(5.5, 1.0, 1.0, 1.0);
    opacity->AddPoint(0.0, 0.0);
    opacity->AddPoint(2.4, 0.0);
    opacity->AddPoint(3.2, 0.5);
    opacity->AddPoint(5.5, 0.8);
  }
  else
  {
    colour->AddRGBPoint(0, 0, 0, 0);
    colour->AddRGBPoint(84, 0.9, 0.2, 0.2);
    colour->AddRGBPoint(127, 0.2, 0.5, 0.9);
    colour->AddRGBPoint(255, 0.8, 0.6, 0.4);
    opacity->AddPoint(0, 0.0);
    opacity->AddPoint(60, 0.0);
    opacity->AddPoint(84, 0.5);
    opacity->AddPoint(127, 0.2);
    opacity->AddPoint(255, 0.03);
  }
  property->SetColor(colour);
  property->SetScalarOpacity(opacity);
  property->SetShade(which == 0 ? 1 : 0);
  property->SetAmbient(0.2);
  property->SetDiffuse(0.8);
  property->SetSpecular(0.2);
  property->SetSpecularPower(20);
  property->SetInterpolationTypeToLinear();
}

// range(0): the volume; range(1): 0 VTK's fixed-point mapper, 1 ShadeKit's, 2 ShadeKit's with
// pre-integrated transfer functions.
void Volume(benchmark::State& state)
{
  const int which = static_cast<int>(state.range(0));
  const bool shadekit = state.range(1) != 0;
  vtkNew<vtkShadeKitVolumeFileReader> reader;
  reader->SetFileName(std::string(SHADEKIT_EXTERNAL_DATA_DIR) +
                      (which == 0 ? "/cgal/skull_2.9.inr" : "/cgal/liver.inr.gz"));
  reader->Update();
  if (!reader->GetErrorMessage().empty())
  {
    state.SkipWithError(reader->GetErrorMessage().c_str());
    return;
  }
  vtkImageData* grid = reader->GetOutput();
  double spacing[3];
  grid->GetSpacing(spacing);
  const double voxel = std::min({ std::abs(spacing[0]), std::abs(spacing[1]), std::abs(spacing[2]) });
  vtkNew<vtkVolumeProperty> property;
  Look(which, property);
  property->SetScalarOpacityUnitDistance(voxel);
  vtkSmartPointer<vtkVolumeMapper> mapper;
  vtkShadeKitVolumeRayCastMapper* ours = nullptr;
  if (shadekit)
  {
    auto m = vtkSmartPointer<vtkShadeKitVolumeRayCastMapper>::New();
    m->SetSampleDistance(voxel);
    m->SetPreIntegrated(state.range(1) == 2);
    ours = m;
    mapper = m;
  }
  else
  {
    auto m = vtkSmartPointer<vtkFixedPointVolumeRayCastMapper>::New();
    m->AutoAdjustSampleDistancesOff();
    m->SetSampleDistance(voxel);
    m->SetInteractiveSampleDistance(voxel);
    m->SetImageSampleDistance(1.0);
    mapper = m;
  }
  mapper->SetInputData(grid);
  vtkNew<vtkVolume> volume;
  volume->SetMapper(mapper);
  volume->SetProperty(property);
  vtkNew<vtkRenderer> renderer;
  renderer->AddVolume(volume);
  renderer->AutomaticLightCreationOff();
  vtkNew<vtkLight> light;
  light->SetLightTypeToHeadlight();
  renderer->AddLight(light);
  // The study's camera: the grid's centre from the front, a little from the side and above.
  double b[6];
  grid->GetBounds(b);
  const double centre[3] = { 0.5 * (b[0] + b[1]), 0.5 * (b[2] + b[3]), 0.5 * (b[4] + b[5]) };
  const double radius =
    0.5 * std::sqrt((b[1] - b[0]) * (b[1] - b[0]) + (b[3] - b[2]) * (b[3] - b[2]) + (b[5] - b[4]) * (b[5] - b[4]));
  const double d[3] = { 0.35, -1.0, 0.45 };
  const double norm = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
  const double distance = radius / std::sin(15.0 * M_PI / 180.0);
  vtkCamera* camera = renderer->GetActiveCamera();
  camera->SetFocalPoint(centre);
  camera->SetPosition(centre[0] + distance * d[0] / norm, centre[1] + distance * d[1] / norm,
                      centre[2] + distance * d[2] / norm);
  camera->SetViewUp(0, 0, 1);
  camera->SetViewAngle(30);
  camera->SetClippingRange(distance - 1.05 * radius, distance + 1.05 * radius);
  vtkNew<vtkShadeKitEGLRenderWindow> window;
  window->SetOffScreenRendering(1);
  window->SetMultiSamples(0);
  window->SetSize(512, 512);
  window->AddRenderer(renderer);
  vtkNew<vtkUnsignedCharArray> pixels;
  for (int i = 0; i < 2; ++i) // the tables, the float copy, the blocks
  {
    window->Render();
    window->GetPixelData(0, 0, 511, 511, 1, pixels, 0);
  }
  double rayCast = 0.0;
  for (auto _ : state)
  {
    window->Render();
    window->GetPixelData(0, 0, 511, 511, 1, pixels, 0);
    benchmark::DoNotOptimize(pixels->GetPointer(0));
    rayCast += ours ? ours->GetLastRayCastSeconds() : 0.0;
  }
  if (ours)
  {
    state.counters["ray_cast_ms"] = 1e3 * rayCast / static_cast<double>(state.iterations());
    const vtkShadeKitVolumeRayCaster::Counts& counts = ours->GetLastCounts();
    state.counters["samples_per_ray"] = static_cast<double>(counts.Samples) / std::max<double>(1.0, counts.Rays);
    state.counters["skipped_per_ray"] = static_cast<double>(counts.SkippedSamples) / std::max<double>(1.0, counts.Rays);
  }
}
} // namespace

BENCHMARK(Volume)
  ->ArgNames({ "volume", "shadekit" })
  ->ArgsProduct({ { 0, 1 }, { 0, 1, 2 } })
  ->Unit(benchmark::kMillisecond)
  ->UseRealTime()
  ->MinTime(2.0);

BENCHMARK_MAIN();
