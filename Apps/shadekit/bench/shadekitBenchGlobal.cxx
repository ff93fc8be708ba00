#include "shadekitBenchGlobal.h"

#include "shadekitBenchRun.h"

#include <nlohmann/json.hpp>

#include "vtkDataArray.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkShadeKitRayScene.h"
#include "vtkShadeKitRayTracedView.h"
#include "vtkShadeKitRayTracer.h"
#include "vtkShadeKitScene.h"
#include "vtkShadeKitSceneParser.h"
#include "vtkShadeKitSceneRenderer.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <iterator>
#include <map>
#include <ostream>
#include <sstream>

namespace shadekit::bench
{
namespace
{
// Every traced row and the reference: the most rays of a path, and their seeds (the reference's
// own, so that its noise is independent of the rows').
constexpr int Depth = 8;
constexpr unsigned RowSeed = 1, ReferenceSeed = 7919;
constexpr int FullReferenceSamples = 1024, QuickReferenceSamples = 256;
constexpr int FullSize = 256, QuickSize = 96;
// The budgets of the summary's choices.
constexpr double Budgets[] = { 0.01, 0.05 };

// The automatic choice's row: its error budget (the summary's wider one).
constexpr double AutoBudget = 0.05;
// The radiosity rows' patch sizes (mm, the Cornell box's unit): the element count grows as their
// inverse square, the solve's time faster (every shot's hemicube sees every element).
constexpr double FullPatchSizes[] = { 120, 80, 60, 50 };
constexpr double QuickPatchSizes[] = { 120, 80 };

struct Method
{
  std::string Name, Renderer; // the row's name; the scene's "renderer"
  int Samples;                // samples a pixel (the raster: 0, one at each pixel's centre)
  std::string Settings;       // the row's settings column (the raster's are the scene's)
  std::string Keys = "";      // more top-level scene keys, as JSON text (", ..."), or none
};

struct Scene
{
  std::string Name;   // global_<name>_<size>
  std::string Raster; // the raster row's settings
  std::string Camera, Lights, Objects;
  std::vector<Method> Methods;
  bool Surfaces = false; // compared on the surfaces only, the light's own pixels left out
};

std::string Number(double v, int digits)
{
  std::ostringstream text;
  text.precision(digits);
  text << v;
  return text.str();
}

// Every scene's rows: the raster renderer, `more` (the radiosity rows, where the scene is
// diffuse), Whitted, the path tracer, and the automatic choice last.
std::vector<Method> GlobalMethods(const std::vector<Method>& more = {})
{
  std::vector<Method> methods = { { "raster", "raster", 0, "" } };
  methods.insert(methods.end(), more.begin(), more.end());
  const std::vector<Method> traced = {
    { "whitted 1 spp", "raytrace", 1, "a ray through each pixel's centre" },
    { "whitted 4 spp", "raytrace", 4, "2x2 stratified" },
    { "path 4 spp", "pathtrace", 4, "2x2 jittered" },
    { "path 16 spp", "pathtrace", 16, "4x4 jittered" },
    { "path 64 spp", "pathtrace", 64, "8x8 jittered" },
    // (Its settings column is what it chose, filled in when it has run.)
    { "auto " + Number(AutoBudget, 3), "auto", 1, "", R"(, "error_budget": )" + Number(AutoBudget, 3) },
  };
  methods.insert(methods.end(), traced.begin(), traced.end());
  return methods;
}

// A Blinn sphere of `radius` resting on the floor z = 0 at (x, y), with `material`'s keys.
std::string Sphere(const std::string& name, double radius, double x, double y, const std::string& material)
{
  std::ostringstream text;
  text << R"({"name": ")" << name << R"(", "source": {"type": "sphere", "radius": )" << radius
       << R"(, "theta_resolution": 96, "phi_resolution": 64}, "material": {)" << material
       << R"(}, "shading": "phong", "reflection": "blinn", "transform": {"translate": [)" << x << ", " << y << ", "
       << radius << "]}}";
  return text.str();
}

// A Lambertian floor: one square, or `tiles` x `tiles` squares of two colours (a checkerboard).
std::string Floor(const std::string& colour, const std::string& other = "", int tiles = 1)
{
  constexpr double Width = 14;
  std::ostringstream text;
  const double tile = Width / tiles;
  for (int i = 0; i < tiles; ++i)
  {
    for (int j = 0; j < tiles; ++j)
    {
      text << (i + j > 0 ? ", " : "") << R"({"name": "floor", "source": {"type": "plane", "width": )" << tile
           << R"(, "height": )" << tile << R"(}, "material": {"diffuse": )" << ((i + j) % 2 == 0 ? colour : other)
           << R"(}, "shading": "phong", "reflection": "lambert", "transform": {"translate": [)"
           << -0.5 * Width + (i + 0.5) * tile << ", " << -0.5 * Width + (j + 0.5) * tile << ", 0]}}";
    }
  }
  return text.str();
}

// The Cornell box's reflectances and its light's radiance, linear sRGB, as the data root's
// colours.json has them (converted from the published spectra); false with `error` if unreadable.
bool CornellColours(std::map<std::string, std::string>& colours, std::string& error)
{
  const std::string file = vtkShadeKitSceneParser::ExternalDataDirectory() + "/cornell/colours.json";
  std::ifstream in(file);
  const nlohmann::json json = nlohmann::json::parse(in, nullptr, false);
  for (const char* name : { "white", "red", "green", "light_radiance" })
  {
    const auto it = json.is_object() ? json.find(name) : json.end();
    if (it == json.end() || !it->is_array() || it->size() != 3 ||
        !std::all_of(it->begin(), it->end(), [](const nlohmann::json& v) { return v.is_number(); }))
    {
      error = file + ": no '" + name + "' of three numbers";
      return false;
    }
    colours[name] = it->dump();
  }
  return true;
}

// The Cornell box: its published geometry and camera, every surface Lambertian, the light a
// rectangle. Its raster stand-in casts PCSS shadows of the light's width; the radiosity rows
// mesh it at each patch size by hemicubes, and (a full run) at 80 mm by ray casting too.
bool CornellBox(const std::string& suffix, bool quick, Scene& scene, std::string& error)
{
  std::map<std::string, std::string> colour;
  if (!CornellColours(colour, error))
  {
    return false;
  }
  scene.Name = "global_cornell" + suffix;
  scene.Raster = "shadow map 1024 (pcss 130 mm); no interreflection";
  scene.Camera = R"({"position": [278, 273, -800], "focal_point": [278, 273, 0], "view_up": [0, 1, 0],
    "view_angle": 39.3077})";
  scene.Lights = R"({"type": "area", "shape": "rectangle", "size": [130, 105], "up": [0, 0, 1],
    "position": [278, 548.7, 279.5], "direction": [0, -1, 0], "diffuse": )" +
    colour["light_radiance"] + R"(, "specular": )" + colour["light_radiance"] +
    R"(, "shadows": {"map_size": 1024, "filter": 1, "light_size": 130}})";
  const std::pair<const char*, const char*> surfaces[] = {
    { "floor", "white" },      { "ceiling", "white" },     { "back_wall", "white" },  { "left_wall", "red" },
    { "right_wall", "green" }, { "short_block", "white" }, { "tall_block", "white" },
  };
  for (const auto& [name, tint] : surfaces)
  {
    scene.Objects += std::string(scene.Objects.empty() ? "" : ", ") + R"({"name": ")" + name +
      R"(", "mesh": "@cornell/)" + name + R"(.obj", "material": {"diffuse": )" + colour[tint] +
      R"(, "ambient": 0, "specular": 0}, "shading": "flat", "reflection": "lambert",
      "normals": {"method": "newell", "feature_angle": 1}})";
  }
  std::vector<Method> radiosity;
  const auto row = [&](double size, const std::string& formFactors, const std::string& name)
  {
    radiosity.push_back({ "radiosity " + Number(size, 3) + " mm" + name, "radiosity", 0, formFactors,
                          R"(, "radiosity": {"form_factors": ")" + formFactors +
                            R"(", "hemicube_resolution": 64, "rays": 16, "patch_size": )" + Number(size, 3) +
                            R"(, "subdivision": 0.2, "convergence": 0.005})" });
  };
  for (double size : quick ? std::vector<double>(std::begin(QuickPatchSizes), std::end(QuickPatchSizes))
                           : std::vector<double>(std::begin(FullPatchSizes), std::end(FullPatchSizes)))
  {
    row(size, "hemicube", "");
  }
  if (!quick)
  {
    row(80, "ray_casting", " rays");
  }
  scene.Methods = GlobalMethods(radiosity);
  scene.Surfaces = true;
  return true;
}

