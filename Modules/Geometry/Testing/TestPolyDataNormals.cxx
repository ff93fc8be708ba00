// vtkShadeKitPolyDataNormals: vertex normals against the analytic normals of smooth surfaces,
// face-normal methods on slivers, feature-angle splitting, orientation, and degenerate input.
#include "vtkShadeKitImplicitNormals.h"
#include "vtkShadeKitNormalFormulas.h"
#include "vtkShadeKitParametricSurface.h"
#include "vtkShadeKitPolyDataNormals.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkCleanPolyData.h"
#include "vtkCubeSource.h"
#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkImageData.h"
#include "vtkMath.h"
#include "vtkNew.h"
#include "vtkParametricEllipsoid.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkQuadric.h"
#include "vtkSmartPointer.h"
#include "vtkSphereSource.h"
#include "vtkTriangleFilter.h"

#include <gtest/gtest.h>

#include <algorithm>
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
  const auto triangle = [&](vtkIdType a, vtkIdType b, vtkIdType c)
  {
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
      [](int r)
      {
        vtkNew<vtkSphereSource> s;
        s->SetThetaResolution(r);
        s->SetPhiResolution(r / 2 + 1);
        return Triangulated(s);
      },
      [](const vec3& p) { return normalize(p); } },
    { "torus",
      [](int r)
      {
        return Grid(r, false,
                    [](double u, double v) {
                      return vec3((1 + 0.4 * std::cos(v)) * std::cos(u), (1 + 0.4 * std::cos(v)) * std::sin(u),
                                  0.4 * std::sin(v));
                    });
      },
      [](const vec3& p)
      {
        const double d = std::sqrt(p.x * p.x + p.y * p.y);
        return normalize(p - vec3(p.x / d, p.y / d, 0.0));
      } },
    { "ellipsoid",
      [](int r)
      {
        return Grid(r, true,
                    [](double u, double v)
                    { return vec3(std::sin(v) * std::cos(u), 0.6 * std::sin(v) * std::sin(u), 0.3 * std::cos(v)); });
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

vtkIdType Count(vtkPolyData* output, const char* name)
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
        const auto mesh = s.Mesh(resolution);
        errors.push_back(NormalError(Normals(mesh, w), s.Normal).first);
        // On triangles the three face methods are one formula: the same error to rounding.
        for (int method : { vtkShadeKitPolyDataNormals::TRIANGLE, vtkShadeKitPolyDataNormals::THREE_VERTEX })
        {
          EXPECT_NEAR(NormalError(Normals(mesh, w, -1, method), s.Normal).first, errors.back(), 1e-6)
            << s.Name << " " << weightings[w] << " method " << method << " at " << resolution;
        }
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

TEST(PolyDataNormals, ThreeVertexFormulaFailsOnNearlyCollinearCornersNewellDoesNot)
{
  // A planar 12-gon in a tilted plane, stored in float as a mesh file would store it, whose first
  // three vertices are nearly collinear (the second one 1e-5 off the line of the first and
  // third). The three-vertex formula turns float rounding into degrees of error; Newell's
  // method, summing every edge, stays at the rounding level.
  const vec3 normal = normalize(vec3(0.3, -0.5, 0.8));
  const vec3 e1 = normalize(cross(normal, vec3(1, 0, 0))), e2 = cross(normal, e1);
  const vec3 origin(1e3, -2e3, 5e2); // far from the origin, as real coordinates are
  std::vector<vec3> corners;
  const double pi = 3.14159265358979323846;
  for (int k = 0; k < 12; ++k)
  {
    const double a = k * 2 * pi / 12;
    corners.push_back(origin + e1 * std::cos(a) + e2 * std::sin(a));
  }
  // Between corners 0 and 1, almost on the chord: the polygon's first three vertices are then
  // nearly collinear.
  corners.insert(corners.begin() + 1, (corners[0] + corners[1]) * 0.5 + (normalize(corners[0] - origin)) * 1e-5);
  vtkNew<vtkPoints> points; // float
  for (const vec3& c : corners)
  {
    points->InsertNextPoint(c.x, c.y, c.z);
  }
  vtkNew<vtkCellArray> polygon;
  polygon->InsertNextCell(static_cast<vtkIdType>(corners.size()));
  for (vtkIdType i = 0; i < static_cast<vtkIdType>(corners.size()); ++i)
  {
    polygon->InsertCellPoint(i);
  }
  vtkNew<vtkPolyData> mesh;
  mesh->SetPoints(points);
  mesh->SetPolys(polygon);
  double errors[3];
  for (int method : { vtkShadeKitPolyDataNormals::TRIANGLE, vtkShadeKitPolyDataNormals::NEWELL,
                      vtkShadeKitPolyDataNormals::THREE_VERTEX })
  {
    vtkNew<vtkShadeKitPolyDataNormals> filter;
    filter->SetInputData(mesh);
    filter->SetFaceMethod(method);
    filter->ConsistencyOff(); // keep the given orientation
    filter->Update();
    double n[3];
    filter->GetOutput()->GetCellData()->GetNormals()->GetTuple(0, n);
    errors[method] = vtkShadeKitNormals::AngleBetween(vec3(n[0], n[1], n[2]), normal);
  }
  std::cout << "angular error of the face normal: triangle fan " << errors[0] << ", Newell " << errors[1]
            << ", three-vertex " << errors[2] << " degrees\n";
  EXPECT_LT(errors[vtkShadeKitPolyDataNormals::NEWELL], 1e-3);
  EXPECT_LT(errors[vtkShadeKitPolyDataNormals::TRIANGLE], 1e-3);
  EXPECT_GT(errors[vtkShadeKitPolyDataNormals::THREE_VERTEX], 0.1) << "the lecture's warning";
}

TEST(PolyDataNormals, AFeatureAngleKeepsACubeFaceted)
{
  // A cube with shared corners: without splitting each corner's normal is the diagonal (the
  // lecture's complaint about smoothing an edge that should stay); with a 30 degree feature
  // angle each face gets its own corners and its own normal.
  vtkNew<vtkCubeSource> cube;
  auto mesh = Triangulated(cube);
  ASSERT_EQ(mesh->GetNumberOfPoints(), 8);
  const auto smooth = Normals(mesh, vtkShadeKitPolyDataNormals::ANGLE);
  EXPECT_EQ(smooth->GetNumberOfPoints(), 8);
  for (vtkIdType i = 0; i < 8; ++i)
  {
    double p[3], n[3];
    smooth->GetPoint(i, p);
    smooth->GetPointData()->GetNormals()->GetTuple(i, n);
    EXPECT_LT(vtkShadeKitNormals::AngleBetween(vec3(n[0], n[1], n[2]), normalize(vec3(p[0], p[1], p[2]))), 1e-9);
  }
  const auto faceted = Normals(mesh, vtkShadeKitPolyDataNormals::ANGLE, 30);
  EXPECT_EQ(faceted->GetNumberOfPoints(), 24);
  EXPECT_EQ(Count(faceted, "SplitVertices"), 16);
  vtkDataArray* cellNormals = faceted->GetCellData()->GetNormals();
  const vtkIdType* ids = nullptr;
  vtkIdType size = 0;
  vtkIdType cell = 0;
  for (faceted->GetPolys()->InitTraversal(); faceted->GetPolys()->GetNextCell(size, ids); ++cell)
  {
    double face[3];
    cellNormals->GetTuple(cell, face);
    for (vtkIdType k = 0; k < size; ++k)
    {
      double n[3];
      faceted->GetPointData()->GetNormals()->GetTuple(ids[k], n);
      EXPECT_LT(vtkShadeKitNormals::AngleBetween(vec3(n[0], n[1], n[2]), vec3(face[0], face[1], face[2])), 1e-9);
    }
  }
  // 180 degrees never splits; 0 splits every edge of a curved surface.
  EXPECT_EQ(Normals(mesh, vtkShadeKitPolyDataNormals::ANGLE, 180)->GetNumberOfPoints(), 8);
}

TEST(PolyDataNormals, FacesAreTurnedConsistentlyAndOutwards)
{
  vtkNew<vtkSphereSource> sphere;
  sphere->SetThetaResolution(24);
  sphere->SetPhiResolution(13);
  auto mesh = Triangulated(sphere);
  // Reverse every third face, and then the whole mesh inside out.
  for (bool insideOut : { false, true })
  {
    vtkNew<vtkCellArray> polys;
    const vtkIdType* ids = nullptr;
    vtkIdType size = 0;
    vtkIdType cell = 0, reversed = 0;
    for (mesh->GetPolys()->InitTraversal(); mesh->GetPolys()->GetNextCell(size, ids); ++cell)
    {
      std::vector<vtkIdType> c(ids, ids + size);
      if (insideOut || cell % 3 == 0)
      {
        std::reverse(c.begin(), c.end());
        ++reversed;
      }
      polys->InsertNextCell(size, c.data());
    }
    vtkNew<vtkPolyData> scrambled;
    scrambled->SetPoints(mesh->GetPoints());
    scrambled->SetPolys(polys);
    vtkNew<vtkShadeKitPolyDataNormals> filter;
    filter->SetInputData(scrambled);
    filter->Update();
    EXPECT_EQ(filter->GetFlippedFaces(), reversed);
    vtkPolyData* out = filter->GetOutput();
    for (vtkIdType i = 0; i < out->GetNumberOfPoints(); ++i)
    {
      double p[3], n[3];
      out->GetPoint(i, p);
      out->GetPointData()->GetNormals()->GetTuple(i, n);
      EXPECT_GT(vtkMath::Dot(p, n) / vtkMath::Norm(p), 0.9) << "outwards at point " << i;
    }
  }
}

TEST(PolyDataNormals, DegenerateInputIsCountedAndNeverNaN)
{
  // Two good triangles and, around them: a zero-area triangle (collinear corners), one with a
  // repeated vertex, one touching a NaN point, and a fin making an edge non-manifold.
  vtkNew<vtkPoints> points;
  const double nan = std::nan("");
  const double coordinates[][3] = { { 0, 0, 0 }, { 1, 0, 0 },   { 1, 1, 0 },    { 0, 1, 0 },
                                    { 2, 2, 0 }, { nan, 0, 0 }, { 0.5, 0.5, 1 } };
  for (const auto& c : coordinates)
  {
    points->InsertNextPoint(c);
  }
  vtkNew<vtkCellArray> polys;
  const vtkIdType faces[][3] = { { 0, 1, 2 }, { 0, 2, 3 }, { 0, 2, 4 }, { 1, 1, 2 }, { 1, 5, 2 }, { 0, 2, 6 } };
  for (const auto& f : faces)
  {
    polys->InsertNextCell(3, f);
  }
  vtkNew<vtkPolyData> mesh;
  mesh->SetPoints(points);
  mesh->SetPolys(polys);
  vtkNew<vtkShadeKitPolyDataNormals> filter;
  filter->SetInputData(mesh);
  filter->Update();
  EXPECT_EQ(filter->GetDegenerateFaces(), 2); // collinear, and the repeated vertex's
  EXPECT_EQ(filter->GetRepeatedVertices(), 1);
  EXPECT_EQ(filter->GetNonFinitePoints(), 1);
  EXPECT_EQ(filter->GetNonFiniteFaces(), 1);
  EXPECT_EQ(filter->GetNonManifoldEdges(), 1); // 0-2: the two good faces and the fin
  vtkPolyData* out = filter->GetOutput();
  EXPECT_EQ(Count(out, "DegenerateFaces"), 2);
  EXPECT_EQ(Count(out, "NonManifoldEdges"), 1);
  for (vtkDataArray* normals : { out->GetPointData()->GetNormals(), out->GetCellData()->GetNormals() })
  {
    ASSERT_NE(normals, nullptr);
    for (vtkIdType i = 0; i < normals->GetNumberOfTuples(); ++i)
    {
      double n[3];
      normals->GetTuple(i, n);
      EXPECT_TRUE(std::isfinite(n[0]) && std::isfinite(n[1]) && std::isfinite(n[2])) << i;
      EXPECT_NEAR(vtkMath::Norm(n), 1.0, 1e-6) << i;
    }
  }
  double n[3];
  out->GetPointData()->GetNormals()->GetTuple(1, n); // only good faces (and skipped ones) meet here
  EXPECT_NEAR(n[2], 1.0, 1e-9);
}

TEST(ParametricSurface, CrossProductOfTheDerivativesWithPolesHandled)
{
  // A unit sphere as a parametric ellipsoid: dP/du vanishes at both poles (every u is the same
  // point there); the normal is the limit from inside the domain, the radial direction.
  vtkNew<vtkParametricEllipsoid> sphere;
  for (bool differences : { false, true })
  {
    vtkNew<vtkShadeKitParametricSurface> surface;
    surface->SetParametricFunction(sphere);
    surface->SetUResolution(33);
    surface->SetVResolution(17);
    surface->SetFiniteDifferences(differences);
    surface->Update();
    vtkPolyData* out = surface->GetOutput();
    EXPECT_EQ(surface->GetDegeneratePoints(), 2 * 33) << "both poles, once per u";
    double worst = 0, side = 0;
    for (vtkIdType i = 0; i < out->GetNumberOfPoints(); ++i)
    {
      double p[3], n[3];
      out->GetPoint(i, p);
      out->GetPointData()->GetNormals()->GetTuple(i, n);
      ASSERT_TRUE(std::isfinite(n[0]) && std::isfinite(n[1]) && std::isfinite(n[2])) << i;
      const vec3 radial = normalize(vec3(p[0], p[1], p[2])), normal(n[0], n[1], n[2]);
      side = side == 0 ? vtkShadeKitGeometry::dot(radial, normal) : side;
      // Every normal on the same side as the first: one orientation over the whole surface.
      EXPECT_GT(vtkShadeKitGeometry::dot(radial, normal) * side, 0) << i;
      worst = std::max(worst, vtkShadeKitNormals::AngleBetween(side > 0 ? normal : -normal, radial));
    }
    std::cout << (differences ? "central differences" : "analytic derivatives") << ": worst " << worst << " degrees\n";
    EXPECT_LT(worst, differences ? 0.01 : 0.001); // (the poles: a step of 1e-6 of the domain away)
  }
}

TEST(ImplicitNormals, TheGradientAnalyticallyAndOnAnAnisotropicGrid)
{
  // An ellipsoid x^2 + (y/0.6)^2 + (z/0.3)^2 = 1: points on it from the grid mesh, normals from
  // vtkQuadric's analytic gradient and from the field sampled on voxels of 0.02 x 0.02 x 0.05.
  auto mesh = Grid(48, true,
                   [](double u, double v)
                   { return vec3(std::sin(v) * std::cos(u), 0.6 * std::sin(v) * std::sin(u), 0.3 * std::cos(v)); });
  const auto exact = [](const vec3& p) { return normalize(vec3(p.x, p.y / 0.36, p.z / 0.09)); };
  vtkNew<vtkQuadric> quadric;
  quadric->SetCoefficients(1, 1 / 0.36, 1 / 0.09, 0, 0, 0, 0, 0, 0, -1);
  vtkNew<vtkShadeKitImplicitNormals> analytic;
  analytic->SetInputData(mesh);
  analytic->SetImplicitFunction(quadric);
  analytic->Update();
  EXPECT_LT(NormalError(analytic->GetOutput(), exact).second, 1e-5); // the normals are stored as floats

  std::vector<double> errors;
  for (double h : { 0.04, 0.02, 0.01 })
  {
    vtkNew<vtkImageData> field;
    const double spacing[3] = { h, h, 2.5 * h };
    const int dims[3] = { int(2.4 / spacing[0]) + 1, int(1.6 / spacing[1]) + 1, int(1.0 / spacing[2]) + 1 };
    field->SetDimensions(dims);
    field->SetSpacing(spacing);
    field->SetOrigin(-1.2, -0.8, -0.5);
    field->AllocateScalars(VTK_DOUBLE, 1);
    for (int k = 0; k < dims[2]; ++k)
    {
      for (int j = 0; j < dims[1]; ++j)
      {
        for (int i = 0; i < dims[0]; ++i)
        {
          double p[3];
          const int ijk[3] = { i, j, k };
          field->GetPoint(field->ComputePointId(const_cast<int*>(ijk)), p);
          // Not a polynomial (central differences would be exact for the quadric itself): an
          // ellipsoidal distance, whose zero set is the same ellipsoid.
          field->SetScalarComponentFromDouble(i, j, k, 0, std::sqrt(quadric->EvaluateFunction(p) + 1) - 1);
        }
      }
    }
    vtkNew<vtkShadeKitImplicitNormals> sampled;
    sampled->SetInputData(mesh);
    sampled->SetField(field);
    sampled->Update();
    EXPECT_EQ(sampled->GetZeroGradients(), 0);
    errors.push_back(NormalError(sampled->GetOutput(), exact).first);
    std::cout << "field at " << h << " x " << h << " x " << 2.5 * h << ": mean error " << errors.back() << " degrees\n";
  }
  EXPECT_LT(errors[2], 0.1);
  EXPECT_LT(errors[2], errors[0] / 3) << "the error falls as the voxels shrink";
}

TEST(ImplicitNormals, ZeroGradientsKeepAFiniteNormal)
{
  vtkNew<vtkSphereSource> sphere;
  sphere->Update();
  vtkNew<vtkImageData> flat; // a plateau: the gradient is zero everywhere
  flat->SetDimensions(8, 8, 8);
  flat->SetSpacing(0.2, 0.2, 0.2);
  flat->SetOrigin(-0.7, -0.7, -0.7);
  flat->AllocateScalars(VTK_FLOAT, 1);
  flat->GetPointData()->GetScalars()->Fill(3.0);
  vtkNew<vtkShadeKitImplicitNormals> normals;
  normals->SetInputConnection(sphere->GetOutputPort());
  normals->SetField(flat);
  normals->Update();
  EXPECT_EQ(normals->GetZeroGradients(), sphere->GetOutput()->GetNumberOfPoints());
  vtkDataArray* out = normals->GetOutput()->GetPointData()->GetNormals();
  vtkDataArray* kept = sphere->GetOutput()->GetPointData()->GetNormals();
  for (vtkIdType i = 0; i < out->GetNumberOfTuples(); ++i)
  {
    for (int c = 0; c < 3; ++c)
    {
      EXPECT_EQ(out->GetComponent(i, c), kept->GetComponent(i, c)) << "the point keeps its normal";
    }
  }
  // Zero spacing is an error, not a division by zero.
  flat->SetSpacing(0.2, 0.0, 0.2);
  normals->Modified();
  normals->Update();
  EXPECT_EQ(normals->GetOutput()->GetNumberOfPoints(), 0);
}

TEST(PolyDataNormals, ASliverIsNotDegenerateAndAStraightTriangleIs)
{
  // CGAL's exact predicate decides: a triangle 1e-12 high is a valid face with the exact normal;
  // one whose third corner is exactly on the first edge has no normal of its own.
  for (double height : { 1e-12, 0.0 })
  {
    vtkNew<vtkPoints> points;
    points->SetDataTypeToDouble();
    points->InsertNextPoint(0, 0, 0);
    points->InsertNextPoint(1, 0, 0);
    points->InsertNextPoint(0.5, height, 0);
    vtkNew<vtkCellArray> polys;
    const vtkIdType t[3] = { 0, 1, 2 };
    polys->InsertNextCell(3, t);
    vtkNew<vtkPolyData> mesh;
    mesh->SetPoints(points);
    mesh->SetPolys(polys);
    vtkNew<vtkShadeKitPolyDataNormals> filter;
    filter->SetInputData(mesh);
    filter->Update();
    EXPECT_EQ(filter->GetDegenerateFaces(), height > 0 ? 0 : 1) << height;
    double n[3];
    filter->GetOutput()->GetCellData()->GetNormals()->GetTuple(0, n);
    EXPECT_NEAR(n[2], 1.0, 1e-12) << height << ": the sliver's exact normal, or the fallback";
  }
}
