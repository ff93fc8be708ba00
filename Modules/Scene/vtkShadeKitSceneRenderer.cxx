#include "vtkShadeKitSceneRenderer.h"

#include "vtkActor.h"
#include "vtkActorCollection.h"
#include "vtkCallbackCommand.h"
#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDoubleArray.h"
#include "vtkDualDepthPeelingPass.h"
#include "vtkFloatArray.h"
#include "vtkFramebufferPass.h"
#include "vtkHiddenLineRemovalPass.h"
#include "vtkImageData.h"
#include "vtkLight.h"
#include "vtkLightCollection.h"
#include "vtkMath.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkOpenGLFramebufferObject.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLState.h"
#include "vtkOrderIndependentTranslucentPass.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkProperty.h"
#include "vtkRenderStepsPass.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkShadeKitEGLRenderWindow.h"
#include "vtkShadeKitPolyDataMapper.h"
#include "vtkShadeKitRadiosityFilter.h"
#include "vtkShadeKitRandom.h"
#include "vtkShadeKitRayTracedView.h"
#include "vtkShadeKitScene.h"
#include "vtkShadeKitShadowMapPass.h"
#include "vtkShadeKitSortedTranslucentPass.h"
#include "vtkShadeKitTransparencyPredictor.h"
#include "vtkShadeKitVolumeRayCastMapper.h"
#include "vtkShadeKitWeightedTranslucentPass.h"
#include "vtkTextureObject.h"
#include "vtkTranslucentPass.h"
#include "vtkVolume.h"
#include "vtkVolumeCollection.h"
#include "vtk_glew.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

vtkStandardNewMacro(vtkShadeKitSceneRenderer);

namespace
{
// The CPU renderers' progress line on standard error ("tracing: 42%"), rewritten in place, and
// cleared when the render ends.
void ShowProgress(const char* what, double share)
{
  std::fprintf(stderr, "\r%s: %3.0f%%", what, 100.0 * share);
  std::fflush(stderr);
}

void ClearProgress()
{
  std::fprintf(stderr, "\r%*s\r", 16, "");
}
} // namespace

vtkShadeKitSceneRenderer::vtkShadeKitSceneRenderer() = default;
vtkShadeKitSceneRenderer::~vtkShadeKitSceneRenderer() = default;

//------------------------------------------------------------------------------
void vtkShadeKitSceneRenderer::SetSize(int width, int height)
{
  this->Size[0] = width;
  this->Size[1] = height;
  this->Modified();
}