// The four scenes. Every light casts shadows (the path tracer's always have visibility: the
// raster renderer's shadow maps and Whitted's shadow rays then draw the same direct light).
bool Scenes(int size, bool quick, std::vector<Scene>& scenes, std::string& error)
{
  const std::string suffix = "_" + std::to_string(size);
  const std::string camera =
    R"({"position": [0, -6.5, 4.0], "focal_point": [0, 0.3, 0.5], "view_up": [0, 0, 1], "view_angle": 36})";
  const std::string shadowed = R"("shadows": {"map_size": 1024, "filter": 1})";
  const std::string blinn = R"("specular": 0.3, "shininess": 30)";
  // The disc's raster stand-in is a spot light of its power at its centre, its shadow PCSS's
  // penumbra of the disc's diameter.
  scenes.push_back(
    { "global_shadows" + suffix, "shadow maps 1024 (pcf 1; pcss 1.0 for the disc)", camera,
      R"({"type": "point", "position": [-2.5, -1.5, 3.5], "diffuse": 0.5, "specular": 0.5, )" + shadowed + R"(},
       {"type": "area", "shape": "disc", "size": 1.0, "position": [1.0, 0.5, 4.0], "direction": [0, 0, -1],
        "diffuse": 30, "specular": 30, "shadows": {"map_size": 1024, "filter": 1, "light_size": 1.0}})",
      Floor("0.75") + ", " + Sphere("red", 0.6, -1.3, 0.4, R"("diffuse": [0.8, 0.2, 0.15], )" + blinn) + ", " +
        Sphere("green", 0.45, 0.2, -0.8, R"("diffuse": [0.2, 0.7, 0.25], )" + blinn) + ", " +
        Sphere("blue", 0.7, 1.4, 1.1, R"("diffuse": [0.15, 0.3, 0.8], )" + blinn),
      GlobalMethods() });
  scenes.push_back(
    { "global_reflections" + suffix, "shadow map 1024 (pcf 1); no mirror", camera,
      R"({"type": "point", "position": [-2.0, -3.0, 4.5], "diffuse": 0.8, "specular": 0.8, )" + shadowed + "}",
      Floor("[0.7, 0.7, 0.65]") + ", " +
        Sphere("mirror", 0.8, -0.9, 0.5, R"("diffuse": 0.1, "specular": 0.6, "shininess": 200, "reflectivity": 0.8)") +
        R"(, {"name": "box", "source": {"type": "cube", "x_length": 1.0, "y_length": 1.0, "z_length": 1.3,
        "center": [0, 0, 0.65]}, "material": {"diffuse": [0.8, 0.3, 0.2]}, "shading": "flat",
        "reflection": "lambert", "transform": {"rotate": [30, 0, 0, 1], "translate": [1.1, -0.1, 0]}})",
      GlobalMethods() });
  scenes.push_back(
    { "global_transparency" + suffix, "shadow map 1024 (pcf 1); exact blend; no refraction", camera,
      R"({"type": "point", "position": [-1.5, -2.5, 4.5], "diffuse": 0.9, "specular": 0.9, )" + shadowed + "}",
      Floor("[0.8, 0.8, 0.75]", "[0.2, 0.25, 0.5]", 7) + ", " +
        Sphere("glass", 0.75, -0.9, -0.2,
               R"("diffuse": 0, "specular": 0.3, "shininess": 300, "transmission": 0.95,
                  "index_of_refraction": 1.5)") +
        ", " + Sphere("translucent", 0.6, 1.1, 0.7, R"("diffuse": [0.2, 0.7, 0.3], "opacity": 0.5, )" + blinn),
      GlobalMethods() });
  scenes.emplace_back();
  return CornellBox(suffix, quick, scenes.back(), error);
}

