#include "shadekitBenchPlot.h"

#include "vtkShadeKitOpenImageIOWriter.h"

#include "vtkAxis.h"
#include "vtkChartXY.h"
#include "vtkContextActor.h"
#include "vtkContextScene.h"
#include "vtkFloatArray.h"
#include "vtkNew.h"
#include "vtkPen.h"
#include "vtkPlot.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkTable.h"
#include "vtkWindowToImageFilter.h"

#include <algorithm>
#include <iterator>
#include <limits>

namespace shadekit::bench
{
namespace
{
constexpr int PlotWidth = 640, PlotHeight = 420;
constexpr float PointSize = 4.0f, FrontWidth = 1.5f;
// One colour a method (ColorBrewer's Set1, and grey).
const unsigned char Colours[][3] = { { 228, 26, 28 },  { 55, 126, 184 }, { 77, 175, 74 },
                                     { 152, 78, 163 }, { 255, 127, 0 },  { 120, 120, 120 } };

// A table of two columns, "ms" and `name`.
vtkSmartPointer<vtkTable> Series(const std::string& name, const std::vector<const Row*>& rows)
{
  auto table = vtkSmartPointer<vtkTable>::New();
  vtkNew<vtkFloatArray> x, y;
  x->SetName("ms");
  y->SetName(name.c_str());
  for (const Row* r : rows)
  {
    x->InsertNextValue(static_cast<float>(r->Median));
    y->InsertNextValue(static_cast<float>(r->Rmse));
  }
  table->AddColumn(x);
  table->AddColumn(y);
  return table;
}

// The Pareto front: the methods no other one beats on both time and error, fastest first.
std::vector<const Row*> ParetoFront(const std::vector<Row>& rows)
{
  std::vector<const Row*> sorted;
  for (const Row& r : rows)
  {
    sorted.push_back(&r);
  }
  std::sort(sorted.begin(), sorted.end(), [](const Row* a, const Row* b) { return a->Median < b->Median; });
  std::vector<const Row*> front;
  double best = std::numeric_limits<double>::infinity();
  for (const Row* r : sorted)
  {
    if (r->Rmse < best)
    {
      best = r->Rmse;
      front.push_back(r);
    }
  }
  return front;
}
} // namespace

bool Plot(const std::vector<Row>& rows, const std::string& file)
{
  // A context actor in an ordinary renderer (a vtkContextView would add an X interactor).
  vtkNew<vtkRenderWindow> window;
  window->SetSize(PlotWidth, PlotHeight);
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
  for (size_t i = 0; i < rows.size(); ++i)
  {
    const Row& r = rows[i];
    vtkPlot* points = chart->AddPlot(vtkChart::POINTS);
    points->SetInputData(Series(r.Method == "auto" ? "auto (" + r.Chose + ")" : r.Method, { &r }), 0, 1);
    const auto* c = Colours[i % std::size(Colours)];
    points->SetColor(c[0], c[1], c[2], 255);
    points->SetWidth(PointSize);
  }
  const std::vector<const Row*> front = ParetoFront(rows);
  if (front.size() > 1) // (one method can be both the fastest and the most exact)
  {
    vtkPlot* line = chart->AddPlot(vtkChart::LINE);
    line->SetInputData(Series("Pareto front", front), 0, 1);
    line->SetColor(0, 0, 0, 255);
    line->SetWidth(FrontWidth);
  }
  window->Render();
  vtkNew<vtkWindowToImageFilter> grab;
  grab->SetInput(window);
  grab->ReadFrontBufferOff();
  grab->Update();
  vtkNew<vtkShadeKitOpenImageIOWriter> writer;
  writer->SetInputData(grab->GetOutput());
  writer->SetFileName(file);
  return writer->Write();
}
} // namespace shadekit::bench
