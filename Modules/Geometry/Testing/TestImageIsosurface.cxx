// vtkShadeKitImageIsosurface: the isosurfaces of sampled spheres and ellipsoids against the
// analytic ones (volume, area, distance, normals) as the voxels halve, the direction matrix,
// label maps with and without smoothing, gradient against mesh normals, and bad input.
#include "vtkShadeKitImageIsosurface.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFloatArray.h"
#include "vtkIdList.h"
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
#include <map>
#include <set>
#include <string>
#include <utility>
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

Vec Sub(const Vec& a, const Vec& b)
{
  return { a[0] - b[0], a[1] - b[1], a[2] - b[2] };
}
Vec Cross(const Vec& a, const Vec& b)
{
  return { a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0] };
}
double Dot(const Vec& a, const Vec& b)
{
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}
double Norm(const Vec& a)
{
  return std::sqrt(Dot(a, a));
}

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
  const std::vector<int> cells = { 16, 32, 64, 128 };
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

// At the coarsest grid, the field's gradient at the vertices is a better normal than the
// average of marching cubes' (or the mesher's) triangle normals.
TEST(ImageIsosurface, GradientNormalsBeatMeshNormalsOnCoarseGrids)
{
  for (const int method : { vtkShadeKitImageIsosurface::FLYING_EDGES, vtkShadeKitImageIsosurface::MARCHING_CUBES,
                            vtkShadeKitImageIsosurface::CGAL_MESHER })
  {
    for (const int zThick : { 1, 2 })
    {
      for (const Ellipsoid* e : { &Sphere, &Spheroid })
      {
        const Study s = Converge(*e, method, { 16 }, zThick);
        std::cout << MethodNames[method] << (e == &Sphere ? ", sphere" : ", spheroid") << ", z spacing " << zThick
                  << "h, h = 0.125: mean normal error, mesh " << s.Angle[0] << " deg, gradient " << s.GradientAngle[0]
                  << " deg\n";
        EXPECT_LT(s.GradientAngle[0], s.Angle[0]);
      }
    }
  }
}