std::string SceneText(const Scene& scene, const Method& method, unsigned seed, int size)
{
  std::ostringstream text;
  text << R"({"image": {"width": )" << size << R"(, "height": )" << size << R"(, "background": [0, 0, 0]},
    "camera": )"
       << scene.Camera << R"(, "lighting": {"global_ambient": 0}, "transparency": {"method": "exact"}, "renderer": ")"
       << method.Renderer << "\"" << method.Keys;
  if (method.Samples > 0)
  {
    text << R"(, "samples_per_pixel": )" << method.Samples << R"(, "max_depth": )" << Depth << R"(, "seed": )" << seed;
  }
  text << R"(, "lights": [)" << scene.Lights << R"(], "objects": [)" << scene.Objects << "]}";
  return text.str();
}

double Milliseconds(std::chrono::steady_clock::time_point start)
{
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

// An image's RGB, bottom row first; false unless it is `size` x `size`.
bool Channels(vtkImageData* image, int size, std::vector<float>& rgb)
{
  vtkDataArray* scalars = image ? image->GetPointData()->GetScalars() : nullptr;
  if (!scalars || scalars->GetNumberOfTuples() != static_cast<vtkIdType>(size) * size ||
      scalars->GetNumberOfComponents() < 3)
  {
    return false;
  }
  rgb.resize(static_cast<size_t>(size) * size * 3);
  for (vtkIdType p = 0; p < scalars->GetNumberOfTuples(); ++p)
  {
    for (int k = 0; k < 3; ++k)
    {
      rgb[static_cast<size_t>(p) * 3 + k] = static_cast<float>(scalars->GetComponent(p, k));
    }
  }
  return true;
}

// What one renderer drew: its image's RGB (bottom row first), its times, and what the scene
// renderer reports of it (the radiosity solution's size; the automatic choice).
struct Drawn
{
  std::vector<float> Rgb;
  FrameTimes Times;
  std::string Report;
  std::string Chose; // the automatic choice's renderer, and its samples a pixel
  int Samples = 0;
};

// The median, minimum and maximum of every time but the first.
FrameTimes Summary(std::vector<double> each)
{
  FrameTimes times;
  times.First = each.front();
  each.erase(each.begin());
  std::sort(each.begin(), each.end());
  times.Median = each[each.size() / 2];
  times.Min = each.front();
  times.Max = each.back();
  return times;
}

bool SameImage(vtkImageData* image, const std::vector<float>& rgb, int size, std::string& error)
{
  std::vector<float> again;
  if (!Channels(image, size, again) || again != rgb)
  {
    error = "a run differs from the first";
    return false;
  }
  return true;
}

// One scene by one method, and, unless `frames` is 0, its times: a first frame, then the median,
// minimum and maximum of `frames` more.
bool Draw(const Scene& scene, const Method& method, unsigned seed, int size, int frames, Drawn& drawn,
          std::string& error)
{
  vtkShadeKitSceneDescription description;
  if (!vtkShadeKitSceneParser::ParseText(SceneText(scene, method, seed, size), scene.Name + ".json",
                                         vtkShadeKitSceneParser::ExternalDataDirectory(), description, error))
  {
    return false;
  }
  vtkNew<vtkShadeKitScene> loaded;
  loaded->SetDescription(description);
  vtkNew<vtkShadeKitSceneRenderer> draw;
  const auto start = std::chrono::steady_clock::now();
  if (!draw->Render(loaded))
  {
    error = draw->GetErrorMessage();
    return false;
  }
  std::vector<double> each = { Milliseconds(start) };
  std::vector<float>& rgb = drawn.Rgb;
  if (!Channels(draw->GetImage(), size, rgb))
  {
    error = "no " + std::to_string(size) + "x" + std::to_string(size) + " image";
    return false;
  }
  const vtkShadeKitSceneRenderer::RendererChoice& choice = draw->GetRendererChoice();
  if (method.Renderer == "auto")
  {
    drawn.Report = "chose " + choice.Choice + " (estimated RMSE: raster " +
      (choice.RasterError < 0 ? std::string("none") : Number(choice.RasterError, 3)) + ", whitted " +
      Number(choice.RayTraceError, 3) + ")";
    drawn.Chose = choice.Choice;
    drawn.Samples = choice.Choice == "pathtrace" ? choice.PathSamples : description.Global.SamplesPerPixel;
  }
  else if (method.Renderer == "radiosity")
  {
    drawn.Report = draw->GetRadiositySummary();
  }
  if (frames == 0)
  {
    return true;
  }
  if (method.Renderer == "raster")
  {
    vtkNew<vtkFloatArray> pixels; // (the window's 8-bit frame; the error is the float target's image's)
    drawn.Times = TimeFrames(draw->GetRenderWindow(), size, frames, pixels);
    return true;
  }
  // Radiosity and the automatic choice: each run the scene renderer's whole Render() (the solve
  // or the pilots, then the final image), in a fresh one.
  if (method.Renderer == "radiosity" || method.Renderer == "auto")
  {
    for (int i = 0; i < frames; ++i)
    {
      vtkNew<vtkShadeKitSceneRenderer> again;
      const auto begin = std::chrono::steady_clock::now();
      if (!again->Render(loaded))
      {
        error = again->GetErrorMessage();
        return false;
      }
      each.push_back(Milliseconds(begin));
      if (!SameImage(again->GetImage(), rgb, size, error))
      {
        return false;
      }
    }
    drawn.Times = Summary(each);
    return true;
  }
  // The tracers: the whole scene traced again each time, its description and ray-query structure
  // included, with the scene renderer's settings (its VTK actors are built once). The same seed,
  // the same image.
  const vtkShadeKitRayTracer::Settings settings = draw->GetTracer()->GetSettings();
  each.clear();
  for (int i = 0; i <= frames; ++i)
  {
    const auto begin = std::chrono::steady_clock::now();
    vtkShadeKitRayScene traced;
    std::vector<float> rgba;
    vtkShadeKitRayTracer tracer;
    if (!vtkShadeKitRayTracedView::Describe(draw->GetRenderer(), size, size, traced, error) ||
        !tracer.Render(traced, settings, rgba))
    {
      error = error.empty() ? tracer.GetError() : error;
      return false;
    }
    each.push_back(Milliseconds(begin));
    for (size_t p = 0; p < rgb.size(); ++p)
    {
      if (rgba.size() != rgb.size() / 3 * 4 || rgba[p / 3 * 4 + p % 3] != rgb[p])
      {
        error = "a trace differs from the scene renderer's image";
        return false;
      }
    }
  }
  drawn.Times = Summary(each);
  return true;
}

// The pixels compared: all of them, or (`surfaces`) all but those where the reference shows a
// light source, a channel at 1 or over, and their eight neighbours. The Cornell box's light is 20
// times as bright as white: a pixel it only partly covers is white in the reference, whose samples
// average radiance, and the ceiling's dark colour wherever one sample a pixel misses it, so its
// edge's few pixels would outweigh every surface's error.
std::vector<char> Compared(const std::vector<float>& reference, int size, bool surfaces)
{
  std::vector<char> keep(reference.size() / 3, 1);
  for (int y = 0; surfaces && y < size; ++y)
  {
    for (int x = 0; x < size; ++x)
    {
      const float* p = &reference[(static_cast<size_t>(y) * size + x) * 3];
      if (std::max({ p[0], p[1], p[2] }) < 1.0f)
      {
        continue;
      }
      for (int v = std::max(0, y - 1); v <= std::min(size - 1, y + 1); ++v)
      {
        for (int u = std::max(0, x - 1); u <= std::min(size - 1, x + 1); ++u)
        {
          keep[static_cast<size_t>(v) * size + u] = 0;
        }
      }
    }
  }
  return keep;
}

// The error as displayed: each channel clamped to [0, 1] (a highlight's HDR values and the path
// tracer's rare bright samples count as white, as on the screen), over the pixels `keep` holds.
void Compare(const std::vector<float>& drawn, const std::vector<float>& reference, const std::vector<char>& keep,
             StudyRow& row)
{
  double sum = 0;
  size_t count = 0;
  row.MaxError = 0;
  for (size_t i = 0; i < reference.size(); ++i)
  {
    if (!keep[i / 3])
    {
      continue;
    }
    const double d =
      std::clamp(static_cast<double>(drawn[i]), 0.0, 1.0) - std::clamp(static_cast<double>(reference[i]), 0.0, 1.0);
    sum += d * d;
    ++count;
    row.MaxError = std::max(row.MaxError, std::fabs(d));
  }
  row.Rmse = std::sqrt(sum / std::max<size_t>(count, 1));
}

std::string Cost(const StudyRow& r)
{
  return r.Method + " (" + Number(r.Median, 4) + " ms, RMSE " + Number(r.Rmse, 3) + ")";
}

// The cheapest row of `rows` within `budget`, null if none is.
const StudyRow* Cheapest(const std::vector<const StudyRow*>& rows, double budget)
{
  const StudyRow* best = nullptr;
  for (const StudyRow* r : rows)
  {
    if (r->Rmse <= budget && (!best || r->Median < best->Median))
    {
      best = r;
    }
  }
  return best;
}

bool IsAuto(const StudyRow& row)
{
  return row.Method.rfind("auto", 0) == 0;
}

const StudyRow* Find(const std::vector<const StudyRow*>& rows, const std::string& method)
{
  for (const StudyRow* r : rows)
  {
    if (r->Method == method)
    {
      return r;
    }
  }
  return nullptr;
}
} // namespace

