// shadekit bench: the speed/accuracy study. Every method renders every scene of a matrix; its
// frame time is measured in the same run, its error against the lighting core evaluated per
// pixel on the exact (analytic) surface; results.csv, results.md and one plot per scene.
#include "shadekitArguments.h"

#include "vtkMeshFileReader.h"
#include "vtkOpenImageIOWriter.h"
#include "vtkShadeKitLightingEquation.h"
#include "vtkShadeKitLoopSubdivision.h"
#include "vtkShadeKitOutputFile.h"
#include "vtkShadeKitPolyDataNormals.h"
#include "vtkShadeKitSceneParser.h"
#include "vtkShadeKitTriangleRasterizer.h"
#include "vtkShadeKitVTKAdapter.h"
#include "vtkShadingPolyDataMapper.h"

#include "vtkActor.h"
#include "vtkAxis.h"
#include "vtkCamera.h"
#include "vtkChartLegend.h"
#include "vtkChartXY.h"
#include "vtkContextActor.h"
#include "vtkContextScene.h"
#include "vtkDataArray.h"
#include "vtkFloatArray.h"
#include "vtkLight.h"
#include "vtkMatrix4x4.h"
#include "vtkNew.h"
#include "vtkOpenGLPolyDataMapper.h"
#include "vtkParametricFunctionSource.h"
#include "vtkParametricTorus.h"
#include "vtkPen.h"
#include "vtkPlot.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkProperty.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkSmartPointer.h"
#include "vtkSphereSource.h"
#include "vtkTable.h"
#include "vtkTransform.h"
#include "vtkTransformPolyDataFilter.h"
#include "vtkWindowToImageFilter.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <map>
#include <memory>
#include <sstream>

namespace
{
using vtkShadeKitGLSL::vec3;
using Shading = vtkShadingPolyDataMapper::Shading;
using Reflection = vtkShadingPolyDataMapper::Reflection;

const char* const About = R"(Renders a matrix of scenes (spheres and tori at several tessellations, shininess, 1 to 16
lights of every type, image sizes, multisampling) with every method (constant, flat, Gouraud,
Phong shading, each reflection model; VTK's stock mapper as the baseline; ShadeKit's automatic
choice), and measures each: median, minimum and maximum frame time over warm frames (pixels
read back, so the GPU has finished), shader build time, GPU buffer bytes, and the error against
the lighting core evaluated per pixel on the exact surface (RMSE, maximum, at the brightest
highlight). Writes DIR/results.csv, DIR/results.md and DIR/plots/<scene>.png (error against time,
the Pareto front drawn), then prints how the automatic choice did as its last two lines.)";

struct Options
{
  bool Quick = false;
  std::string Out = "out/bench";
  double Budget = 0.01;
  std::string Only; // --scenes
};

const double Eye = 5.0; // the camera sits at (0, 0, Eye), looking down -z, parallel projection

struct SceneSpec
{
  std::string Shape; // "sphere" | "torus"
  int Resolution;
  double Shininess;
  int Lights;
  Reflection Model;
  int Size;
  int Samples;
  std::string Name() const
  {
    static const char* const reflections[] = { "lambert", "phong", "blinn", "cook-torrance" };
    std::ostringstream out;
    out << this->Shape << this->Resolution << "_n" << this->Shininess << "_l" << this->Lights << "_"
        << reflections[static_cast<int>(this->Model)] << "_" << this->Size
        << (this->Samples ? "_msaa" + std::to_string(this->Samples) : "");
    return out.str();
  }
  double Scale() const { return this->Shape == "torus" ? 1.5 : 1.1; }               // half the view's height
  bool IsMesh() const { return this->Shape != "sphere" && this->Shape != "torus"; } // Resolution: Loop levels
};

struct Row
{
  std::string Scene, Method;
  vtkIdType Triangles = 0;
  int Width = 0, Height = 0, Samples = 0;
  double Median = 0, Min = 0, Max = 0, Build = 0;
  double GpuBytes = 0;
  double Rmse = 0, MaxError = 0, HighlightError = 0;
  double Baseline = 0; // the stock mapper's median on the same scene
  std::string Chose;   // for "auto": the model it picked
};

