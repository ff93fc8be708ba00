// Frame time of each ShadeKit shading model against VTK's stock vtkOpenGLPolyDataMapper, on the
// same scene (a sphere, one directional light, Blinn specular), window (headless EGL, no MSAA)
// and machine; of flat shading lit per face, per vertex and per fragment, and per face and per
// vertex under a point light; of closed-surface culling against drawing every face (and against
// VTK's own back-face culling); of ShadeKit's specialised shaders against its all-features variant
// (the same image); and what keeping the light counts in the feature key costs and saves; and
// the first frame of a new window, with a context of its own and sharing another's programs. A frame is Render() and
// reading the pixels back (which waits for the driver). The contenders of a benchmark draw in turn in one window, frame
// for frame, and each is reported as its ratio to the first in the same rounds: see MeasureInTurn.
#include "vtkShadeKitClosedSurface.h"
#include "vtkShadeKitEGLRenderWindow.h"
#include "vtkShadeKitPolyDataMapper.h"

#include "vtkActor.h"
#include "vtkLight.h"
#include "vtkNew.h"
#include "vtkOpenGLPolyDataMapper.h"
#include "vtkPolyData.h"
#include "vtkPolyDataNormals.h"
#include "vtkProperty.h"
#include "vtkRenderer.h"
#include "vtkSmartPointer.h"
#include "vtkSphereSource.h"
#include "vtkUnsignedCharArray.h"
#include "vtkVector.h"

#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <limits>
#include <malloc.h>
#include <string>
#include <vector>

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

// What one contender draws: its mapper, with the actor's interpolation.
struct Contender
{
  std::string Name;
  vtkSmartPointer<vtkOpenGLPolyDataMapper> Mapper;
  int Interpolation;
  bool PropertyCulling = false; // vtkProperty's back-face culling on
};

double Median(std::vector<double> values)
{
  std::sort(values.begin(), values.end());
  return values[values.size() / 2];
}

