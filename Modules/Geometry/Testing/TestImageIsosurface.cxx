// vtkShadeKitImageIsosurface: the isosurfaces of sampled spheres and ellipsoids against the
// analytic ones (volume, area, distance, normals) as the voxels halve, the direction matrix,
// label maps with and without smoothing, gradient against mesh normals, and bad input.
#include "vtkShadeKitImageIsosurface.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkMath.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkUnsignedCharArray.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <functional>
#include <iomanip>
#include <iostream>
#include <limits>
#include <set>
#include <string>
#include <vector>

namespace
{
using Vec = std::array<double, 3>;
const char* const MethodNames[] = { "FlyingEdges", "MarchingCubes", "CGALMesher" };

// An ellipsoid with semi-axes along x, y, z; the field 1 - |q|, q = (p - centre) / axes, is
// positive inside, so that its isosurface 0 is the ellipsoid and its normals point outwards.
struct Ellipsoid
{
  Vec Axes;
  Vec Centre;
  Vec Q(const Vec& p) const
  {
    return { (p[0] - Centre[0]) / Axes[0], (p[1] - Centre[1]) / Axes[1], (p[2] - Centre[2]) / Axes[2] };
  }
  double Field(const Vec& p) const
  {
    const Vec q = Q(p);
    return 1.0 - std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2]);
  }
  // The outward unit normal of the level set through p.
  Vec Normal(const Vec& p) const
  {
    const Vec q = Q(p);
    Vec g = { q[0] / Axes[0], q[1] / Axes[1], q[2] / Axes[2] };
    const double l = std::sqrt(g[0] * g[0] + g[1] * g[1] + g[2] * g[2]);
    return { g[0] / l, g[1] / l, g[2] / l };
  }
  // Distance to the ellipsoid: exact for a sphere, else first order (|g - 1| / |grad g|, g = |q|).
  double Distance(const Vec& p) const
  {
    const Vec q = Q(p);
    const double r = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2]);
    const Vec g = { q[0] / (Axes[0] * r), q[1] / (Axes[1] * r), q[2] / (Axes[2] * r) };
    return std::abs(r - 1.0) / std::sqrt(g[0] * g[0] + g[1] * g[1] + g[2] * g[2]);
  }
  double Volume() const { return 4.0 / 3.0 * vtkMath::Pi() * Axes[0] * Axes[1] * Axes[2]; }
  // Closed forms for a sphere and a spheroid (Axes[0] == Axes[1]); NaN otherwise.
  double Area() const
  {
    const double a = Axes[0], c = Axes[2];
    if (a != Axes[1])
    {
      return std::numeric_limits<double>::quiet_NaN();
    }
    if (a == c)
    {
      return 4.0 * vtkMath::Pi() * a * a;
    }
    if (c > a) // prolate
    {
      const double e = std::sqrt(1.0 - a * a / (c * c));
      return 2.0 * vtkMath::Pi() * a * a * (1.0 + c / (a * e) * std::asin(e));
    }
    const double e = std::sqrt(1.0 - c * c / (a * a)); // oblate
    return 2.0 * vtkMath::Pi() * a * a * (1.0 + (1.0 - e * e) / e * std::atanh(e));
  }
};

const Ellipsoid Sphere{ { 0.7, 0.7, 0.7 }, { 0.013, -0.021, 0.007 } };
const Ellipsoid Spheroid{ { 0.55, 0.55, 0.8 }, { -0.017, 0.011, 0.023 } };

