// Projected texture coordinates: the analytic angles at every point, no polygon spanning the
// seam, poles at their polygon's mean angle, point data kept on duplicated points; VTK's own
// sphere mapping shown to squeeze the texture into the seam's strip.
#include "vtkShadeKitTextureCoordinates.h"

#include "vtkCellArray.h"
#include "vtkDataArray.h"
#include "vtkIdList.h"
#include "vtkNew.h"
#include "vtkPlaneSource.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkSphereSource.h"
#include "vtkTextureMapToSphere.h"
#include "vtkTriangleFilter.h"

#include <gtest/gtest.h>

#include <cmath>

namespace
{
constexpr double Pi = 3.14159265358979323846;

vtkSmartPointer<vtkPolyData> Sphere()
{
  vtkNew<vtkSphereSource> sphere;
  sphere->SetThetaResolution(24);
  sphere->SetPhiResolution(12);
  sphere->SetRadius(2);
  sphere->SetCenter(1, -1, 3);
  vtkNew<vtkTriangleFilter> triangles;
  triangles->SetInputConnection(sphere->GetOutputPort());
  triangles->Update();
  return triangles->GetOutput();
}

// The largest spread of u over one polygon's corners.
double WidestPolygon(vtkPolyData* mesh)
{
  vtkDataArray* t = mesh->GetPointData()->GetTCoords();
  double widest = 0;
  vtkNew<vtkIdList> ids;
  for (vtkIdType c = 0; c < mesh->GetNumberOfPolys(); ++c)
  {
    mesh->GetPolys()->GetCellAtId(c, ids);
    double lo = 1e9, hi = -1e9;
    for (vtkIdType k = 0; k < ids->GetNumberOfIds(); ++k)
    {
      lo = std::min(lo, t->GetComponent(ids->GetId(k), 0));
      hi = std::max(hi, t->GetComponent(ids->GetId(k), 0));
    }
    widest = std::max(widest, hi - lo);
  }
  return widest;
}
} // namespace

TEST(TextureCoordinates, SphericalAnglesAreExactAndNoPolygonSpansTheSeam)
{
  auto sphere = Sphere();
  vtkNew<vtkShadeKitTextureCoordinates> map;
  map->SetInputData(sphere);
  map->SetProjection(vtkShadeKitTextureCoordinates::Projection::Spherical);
  map->Update();
  vtkPolyData* out = map->GetOutput();
  ASSERT_TRUE(map->GetProblem().empty());
  EXPECT_GT(map->GetDuplicatedPoints(), 0);
  EXPECT_EQ(out->GetNumberOfPoints(), sphere->GetNumberOfPoints() + map->GetDuplicatedPoints());
  EXPECT_EQ(out->GetNumberOfPolys(), sphere->GetNumberOfPolys());
  // Normals come with the duplicated points.
  ASSERT_NE(out->GetPointData()->GetNormals(), nullptr);
  EXPECT_EQ(out->GetPointData()->GetNormals()->GetNumberOfTuples(), out->GetNumberOfPoints());
  // 24 segments: neighbouring corners are 1/24 of a turn apart, never across the whole texture.
  EXPECT_LE(WidestPolygon(out), 1.0 / 24 + 1e-6); // (coordinates are floats)
  vtkDataArray* t = out->GetPointData()->GetTCoords();
  int checked = 0;
  for (vtkIdType i = 0; i < out->GetNumberOfPoints(); ++i)
  {
    double x[3];
    out->GetPoint(i, x);
    const double dx = x[0] - 1, dy = x[1] + 1, dz = x[2] - 3;
    const double radial = std::hypot(dx, dy);
    EXPECT_NEAR(t->GetComponent(i, 1), std::atan2(radial, -dz) / Pi, 1e-6) << i;
    if (radial < 1e-6)
    {
      continue; // a pole: checked below
    }
    // u is the angle, or the angle plus one turn on the seam's far side.
    const double angle = std::atan2(dy, dx) / (2 * Pi) + 0.5;
    const double u = t->GetComponent(i, 0);
    EXPECT_NEAR(std::fmod(u - angle + 2.0, 1.0) < 0.5 ? std::fmod(u - angle + 2.0, 1.0)
                                                      : std::fmod(u - angle + 2.0, 1.0) - 1.0,
                0.0, 1e-6)
      << i;
    ++checked;
  }
  EXPECT_GT(checked, 200);
}