// A real mesh (libcgal-demo's), centred, scaled to a bounding radius of 1, Loop-subdivided
// `levels` times, with ShadeKit's normals (split at 40 degrees: sharp edges stay sharp).
vtkSmartPointer<vtkPolyData> RealMesh(const std::string& name, int levels)
{
  static std::map<std::pair<std::string, int>, vtkSmartPointer<vtkPolyData>> cache;
  auto& cached = cache[{ name, levels }];
  if (cached)
  {
    return cached;
  }
  vtkNew<vtkMeshFileReader> reader;
  reader->SetFileName(vtkShadeKitSceneParser::ExternalDataDirectory() + "/cgal/" + name + ".off");
  if (!reader->Read()) // the build extracted these meshes: a missing one is an empty mesh
  {
    cached = vtkSmartPointer<vtkPolyData>::New();
    return cached;
  }
  double bounds[6];
  reader->GetOutput()->GetBounds(bounds);
  const double radius = 0.5 *
    std::sqrt(std::pow(bounds[1] - bounds[0], 2) + std::pow(bounds[3] - bounds[2], 2) +
              std::pow(bounds[5] - bounds[4], 2));
  vtkNew<vtkTransform> fit;
  fit->RotateX(-60);
  fit->RotateY(30);
  fit->Scale(1 / radius, 1 / radius, 1 / radius);
  fit->Translate(-(bounds[0] + bounds[1]) / 2, -(bounds[2] + bounds[3]) / 2, -(bounds[4] + bounds[5]) / 2);
  vtkNew<vtkTransformPolyDataFilter> place;
  place->SetInputData(reader->GetOutput());
  place->SetTransform(fit);
  vtkNew<vtkShadeKitLoopSubdivision> loop;
  loop->SetInputConnection(place->GetOutputPort());
  loop->SetNumberOfSubdivisions(levels);
  vtkNew<vtkShadeKitPolyDataNormals> normals;
  normals->SetInputConnection(loop->GetOutputPort());
  normals->SetFeatureAngle(40);
  normals->Update();
  cached = vtkSmartPointer<vtkPolyData>::New();
  cached->ShallowCopy(normals->GetOutput());
  return cached;
}

vtkSmartPointer<vtkPolyData> Geometry(const SceneSpec& s)
{
  if (s.IsMesh())
  {
    return RealMesh(s.Shape, s.Resolution);
  }
  auto mesh = vtkSmartPointer<vtkPolyData>::New();
  if (s.Shape == "sphere")
  {
    vtkNew<vtkSphereSource> sphere;
    sphere->SetRadius(1.0);
    sphere->SetThetaResolution(s.Resolution);
    sphere->SetPhiResolution(s.Resolution / 2 + 1);
    sphere->Update();
    mesh->ShallowCopy(sphere->GetOutput());
  }
  else
  {
    vtkNew<vtkParametricTorus> torus;
    torus->SetRingRadius(1.0);
    torus->SetCrossSectionRadius(0.4);
    vtkNew<vtkParametricFunctionSource> source;
    source->SetParametricFunction(torus);
    source->SetUResolution(s.Resolution);
    source->SetVResolution(s.Resolution / 2);
    source->Update();
    mesh->ShallowCopy(source->GetOutput());
  }
  return mesh;
}

// The exact surface seen from +z at (x, y): point and normal (world), false where none.
bool ExactSurface(const std::string& shape, double x, double y, vec3& point, vec3& normal)
{
  if (shape == "sphere")
  {
    const double r2 = x * x + y * y;
    if (r2 >= 1.0)
    {
      return false;
    }
    normal = vec3(x, y, std::sqrt(1 - r2));
    point = normal;
    return true;
  }
  const double rho = std::sqrt(x * x + y * y), d = rho - 1.0;
  if (std::fabs(d) >= 0.4 || rho == 0.0)
  {
    return false;
  }
  point = vec3(x, y, std::sqrt(0.16 - d * d));
  normal = normalize(point - vec3(x / rho, y / rho, 0.0));
  return true;
}