//------------------------------------------------------------------------------
bool vtkShadeKitSceneRenderer::Render(vtkShadeKitScene* scene)
{
  this->Image = nullptr;
  this->ErrorMessage.clear();
  this->Chosen = RendererChoice();
  if (scene->GetDescription().Global.Method == vtkShadeKitSceneDescription::Renderer::Auto)
  {
    vtkShadeKitSceneDescription chosen;
    if (!this->ChooseRenderer(scene->GetDescription(), chosen))
    {
      return false;
    }
    vtkNew<vtkShadeKitScene> decided;
    decided->SetAllowAnyPath(scene->GetAllowAnyPath());
    decided->SetDescription(chosen);
    const RendererChoice keep = this->Chosen;
    const bool ok = this->Render(decided);
    this->Chosen = keep;
    return ok;
  }
  auto renderer = vtkSmartPointer<vtkRenderer>::New();
  if (!scene->Populate(renderer))
  {
    this->ErrorMessage = scene->GetErrorMessage();
    return false;
  }
  this->Tracer = nullptr;
  const auto who = scene->GetDescription().Global.Method;
  if (who == vtkShadeKitSceneDescription::Renderer::RayTrace || who == vtkShadeKitSceneDescription::Renderer::PathTrace)
  {
    return this->Trace(scene, renderer);
  }
  this->RadiositySummary.clear();
  if (who == vtkShadeKitSceneDescription::Renderer::Radiosity && !this->SolveRadiosity(scene, renderer))
  {
    return false;
  }
  const auto& image = scene->GetDescription().Output;
  auto window = vtkSmartPointer<vtkRenderWindow>::New();
  if (!window)
  {
    this->ErrorMessage = "VTK has no render window class: is VTK::RenderingOpenGL2 initialised?";
    return false;
  }
  window->SetOffScreenRendering(1);
  window->SetMultiSamples(image.MultiSamples);
  window->SetSize(this->Size[0] > 0 ? this->Size[0] : image.Width, this->Size[1] > 0 ? this->Size[1] : image.Height);
  window->AddRenderer(renderer);
  if (auto* egl = vtkShadeKitEGLRenderWindow::SafeDownCast(window))
  {
    // The failure is returned as this object's error message: keep VTK from printing it too.
    vtkNew<vtkCallbackCommand> quiet;
    const unsigned long tag = egl->AddObserver(vtkCommand::ErrorEvent, quiet);
    const bool ok = egl->EnsureContext();
    egl->RemoveObserver(tag);
    if (!ok)
    {
      this->ErrorMessage = "no OpenGL context: EGL failed on every platform:\n" + egl->GetContextAttempts();
      return false;
    }
    // The driver's own limit, before it is asked to allocate (VTK would only fail later, vaguely).
    GLint maximum[2] = { 0, 0 };
    egl->MakeCurrent();
    glGetIntegerv(GL_MAX_TEXTURE_SIZE, &maximum[0]);
    glGetIntegerv(GL_MAX_RENDERBUFFER_SIZE, &maximum[1]);
    const int* size = window->GetSize();
    const int limit = std::min(maximum[0], maximum[1]);
    if (limit > 0 && (size[0] > limit || size[1] > limit))
    {
      this->ErrorMessage = "the OpenGL driver renders images of at most " + std::to_string(limit) + "x" +
        std::to_string(limit) + " pixels, not " + std::to_string(size[0]) + "x" + std::to_string(size[1]);
      return false;
    }
  }
  this->FloatTarget = nullptr;
  this->Sorted = nullptr;
  auto steps = vtkSmartPointer<vtkRenderStepsPass>::New();
  if (renderer->GetUseHiddenLineRemoval())
  {
    // A pass of its own replaces VTK's renderer, which removes hidden lines only without one:
    // the opaque step draws the wireframes as surfaces into the depth buffer first.
    steps->SetOpaquePass(vtkNew<vtkHiddenLineRemovalPass>());
  }
  // The scene's transparency method is the steps' translucent pass (each draws nothing and costs
  // nothing without translucent geometry).
  using Method = vtkShadeKitSceneDescription::TransparencyMethod;
  const auto& translucency = scene->GetDescription().Translucency;
  this->SceneFile = scene->GetDescription().FileName;
  Method method = translucency.Method;
  this->TransparencyLayers = -1;
  if (method == Method::Auto)
  {
    // The cheapest method whose predicted error fits the budget, from the layers estimated.
    using Predictor = vtkShadeKitTransparencyPredictor;
    this->TransparencyLayers = Predictor::LayerEstimate(renderer);
    const Predictor::Choice choice = Predictor::Choose(this->TransparencyLayers, translucency.ErrorBudget);
    method = choice == Predictor::Choice::Unsorted ? Method::Unsorted
      : choice == Predictor::Choice::Weighted      ? Method::Weighted
                                                   : Method::Exact;
  }
  this->TransparencyChoice = vtkShadeKitSceneName(method);
  switch (method)
  {
    case Method::Exact:
      this->Sorted = vtkSmartPointer<vtkShadeKitSortedTranslucentPass>::New();
      steps->SetTranslucentPass(this->Sorted);
      break;
    case Method::Peeling:
    {
      vtkNew<vtkDualDepthPeelingPass> peeling;
      peeling->SetTranslucentPass(vtkNew<vtkTranslucentPass>());
      // (The dual pass stops after its maximum, 0 included: "until none is left" is a number
      // no scene reaches, the peeling then ending when a peel writes no pixel.)
      peeling->SetMaximumNumberOfPeels(translucency.Peels > 0 ? translucency.Peels : 1 << 20);
      peeling->SetOcclusionRatio(0.0); // every pixel peeled to the end: no early stop
      steps->SetTranslucentPass(peeling);
      break;
    }
    case Method::Weighted:
    case Method::Average:
    {
      auto weighted = translucency.Method == Method::Weighted
        ? vtkSmartPointer<vtkOrderIndependentTranslucentPass>(
            vtkSmartPointer<vtkShadeKitWeightedTranslucentPass>::New())
        : vtkSmartPointer<vtkOrderIndependentTranslucentPass>::New();
      weighted->SetTranslucentPass(vtkNew<vtkTranslucentPass>());
      steps->SetTranslucentPass(weighted);
      break;
    }
    case Method::Unsorted:
    case Method::Auto: // (chosen above)
      break;           // the steps' own vtkTranslucentPass
  }
  // Shadows: a pass around the steps (opaque and translucent surfaces receive them), for the
  // lights that ask; each map's size checked against the driver first, naming the light.
  this->Shadows = nullptr;
  vtkSmartPointer<vtkRenderPass> top = steps;
  const auto& lights = scene->GetDescription().Lights;
  for (size_t i = 0; i < lights.size(); ++i)
  {
    const auto& shadow = lights[i].Shadow;
    if (!shadow.On)
    {
      continue;
    }
    using LightType = vtkShadeKitSceneDescription::LightType;
    const bool cube = lights[i].Type == LightType::Point ||
      (lights[i].Type == LightType::Spot && lights[i].SpotCutoff >= vtkShadeKitShadowMapPass::WidestSpot);
    std::string problem;
    if (shadow.MapSize > 0 && vtkShadeKitEGLRenderWindow::SafeDownCast(window) &&
        !vtkShadeKitShadowMapPass::CheckMapSize(shadow.MapSize, cube, problem))
    {
      this->ErrorMessage =
        scene->GetDescription().FileName + ": lights[" + std::to_string(i) + "].shadows.map_size: " + problem;
      return false;
    }
    if (!this->Shadows)
    {
      this->Shadows = vtkSmartPointer<vtkShadeKitShadowMapPass>::New();
      this->Shadows->SetDelegatePass(steps);
      top = this->Shadows;
    }
    vtkShadeKitShadowMapPass::Settings settings;
    settings.MapSize = shadow.MapSize;
    settings.Filter = shadow.Filter;
    settings.LightSize =
      lights[i].Type == LightType::Directional ? vtkMath::RadiansFromDegrees(shadow.LightSize) : shadow.LightSize;
    // The scene's lights are the renderer's, in order (vtkShadeKitScene::AddLights).
    this->Shadows->CastShadows(vtkLight::SafeDownCast(renderer->GetLights()->GetItemAsObject(static_cast<int>(i))),
                               settings);
  }
  if (image.MultiSamples == 0)
  {
    this->FloatTarget = vtkSmartPointer<vtkFramebufferPass>::New();
    this->FloatTarget->SetDelegatePass(top);
    this->FloatTarget->SetColorFormat(vtkTextureObject::Float32);
    renderer->SetPass(this->FloatTarget);
  }
  else
  {
    renderer->SetPass(top);
  }
  this->Window = window;
  this->Renderer = renderer;
  if (!this->RenderAgain() || !this->CheckVolumes(scene) || !this->CheckFinite(scene))
  {
    this->Image = nullptr;
    return false;
  }
  return true;
}