// A rotated, shifted, anisotropic grid sampling a world-aligned ellipsoid gives the world
// ellipsoid back: points by origin + D (index * spacing), normals turned with them. Ignoring the
// direction puts the surface elsewhere, which the same measure sees.
TEST(ImageIsosurface, DirectionMatrixPlacesTheSurface)
{
  const Ellipsoid e{ { 0.45, 0.6, 0.8 }, { 0.3, -0.2, 0.1 } };
  const double a = vtkMath::RadiansFromDegrees(30.0), b = vtkMath::RadiansFromDegrees(25.0);
  // Rz(a) Rx(b), row-major.
  const double rz[3][3] = { { std::cos(a), -std::sin(a), 0 }, { std::sin(a), std::cos(a), 0 }, { 0, 0, 1 } };
  const double rx[3][3] = { { 1, 0, 0 }, { 0, std::cos(b), -std::sin(b) }, { 0, std::sin(b), std::cos(b) } };
  double r[3][3];
  vtkMath::Multiply3x3(rz, rx, r);
  const double direction[9] = { r[0][0], r[0][1], r[0][2], r[1][0], r[1][1], r[1][2], r[2][0], r[2][1], r[2][2] };
  const double h = 2.2 / 48;
  const double spacing[3] = { h, 1.1 * h, 1.5 * h };
  const int dims[3] = { 49, 45, 33 };
  // The grid's centre on the ellipsoid's centre.
  const double half[3] = { 0.5 * (dims[0] - 1) * spacing[0], 0.5 * (dims[1] - 1) * spacing[1],
                           0.5 * (dims[2] - 1) * spacing[2] };
  double turned[3];
  vtkMath::Multiply3x3(r, half, turned);
  const double origin[3] = { e.Centre[0] - turned[0], e.Centre[1] - turned[1], e.Centre[2] - turned[2] };
  const auto image = Sample([&](const Vec& p) { return e.Field(p); }, dims, spacing, origin, direction);
  for (const int method : { vtkShadeKitImageIsosurface::FLYING_EDGES, vtkShadeKitImageIsosurface::MARCHING_CUBES,
                            vtkShadeKitImageIsosurface::CGAL_MESHER })
  {
    Options o;
    o.Method = method;
    const Errors m = Measure(Extract(image, o), e);
    o.Normals = vtkShadeKitImageIsosurface::GRADIENT_NORMALS;
    const Errors g = Measure(Extract(image, o), e);
    std::cout << MethodNames[method] << " on the rotated grid: volume " << m.Volume << ", distance " << m.Distance
              << ", normals mesh " << m.MeanAngle << " deg, gradient " << g.MeanAngle << " deg\n";
    EXPECT_LT(std::abs(m.Volume), 0.05) << MethodNames[method];
    EXPECT_LT(m.Distance, 0.1 * h) << MethodNames[method];
    EXPECT_LT(m.MeanAngle, 3.0) << MethodNames[method];
    EXPECT_LT(g.MeanAngle, 1.0) << MethodNames[method];
  }
  // A reflection (x mirrored, then rotated): the same checks, and the winding stays outward (the
  // volume's sign).
  const double mirrored[9] = { -r[0][0], r[0][1], r[0][2], -r[1][0], r[1][1], r[1][2], -r[2][0], r[2][1], r[2][2] };
  double shifted[3];
  const double flip[3] = { -half[0], half[1], half[2] };
  vtkMath::Multiply3x3(r, flip, shifted);
  const double mirrorOrigin[3] = { e.Centre[0] - shifted[0], e.Centre[1] - shifted[1], e.Centre[2] - shifted[2] };
  const auto reflected = Sample([&](const Vec& p) { return e.Field(p); }, dims, spacing, mirrorOrigin, mirrored);
  for (const int method : { vtkShadeKitImageIsosurface::FLYING_EDGES, vtkShadeKitImageIsosurface::CGAL_MESHER })
  {
    Options o;
    o.Method = method;
    const Errors m = Measure(Extract(reflected, o), e);
    std::cout << MethodNames[method] << " on the reflected grid: volume " << m.Volume << ", distance " << m.Distance
              << ", normals " << m.MeanAngle << " deg\n";
    EXPECT_LT(std::abs(m.Volume), 0.05) << MethodNames[method];
    EXPECT_LT(m.Distance, 0.1 * h) << MethodNames[method];
    EXPECT_LT(m.MeanAngle, 3.0) << MethodNames[method];
  }
  image->SetDirectionMatrix(1, 0, 0, 0, 1, 0, 0, 0, 1);
  const Errors ignored = Measure(Extract(image, Options()), e);
  std::cout << "the same grid without its direction: distance " << ignored.Distance << "\n";
  EXPECT_GT(ignored.Distance, 0.1);
}

namespace
{
// Two labelled balls (1 and 2) in a uint8 segmentation of [-1, 1]^3, 64 voxels a side.
const Ellipsoid BallOne{ { 0.38, 0.38, 0.38 }, { -0.45, 0.02, 0.01 } };
const Ellipsoid BallTwo{ { 0.33, 0.33, 0.33 }, { 0.47, -0.03, 0.02 } };

vtkSmartPointer<vtkImageData> TwoBalls(int cells, int zThick)
{
  const auto grey = SampleBox(
    [](const Vec& p) { return BallOne.Field(p) > 0 ? 1.0
                         : BallTwo.Field(p) > 0    ? 2.0
                                                   : 0.0; }, cells, zThick);
  vtkNew<vtkUnsignedCharArray> labels;
  labels->SetName("labels");
  vtkDataArray* values = grey->GetPointData()->GetScalars();
  labels->SetNumberOfTuples(values->GetNumberOfTuples());
  for (vtkIdType i = 0; i < values->GetNumberOfTuples(); ++i)
  {
    labels->SetValue(i, static_cast<unsigned char>(values->GetComponent(i, 0)));
  }
  grey->GetPointData()->SetScalars(labels);
  return grey;
}
} // namespace

