// vtkShadeKitClosedSurface: which meshes close up into surfaces facing all one way, the condition
// under which the mapper may leave out the faces turned away from the viewer. A wrong "closed"
// would lose visible faces, so every way of not being closed must say None.
#include "vtkShadeKitClosedSurface.h"

#include "vtkAppendPolyData.h"
#include "vtkCellArray.h"
#include "vtkCubeSource.h"
#include "vtkCylinderSource.h"
#include "vtkNew.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkReverseSense.h"
#include "vtkSmartPointer.h"
#include "vtkSphereSource.h"

#include <gtest/gtest.h>

#include <limits>
#include <vector>

namespace
{
using Facing = vtkShadeKitClosedSurface::Facing;

vtkSmartPointer<vtkPolyData> Sphere(double radius = 1.0, double x = 0.0)
{
  vtkNew<vtkSphereSource> sphere;
  sphere->SetRadius(radius);
  sphere->SetCenter(x, 0, 0);
  sphere->SetThetaResolution(24);
  sphere->SetPhiResolution(16);
  sphere->Update();
  return sphere->GetOutput();
}

vtkSmartPointer<vtkPolyData> Reversed(vtkPolyData* mesh)
{
  vtkNew<vtkReverseSense> reverse;
  reverse->SetInputData(mesh);
  reverse->ReverseCellsOn();
  reverse->Update();
  return reverse->GetOutput();
}

vtkSmartPointer<vtkPolyData> Appended(vtkPolyData* a, vtkPolyData* b)
{
  vtkNew<vtkAppendPolyData> append;
  append->AddInputData(a);
  append->AddInputData(b);
  append->Update();
  return append->GetOutput();
}

// The same points with these polygons.
vtkSmartPointer<vtkPolyData> WithPolygons(vtkPolyData* mesh, const std::vector<std::vector<vtkIdType>>& polygons)
{
  auto out = vtkSmartPointer<vtkPolyData>::New();
  out->SetPoints(mesh->GetPoints());
  vtkNew<vtkCellArray> cells;
  for (const auto& p : polygons)
  {
    cells->InsertNextCell(static_cast<vtkIdType>(p.size()), p.data());
  }
  out->SetPolys(cells);
  return out;
}

std::vector<std::vector<vtkIdType>> PolygonsOf(vtkPolyData* mesh)
{
  std::vector<std::vector<vtkIdType>> polygons;
  vtkIdType count = 0;
  const vtkIdType* ids = nullptr;
  for (vtkIdType c = 0; c < mesh->GetNumberOfPolys(); ++c)
  {
    mesh->GetPolys()->GetCellAtId(c, count, ids);
    polygons.emplace_back(ids, ids + count);
  }
  return polygons;
}

// A cube of 8 shared corners and 6 quads, counter-clockwise seen from outside.
vtkSmartPointer<vtkPolyData> Cube()
{
  auto cube = vtkSmartPointer<vtkPolyData>::New();
  vtkNew<vtkPoints> points;
  for (int i = 0; i < 8; ++i)
  {
    points->InsertNextPoint(i & 1, (i >> 1) & 1, (i >> 2) & 1);
  }
  cube->SetPoints(points);
  return WithPolygons(
    cube, { { 0, 2, 3, 1 }, { 4, 5, 7, 6 }, { 0, 1, 5, 4 }, { 2, 6, 7, 3 }, { 0, 4, 6, 2 }, { 1, 3, 7, 5 } });
}
} // namespace