// Draws a sphere of resolution r (2 r (r - 1) triangles) with each contender in turn, in one
// size x size window: each contender's actor alone visible for one frame (Render() and reading
// the pixels back, which waits for the driver), round after round, every actor turned 1 degree a
// round. The machine is shared and noisy: a slow spell slows every contender of its round alike,
// so each is reported as the median over the rounds of its frame time over the first
// contender's in the same round (<name>_ratio), beside its median frame time (<name>_ms) and its
// first frame (<name>_first_ms: shaders and buffers). The rounds fill about 3 s, at least 9.
void MeasureInTurn(benchmark::State& state, const std::vector<Contender>& contenders,
                   const std::vector<vtkSmartPointer<vtkLight>>& lights, int size, int resolution)
{
  vtkNew<vtkSphereSource> sphere;
  sphere->SetThetaResolution(resolution);
  sphere->SetPhiResolution(resolution);
  sphere->Update();
  vtkNew<vtkRenderer> renderer;
  renderer->AutomaticLightCreationOff();
  for (const auto& light : lights)
  {
    renderer->AddLight(light);
  }
  std::vector<vtkSmartPointer<vtkActor>> actors;
  for (const Contender& c : contenders)
  {
    // A copy each, as separate scenes would have (VTK shares the buffer objects of the same
    // arrays between mappers).
    vtkNew<vtkPolyData> mesh;
    mesh->DeepCopy(sphere->GetOutput());
    c.Mapper->SetInputData(mesh);
    auto actor = vtkSmartPointer<vtkActor>::New();
    actor->SetMapper(c.Mapper);
    actor->GetProperty()->SetSpecular(0.5);
    actor->GetProperty()->SetSpecularPower(30);
    actor->GetProperty()->SetInterpolation(c.Interpolation);
    actor->GetProperty()->SetBackfaceCulling(c.PropertyCulling);
    if (getenv("SK_CULL") && c.Name != "stock")
      actor->GetProperty()->BackfaceCullingOn();
    actor->SetVisibility(false);
    renderer->AddActor(actor);
    actors.push_back(actor);
  }
  vtkNew<vtkShadeKitEGLRenderWindow> window;
  window->SetMultiSamples(0);
  window->SetSize(size, size);
  window->AddRenderer(renderer);
  renderer->ResetCamera(sphere->GetOutput()->GetBounds());
  vtkNew<vtkUnsignedCharArray> pixels;
  const auto frame = [&](size_t c)
  {
    for (size_t i = 0; i < actors.size(); ++i)
    {
      actors[i]->SetVisibility(i == c);
    }
    const auto start = std::chrono::steady_clock::now();
    window->Render();
    window->GetPixelData(0, 0, size - 1, size - 1, 1, pixels, 0);
    benchmark::DoNotOptimize(pixels->GetPointer(0));
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  };
  std::vector<double> first(contenders.size());
  double round = 0.0;
  for (size_t c = 0; c < contenders.size(); ++c)
  {
    first[c] = frame(c);
    frame(c); // warm-up: whatever the first frame left for the second
    round += frame(c);
  }
  const int rounds = std::clamp(static_cast<int>(3000.0 / std::max(round, 1e-3)), 9, 200);
  std::vector<std::vector<double>> times(contenders.size()), ratios(contenders.size());
  for (auto _ : state)
  {
    const auto start = std::chrono::steady_clock::now();
    for (int r = 0; r < rounds; ++r)
    {
      for (auto& actor : actors)
      {
        actor->RotateY(1.0);
      }
      for (size_t c = 0; c < contenders.size(); ++c)
      {
        times[c].push_back(frame(c));
        ratios[c].push_back(times[c].back() / times[0].back());
      }
    }
    state.SetIterationTime(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  }
  for (size_t c = 0; c < contenders.size(); ++c)
  {
    const std::string& name = contenders[c].Name;
    state.counters[name + "_ms"] = Median(times[c]);
    state.counters[name + "_first_ms"] = first[c];
    if (c > 0)
    {
      state.counters[name + "_ratio"] = Median(ratios[c]);
    }
  }
  state.counters["rounds"] = rounds;
  state.counters["triangles"] = 2.0 * resolution * (resolution - 1);
}

vtkSmartPointer<vtkOpenGLPolyDataMapper> ShadeKitMapper(vtkShadeKitPolyDataMapper::Shading model, bool specialised)
{
  auto mapper = vtkSmartPointer<vtkShadeKitPolyDataMapper>::New();
  mapper->SetShadingModel(model);
  mapper->SetShaderSpecialization(specialised);
  return mapper;
}

const int Interpolations[] = { VTK_FLAT, VTK_FLAT, VTK_GOURAUD, VTK_PHONG }; // (of Models)

// Stock VTK (Phong interpolation: its per-fragment lighting) and each ShadeKit model, in turn;
// range(0): image size; range(1): sphere resolution.
void ShadingModels(benchmark::State& state)
{
  std::vector<Contender> contenders = { { "stock", vtkSmartPointer<vtkOpenGLPolyDataMapper>::New(), VTK_PHONG } };
  const char* names[] = { "constant", "flat", "gouraud", "phong" };
  for (int m = 0; m < 4; ++m)
  {
    contenders.push_back({ names[m], ShadeKitMapper(Models[m], true), Interpolations[m] });
  }
  MeasureInTurn(state, contenders, { Light(false) }, static_cast<int>(state.range(0)),
                static_cast<int>(state.range(1)));
}

void Matrix(benchmark::internal::Benchmark* b)
{
  for (int size : { 512, 2048 })
  {
    for (int resolution : { 32, 320, 1000 }) // 2e3, 2e5, 2e6 triangles
    {
      b->Args({ size, resolution });
    }
  }
  b->Unit(benchmark::kMillisecond)->UseManualTime()->Iterations(1);
}

// Flat shading's places (SetFlatLighting) against stock VTK and Gouraud, in turn: per face (a
// geometry shader), per vertex (the provoking-vertex copy of the mesh), and under a directional
// light per fragment (the face's normal from screen derivatives); the same image. Under a point
// light the face's colour depends on where it is lit, the copy lights it at its centroid, and per
// fragment is not its one colour. range(0): image size; range(1): sphere resolution.
void FlatPlaces(benchmark::State& state, bool pointLight)
{
  using Where = vtkShadeKitPolyDataMapper::FlatLighting;
  const auto flat = [](Where where)
  {
    auto mapper = vtkSmartPointer<vtkShadeKitPolyDataMapper>::New();
    mapper->SetShadingModel(vtkShadeKitPolyDataMapper::Shading::Flat);
    mapper->SetFlatLighting(where);
    return vtkSmartPointer<vtkOpenGLPolyDataMapper>(mapper);
  };
  std::vector<Contender> contenders = {
    { "stock", vtkSmartPointer<vtkOpenGLPolyDataMapper>::New(), VTK_PHONG },
    { "gouraud", ShadeKitMapper(Models[2], true), VTK_GOURAUD },
    { "per_face", flat(Where::PerFace), VTK_FLAT },
    { "per_vertex", flat(Where::PerVertex), VTK_FLAT },
  };
  if (!pointLight)
  {
    contenders.push_back({ "per_fragment", flat(Where::PerFragment), VTK_FLAT });
  }
  MeasureInTurn(state, contenders, { Light(pointLight) }, static_cast<int>(state.range(0)),
                static_cast<int>(state.range(1)));
}

void FlatLighting(benchmark::State& state)
{
  FlatPlaces(state, false);
}

void FlatPointLight(benchmark::State& state)
{
  FlatPlaces(state, true);
}

// Closed-surface culling: stock VTK drawing every face and with vtkProperty's back-face culling
// (what a user who knows the mesh is closed can ask of VTK), and ShadeKit's Phong drawing every
// face (SetClosedSurfaceCulling(false)) and leaving out the hidden ones (the default): the same
// images. classify_ms: judging the sphere closed (vtkShadeKitClosedSurface), once per mesh.
// range(0): image size; range(1): sphere resolution.
void ClosedSurfaceCulling(benchmark::State& state)
{
  auto allFaces = vtkSmartPointer<vtkShadeKitPolyDataMapper>::New();
  allFaces->SetShadingModel(vtkShadeKitPolyDataMapper::Shading::Phong);
  allFaces->SetClosedSurfaceCulling(false);
  const std::vector<Contender> contenders = {
    { "stock", vtkSmartPointer<vtkOpenGLPolyDataMapper>::New(), VTK_PHONG },
    { "stock_culled", vtkSmartPointer<vtkOpenGLPolyDataMapper>::New(), VTK_PHONG, true },
    { "phong_all_faces", allFaces, VTK_PHONG },
    { "phong", ShadeKitMapper(Models[3], true), VTK_PHONG },
  };
  const int resolution = static_cast<int>(state.range(1));
  MeasureInTurn(state, contenders, { Light(false) }, static_cast<int>(state.range(0)), resolution);
  vtkNew<vtkSphereSource> sphere;
  sphere->SetThetaResolution(resolution);
  sphere->SetPhiResolution(resolution);
  sphere->Update();
  std::vector<double> classify;
  for (int i = 0; i < 3; ++i)
  {
    const auto start = std::chrono::steady_clock::now();
    benchmark::DoNotOptimize(vtkShadeKitClosedSurface::Classify(sphere->GetOutput()));
    classify.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
  }
  state.counters["classify_ms"] = Median(classify);
}

// Each model's all-features variant, then its specialised shaders, in turn; range(0): 2 flat, 3
// Gouraud, 4 Phong; range(1): image size; range(2): sphere resolution. A directional and a
// point light with Blinn specular: the all-features variant adds attenuation, the spot cone,
// emission and the ambient terms.
void Specialisation(benchmark::State& state)
{
  const int model = static_cast<int>(state.range(0)) - 1;
  const std::vector<Contender> contenders = {
    { "general", ShadeKitMapper(Models[model], false), Interpolations[model] },
    { "specialised", ShadeKitMapper(Models[model], true), Interpolations[model] },
  };
  MeasureInTurn(state, contenders, { Light(false), Light(true) }, static_cast<int>(state.range(1)),
                static_cast<int>(state.range(2)));
}

void SpecialisationMatrix(benchmark::internal::Benchmark* b)
{
  for (int size : { 512, 2048 })
  {
    for (int resolution : { 32, 1000 }) // 2e3 (fill-bound), 2e6 triangles (vertex-bound)
    {
      for (int model = 2; model <= 4; ++model)
      {
        b->Args({ model, size, resolution });
      }
    }
  }
  b->Unit(benchmark::kMillisecond)->UseManualTime()->Iterations(1);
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
  MeasureInTurn(state, { { "phong", ShadeKitMapper(vtkShadeKitPolyDataMapper::Shading::Phong, true), VTK_PHONG } },
                lights, 512, 32);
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
  b->Unit(benchmark::kMillisecond)->UseManualTime()->Iterations(1);
}
// The first frame of a new window (256x256) drawing a Phong sphere (2e3 triangles) that another
// window of the process drew before: "own", a context of its own, compiles the programs again
// (from ShadeKit's variant, already built; Mesa's shader cache on disk makes the compile cheaper);
// "shared", SetSharedRenderWindow() to the first window, compiles nothing. Each round makes one
// window of each, in turn; medians of the rounds, the frame including the context's creation.
void NewWindow(benchmark::State& state)
{
  vtkNew<vtkSphereSource> sphere;
  sphere->SetThetaResolution(32);
  sphere->SetPhiResolution(32);
  sphere->Update();
  auto light = Light(false);
  const int size = 256;
  // A window drawing the sphere, its first frame drawn (and read back when `readBack`).
  const auto drawn = [&](vtkRenderWindow* share, bool readBack)
  {
    auto window = vtkSmartPointer<vtkShadeKitEGLRenderWindow>::New();
    window->SetMultiSamples(0);
    window->SetSize(size, size);
    window->SetSharedRenderWindow(share);
    vtkNew<vtkRenderer> renderer;
    renderer->AutomaticLightCreationOff();
    renderer->AddLight(light);
    auto mapper = ShadeKitMapper(vtkShadeKitPolyDataMapper::Shading::Phong, true);
    mapper->SetInputData(sphere->GetOutput());
    vtkNew<vtkActor> actor;
    actor->SetMapper(mapper);
    actor->GetProperty()->SetSpecular(0.5);
    actor->GetProperty()->SetInterpolationToPhong();
    renderer->AddActor(actor);
    window->AddRenderer(renderer);
    renderer->ResetCamera(sphere->GetOutput()->GetBounds());
    window->Render();
    if (readBack)
    {
      vtkNew<vtkUnsignedCharArray> pixels;
      window->GetPixelData(0, 0, size - 1, size - 1, 1, pixels, 0);
      benchmark::DoNotOptimize(pixels->GetPointer(0));
    }
    return window;
  };
  const auto firstFrame = [&](vtkRenderWindow* share)
  {
    const auto start = std::chrono::steady_clock::now();
    const auto window = drawn(share, true);
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  }; // (the window goes after the clock stops)
  // The window the others share with, kept for the whole run (its first frame builds the variant).
  const auto first = drawn(nullptr, false);
  std::vector<double> own, shared, ratios;
  for (auto _ : state)
  {
    const auto start = std::chrono::steady_clock::now();
    for (int round = 0; round < 15; ++round)
    {
      own.push_back(firstFrame(nullptr));
      shared.push_back(firstFrame(first));
      ratios.push_back(shared.back() / own.back());
    }
    state.SetIterationTime(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  }
  state.counters["own_first_ms"] = Median(own);
  state.counters["shared_first_ms"] = Median(shared);
  state.counters["shared_ratio"] = Median(ratios);
}
} // namespace

BENCHMARK(ShadingModels)->Apply(Matrix);
BENCHMARK(FlatLighting)->Apply(Matrix);
BENCHMARK(FlatPointLight)->Apply(Matrix);
BENCHMARK(ClosedSurfaceCulling)->Apply(Matrix);
BENCHMARK(Specialisation)->Apply(SpecialisationMatrix);
BENCHMARK(LightCount)->Apply(LightCountMatrix);
BENCHMARK(NewWindow)->Unit(benchmark::kMillisecond)->UseManualTime()->Iterations(1);
int main(int argc, char** argv)
{
  // Every large allocation from the heap, kept once freed. By default glibc maps each one afresh
  // and unmaps it when freed; llvmpipe allocates per draw, sized by the draw, so contenders
  // drawing in turn made it fault in and zero fresh pages every frame (20% of the time in the
  // kernel): two identical stock mappers among the five measured 53 and 110 ms a frame, against
  // 31 alone. With this, 31.0 and 30.5.
  mallopt(M_MMAP_MAX, 0);
  mallopt(M_TRIM_THRESHOLD, std::numeric_limits<int>::max());
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv))
  {
    return 1;
  }
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