// A label map gives one closed surface per label, each near its ball's volume; smoothing takes
// the staircase of the binary voxels away (area and normals closer to the ball's).
TEST(ImageIsosurface, LabelMapsGiveOneSurfacePerLabel)
{
  for (const int zThick : { 1, 2 })
  {
    const auto image = TwoBalls(64, zThick);
    std::cout << "\nLabel map, 64 voxels a side, z spacing " << zThick << "h\n";
    std::cout << "| method | smoothing | normals | label | volume | area | max distance | normals (deg) |\n";
    std::cout << "|---|---|---|---|---|---|---|---|\n";
    for (const int method : { vtkShadeKitImageIsosurface::FLYING_EDGES, vtkShadeKitImageIsosurface::MARCHING_CUBES,
                              vtkShadeKitImageIsosurface::CGAL_MESHER })
    {
      Errors plain[2], smooth[2];
      for (const bool smoothing : { false, true })
      {
        for (const int normals :
             { vtkShadeKitImageIsosurface::MESH_NORMALS, vtkShadeKitImageIsosurface::GRADIENT_NORMALS })
        {
          Options o;
          o.Method = method;
          o.Labels = true;
          o.Smoothing = smoothing;
          o.Normals = normals;
          const auto mesh = Extract(image, o);
          vtkDataArray* labels = mesh->GetCellData()->GetArray("Label");
          ASSERT_NE(labels, nullptr);
          std::set<int> seen;
          for (vtkIdType c = 0; c < labels->GetNumberOfTuples(); ++c)
          {
            seen.insert(static_cast<int>(labels->GetComponent(c, 0)));
          }
          EXPECT_EQ(seen, (std::set<int>{ 1, 2 })) << MethodNames[method];
          for (int l = 1; l <= 2; ++l)
          {
            const Errors m = Measure(mesh, l == 1 ? BallOne : BallTwo, l);
            std::cout << "| " << MethodNames[method] << " | " << (smoothing ? "on" : "off") << " | "
                      << (normals ? "gradient" : "mesh") << " | " << l << std::setprecision(3) << " | " << m.Volume
                      << " | " << m.Area << " | " << m.Distance << " | " << m.MeanAngle << " |\n";
            EXPECT_LT(std::abs(m.Volume), 0.05) << MethodNames[method] << " label " << l;
            if (normals == vtkShadeKitImageIsosurface::MESH_NORMALS)
            {
              (smoothing ? smooth : plain)[l - 1] = m;
            }
          }
        }
      }
      // What smoothing improves here: the area and the mesh normals. Not the volume (the
      // binary voxels' volume is already within 1 %, and the filter shrinks it a little), nor the
      // largest distance on thick slices.
      for (int l = 0; l < 2; ++l)
      {
        EXPECT_LT(std::abs(smooth[l].Area), 0.25 * std::abs(plain[l].Area)) << MethodNames[method];
        EXPECT_LT(smooth[l].MeanAngle, 0.5 * plain[l].MeanAngle) << MethodNames[method];
      }
    }
  }
}

namespace
{
// Edges not shared by exactly two of the label's triangles, in opposite directions: 0 for a
// closed, consistently oriented surface.
vtkIdType OpenEdges(vtkPolyData* mesh, int label)
{
  std::map<std::pair<vtkIdType, vtkIdType>, int> edges; // +1 for a -> b, -1 for b -> a (a < b)
  std::map<std::pair<vtkIdType, vtkIdType>, int> uses;
  vtkDataArray* labels = mesh->GetCellData()->GetArray("Label");
  vtkNew<vtkIdList> ids;
  vtkCellArray* polys = mesh->GetPolys();
  polys->InitTraversal();
  for (vtkIdType c = 0; polys->GetNextCell(ids); ++c)
  {
    if (labels->GetComponent(c, 0) != label)
    {
      continue;
    }
    for (int k = 0; k < 3; ++k)
    {
      const vtkIdType a = ids->GetId(k), b = ids->GetId((k + 1) % 3);
      const auto key = std::make_pair(std::min(a, b), std::max(a, b));
      edges[key] += a < b ? 1 : -1;
      ++uses[key];
    }
  }
  vtkIdType open = 0;
  for (const auto& e : edges)
  {
    open += e.second != 0 || uses[e.first] != 2;
  }
  return open;
}
} // namespace