void AddLights(vtkRenderer* renderer, int count)
{
  renderer->AutomaticLightCreationOff();
  for (int i = 0; i < count; ++i)
  {
    vtkNew<vtkLight> light;
    light->SetLightTypeToSceneLight();
    const double angle = i * 2.399963; // golden angle: lights spread around
    const double scale = 1.0 / std::sqrt(static_cast<double>(count));
    light->SetDiffuseColor(0.9 * scale, 0.85 * scale, 0.8 * scale);
    light->SetSpecularColor(scale, scale, scale);
    light->SetFocalPoint(0, 0, 0);
    if (i % 3 == 0)
    {
      light->PositionalOff();
      light->SetPosition(-1 + 0.3 * std::cos(angle), 1 + 0.3 * std::sin(angle), 1.5);
    }
    else
    {
      light->PositionalOn();
      light->SetPosition(2 * std::cos(angle), 2 * std::sin(angle), 2.5);
      light->SetAttenuationValues(1, 0.05, 0.02);
      light->SetConeAngle(i % 3 == 2 ? 35 : 180);
      light->SetExponent(i % 3 == 2 ? 4 : 0);
    }
    renderer->AddLight(light);
  }
}

void SetMaterial(vtkProperty* p, double shininess)
{
  p->SetAmbient(1.0);
  p->SetAmbientColor(0.1, 0.1, 0.15);
  p->SetDiffuse(1.0);
  p->SetDiffuseColor(0.7, 0.45, 0.25);
  p->SetSpecular(0.5);
  p->SetSpecularColor(1, 1, 1);
  p->SetSpecularPower(std::min(shininess, 128.0)); // vtkProperty's clamp; ShadeKit's mapper is told
}

// What of the material vtkProperty does not hold: the reflection model and Cook-Torrance's
// parameters (Schlick's Fresnel for glass, roughness 0.3), for the renders and the reference alike.
vtkShadeKitMaterial PhysicalMaterial(const SceneSpec& spec)
{
  vtkShadeKitMaterial m;
  m.Model = spec.Model;
  m.FresnelModel = vtkShadeKitMaterial::Fresnel::Schlick;
  m.IndexOfRefraction = 1.5;
  m.Roughness = 0.3;
  m.Metallic = 0.0;
  return m;
}