//------------------------------------------------------------------------------
bool vtkShadeKitSceneRenderer::Trace(vtkShadeKitScene* scene, vtkRenderer* renderer)
{
  const vtkShadeKitSceneDescription& description = scene->GetDescription();
  const auto& global = description.Global;
  const bool path = global.Method == vtkShadeKitSceneDescription::Renderer::PathTrace;
  this->Tracer = vtkSmartPointer<vtkShadeKitRayTracedView>::New();
  this->Tracer->SetRenderer(renderer);
  this->Tracer->SetSize(this->Size[0] > 0 ? this->Size[0] : description.Output.Width,
                        this->Size[1] > 0 ? this->Size[1] : description.Output.Height);
  if (path)
  {
    this->Tracer->SetMethodToPathTracing();
  }
  this->Tracer->SetSamplesPerPixel(global.SamplesPerPixel > 0 ? global.SamplesPerPixel : (path ? 64 : 1));
  this->Tracer->SetMaxDepth(global.MaxDepth);
  this->Tracer->SetSeed(global.Seed);
  this->Tracer->SetAbortFlag(this->AbortFlag);
  this->Tracer->SetPixelCentres(this->PixelCentres);
  if (this->Progress)
  {
    vtkNew<vtkCallbackCommand> progress;
    progress->SetCallback([](vtkObject*, unsigned long, void*, void* data)
                          { ShowProgress("tracing", *static_cast<double*>(data)); });
    this->Tracer->AddObserver(vtkCommand::ProgressEvent, progress);
  }
  this->Renderer = renderer;
  this->Window = nullptr;
  this->FloatTarget = nullptr;
  this->SceneFile = description.FileName;
  return this->RenderAgain();
}

