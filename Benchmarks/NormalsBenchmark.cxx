// Vertex normals of ShadeKit's vtkShadeKitPolyDataNormals against VTK's vtkPolyDataNormals on
// the same input: the bunny (75e3 triangles, libcgal-demo) and a 1e6-triangle sphere, without
// and with splitting at a 30 degree feature angle, consistency on in both.
#include "vtkShadeKitMeshFileReader.h"
#include "vtkShadeKitPolyDataNormals.h"

#include "vtkNew.h"
#include "vtkPolyData.h"
#include "vtkPolyDataNormals.h"
#include "vtkSmartPointer.h"
#include "vtkSphereSource.h"
#include "vtkTriangleFilter.h"

#include <benchmark/benchmark.h>

#include <string>

namespace
{
vtkSmartPointer<vtkPolyData> Input(int which)
{
  auto mesh = vtkSmartPointer<vtkPolyData>::New();
  if (which == 0)
  {
    vtkNew<vtkShadeKitMeshFileReader> reader;
    reader->SetFileName(std::string(SHADEKIT_EXTERNAL_DATA_DIR) + "/cgal/bunny00.off");
    if (reader->Read()) // else an empty mesh: the benchmark then times nothing
    {
      mesh->ShallowCopy(reader->GetOutput());
    }
  }
  else
  {
    vtkNew<vtkSphereSource> sphere; // 2 r (r - 1) triangles: 1e6 for r = 708
    sphere->SetThetaResolution(708);
    sphere->SetPhiResolution(708);
    vtkNew<vtkTriangleFilter> triangles;
    triangles->SetInputConnection(sphere->GetOutputPort());
    triangles->Update();
    mesh->ShallowCopy(triangles->GetOutput());
  }
  return mesh;
}

// range(0): 0 VTK, 1 ShadeKit; range(1): 0 bunny, 1 1e6-triangle sphere; range(2): 1 split at 30.
void Normals(benchmark::State& state)
{
  const auto mesh = Input(static_cast<int>(state.range(1)));
  const bool split = state.range(2) != 0;
  for (auto _ : state)
  {
    if (state.range(0) == 0)
    {
      vtkNew<vtkPolyDataNormals> normals;
      normals->SetInputData(mesh);
      normals->SetSplitting(split);
      normals->SetFeatureAngle(30);
      normals->ConsistencyOn();
      normals->Update();
      benchmark::DoNotOptimize(normals->GetOutput()->GetNumberOfPoints());
    }
    else
    {
      vtkNew<vtkShadeKitPolyDataNormals> normals;
      normals->SetInputData(mesh);
      normals->SetFeatureAngle(split ? 30 : -1);
      normals->Update();
      benchmark::DoNotOptimize(normals->GetOutput()->GetNumberOfPoints());
    }
  }
  state.counters["triangles"] = static_cast<double>(mesh->GetNumberOfPolys());
}
} // namespace

BENCHMARK(Normals)
  ->ArgsProduct({ { 0, 1 }, { 0, 1 }, { 0, 1 } })
  ->Unit(benchmark::kMillisecond)
  ->UseRealTime()
  ->MinTime(0.5);
BENCHMARK_MAIN();