// Renders `spec` with `method` and measures it; `reference` is the exact image (RGB per pixel,
// negative where the exact surface does not cover the pixel).
Row Measure(const SceneSpec& spec, const std::string& method, vtkPolyData* mesh, double budget,
            const std::vector<vec3>& reference, int frames)
{
  vtkNew<vtkRenderer> renderer;
  renderer->SetBackground(0, 0, 0);
  AddLights(renderer, spec.Lights);
  vtkNew<vtkActor> actor;
  SetMaterial(actor->GetProperty(), spec.Shininess);
  vtkSmartPointer<vtkOpenGLPolyDataMapper> mapper;
  Row row;
  if (method == "stock")
  {
    mapper = vtkSmartPointer<vtkOpenGLPolyDataMapper>::New();
    actor->GetProperty()->SetInterpolationToPhong();
  }
  else
  {
    auto shading = vtkSmartPointer<vtkShadingPolyDataMapper>::New();
    shading->SetShininess(spec.Shininess);
    const vtkShadeKitMaterial physical = PhysicalMaterial(spec);
    shading->SetReflection(physical.Model);
    shading->SetPhysicalMaterial(physical.FresnelModel, physical.IndexOfRefraction, physical.Roughness,
                                 physical.Metallic);
    vtkShadeKitLightingModel model; // OpenGL's, one-sided
    shading->SetLightingModel(model);
    if (method == "auto")
    {
      shading->SetShadingModelToAuto();
      shading->SetErrorBudget(budget);
    }
    else
    {
      shading->SetShadingModel(method == "constant"    ? Shading::Constant
                                 : method == "flat"    ? Shading::Flat
                                 : method == "gouraud" ? Shading::Gouraud
                                                       : Shading::Phong);
    }
    mapper = shading;
  }
  mapper->SetInputData(mesh);
  actor->SetMapper(mapper);
  renderer->AddActor(actor);
  vtkCamera* camera = renderer->GetActiveCamera();
  camera->SetPosition(0, 0, Eye);
  camera->SetFocalPoint(0, 0, 0);
  camera->SetViewUp(0, 1, 0);
  camera->ParallelProjectionOn();
  camera->SetParallelScale(spec.Scale());
  camera->SetClippingRange(1, 10);
  vtkNew<vtkRenderWindow> window; // the headless EGL window, through ShadeKit's factory
  window->SetSize(spec.Size, spec.Size);
  window->SetMultiSamples(spec.Samples);
  window->AddRenderer(renderer);
  vtkNew<vtkFloatArray> pixels;
  pixels->SetNumberOfComponents(4);
  const auto frame = [&]()
  {
    const auto start = std::chrono::steady_clock::now();
    window->Render();
    window->GetRGBAPixelData(0, 0, spec.Size - 1, spec.Size - 1, 0, pixels); // waits for the GPU
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  };
  row.Build = frame(); // the first frame builds the shaders and buffers
  std::vector<double> times;
  for (int i = 0; i < frames; ++i)
  {
    times.push_back(frame());
  }
  std::sort(times.begin(), times.end());
  row.Median = times[times.size() / 2];
  row.Min = times.front();
  row.Max = times.back();
  row.Scene = spec.Name();
  row.Method = method;
  row.Triangles = mesh->GetNumberOfPolys();
  row.Width = row.Height = spec.Size;
  row.Samples = spec.Samples;
  // Positions and normals as floats, three indices per triangle.
  row.GpuBytes = static_cast<double>(mesh->GetNumberOfPoints()) * 24 + static_cast<double>(row.Triangles) * 12;
  if (auto* shading = vtkShadingPolyDataMapper::SafeDownCast(mapper))
  {
    static const char* const names[] = { "constant", "flat", "gouraud", "phong" };
    row.Chose = method == "auto" ? names[static_cast<int>(shading->GetAutoChoice())] : "";
  }
  // Errors over the pixels that the exact surface or the rendering covers.
  double sum = 0, brightest = -1;
  long count = 0;
  for (int k = 0; k < spec.Size * spec.Size; ++k)
  {
    const vec3& exact = reference[k];
    if (exact.x < -1.5)
    {
      continue; // on an edge of the reference mesh: left out
    }
    const bool exactCovers = exact.x >= 0;
    const vec3 got(pixels->GetComponent(k, 0), pixels->GetComponent(k, 1), pixels->GetComponent(k, 2));
    const bool rendered = got.x + got.y + got.z > 0;
    if (!exactCovers && !rendered)
    {
      continue;
    }
    const vec3 want = exactCovers ? exact : vec3(0.0);
    for (int c = 0; c < 3; ++c)
    {
      const double e = std::fabs(got[c] - want[c]);
      sum += e * e;
      row.MaxError = std::max(row.MaxError, e);
    }
    ++count;
    if (exactCovers && want.x + want.y + want.z > brightest)
    {
      brightest = want.x + want.y + want.z;
      row.HighlightError =
        std::max({ std::fabs(got.x - want.x), std::fabs(got.y - want.y), std::fabs(got.z - want.z) });
    }
  }
  row.Rmse = count > 0 ? std::sqrt(sum / (3.0 * count)) : 0.0;
  return row;
}