//------------------------------------------------------------------------------
namespace
{
// RMSE over the RGB channels of two images of the same size, as displayed: each channel clamped to [0, 1] (a visible
// light's radiance, or a highlight's, counts as white, as on the screen and in the benchmark).
double RMSE(vtkImageData* a, vtkImageData* b)
{
  vtkDataArray* pa = a->GetPointData()->GetScalars();
  vtkDataArray* pb = b->GetPointData()->GetScalars();
  double sum = 0.0;
  const vtkIdType n = std::min(pa->GetNumberOfTuples(), pb->GetNumberOfTuples());
  for (vtkIdType i = 0; i < n; ++i)
  {
    for (int c = 0; c < 3; ++c)
    {
      const double e = std::clamp(pa->GetComponent(i, c), 0.0, 1.0) - std::clamp(pb->GetComponent(i, c), 0.0, 1.0);
      sum += e * e;
    }
  }
  return n > 0 ? std::sqrt(sum / (3.0 * n)) : 0.0;
}

// The mean of two images, into the first.
void Average(vtkImageData* into, vtkImageData* other)
{
  vtkDataArray* a = into->GetPointData()->GetScalars();
  vtkDataArray* b = other->GetPointData()->GetScalars();
  for (vtkIdType i = 0; i < a->GetNumberOfTuples(); ++i)
  {
    for (int c = 0; c < 3; ++c)
    {
      a->SetComponent(i, c, 0.5 * (a->GetComponent(i, c) + b->GetComponent(i, c)));
    }
  }
}
} // namespace

bool vtkShadeKitSceneRenderer::ChooseRenderer(const vtkShadeKitSceneDescription& scene,
                                              vtkShadeKitSceneDescription& chosen)
{
  using Method = vtkShadeKitSceneDescription::Renderer;
  const int width = this->Size[0] > 0 ? this->Size[0] : scene.Output.Width;
  const int height = this->Size[1] > 0 ? this->Size[1] : scene.Output.Height;
  // `size`: the image's width and height; `centres`: every pixel sampled at its centre only;
  // `multisamples`: the raster renderer's, -1 for the scene's.
  struct Pilot
  {
    int Width, Height;
    bool Centres;
    int MultiSamples;
  };
  auto pilot = [&](Method method, int samples, unsigned long long seed, const Pilot& how, std::string* error)
  {
    vtkShadeKitSceneDescription d = scene;
    d.Global.Method = method;
    d.Global.SamplesPerPixel = samples;
    d.Global.Seed = seed;
    d.Output.MultiSamples = how.MultiSamples >= 0 ? how.MultiSamples : d.Output.MultiSamples;
    vtkNew<vtkShadeKitScene> s;
    s->SetDescription(d);
    vtkNew<vtkShadeKitSceneRenderer> r;
    r->SetSize(how.Width, how.Height);
    r->SetAbortFlag(this->AbortFlag);
    r->SetPixelCentres(how.Centres);
    vtkSmartPointer<vtkImageData> image;
    if (r->Render(s))
    {
      image = vtkSmartPointer<vtkImageData>::New();
      image->DeepCopy(r->GetImage());
    }
    else if (error)
    {
      *error = r->GetErrorMessage();
    }
    return image;
  };
  // A candidate's error in the final image has two parts. Its bias, the light it misses or gets
  // wrong, does not depend on the size: measured on a pilot a quarter as wide and high, through
  // pixel centres, against the path tracer's (twice, with different seeds: their difference is
  // sqrt(2) times one's noise, their mean has half of it). Its aliasing, against the same
  // renderer sampling each pixel densely (8 multisamples; 16 jittered rays), at half the width
  // and height: edges cover a share of the pixels that falls as the inverse of the width, so the
  // final image's square is half of that. It is an estimate: a straight edge's error depends on
  // where it falls in its pixels, and features thinner than a pilot's pixel (a light seen
  // edge-on) are undercounted.
  const Pilot centres = { std::min(width, std::max(16, width / 4)), std::min(height, std::max(16, height / 4)), true,
                          0 };
  const Pilot half = { std::min(width, std::max(16, width / 2)), std::min(height, std::max(16, height / 2)), false,
                       -1 };
  Pilot supersampled = half;
  supersampled.MultiSamples = 8;
  const double scale = double(half.Width) / width;
  std::string error;
  constexpr int ReferenceSamples = 32, Supersamples = 16;
  auto first = pilot(Method::PathTrace, ReferenceSamples, scene.Global.Seed, centres, &error);
  auto second = first ? pilot(Method::PathTrace, ReferenceSamples, scene.Global.Seed + 1, centres, &error) : nullptr;
  if (!first || !second)
  {
    this->ErrorMessage = error;
    return false;
  }
  const double halves = RMSE(first, second);
  const double noise = halves / 2.0;
  Average(first, second);
  auto estimate = [&](vtkImageData* centred, vtkImageData* sampled, vtkImageData* dense)
  {
    const double e = RMSE(centred, first);
    const double bias2 = std::max(0.0, e * e - noise * noise);
    const double aliasing = RMSE(sampled, dense);
    return std::sqrt(bias2 + aliasing * aliasing * scale);
  };
  RendererChoice choice;
  choice.ReferenceNoise = noise;
  auto raster = pilot(Method::Raster, 0, 0, centres, nullptr);
  auto rasterSampled = raster ? pilot(Method::Raster, 0, 0, half, nullptr) : nullptr;
  auto rasterDense = rasterSampled ? pilot(Method::Raster, 0, 0, supersampled, nullptr) : nullptr;
  if (rasterDense)
  {
    choice.RasterError = estimate(raster, rasterSampled, rasterDense);
  }
  const int samples = scene.Global.SamplesPerPixel;
  auto whitted = pilot(Method::RayTrace, samples, scene.Global.Seed, centres, &error);
  auto whittedSampled = whitted ? pilot(Method::RayTrace, samples, scene.Global.Seed, half, &error) : nullptr;
  auto whittedDense = whittedSampled
    ? pilot(Method::RayTrace, std::max(Supersamples, samples), scene.Global.Seed + 1, half, &error)
    : nullptr;
  if (!whittedDense)
  {
    this->ErrorMessage = error;
    return false;
  }
  choice.RayTraceError = estimate(whitted, whittedSampled, whittedDense);
  // One path's noise, and the paths a pixel that bring it within the budget.
  const double perPath = (halves / std::sqrt(2.0)) * std::sqrt(static_cast<double>(ReferenceSamples));
  const double needed = std::ceil(std::pow(perPath / scene.Global.ErrorBudget, 2.0));
  choice.PathSamples = static_cast<int>(std::clamp(needed, 16.0, 65536.0));
  chosen = scene;
  const double budget = scene.Global.ErrorBudget;
  if (choice.RasterError >= 0.0 && choice.RasterError <= budget)
  {
    chosen.Global.Method = Method::Raster;
  }
  else if (choice.RayTraceError <= budget)
  {
    chosen.Global.Method = Method::RayTrace;
  }
  else
  {
    chosen.Global.Method = Method::PathTrace;
    chosen.Global.SamplesPerPixel = choice.PathSamples;
  }
  choice.Choice = vtkShadeKitSceneName(chosen.Global.Method);
  this->Chosen = choice;
  return true;
}