std::vector<StudyRow> MeasureGlobal(bool quick, int frames, const std::string& only, std::string& error)
{
  const int size = quick ? QuickSize : FullSize;
  const int referenceSamples = quick ? QuickReferenceSamples : FullReferenceSamples;
  std::vector<Scene> scenes;
  if (!Scenes(size, quick, scenes, error))
  {
    return {};
  }
  // --scenes global_reflections: that scene alone; --scenes global (or anything else that chose
  // the family): all of them.
  std::vector<Scene> chosen;
  std::copy_if(scenes.begin(), scenes.end(), std::back_inserter(chosen),
               [&](const Scene& s) { return !only.empty() && s.Name.find(only) != std::string::npos; });
  std::vector<StudyRow> rows;
  for (const Scene& scene : chosen.empty() ? scenes : chosen)
  {
    Drawn reference;
    if (!Draw(scene, { "reference", "pathtrace", referenceSamples, "" }, ReferenceSeed, size, 0, reference, error))
    {
      error = scene.Name + " (reference): " + error;
      return {};
    }
    const std::vector<char> keep = Compared(reference.Rgb, size, scene.Surfaces);
    double baseline = 0;
    for (const Method& m : scene.Methods)
    {
      Drawn drawn;
      if (!Draw(scene, m, RowSeed, size, frames, drawn, error))
      {
        error = scene.Name + " (" + m.Name + "): " + error;
        return {};
      }
      StudyRow row;
      row.Scene = scene.Name;
      row.Method = m.Name;
      // The columns settings, spp and depth: the automatic choice's are those of what it chose.
      const std::string renderer = m.Renderer == "auto" ? drawn.Chose : m.Renderer;
      const int samples = m.Renderer == "auto" ? drawn.Samples : m.Samples;
      const bool traced = renderer == "raytrace" || renderer == "pathtrace";
      row.Extra = { m.Renderer == "raster"   ? scene.Raster
                      : drawn.Report.empty() ? m.Settings
                      : m.Settings.empty()   ? drawn.Report
                                             : m.Settings + ": " + drawn.Report,
                    traced ? std::to_string(samples) : "", traced ? std::to_string(Depth) : "" };
      row.First = drawn.Times.First;
      row.Median = drawn.Times.Median;
      row.Min = drawn.Times.Min;
      row.Max = drawn.Times.Max;
      Compare(drawn.Rgb, reference.Rgb, keep, row);
      baseline = m.Renderer == "raster" ? row.Median : baseline; // (the raster row comes first)
      row.Baseline = baseline;
      rows.push_back(row);
    }
  }
  return rows;
}