// The exact image of a scene: the lighting core at each pixel's point of the exact surface.
std::vector<vec3> Reference(const SceneSpec& spec)
{
  vtkNew<vtkRenderer> renderer;
  AddLights(renderer, spec.Lights);
  vtkCamera* camera = renderer->GetActiveCamera();
  camera->SetPosition(0, 0, Eye);
  camera->SetFocalPoint(0, 0, 0);
  camera->SetViewUp(0, 1, 0);
  vtkNew<vtkProperty> property;
  SetMaterial(property, spec.Shininess);
  const auto lights = vtkShadeKitVTKAdapter::LightsOf(renderer); // in eye coordinates
  const auto material = vtkShadeKitVTKAdapter::MaterialOf(property, PhysicalMaterial(spec), spec.Shininess);
  const vtkShadeKitLightingModel model;
  vtkShadeKitLightingEquation::Viewer viewer;
  viewer.Position = vec3(0.0);
  std::vector<vec3> image(static_cast<size_t>(spec.Size) * spec.Size, vec3(-1.0));
  const double scale = spec.Scale();
  if (spec.IsMesh())
  {
    // No analytic surface: the finest tessellation (three Loop levels), its normals
    // interpolated at the exact point of each pixel.
    camera->ParallelProjectionOn();
    camera->SetParallelScale(scale);
    camera->SetClippingRange(1, 10);
    vtkPolyData* finest = RealMesh(spec.Shape, 3);
    const auto hits = vtkShadeKitTriangleRasterizer::Rasterize(
      finest, camera->GetCompositeProjectionTransformMatrix(1.0, -1.0, 1.0), spec.Size, spec.Size);
    vtkDataArray* normals = finest->GetPointData()->GetNormals();
    for (size_t k = 0; k < hits.size(); ++k)
    {
      const auto& hit = hits[k];
      if (hit.Ambiguous)
      {
        image[k] = vec3(-2.0);
        continue;
      }
      if (hit.Cell < 0)
      {
        continue;
      }
      vec3 point(0.0), normal(0.0);
      for (int v = 0; v < 3; ++v)
      {
        double p[3], n[3];
        finest->GetPoint(hit.Points[v], p);
        normals->GetTuple(hit.Points[v], n);
        point = point + vec3(p[0], p[1], p[2]) * hit.Perspective[v];
        normal = normal + vec3(n[0], n[1], n[2]) * hit.Perspective[v];
      }
      image[k] = vtkShadeKitLightingEquation::Clamp(
        vtkShadeKitLightingEquation::Colour(model, lights, material, point - vec3(0, 0, Eye), normal, viewer));
    }
    return image;
  }
  for (int j = 0; j < spec.Size; ++j)
  {
    for (int i = 0; i < spec.Size; ++i)
    {
      const double x = ((i + 0.5) / spec.Size * 2 - 1) * scale, y = ((j + 0.5) / spec.Size * 2 - 1) * scale;
      vec3 point, normal;
      if (ExactSurface(spec.Shape, x, y, point, normal))
      {
        image[static_cast<size_t>(j) * spec.Size + i] = vtkShadeKitLightingEquation::Clamp(
          vtkShadeKitLightingEquation::Colour(model, lights, material, point - vec3(0, 0, Eye), normal, viewer));
      }
    }
  }
  return image;
}

bool MakeFolder(const std::string& folder, std::string& error)
{
  std::error_code code;
  std::filesystem::create_directories(folder, code);
  if (code)
  {
    error = folder + ": cannot create the folder: " + code.message();
    return false;
  }
  return true;
}

