#include "shadekitBenchRun.h"

#include "vtkShadeKitPolyDataMapper.h"

#include "vtkActor.h"
#include "vtkFloatArray.h"
#include "vtkNew.h"
#include "vtkOpenGLPolyDataMapper.h"
#include "vtkPolyData.h"
#include "vtkProperty.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkSmartPointer.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <optional>

namespace shadekit::bench
{
const std::vector<std::string> Methods = { "stock", "constant", "flat", "gouraud", "phong", "auto" };

namespace
{
using vtkShadeKitGLSL::vec3;
using Shading = vtkShadeKitPolyDataMapper::Shading;

// The names of ShadeKit's shading models among the methods.
const std::pair<Shading, const char*> ShadingMethods[] = { { Shading::Constant, "constant" },
                                                           { Shading::Flat, "flat" },
                                                           { Shading::Gouraud, "gouraud" },
                                                           { Shading::Phong, "phong" } };

// What the GPU holds: positions and normals as floats, three indices per triangle.
constexpr double BytesPerPoint = 2 * 3 * sizeof(float);
constexpr double BytesPerTriangle = 3 * sizeof(std::uint32_t);

vtkSmartPointer<vtkOpenGLPolyDataMapper> Mapper(const SceneSpec& spec, const std::string& method, double budget,
                                                vtkActor* actor)
{
  if (method == "stock")
  {
    actor->GetProperty()->SetInterpolationToPhong();
    return vtkSmartPointer<vtkOpenGLPolyDataMapper>::New();
  }
  auto shading = vtkSmartPointer<vtkShadeKitPolyDataMapper>::New();
  shading->SetShininess(spec.Shininess);
  const vtkShadeKitMaterial physical = PhysicalMaterial(spec);
  shading->SetReflection(physical.Model);
  shading->SetPhysicalMaterial(physical.FresnelModel, physical.IndexOfRefraction, physical.Roughness,
                               physical.Metallic);
  const vtkShadeKitLightingModel opengl; // OpenGL's, one-sided
  shading->SetLightingModel(opengl);
  if (method == "auto")
  {
    shading->SetShadingModelToAuto();
    shading->SetErrorBudget(budget);
  }
  for (const auto& [model, name] : ShadingMethods)
  {
    if (method == name)
    {
      shading->SetShadingModel(model);
    }
  }
  return shading;
}

std::string ShadingName(Shading model)
{
  for (const auto& [m, name] : ShadingMethods)
  {
    if (m == model)
    {
      return name;
    }
  }
  return "";
}

// The errors over the pixels that the exact surface or the rendering covers: RMSE, the maximum,
// and the error at the reference's brightest pixel.
void MeasureErrors(vtkFloatArray* pixels, const std::vector<ReferencePixel>& reference, Row& row)
{
  double sum = 0;
  std::optional<double> brightest;
  long count = 0;
  for (size_t k = 0; k < reference.size(); ++k)
  {
    const ReferencePixel& exact = reference[k];
    if (exact.What == ReferencePixel::Coverage::Edge)
    {
      continue;
    }
    const bool exactCovers = exact.What == ReferencePixel::Coverage::Surface;
    const vtkIdType pixel = static_cast<vtkIdType>(k);
    const vec3 got(pixels->GetComponent(pixel, 0), pixels->GetComponent(pixel, 1), pixels->GetComponent(pixel, 2));
    const bool rendered = got.x + got.y + got.z > 0;
    if (!exactCovers && !rendered)
    {
      continue;
    }
    const vec3 want = exactCovers ? exact.Colour : vec3(0.0);
    for (int c = 0; c < 3; ++c)
    {
      const double e = std::fabs(got[c] - want[c]);
      sum += e * e;
      row.MaxError = std::max(row.MaxError, e);
    }
    ++count;
    const double brightness = want.x + want.y + want.z;
    if (exactCovers && (!brightest || brightness > *brightest))
    {
      brightest = brightness;
      row.HighlightError =
        std::max({ std::fabs(got.x - want.x), std::fabs(got.y - want.y), std::fabs(got.z - want.z) });
    }
  }
  row.Rmse = count > 0 ? std::sqrt(sum / (3.0 * count)) : 0.0;
}
} // namespace

FrameTimes TimeFrames(vtkRenderWindow* window, int size, int frames, vtkFloatArray* pixels,
                      const std::function<void()>& afterFirst)
{
  pixels->SetNumberOfComponents(4);
  const auto frame = [&]()
  {
    const auto start = std::chrono::steady_clock::now();
    window->Render();
    window->GetRGBAPixelData(0, 0, size - 1, size - 1, 0, pixels); // waits for the GPU
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  };
  FrameTimes result;
  result.First = frame();
  if (afterFirst)
  {
    afterFirst();
  }
  std::vector<double> times;
  for (int i = 0; i < frames; ++i)
  {
    times.push_back(frame());
  }
  std::sort(times.begin(), times.end());
  result.Median = times[times.size() / 2];
  result.Min = times.front();
  result.Max = times.back();
  return result;
}

Row Measure(const SceneSpec& spec, const std::string& method, vtkPolyData* mesh, double budget,
            const std::vector<ReferencePixel>& reference, int frames)
{
  vtkNew<vtkRenderer> renderer;
  renderer->SetBackground(0, 0, 0);
  AddLights(renderer, spec.Lights);
  vtkNew<vtkActor> actor;
  SetMaterial(actor->GetProperty(), spec.Shininess);
  const vtkSmartPointer<vtkOpenGLPolyDataMapper> mapper = Mapper(spec, method, budget, actor);
  mapper->SetInputData(mesh);
  actor->SetMapper(mapper);
  renderer->AddActor(actor);
  PlaceCamera(renderer->GetActiveCamera(), spec);
  vtkNew<vtkRenderWindow> window; // the headless EGL window, through ShadeKit's factory
  window->SetSize(spec.Size, spec.Size);
  window->SetMultiSamples(spec.Samples);
  window->AddRenderer(renderer);
  vtkNew<vtkFloatArray> pixels;
  const FrameTimes times = TimeFrames(window, spec.Size, frames, pixels);
  Row row;
  row.Build = times.First; // the first frame builds the shaders and buffers
  row.Median = times.Median;
  row.Min = times.Min;
  row.Max = times.Max;
  row.Scene = spec.Name();
  row.Method = method;
  row.Triangles = mesh->GetNumberOfPolys();
  row.Width = row.Height = spec.Size;
  row.Samples = spec.Samples;
  row.GpuBytes = static_cast<double>(mesh->GetNumberOfPoints()) * BytesPerPoint +
    static_cast<double>(row.Triangles) * BytesPerTriangle;
  if (auto* shading = vtkShadeKitPolyDataMapper::SafeDownCast(mapper); shading && method == "auto")
  {
    row.Chose = ShadingName(shading->GetAutoChoice());
  }
  MeasureErrors(pixels, reference, row);
  return row;
}
} // namespace shadekit::bench