TEST(TextureCoordinates, APoleTakesItsPolygonsMeanAngle)
{
  vtkNew<vtkShadeKitTextureCoordinates> map;
  map->SetInputData(Sphere());
  map->Update();
  vtkPolyData* out = map->GetOutput();
  vtkDataArray* t = out->GetPointData()->GetTCoords();
  vtkNew<vtkIdList> ids;
  int poles = 0;
  for (vtkIdType c = 0; c < out->GetNumberOfPolys(); ++c)
  {
    out->GetPolys()->GetCellAtId(c, ids);
    for (vtkIdType k = 0; k < 3; ++k)
    {
      double x[3];
      out->GetPoint(ids->GetId(k), x);
      if (std::hypot(x[0] - 1, x[1] + 1) > 1e-6)
      {
        continue;
      }
      const double mean =
        0.5 * (t->GetComponent(ids->GetId((k + 1) % 3), 0) + t->GetComponent(ids->GetId((k + 2) % 3), 0));
      EXPECT_NEAR(t->GetComponent(ids->GetId(k), 0), mean, 1e-6); // (floats)
      ++poles;
    }
  }
  EXPECT_EQ(poles, 48); // 24 triangles at each pole
}

TEST(TextureCoordinates, VTKsSphereMappingSqueezesTheTextureIntoTheSeam)
{
  // Why ShadeKit has its own: without PreventSeam, VTK's seam polygons span almost all of u.
  vtkNew<vtkTextureMapToSphere> vtkMap;
  vtkMap->SetInputData(Sphere());
  vtkMap->PreventSeamOff();
  vtkMap->Update();
  EXPECT_GT(WidestPolygon(vtkMap->GetPolyDataOutput()), 0.9);
}

TEST(TextureCoordinates, PlanarIsThePositionAlongTheTwoLongestSides)
{
  vtkNew<vtkPlaneSource> plane;
  plane->SetOrigin(-2, 0, -1);
  plane->SetPoint1(2, 0, -1); // 4 along x
  plane->SetPoint2(-2, 0, 1); // 2 along z; the plane's normal is y
  plane->SetResolution(4, 3);
  vtkNew<vtkShadeKitTextureCoordinates> map;
  map->SetInputConnection(plane->GetOutputPort());
  map->SetProjection(vtkShadeKitTextureCoordinates::Projection::Planar);
  map->SetScale(3, 2);
  map->Update();
  vtkPolyData* out = map->GetOutput();
  EXPECT_EQ(map->GetDuplicatedPoints(), 0);
  vtkDataArray* t = out->GetPointData()->GetTCoords();
  for (vtkIdType i = 0; i < out->GetNumberOfPoints(); ++i)
  {
    double x[3];
    out->GetPoint(i, x);
    EXPECT_NEAR(t->GetComponent(i, 0), 3 * (x[0] + 2) / 4, 1e-6);
    EXPECT_NEAR(t->GetComponent(i, 1), 2 * (x[2] + 1) / 2, 1e-6);
  }
}

TEST(TextureCoordinates, KeepScalesTheMeshsOwnAndFailsWithoutThem)
{
  vtkNew<vtkPlaneSource> plane; // with coordinates from 0 to 1
  vtkNew<vtkShadeKitTextureCoordinates> map;
  map->SetInputConnection(plane->GetOutputPort());
  map->SetProjection(vtkShadeKitTextureCoordinates::Projection::Keep);
  map->SetScale(4, 4);
  map->Update();
  double range[2];
  map->GetOutput()->GetPointData()->GetTCoords()->GetRange(range, 0);
  EXPECT_DOUBLE_EQ(range[1], 4.0);

  vtkNew<vtkShadeKitTextureCoordinates> none;
  none->SetInputData(Sphere()); // a sphere source has no coordinates
  none->SetProjection(vtkShadeKitTextureCoordinates::Projection::Keep);
  none->Update();
  EXPECT_NE(none->GetProblem().find("no texture coordinates"), std::string::npos);
  EXPECT_EQ(none->GetOutput()->GetNumberOfPoints(), 0);
}