// Error against time for one scene's methods, the Pareto front drawn through the best ones.
bool Plot(const std::vector<Row>& rows, const std::string& file)
{
  // A context actor in an ordinary renderer (a vtkContextView would add an X interactor).
  vtkNew<vtkRenderWindow> window;
  window->SetSize(640, 420);
  window->SetMultiSamples(0);
  vtkNew<vtkRenderer> renderer;
  renderer->SetBackground(1, 1, 1);
  window->AddRenderer(renderer);
  vtkNew<vtkContextActor> actor;
  vtkNew<vtkContextScene> scene;
  actor->SetScene(scene);
  scene->SetRenderer(renderer);
  renderer->AddActor(actor);
  vtkNew<vtkChartXY> chart;
  scene->AddItem(chart);
  chart->SetShowLegend(true);
  chart->SetTitle(rows.front().Scene);
  chart->GetAxis(vtkAxis::BOTTOM)->SetTitle("ms per frame (median)");
  chart->GetAxis(vtkAxis::LEFT)->SetTitle("RMSE against the reference (log)");
  // A log scale shows Gouraud against Phong next to constant's errors ten times larger.
  const bool positive = std::all_of(rows.begin(), rows.end(), [](const Row& r) { return r.Rmse > 0; });
  chart->GetAxis(vtkAxis::LEFT)->SetLogScale(positive);
  const unsigned char colours[][3] = { { 228, 26, 28 },  { 55, 126, 184 }, { 77, 175, 74 },
                                       { 152, 78, 163 }, { 255, 127, 0 },  { 120, 120, 120 } };
  int colour = 0;
  std::vector<const Row*> sorted;
  for (const Row& r : rows)
  {
    vtkNew<vtkTable> table;
    vtkNew<vtkFloatArray> x, y;
    x->SetName("ms");
    y->SetName(r.Method == "auto" ? ("auto (" + r.Chose + ")").c_str() : r.Method.c_str());
    x->InsertNextValue(static_cast<float>(r.Median));
    y->InsertNextValue(static_cast<float>(r.Rmse));
    table->AddColumn(x);
    table->AddColumn(y);
    vtkPlot* points = chart->AddPlot(vtkChart::POINTS);
    points->SetInputData(table, 0, 1);
    const auto* c = colours[colour++ % 6];
    points->SetColor(c[0], c[1], c[2], 255);
    points->SetWidth(4.0);
    sorted.push_back(&r);
  }
  // The Pareto front: the methods no other one beats on both time and error.
  std::sort(sorted.begin(), sorted.end(), [](const Row* a, const Row* b) { return a->Median < b->Median; });
  vtkNew<vtkTable> front;
  vtkNew<vtkFloatArray> fx, fy;
  fx->SetName("ms");
  fy->SetName("Pareto front");
  double best = 1e300;
  for (const Row* r : sorted)
  {
    if (r->Rmse < best)
    {
      best = r->Rmse;
      fx->InsertNextValue(static_cast<float>(r->Median));
      fy->InsertNextValue(static_cast<float>(r->Rmse));
    }
  }
  front->AddColumn(fx);
  front->AddColumn(fy);
  if (fx->GetNumberOfTuples() > 1) // (one method can be both the fastest and the most exact)
  {
    vtkPlot* line = chart->AddPlot(vtkChart::LINE);
    line->SetInputData(front, 0, 1);
    line->SetColor(0, 0, 0, 255);
    line->SetWidth(1.5);
  }
  window->Render();
  vtkNew<vtkWindowToImageFilter> grab;
  grab->SetInput(window);
  grab->ReadFrontBufferOff();
  grab->Update();
  vtkNew<vtkOpenImageIOWriter> writer;
  writer->SetInputData(grab->GetOutput());
  writer->SetFileName(file);
  return writer->Write();
}