TEST(ClosedSurface, TellsWhichWayAClosedSurfaceFaces)
{
  EXPECT_EQ(vtkShadeKitClosedSurface::Classify(Sphere()), Facing::Outward);
  EXPECT_EQ(vtkShadeKitClosedSurface::Classify(Reversed(Sphere())), Facing::Inward);
  EXPECT_EQ(vtkShadeKitClosedSurface::Classify(Cube()), Facing::Outward) << "quads, fanned as VTK draws them";
  EXPECT_EQ(vtkShadeKitClosedSurface::Classify(Appended(Sphere(1, 0), Sphere(1, 3))), Facing::Outward) << "two spheres";
  EXPECT_EQ(vtkShadeKitClosedSurface::Classify(Appended(Reversed(Sphere(1, 0)), Reversed(Sphere(1, 3)))),
            Facing::Inward);
  // 64-bit cell storage, and a sphere of radius 1e-3 whose centre is 1e7 from the origin.
  vtkSmartPointer<vtkPolyData> wide = Sphere();
  wide->GetPolys()->ConvertTo64BitStorage();
  EXPECT_EQ(vtkShadeKitClosedSurface::Classify(wide), Facing::Outward);
  vtkSmartPointer<vtkPolyData> far = Sphere();
  vtkNew<vtkPoints> farPoints;
  farPoints->SetDataTypeToDouble();
  for (vtkIdType i = 0; i < far->GetNumberOfPoints(); ++i)
  {
    const double* p = far->GetPoint(i);
    farPoints->InsertNextPoint(1e7 + 1e-3 * p[0], -1e7 + 1e-3 * p[1], 1e-3 * p[2]);
  }
  far->SetPoints(farPoints);
  EXPECT_EQ(vtkShadeKitClosedSurface::Classify(far), Facing::Outward);
}

TEST(ClosedSurface, EveryWayOfNotBeingClosedIsNone)
{
  vtkSmartPointer<vtkPolyData> sphere = Sphere();
  const auto polygons = PolygonsOf(sphere);
  auto open = polygons;
  open.pop_back();
  EXPECT_EQ(vtkShadeKitClosedSurface::Classify(WithPolygons(sphere, open)), Facing::None) << "a hole";
  auto twice = polygons;
  twice.push_back(polygons.front());
  EXPECT_EQ(vtkShadeKitClosedSurface::Classify(WithPolygons(sphere, twice)), Facing::None) << "a face twice";
  auto flipped = polygons;
  std::swap(flipped[5][0], flipped[5][1]);
  EXPECT_EQ(vtkShadeKitClosedSurface::Classify(WithPolygons(sphere, flipped)), Facing::None)
    << "a face wound against its neighbours";
  auto fin = polygons;
  fin.push_back({ polygons[7][0], polygons[7][1], polygons[40][2] });
  fin.push_back({ polygons[7][1], polygons[7][0], polygons[40][2] });
  EXPECT_EQ(vtkShadeKitClosedSurface::Classify(WithPolygons(sphere, fin)), Facing::None)
    << "a fin: an edge of four faces";
  auto repeated = polygons;
  repeated[3] = { repeated[3][0], repeated[3][0], repeated[3][1], repeated[3][2] };
  EXPECT_EQ(vtkShadeKitClosedSurface::Classify(WithPolygons(sphere, repeated)), Facing::None) << "a repeated corner";
  auto outside = polygons;
  outside[3][1] = sphere->GetNumberOfPoints() + 4;
  EXPECT_EQ(vtkShadeKitClosedSurface::Classify(WithPolygons(sphere, outside)), Facing::None)
    << "a corner that is not a point";
  auto line = polygons;
  line.push_back({ 0, 1 });
  EXPECT_EQ(vtkShadeKitClosedSurface::Classify(WithPolygons(sphere, line)), Facing::None) << "a two-point polygon";

  // Closed, but bounding nothing or facing both ways.
  EXPECT_EQ(vtkShadeKitClosedSurface::Classify(WithPolygons(sphere, { { 0, 2, 3 }, { 0, 3, 2 } })), Facing::None)
    << "a triangle drawn with both windings";
  EXPECT_EQ(vtkShadeKitClosedSurface::Classify(Appended(Sphere(1, 0), Reversed(Sphere(1, 3)))), Facing::None)
    << "one sphere out, one in";
  EXPECT_EQ(vtkShadeKitClosedSurface::Classify(Appended(Sphere(2, 0), Reversed(Sphere(1, 0)))), Facing::None)
    << "a hollow shell: its inside is seen where the outside is cut";

  // Not finite, no polygons.
  vtkSmartPointer<vtkPolyData> nan = Sphere();
  nan->GetPoints()->SetPoint(5, std::numeric_limits<double>::quiet_NaN(), 0, 0);
  EXPECT_EQ(vtkShadeKitClosedSurface::Classify(nan), Facing::None) << "a NaN point";
  EXPECT_EQ(vtkShadeKitClosedSurface::Classify(nullptr), Facing::None);
  vtkNew<vtkPolyData> empty;
  EXPECT_EQ(vtkShadeKitClosedSurface::Classify(empty), Facing::None);
}

