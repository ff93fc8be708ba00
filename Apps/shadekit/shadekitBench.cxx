// shadekit bench: the speed/accuracy study. Every method renders every scene of a matrix; its
// frame time is measured in the same run, its error against the lighting core evaluated per
// pixel on the exact (analytic) surface; results.csv, results.md and one plot per scene.
//   bench/shadekitBenchMatrix      which scenes, how many frames
//   bench/shadekitBenchScene       one scene: its name, camera, lights and material
//   bench/shadekitBenchShapes      the sphere, the torus and the real meshes, tessellated and exact
//   bench/shadekitBenchReference   the exact image of a scene
//   bench/shadekitBenchRun         one method on one scene: times and errors
//   bench/shadekitBenchReport      results.csv, results.md, how the automatic choice did
//   bench/shadekitBenchPlot        error against time, with the Pareto front
//   bench/shadekitBenchVolume      the volumes: ray casters, sample distances, the choice, the mesh
//   bench/shadekitBenchTexture     texture filters against the exact checkerboard
//   bench/shadekitBenchTransparency the transparency methods against the blend on the CPU
//   bench/shadekitBenchShadows      shadow maps (ShadeKit's, VTK's) against exact shadows
//   bench/shadekitBenchGlobal       raster, radiosity, Whitted, path tracing, the automatic choice
#include "shadekitArguments.h"

#include "bench/shadekitBenchGlobal.h"
#include "bench/shadekitBenchMatrix.h"
#include "bench/shadekitBenchPlot.h"
#include "bench/shadekitBenchReference.h"
#include "bench/shadekitBenchReport.h"
#include "bench/shadekitBenchRun.h"
#include "bench/shadekitBenchShadows.h"
#include "bench/shadekitBenchShapes.h"
#include "bench/shadekitBenchTexture.h"
#include "bench/shadekitBenchTransparency.h"
#include "bench/shadekitBenchVolume.h"

#include "vtkShadeKitSceneParser.h"

#include "vtkPolyData.h"

#include <algorithm>
#include <iostream>
#include <memory>

namespace
{
using namespace shadekit::bench;

const char* const About = R"(Renders a matrix of scenes (spheres and tori at several tessellations, shininess, 1 to 16
lights of every type, image sizes, multisampling) with every method (constant, flat, Gouraud,
Phong shading, each reflection model; VTK's stock mapper as the baseline; ShadeKit's automatic
choice), and measures each: median, minimum and maximum frame time over warm frames (pixels
read back, so the GPU has finished), shader build time, GPU buffer bytes, and the error against
the lighting core evaluated per pixel on the exact surface (RMSE, maximum, at the brightest
highlight). Writes DIR/results.csv, DIR/results.md and DIR/plots/<scene>.png (error against time,
the Pareto front drawn), then prints how the automatic choice did as its last two lines.
Volumes first: the Shepp-Logan phantom and CGAL's skull and liver, each by ShadeKit's ray caster
at several sample distances and interpolations, by VTK's fixed-point and GPU ray casters, by the
automatic choice and (isosurfaces) as a mesh; their times, heap and error against the phantom's
closed form or a fine reference in DIR/volumes.csv, DIR/volumes.md and DIR/plots/<volume>.png.
Textures next: a receding checkerboard plane, magnified and minified, by VTK's stock mapper and
by ShadeKit's with each filter (nearest, bilinear, trilinear mipmaps, anisotropic) and with
screen-space coordinates; times and the error against the exact area-averaged checks in
DIR/textures.csv, DIR/textures.md and DIR/plots/checkerboard_*.png.
Transparency then: 2 to 16 nested translucent squares drawn front first by each transparency
method (exact, peeling, weighted, average, unsorted); times and the error against the linear blend
computed on the CPU in DIR/transparency.csv, DIR/transparency.md and DIR/plots/squares_*.png.
Shadows next: a sphere over a plane under a directional light and a disc light over a straight
edge, by ShadeKit's shadow maps (map sizes, filter radii, soft shadows) and VTK's vtkShadowMapPass;
times, the plane's brightness error against the exact shadows, the umbra's boundary displacement
and the penumbra's width in DIR/shadows.csv, DIR/shadows.md and DIR/plots/shadow_*.png.
Global effects last: shadows, reflections, transparency and the Cornell box by the raster renderer
(shadow maps, PCSS, exact transparency), radiosity (the Cornell box: 120 to 50 mm patches; --quick:
120, 80), Whitted ray tracing (1, 4 samples a pixel), the path tracer (4, 16, 64) and the automatic
choice within 0.05, against the path tracer at 1024 (--quick: 256); times, errors and the cheapest
method within an RMSE of 0.01 and 0.05 in DIR/global.csv, DIR/global.md and
DIR/plots/global_*.png.)";

struct Options
{
  bool Quick = false;
  std::string Out = "out/bench";
  double Budget = 0.01;
  std::string Only; // --scenes
};

// Whether --scenes (`only`, empty: everything) selects the study whose scenes are named `family`_...
bool Wanted(const std::string& only, const std::string& family)
{
  return only.empty() || family.find(only) != std::string::npos || only.find(family) != std::string::npos;
}