//------------------------------------------------------------------------------
bool vtkShadeKitSceneRenderer::ChooseRendererFor(vtkShadeKitScene* scene)
{
  this->ErrorMessage.clear();
  this->Chosen = RendererChoice();
  vtkShadeKitSceneDescription chosen;
  return this->ChooseRenderer(scene->GetDescription(), chosen);
}

//------------------------------------------------------------------------------
bool vtkShadeKitSceneRenderer::SolveRadiosity(vtkShadeKitScene* scene, vtkRenderer* renderer)
{
  using vec3 = vtkShadeKitGLSL::vec3;
  const vtkShadeKitSceneDescription& description = scene->GetDescription();
  // The surfaces in world coordinates with their materials, as the ray tracers see them.
  vtkShadeKitRayScene traced;
  std::string error;
  if (!vtkShadeKitRayTracedView::Describe(renderer, 1, 1, traced, error))
  {
    this->ErrorMessage = description.FileName + ": " + error;
    return false;
  }
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  vtkNew<vtkCellArray> polygons;
  vtkNew<vtkDoubleArray> reflectance, emission;
  reflectance->SetName("Reflectance");
  reflectance->SetNumberOfComponents(3);
  emission->SetName("Emission");
  emission->SetNumberOfComponents(3);
  auto add = [&](const std::vector<vec3>& corners, const vec3& rho, const vec3& emitted)
  {
    const vtkIdType first = points->GetNumberOfPoints();
    for (const vec3& c : corners)
    {
      points->InsertNextPoint(c.x, c.y, c.z);
    }
    polygons->InsertNextCell(static_cast<vtkIdType>(corners.size()));
    for (size_t k = 0; k < corners.size(); ++k)
    {
      polygons->InsertCellPoint(first + static_cast<vtkIdType>(k));
    }
    const double r[3] = { rho.x, rho.y, rho.z }, e[3] = { emitted.x, emitted.y, emitted.z };
    reflectance->InsertNextTuple(r);
    emission->InsertNextTuple(e);
  };
  // A surface's patches reflect its diffuse colour (clamped to [0, 1]) and emit its emission.
  for (const auto& mesh : traced.Meshes)
  {
    const vec3 rho(std::clamp(mesh.Front.Diffuse.x, 0.0, 1.0), std::clamp(mesh.Front.Diffuse.y, 0.0, 1.0),
                   std::clamp(mesh.Front.Diffuse.z, 0.0, 1.0));
    for (size_t t = 0; t + 2 < mesh.Triangles.size(); t += 3)
    {
      std::vector<vec3> corners;
      for (int k = 0; k < 3; ++k)
      {
        const unsigned i = mesh.Triangles[t + k];
        corners.emplace_back(mesh.Points[3 * i], mesh.Points[3 * i + 1], mesh.Points[3 * i + 2]);
      }
      add(corners, rho, mesh.Front.Emission);
    }
  }
  // Area lights are emitting patches (a disc as a 32-gon of its area; a sphere as its 6 faces'
  // worth is not a patch: refused).
  for (size_t l = 0; l < traced.AreaLights.size(); ++l)
  {
    const auto& light = traced.AreaLights[l];
    using Shape = vtkShadeKitRayScene::AreaLight::Shape;
    std::vector<vec3> corners;
    if (light.Kind == Shape::Rectangle)
    {
      corners = { light.Centre - light.U - light.V, light.Centre + light.U - light.V, light.Centre + light.U + light.V,
                  light.Centre - light.U + light.V };
      // Counter-clockwise seen from the side it emits to.
      if (vtkShadeKitGLSL::dot(vtkShadeKitGLSL::cross(corners[1] - corners[0], corners[2] - corners[0]), light.Normal) <
          0.0)
      {
        std::reverse(corners.begin(), corners.end());
      }
    }
    else if (light.Kind == Shape::Disc)
    {
      vec3 t, b;
      vtkShadeKitRandom::Frame(light.Normal, t, b);
      const int n = 32;
      const double pi = vtkShadeKitRandom::Pi;
      const double r = light.Radius * std::sqrt(2.0 * pi / (n * std::sin(2.0 * pi / n))); // the disc's area
      for (int k = 0; k < n; ++k)
      {
        const double a = 2.0 * pi * k / n;
        corners.push_back(light.Centre + (t * std::cos(a) + b * std::sin(a)) * r);
      }
    }
    else
    {
      this->ErrorMessage = description.FileName + ": lights[" + std::to_string(l) +
        "]: a sphere light is not a patch the radiosity renderer can shoot from (use a rectangle or a disc)";
      return false;
    }
    add(corners, vec3(0.0), light.Radiance);
  }
  vtkNew<vtkPolyData> patches;
  patches->SetPoints(points);
  patches->SetPolys(polygons);
  patches->GetCellData()->AddArray(reflectance);
  patches->GetCellData()->AddArray(emission);

  const auto& settings = description.RadiositySolver;
  vtkNew<vtkShadeKitRadiosityFilter> solver;
  solver->SetInputData(patches);
  solver->SetLights(traced.Lights);
  if (settings.FormFactors == vtkShadeKitSceneDescription::FormFactorMethod::RayCasting)
  {
    solver->SetFormFactorMethodToRayCasting();
  }
  else
  {
    solver->SetFormFactorMethodToHemicube();
  }
  solver->SetHemicubeResolution(settings.HemicubeResolution);
  solver->SetRaysPerReceiver(settings.Rays);
  solver->SetPatchSize(settings.PatchSize);
  solver->SetSubdivisionThreshold(settings.Subdivision);
  solver->SetConvergence(settings.Convergence);
  solver->SetMaxIterations(settings.MaxIterations);
  // Progress on the terminal and the caller's abort flag (Ctrl-C), checked between shots, as the
  // tracers have them between tiles.
  struct Watch
  {
    const std::atomic<bool>* Abort;
    bool Print;
  } watch{ this->AbortFlag, this->Progress };
  vtkNew<vtkCallbackCommand> progress;
  progress->SetClientData(&watch);
  progress->SetCallback(
    [](vtkObject* caller, unsigned long, void* client, void* data)
    {
      const auto* w = static_cast<const Watch*>(client);
      if (w->Print)
      {
        ShowProgress("radiosity", *static_cast<double*>(data));
      }
      if (w->Abort && w->Abort->load())
      {
        static_cast<vtkAlgorithm*>(caller)->SetAbortExecute(1);
      }
    });
  solver->AddObserver(vtkCommand::ProgressEvent, progress);
  solver->Update();
  if (this->Progress)
  {
    ClearProgress();
  }
  vtkPolyData* solved = solver->GetOutput();
  if (!solver->GetErrorMessage().empty() || !solved || solved->GetNumberOfCells() == 0)
  {
    this->ErrorMessage = description.FileName + ": radiosity: " +
      (solver->GetErrorMessage().empty() ? std::string("nothing to solve") : solver->GetErrorMessage());
    return false;
  }
  const auto& stats = solver->GetStatistics();
  this->RadiositySummary = std::to_string(solved->GetNumberOfCells()) + " elements, " +
    std::to_string(stats.Iterations) + " shots, unshot share " + std::to_string(stats.UnshotShare);

  // Drawn as the lecture pairs them: the vertices' radiance, interpolated across each element
  // (Gouraud), unlit.
  // (VTK turns float colours into bytes without clamping: an emitter's radiance of 20 would wrap,
  // so the colours drawn are clamped to [0, 1], as any 8-bit display would show them.)
  auto output = vtkSmartPointer<vtkPolyData>::New();
  output->ShallowCopy(solved);
  vtkDataArray* radiance = solved->GetPointData()->GetArray("Radiosity");
  vtkNew<vtkFloatArray> shown;
  shown->SetName("RadiosityShown");
  shown->SetNumberOfComponents(3);
  shown->SetNumberOfTuples(radiance ? radiance->GetNumberOfTuples() : 0);
  for (vtkIdType i = 0; radiance && i < radiance->GetNumberOfTuples(); ++i)
  {
    for (int c = 0; c < 3; ++c)
    {
      shown->SetComponent(i, c, std::clamp(radiance->GetComponent(i, c), 0.0, 1.0));
    }
  }
  output->GetPointData()->AddArray(shown);
  vtkNew<vtkShadeKitPolyDataMapper> mapper;
  mapper->SetInputData(output);
  mapper->SetScalarModeToUsePointFieldData();
  mapper->SelectColorArray("RadiosityShown");
  mapper->SetColorModeToDirectScalars();
  mapper->ScalarVisibilityOn();
  mapper->SetShadingModelToConstant();
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  actor->GetProperty()->SetAmbient(0.0);
  actor->GetProperty()->SetDiffuse(1.0);
  actor->GetProperty()->SetInterpolationToGouraud();
  renderer->RemoveAllViewProps();
  renderer->AddActor(actor);
  return true;
}