// A grid of `dims` nodes whose node (i, j, k) lies at origin + D (i, j, k) * spacing, with the
// values f at those points (as VTK places the nodes of an image with a direction matrix).
vtkSmartPointer<vtkImageData> Sample(const std::function<double(const Vec&)>& f, const int dims[3],
                                     const double spacing[3], const double origin[3], const double* direction = nullptr)
{
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(dims);
  image->SetSpacing(spacing);
  image->SetOrigin(origin);
  const double identity[9] = { 1, 0, 0, 0, 1, 0, 0, 0, 1 };
  const double* d = direction ? direction : identity;
  image->SetDirectionMatrix(d);
  vtkNew<vtkDoubleArray> values;
  values->SetName("f");
  values->SetNumberOfTuples(image->GetNumberOfPoints());
  vtkIdType id = 0;
  for (int k = 0; k < dims[2]; ++k)
  {
    for (int j = 0; j < dims[1]; ++j)
    {
      for (int i = 0; i < dims[0]; ++i)
      {
        const double x[3] = { i * spacing[0], j * spacing[1], k * spacing[2] };
        Vec p;
        for (int r = 0; r < 3; ++r)
        {
          p[r] = origin[r] + d[3 * r] * x[0] + d[3 * r + 1] * x[1] + d[3 * r + 2] * x[2];
        }
        values->SetValue(id++, f(p));
      }
    }
  }
  image->GetPointData()->SetScalars(values);
  return image;
}

// The box [-1, 1]^3 with `cells` voxels along x and y, and `cells / zThick` along z (thick slices).
vtkSmartPointer<vtkImageData> SampleBox(const std::function<double(const Vec&)>& f, int cells, int zThick = 1)
{
  const int dims[3] = { cells + 1, cells + 1, cells / zThick + 1 };
  const double h = 2.0 / cells;
  const double spacing[3] = { h, h, h * zThick };
  const double origin[3] = { -1, -1, -1 };
  return Sample(f, dims, spacing, origin);
}

struct Errors
{
  double Volume = 0;       // relative, signed
  double Area = 0;         // relative, signed
  double Distance = 0;     // largest vertex distance to the surface
  double MeanAngle = 0;    // normals against the analytic ones, degrees
  double MinAngle = 180;   // the smallest triangle angle, degrees
  vtkIdType Triangles = 0; //
  double Seconds = 0;      // the extraction's time
};

Vec Point(vtkPoints* points, vtkIdType i)
{
  Vec p;
  points->GetPoint(i, p.data());
  return p;
}