int Run(const CLI::App& command, const Options& o)
{
  using shadekit::Fail;
  const std::vector<std::string> unexpected = command.remaining();
  if (!unexpected.empty())
  {
    return Fail("bench", shadekit::UnknownOption("bench", unexpected.front()));
  }
  std::vector<SceneSpec> scenes = Matrix(o.Quick);
  std::vector<VolumeSpec> volumes = VolumeMatrix(o.Quick);
  if (!o.Only.empty())
  {
    scenes.erase(std::remove_if(scenes.begin(), scenes.end(),
                                [&](const SceneSpec& spec) { return spec.Name().find(o.Only) == std::string::npos; }),
                 scenes.end());
    volumes.erase(std::remove_if(volumes.begin(), volumes.end(),
                                 [&](const VolumeSpec& spec) { return spec.Name.find(o.Only) == std::string::npos; }),
                  volumes.end());
    if (scenes.empty() && volumes.empty() && !Wanted(o.Only, "checkerboard") && !Wanted(o.Only, "squares") &&
        !Wanted(o.Only, "shadow") && !Wanted(o.Only, "global"))
    {
      return Fail("bench", "--scenes '" + o.Only + "': no scene's or volume's name contains it");
    }
  }
  // Folders only now that every argument is known to be good: a refused run leaves nothing.
  std::string error;
  if (!shadekit::MakeFolder(o.Out + "/plots", error))
  {
    return Fail("bench", error);
  }
  const int frames = WarmFrames(o.Quick);
  VolumeReport volumeReport(frames, o.Budget);
  for (const VolumeSpec& spec : volumes)
  {
    std::vector<VolumeRow> rows =
      MeasureVolume(spec, vtkShadeKitSceneParser::ExternalDataDirectory(), o.Budget, frames, error);
    if (rows.empty())
    {
      return Fail("bench", spec.Name + ": " + error);
    }
    volumeReport.Add(rows);
    std::vector<Row> points; // the plot's: one point a row
    for (const VolumeRow& r : rows)
    {
      Row point;
      point.Scene = r.Volume;
      point.Method = r.Method + (r.Interpolation == "-" || r.Method == "auto" ? "" : " " + r.Interpolation) +
        (r.SampleDistance > 0 && r.Method != "auto" ? " " + std::to_string(r.SampleDistance).substr(0, 4) : "");
      point.Chose = r.Chose;
      point.Median = r.Median;
      point.Rmse = r.Rmse;
      points.push_back(point);
    }
    const std::string plot = o.Out + "/plots/" + spec.Name + ".png";
    if (!Plot(points, plot))
    {
      return Fail("bench", plot + ": cannot write the plot");
    }
    std::cout << spec.Name << ": auto chose " << rows.back().Chose << " (RMSE " << rows.back().Rmse << ")\n";
  }
  if (!volumes.empty() && !volumeReport.Write(o.Out, error))
  {
    return Fail("bench", error);
  }
  if (!volumes.empty())
  {
    volumeReport.PrintSummary(std::cout, o.Out);
  }
  // The smaller studies, unless --scenes names something else.
  const struct
  {
    const char* Family; // the start of their scenes' names
    std::vector<StudyRow> (*Measure)(bool, int, std::string&);
    StudyTable (*Table)();
  } studies[] = { { "checkerboard", MeasureTextures, TextureTable },
                  { "squares", MeasureTransparency, TransparencyTable },
                  { "shadow", MeasureShadows, ShadowTable } };
  for (const auto& study : studies)
  {
    if (!Wanted(o.Only, study.Family))
    {
      continue;
    }
    const StudyTable table = study.Table();
    const std::vector<StudyRow> rows = study.Measure(o.Quick, frames, error);
    if (rows.empty())
    {
      return Fail("bench", table.Name + ": " + error);
    }
    if (!WriteStudy(rows, table, o.Out, error))
    {
      return Fail("bench", error);
    }
    std::cout << table.Name << ": " << rows.size() << " rows in " << o.Out << "/" << table.Name << ".md\n";
  }
  if (Wanted(o.Only, "global") && !GlobalStudy(o.Quick, frames, o.Only, o.Out, std::cout, error))
  {
    return Fail("bench", error);
  }
  if (scenes.empty())
  {
    return shadekit::Success;
  }
  Report report(o.Quick, frames, o.Budget);
  for (const SceneSpec& spec : scenes)
  {
    const auto mesh = Tessellation(spec);
    const auto reference = Reference(spec);
    std::vector<Row> rows;
    for (const std::string& method : Methods)
    {
      rows.push_back(Measure(spec, method, mesh, o.Budget, reference, frames));
    }
    report.Add(rows);
    const std::string plot = o.Out + "/plots/" + spec.Name() + ".png";
    if (!Plot(rows, plot))
    {
      return Fail("bench", plot + ": cannot write the plot");
    }
    std::cout << spec.Name() << ": auto chose " << rows.back().Chose << " (RMSE " << rows.back().Rmse << ")\n";
  }
  if (!report.Write(o.Out, error))
  {
    return Fail("bench", error);
  }
  report.PrintSummary(std::cout, o.Out, scenes.size());
  return shadekit::Success;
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
