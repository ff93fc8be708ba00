// shadekit bench: the runs. One method draws one scene: its frame times, and its error against the
// reference.
#ifndef shadekitBenchRun_h
#define shadekitBenchRun_h

#include "shadekitBenchReference.h"
#include "shadekitBenchScene.h"

#include "vtkType.h"

#include <functional>
#include <string>
#include <vector>

class vtkFloatArray;
class vtkPolyData;
class vtkRenderWindow;

namespace shadekit::bench
{
// Every method, in the order of the tables: VTK's stock mapper first (the baseline), ShadeKit's
// shading models, and its automatic choice last.
extern const std::vector<std::string> Methods;

// One method on one scene: a row of results.csv.
struct Row
{
  std::string Scene, Method;
  vtkIdType Triangles = 0;
  int Width = 0, Height = 0, Samples = 0;
  double Median = 0, Min = 0, Max = 0, Build = 0; // ms per frame; Build: the first frame
  double GpuBytes = 0;
  double Rmse = 0, MaxError = 0, HighlightError = 0;
  double Baseline = 0; // the stock mapper's median on the same scene
  std::string Chose;   // for "auto": the model it picked
};

// One frame of `window` (the first: shaders, buffers, a mapper's set-up) and `frames` more, each
// timed until its `size` x `size` pixels are read back into `pixels` (so the GPU has finished),
// in ms; `afterFirst` runs between them (the volume study measures the heap there).
struct FrameTimes
{
  double First = 0, Median = 0, Min = 0, Max = 0;
};
FrameTimes TimeFrames(vtkRenderWindow* window, int size, int frames, vtkFloatArray* pixels,
                      const std::function<void()>& afterFirst = {});

// Renders `spec`'s `mesh` with `method` (the automatic choice within an RMSE of `budget`), times
// `frames` warm frames, and measures the error against `reference`.
Row Measure(const SceneSpec& spec, const std::string& method, vtkPolyData* mesh, double budget,
            const std::vector<ReferencePixel>& reference, int frames);
} // namespace shadekit::bench

#endif