// A ball cut in two labels (1 left of x = 0.05, 2 right): two closed surfaces sharing the cut,
// each with its part's volume.
TEST(ImageIsosurface, TouchingLabelsAreEachClosed)
{
  const Ellipsoid ball{ { 0.6, 0.6, 0.6 }, { 0.01, 0.02, -0.015 } };
  const double cut = 0.05;
  const auto grey = SampleBox([&](const Vec& p) { return ball.Field(p) > 0 ? (p[0] < cut ? 1.0 : 2.0) : 0.0; }, 64);
  const double height = ball.Axes[0] - (cut - ball.Centre[0]); // of the right cap
  const double right = vtkMath::Pi() * height * height * (3 * ball.Axes[0] - height) / 3;
  const double expected[2] = { ball.Volume() - right, right };
  for (const int method : { vtkShadeKitImageIsosurface::FLYING_EDGES, vtkShadeKitImageIsosurface::MARCHING_CUBES,
                            vtkShadeKitImageIsosurface::CGAL_MESHER })
  {
    Options o;
    o.Method = method;
    o.Labels = true;
    const auto mesh = Extract(grey, o);
    for (int l = 1; l <= 2; ++l)
    {
      const double volume = (Measure(mesh, ball, l).Volume + 1) * ball.Volume();
      std::cout << MethodNames[method] << ", label " << l << ": volume " << volume << " of " << expected[l - 1]
                << ", open edges " << OpenEdges(mesh, l) << "\n";
      EXPECT_NEAR(volume, expected[l - 1], 0.05 * expected[l - 1]) << MethodNames[method] << " label " << l;
      EXPECT_EQ(OpenEdges(mesh, l), 0) << MethodNames[method] << " label " << l;
    }
  }
}

namespace
{
// The update's error message, with the output checked empty.
std::string ErrorOf(vtkImageData* image, bool labels = false, double iso = 0.0)
{
  vtkNew<vtkShadeKitImageIsosurface> iso_;
  iso_->SetInputData(image);
  iso_->SetLabelMode(labels);
  iso_->SetIsoValue(iso);
  vtkObject::GlobalWarningDisplayOff();
  iso_->Update();
  vtkObject::GlobalWarningDisplayOn();
  EXPECT_EQ(iso_->GetOutput()->GetNumberOfPoints(), 0);
  EXPECT_EQ(iso_->GetOutput()->GetNumberOfCells(), 0);
  return iso_->GetErrorMessage();
}

vtkSmartPointer<vtkImageData> SmallSphere()
{
  return SampleBox([](const Vec& p) { return Sphere.Field(p); }, 16);
}
} // namespace

TEST(ImageIsosurface, BadInputIsNamed)
{
  {
    auto image = SmallSphere();
    image->GetPointData()->SetScalars(nullptr);
    EXPECT_NE(ErrorOf(image).find("no point scalars"), std::string::npos);
  }
  {
    auto image = SmallSphere();
    vtkNew<vtkFloatArray> vectors;
    vectors->SetName("v");
    vectors->SetNumberOfComponents(3);
    vectors->SetNumberOfTuples(image->GetNumberOfPoints());
    vectors->Fill(0.0);
    image->GetPointData()->SetScalars(vectors);
    EXPECT_NE(ErrorOf(image).find("'v' have 3 components"), std::string::npos);
  }
  for (const double bad : { std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity() })
  {
    auto image = SmallSphere();
    image->GetPointData()->GetScalars()->SetComponent(100, 0, bad);
    EXPECT_NE(ErrorOf(image).find("point 100 is NaN or infinite"), std::string::npos);
  }
  {
    const int dims[3] = { 17, 17, 1 };
    const double spacing[3] = { 0.1, 0.1, 0.1 }, origin[3] = { -1, -1, 0 };
    auto image = Sample([](const Vec& p) { return Sphere.Field(p); }, dims, spacing, origin);
    EXPECT_NE(ErrorOf(image).find("17 x 17 x 1 points"), std::string::npos);
  }
  for (const double s : { 0.0, -0.1, std::numeric_limits<double>::quiet_NaN() })
  {
    auto image = SmallSphere();
    image->SetSpacing(0.125, s, 0.125);
    EXPECT_NE(ErrorOf(image).find("spacing must be positive"), std::string::npos) << s;
  }
  {
    auto image = SmallSphere();
    image->SetDirectionMatrix(1, 0, 0, 1, 0, 0, 0, 0, 1);
    EXPECT_NE(ErrorOf(image).find("direction matrix is singular"), std::string::npos);
  }
  {
    auto image = SmallSphere();
    image->SetDimensions(40, 40, 40); // more points than values
    EXPECT_NE(ErrorOf(image).find("values for 64000 points"), std::string::npos);
  }
  EXPECT_NE(ErrorOf(SmallSphere(), false, std::numeric_limits<double>::quiet_NaN()).find("iso value is NaN"),
            std::string::npos);
  EXPECT_NE(ErrorOf(SmallSphere(), true).find("integer labels"), std::string::npos);
  {
    vtkNew<vtkShadeKitImageIsosurface> iso;
    vtkObject::GlobalWarningDisplayOff();
    iso->Update(); // no input: the pipeline refuses before RequestData
    vtkObject::GlobalWarningDisplayOn();
    EXPECT_EQ(iso->GetOutput()->GetNumberOfPoints(), 0);
  }
}