//------------------------------------------------------------------------------
vtkShadeKitRayTracedView* vtkShadeKitSceneRenderer::GetTracer()
{
  return this->Tracer;
}

//------------------------------------------------------------------------------
long long vtkShadeKitSceneRenderer::CountNonFinite(vtkImageData* image)
{
  auto* samples = image ? vtkFloatArray::SafeDownCast(image->GetPointData()->GetScalars()) : nullptr;
  if (!samples)
  {
    return 0;
  }
  const float* p = samples->GetPointer(0);
  const vtkIdType count = samples->GetNumberOfValues();
  long long bad = 0;
  for (vtkIdType i = 0; i < count; ++i)
  {
    bad += std::isfinite(p[i]) ? 0 : 1;
  }
  return bad;
}

//------------------------------------------------------------------------------
bool vtkShadeKitSceneRenderer::CheckVolumes(vtkShadeKitScene* scene)
{
  // The k-th vtkVolume is the k-th volume object of the description (vtkShadeKitScene adds them
  // in order).
  const auto& description = scene->GetDescription();
  std::vector<size_t> objects;
  for (size_t i = 0; i < description.Objects.size(); ++i)
  {
    if (description.Objects[i].Kind == vtkShadeKitSceneDescription::ObjectKind::Volume)
    {
      objects.push_back(i);
    }
  }
  vtkVolumeCollection* volumes = this->Renderer->GetVolumes();
  vtkCollectionSimpleIterator it;
  volumes->InitTraversal(it);
  size_t k = 0;
  while (vtkVolume* volume = volumes->GetNextVolume(it))
  {
    auto* mapper = vtkShadeKitVolumeRayCastMapper::SafeDownCast(volume->GetMapper());
    if (mapper && !mapper->GetErrorMessage().empty())
    {
      const std::string which = k < objects.size()
        ? "objects[" + std::to_string(objects[k]) + "] (" + description.Objects[objects[k]].Name + ")"
        : std::string("a volume");
      this->ErrorMessage = description.FileName + ": " + which + ": " + mapper->GetErrorMessage();
      return false;
    }
    ++k;
  }
  return true;
}

