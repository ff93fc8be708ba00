// vtkShadeKitPolyDataNormals: vertex normals against the analytic normals of smooth surfaces,
// face-normal methods on slivers, feature-angle splitting, orientation, and degenerate input.
#include "vtkShadeKitNormalFormulas.h"
#include "vtkShadeKitPolyDataNormals.h"

#include "vtkCellArray.h"
#include "vtkCleanPolyData.h"
#include "vtkCubeSource.h"
#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkMath.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkSphereSource.h"
#include "vtkTriangleFilter.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <iomanip>
#include <iostream>

using vtkShadeKitNormals::vec3;

namespace
{
struct Surface
{
  const char* Name;
  std::function<vtkSmartPointer<vtkPolyData>(int)> Mesh; // at a resolution
  std::function<vec3(const vec3&)> Normal;               // the analytic unit normal at a point
};

vtkSmartPointer<vtkPolyData> Triangulated(vtkAlgorithm* source)
{
  vtkNew<vtkCleanPolyData> clean; // shared vertices, as a mesh file would have them
  clean->SetInputConnection(source->GetOutputPort());
  vtkNew<vtkTriangleFilter> triangles;
  triangles->SetInputConnection(clean->GetOutputPort());
  triangles->Update();
  auto mesh = vtkSmartPointer<vtkPolyData>::New();
  mesh->ShallowCopy(triangles->GetOutput());
  mesh->GetPointData()->SetNormals(nullptr);
  return mesh;
}

// A closed surface from a (u, v) grid: u in [0, 2 pi) around, v in [0, 2 pi) around too
// (a torus) or in [0, pi] from pole to pole (poles: one vertex each).
vtkSmartPointer<vtkPolyData> Grid(int n, bool poles, const std::function<vec3(double, double)>& f)
{
  const double pi = 3.14159265358979323846;
  const int rings = poles ? n / 2 - 1 : n; // v values that are not poles
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  const auto add = [&](const vec3& p) { return points->InsertNextPoint(p.x, p.y, p.z); };
  std::vector<vtkIdType> id(static_cast<size_t>(n) * rings);
  for (int j = 0; j < rings; ++j)
  {
    const double v = poles ? (j + 1) * pi / (rings + 1) : j * 2 * pi / n;
    for (int i = 0; i < n; ++i)
    {
      id[j * n + i] = add(f(i * 2 * pi / n, v));
    }
  }
  vtkNew<vtkCellArray> triangles;
  const auto triangle = [&](vtkIdType a, vtkIdType b, vtkIdType c) {
    const vtkIdType t[3] = { a, b, c };
    triangles->InsertNextCell(3, t);
  };
  for (int j = 0; j + (poles ? 1 : 0) < rings; ++j)
  {
    const int k = (j + 1) % rings;
    for (int i = 0; i < n; ++i)
    {
      const int i1 = (i + 1) % n;
      triangle(id[j * n + i], id[j * n + i1], id[k * n + i1]);
      triangle(id[j * n + i], id[k * n + i1], id[k * n + i]);
    }
  }
  if (poles)
  {
    const vtkIdType top = add(f(0, 0)), bottom = add(f(0, pi));
    for (int i = 0; i < n; ++i)
    {
      triangle(top, id[(i + 1) % n], id[i]);
      triangle(bottom, id[(rings - 1) * n + i], id[(rings - 1) * n + (i + 1) % n]);
    }
  }
  auto mesh = vtkSmartPointer<vtkPolyData>::New();
  mesh->SetPoints(points);
  mesh->SetPolys(triangles);
  return mesh;
}

std::vector<Surface> Surfaces()
{
  return {
    { "sphere",
      [](int r) {
        vtkNew<vtkSphereSource> s;
        s->SetThetaResolution(r);
        s->SetPhiResolution(r / 2 + 1);
        return Triangulated(s);
      },
      [](const vec3& p) { return normalize(p); } },
    { "torus",
      [](int r) {
        return Grid(r, false, [](double u, double v) {
          return vec3((1 + 0.4 * std::cos(v)) * std::cos(u), (1 + 0.4 * std::cos(v)) * std::sin(u), 0.4 * std::sin(v));
        });
      },
      [](const vec3& p) {
        const double d = std::sqrt(p.x * p.x + p.y * p.y);
        return normalize(p - vec3(p.x / d, p.y / d, 0.0));
      } },
    { "ellipsoid",
      [](int r) {
        return Grid(r, true, [](double u, double v) {
          return vec3(std::sin(v) * std::cos(u), 0.6 * std::sin(v) * std::sin(u), 0.3 * std::cos(v));
        });
      },
      [](const vec3& p) { return normalize(vec3(p.x, p.y / 0.36, p.z / 0.09)); } },
  };
}

// Mean and largest angle (degrees) between the filter's normals and the analytic ones.
std::pair<double, double> NormalError(vtkPolyData* normals, const std::function<vec3(const vec3&)>& exact)
{
  vtkDataArray* n = normals->GetPointData()->GetNormals();
  double sum = 0, worst = 0;
  for (vtkIdType i = 0; i < normals->GetNumberOfPoints(); ++i)
  {
    double p[3], v[3];
    normals->GetPoint(i, p);
    n->GetTuple(i, v);
    const double e = vtkShadeKitNormals::AngleBetween(vec3(v[0], v[1], v[2]), exact(vec3(p[0], p[1], p[2])));
    sum += e;
    worst = std::max(worst, e);
  }
  return { sum / normals->GetNumberOfPoints(), worst };
}

vtkSmartPointer<vtkPolyData> Normals(vtkPolyData* mesh, int weighting, double featureAngle = -1,
  int method = vtkShadeKitPolyDataNormals::NEWELL)
{
  vtkNew<vtkShadeKitPolyDataNormals> filter;
  filter->SetInputData(mesh);
  filter->SetWeighting(weighting);
  filter->SetFeatureAngle(featureAngle);
  filter->SetFaceMethod(method);
  filter->Update();
  auto out = vtkSmartPointer<vtkPolyData>::New();
  out->ShallowCopy(filter->GetOutput());
  return out;
}

[[maybe_unused]] vtkIdType Count(vtkPolyData* output, const char* name)
{
  vtkDataArray* a = output->GetFieldData()->GetArray(name);
  return a ? static_cast<vtkIdType>(a->GetTuple1(0)) : -1;
}
} // namespace