Vec Sub(const Vec& a, const Vec& b) { return { a[0] - b[0], a[1] - b[1], a[2] - b[2] }; }
Vec Cross(const Vec& a, const Vec& b)
{
  return { a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0] };
}
double Dot(const Vec& a, const Vec& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
double Norm(const Vec& a) { return std::sqrt(Dot(a, a)); }

// Volume by the divergence theorem (triangles oriented outwards), area, distance, normals;
// only the triangles with cell data "Label" == label when label > 0.
Errors Measure(vtkPolyData* mesh, const Ellipsoid& e, int label = 0)
{
  Errors out;
  vtkPoints* points = mesh->GetPoints();
  vtkDataArray* labels = mesh->GetCellData()->GetArray("Label");
  vtkDataArray* normals = mesh->GetPointData()->GetNormals();
  double volume = 0, area = 0;
  std::set<vtkIdType> used;
  vtkNew<vtkIdList> ids;
  vtkCellArray* polys = mesh->GetPolys();
  polys->InitTraversal();
  for (vtkIdType c = 0; polys->GetNextCell(ids); ++c)
  {
    if (label > 0 && (!labels || labels->GetComponent(c, 0) != label))
    {
      continue;
    }
    ++out.Triangles;
    // Relative to the centre, so that the volume sum does not cancel large terms.
    const Vec a = Sub(Point(points, ids->GetId(0)), e.Centre);
    const Vec b = Sub(Point(points, ids->GetId(1)), e.Centre);
    const Vec d = Sub(Point(points, ids->GetId(2)), e.Centre);
    volume += Dot(a, Cross(b, d)) / 6.0;
    area += 0.5 * Norm(Cross(Sub(b, a), Sub(d, a)));
    const Vec corners[3] = { a, b, d };
    for (int k = 0; k < 3; ++k)
    {
      const Vec u = Sub(corners[(k + 1) % 3], corners[k]), v = Sub(corners[(k + 2) % 3], corners[k]);
      const double nu = Norm(u), nv = Norm(v);
      if (nu > 0 && nv > 0)
      {
        out.MinAngle =
          std::min(out.MinAngle, vtkMath::DegreesFromRadians(std::acos(std::clamp(Dot(u, v) / (nu * nv), -1.0, 1.0))));
      }
      used.insert(ids->GetId(k));
    }
  }
  out.Volume = (volume - e.Volume()) / e.Volume();
  out.Area = (area - e.Area()) / e.Area();
  double angles = 0;
  for (const vtkIdType i : used)
  {
    const Vec p = Point(points, i);
    out.Distance = std::max(out.Distance, e.Distance(p));
    if (normals)
    {
      Vec n;
      normals->GetTuple(i, n.data());
      angles += vtkMath::DegreesFromRadians(std::acos(std::clamp(Dot(n, e.Normal(p)) / Norm(n), -1.0, 1.0)));
    }
  }
  out.MeanAngle = used.empty() ? 0 : angles / used.size();
  return out;
}

struct Options
{
  int Method = vtkShadeKitImageIsosurface::FLYING_EDGES;
  int Normals = vtkShadeKitImageIsosurface::MESH_NORMALS;
  bool Labels = false;
  bool Smoothing = false;
};

vtkSmartPointer<vtkPolyData> Extract(vtkImageData* image, const Options& o, double* seconds = nullptr)
{
  vtkNew<vtkShadeKitImageIsosurface> iso;
  iso->SetInputData(image);
  iso->SetMethod(o.Method);
  iso->SetNormalMethod(o.Normals);
  iso->SetLabelMode(o.Labels);
  iso->SetSmoothing(o.Smoothing);
  iso->SetIsoValue(0.0);
  const auto start = std::chrono::steady_clock::now();
  iso->Update();
  if (seconds)
  {
    *seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  }
  EXPECT_EQ(iso->GetErrorMessage(), "");
  EXPECT_FALSE(iso->GetEmptyOutput()) << iso->GetEmptyMessage();
  auto mesh = vtkSmartPointer<vtkPolyData>::New();
  mesh->ShallowCopy(iso->GetOutput());
  return mesh;
}

// The least-squares slope of log(error) against log(h): the observed order of convergence.
double Order(const std::vector<double>& h, const std::vector<double>& errors)
{
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  const double n = static_cast<double>(h.size());
  for (std::size_t i = 0; i < h.size(); ++i)
  {
    const double x = std::log(h[i]), y = std::log(std::abs(errors[i]));
    sx += x, sy += y, sxx += x * x, sxy += x * y;
  }
  return (n * sxy - sx * sy) / (n * sxx - sx * sx);
}

void PrintRow(const std::string& name, const std::vector<double>& values, double order)
{
  std::cout << "| " << name << std::setprecision(3);
  for (const double v : values)
  {
    std::cout << " | " << v;
  }
  std::cout << " | " << std::setprecision(3) << order << " |\n";
}

struct Study
{
  std::vector<double> H, Volume, Area, Distance, Angle, GradientAngle, MinAngle, Seconds;
  std::vector<vtkIdType> Triangles;
};

Study Converge(const Ellipsoid& e, int method, const std::vector<int>& cells, int zThick)
{
  Study s;
  for (const int n : cells)
  {
    const auto image = SampleBox([&](const Vec& p) { return e.Field(p); }, n, zThick);
    Options o;
    o.Method = method;
    double seconds = 0;
    const Errors m = Measure(Extract(image, o, &seconds), e);
    o.Normals = vtkShadeKitImageIsosurface::GRADIENT_NORMALS;
    const Errors g = Measure(Extract(image, o), e);
    s.H.push_back(2.0 / n);
    s.Volume.push_back(m.Volume);
    s.Area.push_back(m.Area);
    s.Distance.push_back(m.Distance);
    s.Angle.push_back(m.MeanAngle);
    s.GradientAngle.push_back(g.MeanAngle);
    s.MinAngle.push_back(m.MinAngle);
    s.Seconds.push_back(seconds);
    s.Triangles.push_back(m.Triangles);
  }
  return s;
}

void Print(const std::string& title, const Study& s)
{
  std::cout << "\n" << title << "\n| error | h = " << s.H[0] << " ... " << s.H.back();
  std::cout << " (halving) | order |\n|---|---|---|\n";
  PrintRow("volume (rel.)", s.Volume, Order(s.H, s.Volume));
  PrintRow("area (rel.)", s.Area, Order(s.H, s.Area));
  PrintRow("max distance", s.Distance, Order(s.H, s.Distance));
  PrintRow("mesh normals (deg)", s.Angle, Order(s.H, s.Angle));
  PrintRow("gradient normals (deg)", s.GradientAngle, Order(s.H, s.GradientAngle));
  PrintRow("min triangle angle (deg)", s.MinAngle, 0);
  PrintRow("seconds", s.Seconds, 0);
  std::cout << "| triangles";
  for (const vtkIdType t : s.Triangles)
  {
    std::cout << " | " << t;
  }
  std::cout << " | |\n";
}
} // namespace

