#include "shadekitBenchShadows.h"

#include "shadekitBenchRun.h"

#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkCameraPass.h"
#include "vtkFloatArray.h"
#include "vtkLight.h"
#include "vtkLightsPass.h"
#include "vtkNew.h"
#include "vtkOpaquePass.h"
#include "vtkPlaneSource.h"
#include "vtkProperty.h"
#include "vtkRenderPassCollection.h"
#include "vtkRenderStepsPass.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkSequencePass.h"
#include "vtkShadeKitPolyDataMapper.h"
#include "vtkShadeKitShadowMapPass.h"
#include "vtkShadeKitShadowReference.h"
#include "vtkShadowMapBakerPass.h"
#include "vtkShadowMapPass.h"
#include "vtkSphereSource.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <sstream>

namespace shadekit::bench
{
namespace
{
// The two scenes. Sphere: radius 0.5 at height 1 over the plane z = 0, a directional light from
// (-1.5, 0, 1.5), seen from above over [-2.5, 2.5]^2. Edge: a half-plane x < 0 at height 2, a
// spot light straight down from (-2, 0, 4) of diameter 0.4, seen over x in [1.5, 2.5] (the
// penumbra is [1.8, 2.2]).
struct Case
{
  bool Edge;
  std::string Method; // "shadekit" or "vtk"
  int MapSize;
  double Filter, LightSize;
};

constexpr double EdgeLightX = -2.0, EdgeLightHeight = 4.0, EdgeHeight = 2.0, EdgeDiameter = 0.4;
const std::array<double, 3> SunTowards{ { -1.5, 0.0, 1.5 } };
const std::array<double, 3> SphereCentre{ { 0.0, 0.0, 1.0 } };
constexpr double SphereRadius = 0.5;

vtkSmartPointer<vtkActor> Matte(vtkAlgorithm* source)
{
  vtkNew<vtkShadeKitPolyDataMapper> mapper;
  mapper->SetInputConnection(source->GetOutputPort());
  mapper->SetShadingModelToPhong();
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  actor->GetProperty()->SetAmbient(0);
  actor->GetProperty()->SetDiffuse(1);
  actor->GetProperty()->SetSpecular(0);
  actor->GetProperty()->SetColor(1, 1, 1);
  return actor;
}

struct Built
{
  vtkSmartPointer<vtkRenderWindow> Window;
  vtkSmartPointer<vtkShadeKitShadowMapPass> Pass;
};

Built Build(const Case& c, int size)
{
  auto renderer = vtkSmartPointer<vtkRenderer>::New();
  renderer->SetBackground(0, 0, 0);
  renderer->SetAmbient(0, 0, 0);
  renderer->AutomaticLightCreationOff();
  vtkNew<vtkPlaneSource> plane;
  plane->SetOrigin(-4, -4, 0);
  plane->SetPoint1(4, -4, 0);
  plane->SetPoint2(-4, 4, 0);
  renderer->AddActor(Matte(plane));
  vtkNew<vtkLight> light;
  light->SetLightTypeToSceneLight();
  vtkCamera* camera = renderer->GetActiveCamera();
  camera->ParallelProjectionOn();
  camera->SetClippingRange(1, 20);
  if (c.Edge)
  {
    vtkNew<vtkPlaneSource> edge;
    edge->SetOrigin(-4, -4, EdgeHeight);
    edge->SetPoint1(0, -4, EdgeHeight);
    edge->SetPoint2(-4, 4, EdgeHeight);
    renderer->AddActor(Matte(edge));
    light->PositionalOn();
    light->SetPosition(EdgeLightX, 0, EdgeLightHeight);
    light->SetFocalPoint(EdgeLightX, 0, 0);
    light->SetConeAngle(70);
    light->SetExponent(0); // no falloff inside the cone
    light->SetAttenuationValues(1, 0, 0);
    camera->SetPosition(2, 0, 10);
    camera->SetFocalPoint(2, 0, 0);
    camera->SetParallelScale(0.5);
  }
  else
  {
    vtkNew<vtkSphereSource> sphere;
    sphere->SetCenter(SphereCentre.data());
    sphere->SetRadius(SphereRadius);
    sphere->SetThetaResolution(96);
    sphere->SetPhiResolution(48);
    renderer->AddActor(Matte(sphere));
    light->PositionalOff();
    light->SetPosition(SunTowards.data());
    light->SetFocalPoint(0, 0, 0);
    camera->SetPosition(0, 0, 10);
    camera->SetFocalPoint(0, 0, 0);
    camera->SetParallelScale(2.5);
  }
  camera->SetViewUp(0, 1, 0);
  renderer->AddLight(light);
  Built built;
  if (c.Method == "vtk")
  {
    // VTK's own arrangement (its TestShadowMapPass): the baker, then the shadow pass, in sequence.
    vtkNew<vtkShadowMapPass> shadows;
    shadows->GetShadowMapBakerPass()->SetResolution(c.MapSize);
    vtkNew<vtkRenderPassCollection> passes;
    passes->AddItem(shadows->GetShadowMapBakerPass());
    passes->AddItem(shadows);
    vtkNew<vtkSequencePass> sequence;
    sequence->SetPasses(passes);
    vtkNew<vtkCameraPass> cameraPass;
    cameraPass->SetDelegatePass(sequence);
    renderer->SetPass(cameraPass);
  }
  else
  {
    built.Pass = vtkSmartPointer<vtkShadeKitShadowMapPass>::New();
    built.Pass->SetDelegatePass(vtkNew<vtkRenderStepsPass>());
    vtkShadeKitShadowMapPass::Settings settings;
    settings.MapSize = c.MapSize;
    settings.Filter = c.Filter;
    settings.LightSize = c.LightSize;
    built.Pass->CastShadows(light, settings);
    renderer->SetPass(built.Pass);
  }
  built.Window = vtkSmartPointer<vtkRenderWindow>::New();
  built.Window->SetOffScreenRendering(1);
  built.Window->SetMultiSamples(0);
  built.Window->SetSize(size, size);
  built.Window->AddRenderer(renderer);
  return built;
}

// The plane's exact brightness at (x, y): Lambert's cosine times the share of the light seen.
double Exact(bool edge, double x, double y)
{
  const double p[3] = { x, y, 0.0 };
  if (edge)
  {
    const double lx = EdgeLightX - x, lz = EdgeLightHeight;
    const double cosine = lz / std::sqrt(lx * lx + y * y + lz * lz);
    return cosine *
      vtkShadeKitShadowReference::DiscPastEdge(x, EdgeLightX, 0.5 * EdgeDiameter, EdgeLightHeight, EdgeHeight);
  }
  const double cosine = SunTowards[2] / std::sqrt(SunTowards[0] * SunTowards[0] + SunTowards[2] * SunTowards[2]);
  return vtkShadeKitShadowReference::InSphereUmbra(p, SunTowards.data(), true, SphereCentre.data(), SphereRadius)
    ? 0.0
    : cosine;
}

std::string Number(double v)
{
  std::ostringstream text;
  text.precision(4);
  text << v;
  return text.str();
}
} // namespace

std::vector<StudyRow> MeasureShadows(bool quick, int frames, std::string& error)
{
  const int size = quick ? 128 : 384;
  const std::vector<int> maps = quick ? std::vector<int>{ 512, 2048 } : std::vector<int>{ 512, 1024, 2048, 4096 };
  std::vector<StudyRow> rows;
  for (bool edge : { false, true })
  {
    std::vector<Case> cases;
    for (int map : maps)
    {
      cases.push_back({ edge, "vtk", map, 0, 0 });
      for (double filter : quick ? std::vector<double>{ 0, 1 } : std::vector<double>{ 0, 1, 2, 4 })
      {
        cases.push_back({ edge, "shadekit", map, filter, 0 });
      }
      if (edge)
      {
        cases.push_back({ edge, "shadekit pcss", map, 0, EdgeDiameter });
      }
    }
    // The automatic size: a texel no wider than a pixel at the scene's centre.
    cases.push_back({ edge, "shadekit auto", 0, 1, edge ? EdgeDiameter : 0.0 });
    const std::string scene = std::string(edge ? "shadow_edge_" : "shadow_sphere_") + std::to_string(size);
    const double half = edge ? 0.5 : 2.5, centreX = edge ? 2.0 : 0.0;
    double baseline = 0;
    for (const Case& c : cases)
    {
      Built built = Build(c, size);
      vtkNew<vtkFloatArray> pixels;
      const FrameTimes times = TimeFrames(built.Window, size, frames, pixels);
      if (built.Pass && !built.Pass->GetLastError().empty())
      {
        error = c.Method + " " + std::to_string(c.MapSize) + ": " + built.Pass->GetLastError();
        return {};
      }
      StudyRow row;
      row.Scene = scene;
      row.Method = c.Method;
      row.First = times.First;
      row.Median = times.Median;
      row.Min = times.Min;
      row.Max = times.Max;
      // The error of the plane's brightness where the camera sees the plane (not the sphere);
      // the umbra's boundary displacement, or the penumbra's width along the middle row.
      double sum = 0;
      long long count = 0, wrong = 0, crossings = 0;
      double from = 1e9, to = -1e9;
      const double pixel = 2.0 * half / size;
      for (int j = 0; j < size; ++j)
      {
        for (int i = 0; i < size; ++i)
        {
          const double x = centreX - half + (i + 0.5) * pixel, y = -half + (j + 0.5) * pixel;
          if (!edge && std::hypot(x - SphereCentre[0], y - SphereCentre[1]) < SphereRadius + 2 * pixel)
          {
            continue;
          }
          const double exact = Exact(edge, x, y);
          const double drawn = pixels->GetComponent(static_cast<vtkIdType>(j) * size + i, 0);
          sum += (drawn - exact) * (drawn - exact);
          row.MaxError = std::max(row.MaxError, std::fabs(drawn - exact));
          ++count;
          if (!edge)
          {
            const double lit = Exact(false, 3.9, 3.9);
            wrong += (exact < 0.5 * lit) != (drawn < 0.5 * lit) ? 1 : 0;
            crossings += i + 1 < size && (Exact(false, x + pixel, y) < 0.5 * lit) != (exact < 0.5 * lit) ? 1 : 0;
            crossings += j + 1 < size && (Exact(false, x, y + pixel) < 0.5 * lit) != (exact < 0.5 * lit) ? 1 : 0;
          }
          else if (j == size / 2)
          {
            const double full = Exact(true, 3.0, 0.0) * 1.0;
            const double share = drawn / std::max(full, 1e-9);
            if (share > 0.01 && share < 0.99)
            {
              from = std::min(from, x);
              to = std::max(to, x);
            }
          }
        }
      }
      row.Rmse = std::sqrt(sum / std::max<long long>(count, 1));
      const double boundary =
        edge ? 0.0 : wrong * pixel * pixel / (std::max<long long>(crossings, 1) * pixel * M_PI / 4.0);
      const double penumbra = edge ? std::max(to - from + pixel, 0.0) : 0.0;
      const int used = built.Pass ? built.Pass->GetLastMapSize(0) : c.MapSize;
      row.Extra = { std::to_string(used), Number(c.Filter), Number(c.LightSize), edge ? "" : Number(boundary),
                    edge ? Number(penumbra) : "" };
      if (c.Method == "vtk" && c.MapSize == 1024)
      {
        baseline = row.Median;
      }
      rows.push_back(row);
    }
    // The ratio column: against VTK's pass at 1024 texels (or the first map size, in a quick run).
    for (StudyRow& row : rows)
    {
      if (row.Scene == scene)
      {
        row.Baseline = baseline > 0 ? baseline : rows[rows.size() - cases.size()].Median;
      }
    }
  }
  return rows;
}

StudyTable ShadowTable()
{
  return { "shadows",
           "Shadows: ShadeKit's maps and VTK's vtkShadowMapPass against exact shadows (the penumbra of a 0.4-wide "
           "disc light is 0.4 wide)",
           { "map", "filter", "light_size", "boundary", "penumbra" },
           "VTK's at 1024" };
}
} // namespace shadekit::bench