// An iso value outside the field's range, or a label that is not there, is an empty surface,
// not an error; the filter says why.
TEST(ImageIsosurface, EmptySurfacesAreSaid)
{
  for (const int method : { vtkShadeKitImageIsosurface::FLYING_EDGES, vtkShadeKitImageIsosurface::MARCHING_CUBES,
                            vtkShadeKitImageIsosurface::CGAL_MESHER })
  {
    for (const double level : { 5.0, -50.0 })
    {
      vtkNew<vtkShadeKitImageIsosurface> iso;
      iso->SetInputData(SmallSphere());
      iso->SetMethod(method);
      iso->SetIsoValue(level);
      iso->Update();
      const bool above = level > 1.0;
      if (above || method != vtkShadeKitImageIsosurface::CGAL_MESHER)
      {
        EXPECT_EQ(iso->GetErrorMessage(), "");
        EXPECT_TRUE(iso->GetEmptyOutput()) << MethodNames[method] << " " << level;
        EXPECT_NE(iso->GetEmptyMessage().find("gives no surface"), std::string::npos) << iso->GetEmptyMessage();
        EXPECT_EQ(iso->GetOutput()->GetNumberOfCells(), 0);
      }
      else
      {
        // Everything above the level: the mesher closes the region at the grid's box.
        EXPECT_FALSE(iso->GetEmptyOutput()) << iso->GetEmptyMessage();
        EXPECT_GT(iso->GetOutput()->GetNumberOfCells(), 0);
      }
    }
    auto labels = TwoBalls(16, 1);
    vtkNew<vtkShadeKitImageIsosurface> iso;
    iso->SetInputData(labels);
    iso->SetMethod(method);
    iso->LabelModeOn();
    iso->AddLabel(7);
    iso->Update();
    EXPECT_EQ(iso->GetErrorMessage(), "");
    EXPECT_TRUE(iso->GetEmptyOutput());
    EXPECT_NE(iso->GetEmptyMessage().find("labels 7"), std::string::npos) << iso->GetEmptyMessage();
    iso->AddLabel(2);
    iso->Update();
    EXPECT_FALSE(iso->GetEmptyOutput());
    EXPECT_GT(iso->GetOutput()->GetNumberOfCells(), 0);
    EXPECT_NE(iso->GetEmptyMessage().find("labels 7"), std::string::npos) << iso->GetEmptyMessage();
    labels->GetPointData()->GetScalars()->Fill(0.0);
    labels->Modified();
    iso->RemoveAllLabels();
    iso->Update();
    EXPECT_TRUE(iso->GetEmptyOutput());
    EXPECT_NE(iso->GetEmptyMessage().find("no non-zero label"), std::string::npos) << iso->GetEmptyMessage();
  }
}