TEST(ClosedSurface, FacesMeetingAtDuplicatedPointsCloseUpByPosition)
{
  // VTK's cube and capped cylinder give each face its own points (for its normals).
  vtkNew<vtkCubeSource> cubeSource;
  cubeSource->Update();
  EXPECT_EQ(vtkShadeKitClosedSurface::Classify(cubeSource->GetOutput()), Facing::Outward);
  vtkNew<vtkCylinderSource> cylinder;
  cylinder->SetResolution(24);
  cylinder->CappingOn();
  cylinder->Update();
  EXPECT_EQ(vtkShadeKitClosedSurface::Classify(cylinder->GetOutput()), Facing::Outward);
  cylinder->CappingOff();
  cylinder->Update();
  EXPECT_EQ(vtkShadeKitClosedSurface::Classify(cylinder->GetOutput()), Facing::None) << "uncapped";
  EXPECT_EQ(vtkShadeKitClosedSurface::Classify(Reversed(cubeSource->GetOutput())), Facing::Inward);

  // A corner given again as -0: the same position.
  vtkSmartPointer<vtkPolyData> cube = Cube();
  vtkNew<vtkPoints> points;
  points->DeepCopy(cube->GetPoints());
  const vtkIdType negativeZero = points->InsertNextPoint(-0.0, -0.0, -0.0);
  auto polygons = PolygonsOf(cube);
  polygons[0][0] = negativeZero; // (it was point 0, at 0 0 0)
  auto seamed = WithPolygons(cube, polygons);
  seamed->SetPoints(points);
  EXPECT_EQ(vtkShadeKitClosedSurface::Classify(seamed), Facing::Outward);

  // Two cubes touching along a face: by id, two closed surfaces (as they are); the cube source's,
  // open by id, merged by position have edges of four faces, which the test does not pair.
  vtkSmartPointer<vtkPolyData> second = Cube();
  vtkNew<vtkPoints> shifted;
  for (vtkIdType i = 0; i < second->GetNumberOfPoints(); ++i)
  {
    const double* p = second->GetPoint(i);
    shifted->InsertNextPoint(p[0] + 1.0, p[1], p[2]);
  }
  second->SetPoints(shifted);
  EXPECT_EQ(vtkShadeKitClosedSurface::Classify(Appended(Cube(), second)), Facing::Outward);
  vtkNew<vtkCubeSource> neighbour;
  neighbour->SetCenter(1, 0, 0);
  neighbour->Update();
  EXPECT_EQ(vtkShadeKitClosedSurface::Classify(Appended(cubeSource->GetOutput(), neighbour->GetOutput())),
            Facing::None);
  // A face missing from the cube source, and a duplicated point that is not finite.
  auto open = PolygonsOf(cubeSource->GetOutput());
  open.pop_back();
  EXPECT_EQ(vtkShadeKitClosedSurface::Classify(WithPolygons(cubeSource->GetOutput(), open)), Facing::None);
  vtkNew<vtkPolyData> nan;
  nan->DeepCopy(cubeSource->GetOutput());
  nan->GetPoints()->SetPoint(0, std::numeric_limits<double>::quiet_NaN(), 0.5, 0.5);
  EXPECT_EQ(vtkShadeKitClosedSurface::Classify(nan), Facing::None);
}