int Run(const CLI::App& command, const Options& o)
{
  using namespace shadekit;
  const std::vector<std::string> unexpected = command.remaining();
  if (!unexpected.empty())
  {
    return Fail("bench", UnknownOption("bench", unexpected.front()));
  }
  const bool quick = o.Quick;
  const std::string& out = o.Out;
  const double budget = o.Budget;
  const std::string& only = o.Only;
  // The matrix. --quick: what runs in about a minute here.
  std::vector<SceneSpec> scenes;
  const std::vector<std::string> shapes = { "sphere", "torus" };
  const std::vector<int> resolutions = quick ? std::vector<int>{ 16, 64 } : std::vector<int>{ 12, 48, 192 };
  const std::vector<double> shininess =
    quick ? std::vector<double>{ 10, 200 } : std::vector<double>{ 1, 10, 100, 1000 };
  const std::vector<int> lightCounts = quick ? std::vector<int>{ 1, 4 } : std::vector<int>{ 1, 4, 16 };
  const std::vector<Reflection> reflections = quick
    ? std::vector<Reflection>{ Reflection::Blinn }
    : std::vector<Reflection>{ Reflection::Blinn, Reflection::Phong, Reflection::CookTorrance };
  const std::vector<int> sizes = { quick ? 256 : 512 };
  for (const auto& shape : shapes)
    for (int r : resolutions)
      for (double n : shininess)
        for (int l : lightCounts)
          for (Reflection m : reflections)
            for (int size : sizes)
              scenes.push_back({ shape, r, n, l, m, size, 0 });
  if (!quick)
  {
    // The real meshes, as given and Loop-subdivided once and twice.
    for (const char* mesh : { "fandisk", "elephant" })
      for (int level : { 0, 1, 2 })
        for (double n : { 10.0, 200.0 })
          scenes.push_back({ mesh, level, n, 4, Reflection::Blinn, 512, 0 });
    // 2048x2048 for a few, and multisampling: silhouettes are part of the error.
    for (int r : { 48, 192 })
    {
      scenes.push_back({ "sphere", r, 100, 4, Reflection::Blinn, 2048, 0 });
      scenes.push_back({ "torus", r, 100, 4, Reflection::Blinn, 2048, 0 });
    }
    for (int samples : { 4, 8 })
    {
      scenes.push_back({ "sphere", 48, 100, 4, Reflection::Blinn, 512, samples });
      scenes.push_back({ "sphere", 192, 100, 4, Reflection::Blinn, 512, samples });
    }
  }
  if (!only.empty())
  {
    scenes.erase(std::remove_if(scenes.begin(), scenes.end(),
                                [&](const SceneSpec& spec) { return spec.Name().find(only) == std::string::npos; }),
                 scenes.end());
    if (scenes.empty())
    {
      return Fail("bench", "--scenes '" + only + "': no scene's name contains it");
    }
  }
  // Folders only now that every argument is known to be good: a refused run leaves nothing.
  std::string error;
  if (!MakeFolder(out + "/plots", error))
  {
    return Fail("bench", error);
  }
  const std::vector<std::string> methods = { "stock", "constant", "flat", "gouraud", "phong", "auto" };
  const int frames = quick ? 5 : 9;
  std::ostringstream csv;
  csv << "scene,method,chose,triangles,width,height,samples,ms_median,ms_min,ms_max,build_ms,gpu_bytes,rmse,max_error,"
         "highlight_error,baseline\n";
  std::ostringstream md;
  md << "# shadekit bench" << (quick ? " --quick" : "") << "\n\nFrame times in ms (median of " << frames
     << " warm frames), errors against the lighting core on the exact surface (colours in [0, 1]); baseline: VTK's "
        "stock "
        "mapper on the same scene. Automatic choice within an RMSE of "
     << budget
     << ".\n\n| scene | method | triangles | ms | x stock | build ms | RMSE | max | highlight "
        "|\n|---|---|---|---|---|---|---|---|---|\n";
  int met = 0, judged = 0;
  std::vector<double> ratios;
  for (const SceneSpec& spec : scenes)
  {
    const auto mesh = Geometry(spec);
    const auto reference = Reference(spec);
    std::vector<Row> rows;
    for (const std::string& method : methods)
    {
      rows.push_back(Measure(spec, method, mesh, budget, reference, frames));
    }
    for (Row& r : rows)
    {
      r.Baseline = rows.front().Median;
      csv << r.Scene << "," << r.Method << "," << r.Chose << "," << r.Triangles << "," << r.Width << "," << r.Height
          << "," << r.Samples << "," << r.Median << "," << r.Min << "," << r.Max << "," << r.Build << "," << r.GpuBytes
          << "," << r.Rmse << "," << r.MaxError << "," << r.HighlightError << "," << r.Baseline << "\n";
      md << "| " << r.Scene << " | " << r.Method << (r.Chose.empty() ? "" : " (" + r.Chose + ")") << " | "
         << r.Triangles << " | " << std::fixed << std::setprecision(2) << r.Median << " | " << r.Median / r.Baseline
         << " | " << r.Build << " | " << std::setprecision(4) << r.Rmse << " | " << r.MaxError << " | "
         << r.HighlightError << " |\n"
         << std::defaultfloat;
    }
    if (!Plot(rows, out + "/plots/" + spec.Name() + ".png"))
    {
      return Fail("bench", out + "/plots/" + spec.Name() + ".png: cannot write the plot");
    }
    // How the automatic choice did: within the budget? at what cost against the cheapest
    // method that is (the chosen method's own row, so that both times come from one table)?
    const Row& automatic = rows.back();
    const Row* cheapest = nullptr;
    const Row* chosen = nullptr;
    for (const Row& r : rows)
    {
      if (r.Method != "stock" && r.Method != "auto" && r.Rmse <= budget && (!cheapest || r.Median < cheapest->Median))
      {
        cheapest = &r;
      }
      chosen = r.Method == automatic.Chose ? &r : chosen;
    }
    // A scene where no method is within the budget (too coarse a tessellation: its silhouette
    // alone is over it) is not one the choice can meet; it is counted apart.
    if (cheapest)
    {
      ++judged;
      met += automatic.Rmse <= budget ? 1 : 0;
      if (chosen)
      {
        ratios.push_back(chosen->Median / cheapest->Median);
      }
    }
    std::cout << spec.Name() << ": auto chose " << automatic.Chose << " (RMSE " << automatic.Rmse << ")\n";
  }
  std::sort(ratios.begin(), ratios.end());
  const double ratio = ratios.empty() ? 0.0 : ratios[ratios.size() / 2];
  if (!vtkShadeKitOutputFile::WriteWhole(out + "/results.csv", csv.str(), error) ||
      !vtkShadeKitOutputFile::WriteWhole(out + "/results.md", md.str(), error))
  {
    return Fail("bench", error);
  }
  std::cout << "wrote " << out << "/results.csv, " << out << "/results.md and " << scenes.size() << " plots in " << out
            << "/plots\n";
  std::cout << "auto: " << judged << " of " << scenes.size() << " scenes have a method within the budget of " << budget
            << " (in the others the tessellation's silhouette alone exceeds it); the figures below are over those\n";
  std::cout << std::fixed << "auto: budget met on " << std::setprecision(1) << (judged ? 100.0 * met / judged : 0.0)
            << "% of scenes\n";
  std::cout << "auto: cost ratio " << std::setprecision(2) << ratio
            << " (median, against the cheapest method within budget)\n";
  return Success;
}
} // namespace

shadekit::Command shadekitBench(CLI::App& shadekit)
{
  auto o = std::make_shared<Options>();
  CLI::App* command =
    shadekit::AddCommand(shadekit, "bench", "", "the speed/accuracy study: CSV, Markdown, plots", About);
  command->add_flag("--quick", o->Quick, "a subset that runs in about a minute (make demo, the tests)");
  shadekit::AddOutput(*command, o->Out, "DIR", "where to write (default out/bench)");
  shadekit::AddValue(
    *command, "--budget", "E",
    [o](const std::string& text)
    {
      if (!shadekit::ParseNumber(text, o->Budget) || !(o->Budget > 0 && o->Budget <= 1))
      {
        return "--budget '" + text + "': expected a number in (0, 1]";
      }
      return std::string();
    },
    "the automatic choice's error budget, an RMSE in (0, 1] (default 0.01)");
  command->add_option("--scenes", o->Only, "only the scenes whose name contains T (e.g. fandisk, torus48, _l16_)")
    ->type_name("T");
  return { command, [command, o]() { return Run(*command, *o); } };
}