//------------------------------------------------------------------------------
bool vtkShadeKitSceneRenderer::CheckFinite(vtkShadeKitScene* scene)
{
  const long long bad = CountNonFinite(this->Image);
  if (bad == 0)
  {
    return true;
  }
  // Which object: render each alone (the others hidden) until one shows NaN or Inf.
  const auto& description = scene->GetDescription();
  std::vector<vtkActor*> actors;
  vtkActorCollection* collection = this->Renderer->GetActors();
  collection->InitTraversal();
  while (vtkActor* actor = collection->GetNextActor())
  {
    actors.push_back(actor);
  }
  std::string culprit;
  for (size_t i = 0; i < actors.size() && culprit.empty(); ++i)
  {
    for (size_t j = 0; j < actors.size(); ++j)
    {
      actors[j]->SetVisibility(i == j);
    }
    if (this->RenderAgain() && CountNonFinite(this->Image) > 0)
    {
      culprit = "objects[" + std::to_string(i) + "]" +
        (i < description.Objects.size() ? " (" + description.Objects[i].Name + ")" : std::string());
    }
  }
  for (vtkActor* actor : actors)
  {
    actor->SetVisibility(true);
  }
  this->ErrorMessage = description.FileName + ": " + (culprit.empty() ? std::string("the scene") : culprit) +
    " renders " + std::to_string(bad) + " NaN or infinite colour samples: a number of the scene overflows " +
    "a float in the lighting arithmetic (make its colours, intensities or index of refraction smaller)";
  return false;
}