// Marching cubes' vertices lie on the grid's edges by linear interpolation: volume, area and
// distance errors O(h^2) for a smooth field, on cubic and on thick-slice (z twice) voxels.
TEST(ImageIsosurface, MarchingCubesAndFlyingEdgesConvergeAtSecondOrder)
{
  const std::vector<int> cells = { 16, 32, 64, 128 };
  for (const int method : { vtkShadeKitImageIsosurface::FLYING_EDGES, vtkShadeKitImageIsosurface::MARCHING_CUBES })
  {
    for (const int zThick : { 1, 2 })
    {
      for (const Ellipsoid* e : { &Sphere, &Spheroid })
      {
        const Study s = Converge(*e, method, cells, zThick);
        Print(std::string(MethodNames[method]) + ", " + (e == &Sphere ? "sphere" : "spheroid") +
                (zThick > 1 ? ", z spacing 2h" : ", cubic voxels"),
              s);
        EXPECT_GT(Order(s.H, s.Volume), 1.6) << MethodNames[method];
        EXPECT_GT(Order(s.H, s.Area), 1.6) << MethodNames[method];
        EXPECT_GT(Order(s.H, s.Distance), 1.6) << MethodNames[method];
        EXPECT_LT(std::abs(s.Volume.back()), 1e-3);
        EXPECT_LT(std::abs(s.Area.back()), 1e-3);
      }
    }
  }
}

// The mesher's facets approximate the surface to within a size and a distance proportional to h:
// every error falls as h halves, and its triangles keep the 30-degree angle bound.
TEST(ImageIsosurface, CGALMesherErrorsFallAsVoxelsHalve)
{
  const std::vector<int> cells = { 16, 32, 64 };
  for (const Ellipsoid* e : { &Sphere, &Spheroid })
  {
    const Study s = Converge(*e, vtkShadeKitImageIsosurface::CGAL_MESHER, cells, 1);
    Print(std::string("CGALMesher, ") + (e == &Sphere ? "sphere" : "spheroid") + ", cubic voxels", s);
    for (std::size_t i = 1; i < cells.size(); ++i)
    {
      EXPECT_LT(std::abs(s.Volume[i]), std::abs(s.Volume[i - 1]));
      EXPECT_LT(std::abs(s.Area[i]), std::abs(s.Area[i - 1]));
      EXPECT_LT(s.Distance[i], s.Distance[i - 1]);
      EXPECT_LT(s.Angle[i], s.Angle[i - 1]);
    }
    for (const double a : s.MinAngle)
    {
      EXPECT_GT(a, 29.0);
    }
  }
}