StudyTable GlobalTable()
{
  return { "global",
           "Global effects: raster, radiosity, Whitted, path tracing and the automatic choice against the converged "
           "path tracer",
           { "settings", "spp", "depth" },
           "the raster's" };
}

bool GlobalStudy(bool quick, int frames, const std::string& only, const std::string& folder, std::ostream& out,
                 std::string& error)
{
  const std::vector<StudyRow> rows = MeasureGlobal(quick, frames, only, error);
  const StudyTable table = GlobalTable();
  if (rows.empty() || !WriteStudy(rows, table, folder, error))
  {
    error = "global: " + error;
    return false;
  }
  const int referenceSamples = quick ? QuickReferenceSamples : FullReferenceSamples;
  const int grid = static_cast<int>(std::lround(std::sqrt(referenceSamples)));
  std::ostringstream notes;
  notes << "\nTimes: the median of " << frames << " runs after a first. The raster renderer's frames are read "
        << "back from the window; the tracers trace the whole scene each run, its description and ray-query "
        << "structure included; radiosity and the automatic choice run the scene renderer's whole render each "
        << "time (the solve and one raster frame; the pilots and the final image). "
        << "RMSE: RGB, each channel clamped to [0, 1], over the whole image, against the path tracer at "
        << referenceSamples << " samples a pixel (" << grid << "x" << grid << " jittered), max_depth " << Depth
        << ", seed " << ReferenceSeed << " (the rows' seed is " << RowSeed
        << "). Global ambient 0: the path tracer has no ambient term. The Cornell box is compared on its surfaces: "
        << "the pixels where the reference shows the light, 20 times as bright as white, and their neighbours are "
        << "left out (a pixel the light partly covers is white in the reference and the ceiling's colour in any "
        << "image that samples it once, which would outweigh every surface's error).\n\n"
        << "## The cheapest method within an error budget\n\n"
        << "(The automatic choice is not a candidate: its time includes its pilots.)\n\n";
  std::vector<std::string> scenes;
  for (const StudyRow& r : rows)
  {
    if (std::find(scenes.begin(), scenes.end(), r.Scene) == scenes.end())
    {
      scenes.push_back(r.Scene);
    }
  }
  std::ostringstream shape, radiosity;
  // With the reference's own noise (variance 1/R of one sample's), the measured ratio of the errors
  // at 16 and 64 samples is sqrt((1/16 + 1/R) / (1/64 + 1/R)), a little under 2.
  const double expected = std::sqrt((1.0 / 16 + 1.0 / referenceSamples) / (1.0 / 64 + 1.0 / referenceSamples));
  shape << "\n## The path tracer's error against its samples\n\nMonte Carlo error falls as 1/sqrt(spp): four "
        << "times the samples, half the error (a ratio of 2 between 16 and 64 samples; " << std::fixed
        << std::setprecision(2) << expected << " expected against a reference of " << referenceSamples
        << " samples, whose own noise adds to both).\n\n"
        << std::defaultfloat;
  for (const std::string& scene : scenes)
  {
    std::vector<const StudyRow*> own;
    for (const StudyRow& r : rows)
    {
      if (r.Scene == scene)
      {
        own.push_back(&r);
      }
    }
    const auto automatic = std::find_if(own.begin(), own.end(), [](const StudyRow* r) { return IsAuto(*r); });
    const StudyRow* chosen = automatic == own.end() ? nullptr : *automatic;
    own.erase(std::remove(own.begin(), own.end(), chosen), own.end());
    // (None within the budget: the closest instead.)
    const StudyRow* closest =
      *std::min_element(own.begin(), own.end(), [](const StudyRow* a, const StudyRow* b) { return a->Rmse < b->Rmse; });
    std::string line = "- " + scene + ":";
    for (double budget : Budgets)
    {
      const StudyRow* best = Cheapest(own, budget);
      line += std::string(budget == Budgets[0] ? "" : ";") + " within RMSE " + Number(budget, 3) + ": " +
        (best ? Cost(*best) : "none (the closest: " + Cost(*closest) + ")");
    }
    if (chosen)
    {
      line += "; " + chosen->Method + " " + chosen->Extra[0] + ": RMSE " + Number(chosen->Rmse, 3) + " in " +
        Number(chosen->Median, 4) + " ms";
    }
    notes << line << "\n";
    out << line << "\n";
    for (const StudyRow* r : own)
    {
      if (r->Method.rfind("radiosity", 0) == 0)
      {
        radiosity << "- " << scene << ", " << r->Method << " (" << r->Extra[0] << "): RMSE " << Number(r->Rmse, 3)
                  << " in " << Number(r->Median, 4) << " ms\n";
      }
    }
    const StudyRow *p4 = Find(own, "path 4 spp"), *p16 = Find(own, "path 16 spp"), *p64 = Find(own, "path 64 spp");
    if (p4 && p16 && p64)
    {
      const std::string ratio = p64->Rmse > 0 ? Number(p16->Rmse / p64->Rmse, 3) : "-";
      shape << "- " << scene << ": RMSE " << Number(p4->Rmse, 3) << " / " << Number(p16->Rmse, 3) << " / "
            << Number(p64->Rmse, 3) << " at 4 / 16 / 64 spp; 16 over 64: " << ratio << "; time per sample "
            << Number(p64->Median / 64, 3) << " ms at 64 spp\n";
      out << scene << ": path tracer RMSE at 16 over 64 spp: " << ratio << " (1/sqrt(spp): 2)\n";
    }
  }
  const std::string file = folder + "/" + table.Name + ".md";
  std::ofstream markdown(file, std::ios::app);
  markdown << notes.str() << shape.str();
  if (!radiosity.str().empty())
  {
    markdown << "\n## Radiosity: elements against error\n\nProgressive refinement to an unshot share of "
             << "0.005, adaptive subdivision at 0.2, drawn with Gouraud shading; the solve does not depend "
             << "on the view or the image size, the tracers' time grows with the pixels.\n\n"
             << radiosity.str();
  }
  if (!markdown)
  {
    error = file + ": cannot write it";
    return false;
  }
  out << table.Name << ": " << rows.size() << " rows in " << file << "\n";
  return true;
}
} // namespace shadekit::bench