//------------------------------------------------------------------------------
bool vtkShadeKitSceneRenderer::RenderAgain()
{
  if (this->Tracer)
  {
    const bool ok = this->Tracer->Render();
    if (this->Progress)
    {
      ClearProgress();
    }
    if (!ok)
    {
      this->ErrorMessage = this->SceneFile + ": " + this->Tracer->GetErrorMessage();
      this->Image = nullptr;
      return false;
    }
    this->Image = this->Tracer->GetImage();
    return true;
  }
  if (!this->Window)
  {
    return false;
  }
  this->Window->Render();
  if (this->Sorted && !this->Sorted->GetLastError().empty())
  {
    // An exact image or none: missing layers are an error.
    this->ErrorMessage = this->SceneFile + ": transparency (exact): " + this->Sorted->GetLastError();
    return false;
  }
  if (this->Shadows && !this->Shadows->GetLastError().empty())
  {
    this->ErrorMessage = this->SceneFile + ": shadows: " + this->Shadows->GetLastError();
    return false;
  }
  return this->ReadBack();
}

//------------------------------------------------------------------------------
bool vtkShadeKitSceneRenderer::ReadBack()
{
  const int* size = this->Window->GetSize();
  const int width = size[0], height = size[1];
  vtkNew<vtkFloatArray> rgba;
  rgba->SetNumberOfComponents(4);
  bool read = false;
  vtkTextureObject* target = this->FloatTarget ? this->FloatTarget->GetColorTexture() : nullptr;
  auto* gl = vtkOpenGLRenderWindow::SafeDownCast(this->Window);
  if (target && gl && target->GetHandle() && static_cast<int>(target->GetWidth()) == width &&
      static_cast<int>(target->GetHeight()) == height)
  {
    rgba->SetNumberOfTuples(static_cast<vtkIdType>(width) * height);
    gl->MakeCurrent();
    vtkOpenGLState* state = gl->GetState();
    state->PushReadFramebufferBinding();
    vtkNew<vtkOpenGLFramebufferObject> reader;
    reader->SetContext(gl);
    reader->Bind(GL_READ_FRAMEBUFFER);
    reader->AddColorAttachment(0, target);
    reader->ActivateReadBuffer(0);
    state->vtkglPixelStorei(GL_PACK_ALIGNMENT, 1);
    while (glGetError() != GL_NO_ERROR)
    {
    }
    glReadPixels(0, 0, width, height, GL_RGBA, GL_FLOAT, rgba->GetPointer(0));
    read = glGetError() == GL_NO_ERROR;
    reader->RemoveColorAttachment(0);
    state->PopReadFramebufferBinding();
  }
  else
  {
    // Front buffer: the resolved (multisampled) image of the frame just rendered.
    read = this->Window->GetRGBAPixelData(0, 0, width - 1, height - 1, 1, rgba) != VTK_ERROR;
  }
  if (!read)
  {
    this->ErrorMessage = "could not read the rendered pixels back";
    return false;
  }
  rgba->SetName("RGBA");
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(width, height, 1);
  image->GetPointData()->SetScalars(rgba);
  this->Image = image;
  return true;
}

//------------------------------------------------------------------------------
vtkImageData* vtkShadeKitSceneRenderer::GetImage()
{
  return this->Image;
}

vtkRenderWindow* vtkShadeKitSceneRenderer::GetRenderWindow()
{
  return this->Window;
}

vtkRenderer* vtkShadeKitSceneRenderer::GetRenderer()
{
  return this->Renderer;
}

//------------------------------------------------------------------------------
void vtkShadeKitSceneRenderer::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Size: " << this->Size[0] << " x " << this->Size[1] << "\n";
}