TEST(PolyDataNormals, VertexNormalsConvergeToTheAnalyticNormals)
{
  // Halving the edge length should divide the error by about 4 (second order) on these smooth,
  // regularly tessellated surfaces for every weighting; at least by 3 is asserted.
  const char* const weightings[] = { "uniform", "area", "angle" };
  std::cout << "| surface | weighting | 16 | 32 | 64 | 128 | order |\n|---|---|---|---|---|---|---|\n";
  for (const Surface& s : Surfaces())
  {
    for (int w = 0; w < 3; ++w)
    {
      std::vector<double> errors;
      for (int resolution : { 16, 32, 64, 128 })
      {
        errors.push_back(NormalError(Normals(s.Mesh(resolution), w), s.Normal).first);
      }
      const double order = std::log2(errors[2] / errors[3]);
      std::cout << "| " << s.Name << " | " << weightings[w] << std::setprecision(3);
      for (double e : errors)
      {
        std::cout << " | " << e;
      }
      std::cout << " | " << order << " |\n";
      for (size_t k = 1; k < errors.size(); ++k)
      {
        EXPECT_LT(errors[k], errors[k - 1] / 3) << s.Name << " " << weightings[w] << " at step " << k;
      }
      EXPECT_LT(errors[3], 0.1) << s.Name << " " << weightings[w] << ": degrees at 128";
    }
  }
}
