// vtkShadeKitTransparencyPredictor: the layers it estimates for flat and closed translucent
// objects, overlapping or not, and the choice each count and budget gives.
#include "vtkShadeKitTransparencyPredictor.h"

#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkNew.h"
#include "vtkPlaneSource.h"
#include "vtkPolyDataMapper.h"
#include "vtkProperty.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkSphereSource.h"

#include <gtest/gtest.h>

namespace
{
void Add(vtkRenderer* renderer, vtkAlgorithm* source, double opacity, double x)
{
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputConnection(source->GetOutputPort());
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  actor->GetProperty()->SetOpacity(opacity);
  actor->SetPosition(x, 0, 0);
  renderer->AddActor(actor);
}

int Layers(const std::vector<std::pair<bool, double>>& objects) // (a sphere?, x) each, translucent
{
  vtkNew<vtkRenderer> renderer;
  vtkNew<vtkRenderWindow> window;
  window->SetSize(64, 64);
  window->AddRenderer(renderer);
  vtkNew<vtkPlaneSource> plane;
  vtkNew<vtkSphereSource> sphere;
  for (const auto& [round, x] : objects)
  {
    Add(renderer, round ? static_cast<vtkAlgorithm*>(sphere) : static_cast<vtkAlgorithm*>(plane), 0.5, x);
  }
  Add(renderer, plane, 1.0, 0.0); // opaque: never counted
  vtkCamera* camera = renderer->GetActiveCamera();
  camera->SetPosition(0, 0, 10);
  camera->SetFocalPoint(0, 0, 0);
  camera->ParallelProjectionOn();
  camera->SetParallelScale(4);
  camera->SetClippingRange(1, 20);
  return vtkShadeKitTransparencyPredictor::LayerEstimate(renderer);
}
} // namespace

TEST(TransparencyPredictor, CountsFlatObjectsOnceAndClosedOnesTwiceWhereTheyOverlap)
{
  EXPECT_EQ(Layers({}), 0);
  EXPECT_EQ(Layers({ { false, 0.0 } }), 1);
  EXPECT_EQ(Layers({ { false, -2.0 }, { false, 2.0 } }), 1) << "side by side";
  EXPECT_EQ(Layers({ { false, 0.0 }, { false, 0.2 } }), 2) << "overlapping";
  EXPECT_EQ(Layers({ { true, 0.0 } }), 2) << "front and back";
  EXPECT_EQ(Layers({ { true, 0.0 }, { false, 0.1 }, { true, 0.2 } }), 5);
  EXPECT_EQ(Layers({ { false, 30.0 } }), 0) << "off screen";
}

TEST(TransparencyPredictor, ChoosesTheCheapestMethodWithinTheBudget)
{
  using P = vtkShadeKitTransparencyPredictor;
  EXPECT_EQ(P::Choose(0, 0.01), P::Choice::Unsorted);
  EXPECT_EQ(P::Choose(1, 1e-9), P::Choice::Unsorted) << "one layer blends exactly in any order";
  EXPECT_EQ(P::Choose(2, 0.01), P::Choice::Exact) << "the weighted blend errs by 0.014 on 2 layers";
  EXPECT_EQ(P::Choose(2, 0.02), P::Choice::Weighted);
  EXPECT_EQ(P::Choose(8, 0.05), P::Choice::Exact);
  EXPECT_EQ(P::Choose(7, 0.05), P::Choice::Weighted);
  EXPECT_STREQ(P::Name(P::Choose(7, 0.05)), "weighted");
}