// The field's scale does not move the surface, from 1e-30 to 1e30 (the mesher works in float).
TEST(ImageIsosurface, FieldScaleDoesNotMatter)
{
  for (const double scale : { 1e-30, 1.0, 1e30 })
  {
    const auto image = SampleBox([&](const Vec& p) { return scale * Sphere.Field(p); }, 32);
    for (const int method : { vtkShadeKitImageIsosurface::FLYING_EDGES, vtkShadeKitImageIsosurface::MARCHING_CUBES,
                              vtkShadeKitImageIsosurface::CGAL_MESHER })
    {
      for (const int normals :
           { vtkShadeKitImageIsosurface::MESH_NORMALS, vtkShadeKitImageIsosurface::GRADIENT_NORMALS })
      {
        Options o;
        o.Method = method;
        o.Normals = normals;
        const Errors m = Measure(Extract(image, o), Sphere);
        EXPECT_LT(std::abs(m.Volume), 0.05) << MethodNames[method] << " " << scale;
        EXPECT_LT(m.Distance, 0.005) << MethodNames[method] << " " << scale;
        EXPECT_LT(m.MeanAngle, 2.0) << MethodNames[method] << " " << scale;
      }
    }
  }
}

// Where the field's gradient vanishes (f = 0, 1, 0, 1, ... along x: every interior central
// difference is zero) a vertex keeps its mesh normal, counted, never NaN.
TEST(ImageIsosurface, ZeroGradientsFallBackToMeshNormals)
{
  const int dims[3] = { 8, 4, 4 };
  const double spacing[3] = { 0.5, 0.5, 0.5 }, origin[3] = { 0, 0, 0 };
  const auto image =
    Sample([](const Vec& p) { return static_cast<int>(std::lround(2 * p[0])) % 2; }, dims, spacing, origin);
  for (const int method : { vtkShadeKitImageIsosurface::FLYING_EDGES, vtkShadeKitImageIsosurface::MARCHING_CUBES })
  {
    vtkNew<vtkShadeKitImageIsosurface> iso;
    iso->SetInputData(image);
    iso->SetMethod(method);
    iso->SetIsoValue(0.5);
    iso->SetNormalMethod(vtkShadeKitImageIsosurface::GRADIENT_NORMALS);
    iso->Update();
    ASSERT_EQ(iso->GetErrorMessage(), "");
    vtkPolyData* out = iso->GetOutput();
    ASSERT_GT(out->GetNumberOfPoints(), 0);
    EXPECT_GT(iso->GetZeroGradients(), 0) << MethodNames[method];
    EXPECT_LT(iso->GetZeroGradients(), out->GetNumberOfPoints()); // not at the grid's first and last planes
    vtkDataArray* normals = out->GetPointData()->GetNormals();
    for (vtkIdType i = 0; i < out->GetNumberOfPoints(); ++i)
    {
      Vec n;
      normals->GetTuple(i, n.data());
      // Planes x = const: mesh and gradient normals are both +-x.
      EXPECT_NEAR(std::abs(n[0]), 1.0, 1e-6) << i;
    }
  }
}

// A failed update's message does not outlive the next, good, input.
TEST(ImageIsosurface, MessagesAreResetByTheNextUpdate)
{
  vtkNew<vtkShadeKitImageIsosurface> iso;
  auto image = SmallSphere();
  image->GetPointData()->GetScalars()->SetComponent(7, 0, std::numeric_limits<double>::quiet_NaN());
  iso->SetInputData(image);
  vtkObject::GlobalWarningDisplayOff();
  iso->Update();
  vtkObject::GlobalWarningDisplayOn();
  EXPECT_NE(iso->GetErrorMessage(), "");
  iso->SetInputData(SmallSphere());
  iso->Update();
  EXPECT_EQ(iso->GetErrorMessage(), "");
  EXPECT_FALSE(iso->GetEmptyOutput());
  EXPECT_GT(iso->GetOutput()->GetNumberOfCells(), 0);
  iso->SetIsoValue(3.0);
  iso->Update();
  EXPECT_TRUE(iso->GetEmptyOutput());
  iso->SetIsoValue(0.0);
  iso->Update();
  EXPECT_FALSE(iso->GetEmptyOutput());
  EXPECT_EQ(iso->GetEmptyMessage(), "");
}
