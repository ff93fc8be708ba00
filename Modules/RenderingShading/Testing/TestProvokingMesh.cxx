// vtkShadeKitProvokingMesh: the copy flat shading draws to light each triangle at a provoking
// vertex of its own. It must be the same surface (points, triangles in order, orientation, every
// point array) with one distinct last vertex per triangle carrying the face's unit normal.
#include "vtkShadeKitProvokingMesh.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkFloatArray.h"
#include "vtkIdTypeArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSphereSource.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <limits>
#include <set>
#include <vector>

namespace
{
vtkSmartPointer<vtkPolyData> Sphere(int resolution)
{
  vtkNew<vtkSphereSource> sphere;
  sphere->SetThetaResolution(resolution);
  sphere->SetPhiResolution(resolution);
  sphere->Update();
  vtkSmartPointer<vtkPolyData> mesh = sphere->GetOutput();
  // A point array and a cell array of the caller's own, to be carried over.
  vtkNew<vtkFloatArray> height;
  height->SetName("height");
  for (vtkIdType i = 0; i < mesh->GetNumberOfPoints(); ++i)
  {
    height->InsertNextValue(static_cast<float>(mesh->GetPoint(i)[2]));
  }
  mesh->GetPointData()->AddArray(height);
  vtkNew<vtkIdTypeArray> cellIds;
  cellIds->SetName("cell");
  for (vtkIdType c = 0; c < mesh->GetNumberOfPolys(); ++c)
  {
    cellIds->InsertNextValue(c);
  }
  mesh->GetCellData()->AddArray(cellIds);
  return mesh;
}

std::array<vtkIdType, 3> Triangle(vtkPolyData* mesh, vtkIdType cell)
{
  vtkIdType count = 0;
  const vtkIdType* ids = nullptr;
  mesh->GetPolys()->GetCellAtId(cell, count, ids);
  EXPECT_EQ(count, 3);
  return { ids[0], ids[1], ids[2] };
}

bool SamePoint(vtkPolyData* a, vtkIdType i, vtkPolyData* b, vtkIdType j)
{
  double p[3], q[3];
  a->GetPoint(i, p);
  b->GetPoint(j, q);
  return p[0] == q[0] && p[1] == q[1] && p[2] == q[2];
}
} // namespace

TEST(ProvokingMesh, IsTheSameSurfaceWithOneProvokingVertexPerTriangle)
{
  vtkSmartPointer<vtkPolyData> mesh = Sphere(24);
  vtkSmartPointer<vtkPolyData> copy = vtkShadeKitProvokingMesh::Build(mesh);
  ASSERT_NE(copy, nullptr);
  const vtkIdType points = mesh->GetNumberOfPoints();
  const vtkIdType triangles = mesh->GetNumberOfPolys();
  ASSERT_EQ(copy->GetNumberOfPolys(), triangles);
  EXPECT_EQ(copy->GetNumberOfVerts() + copy->GetNumberOfLines() + copy->GetNumberOfStrips(), 0);
  // A closed mesh has about twice as many triangles as points: as many points as triangles, or
  // one more where a vertex provokes none.
  EXPECT_GE(copy->GetNumberOfPoints(), triangles);
  EXPECT_LE(copy->GetNumberOfPoints(), triangles + 2);
  for (vtkIdType i = 0; i < points; ++i)
  {
    ASSERT_TRUE(SamePoint(mesh, i, copy, i)) << "point " << i;
  }
  vtkDataArray* faceNormals = copy->GetPointData()->GetArray(vtkShadeKitProvokingMesh::FaceNormalArrayName());
  ASSERT_NE(faceNormals, nullptr);
  ASSERT_EQ(faceNormals->GetNumberOfComponents(), 3);
  std::set<vtkIdType> provoking;
  for (vtkIdType t = 0; t < triangles; ++t)
  {
    const auto before = Triangle(mesh, t);
    const auto after = Triangle(copy, t);
    // The same corners in the same cyclic order (the same orientation), wherever they now start.
    int shift = -1;
    for (int s = 0; s < 3 && shift < 0; ++s)
    {
      bool all = true;
      for (int k = 0; k < 3; ++k)
      {
        all = all && SamePoint(mesh, before[(k + s) % 3], copy, after[k]);
      }
      shift = all ? s : -1;
    }
    ASSERT_GE(shift, 0) << "triangle " << t << " is not a rotation of the original";
    EXPECT_TRUE(provoking.insert(after[2]).second) << "triangle " << t << " shares its provoking vertex";
    // Its unit normal, from its corners.
    double p[3][3];
    for (int k = 0; k < 3; ++k)
    {
      copy->GetPoint(after[k], p[k]);
    }
    const double u[3] = { p[1][0] - p[0][0], p[1][1] - p[0][1], p[1][2] - p[0][2] };
    const double v[3] = { p[2][0] - p[0][0], p[2][1] - p[0][1], p[2][2] - p[0][2] };
    double n[3] = { u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0] };
    const double length = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
    double stored[3];
    faceNormals->GetTuple(after[2], stored);
    for (int c = 0; c < 3; ++c)
    {
      EXPECT_NEAR(stored[c], n[c] / length, 1e-6) << "triangle " << t;
    }
    // Outward, as the sphere's own normals.
    double centre[3] = { 0, 0, 0 };
    for (int k = 0; k < 3; ++k)
    {
      for (int c = 0; c < 3; ++c)
      {
        centre[c] += p[k][c] / 3.0;
      }
    }
    EXPECT_GT(stored[0] * centre[0] + stored[1] * centre[1] + stored[2] * centre[2], 0.0);
  }
  // Every point array carried to the added points; cell data as it was.
  vtkDataArray* height = copy->GetPointData()->GetArray("height");
  vtkDataArray* normals = copy->GetPointData()->GetNormals();
  ASSERT_NE(height, nullptr);
  ASSERT_NE(normals, nullptr);
  for (vtkIdType i = points; i < copy->GetNumberOfPoints(); ++i)
  {
    EXPECT_FLOAT_EQ(static_cast<float>(height->GetTuple1(i)), static_cast<float>(copy->GetPoint(i)[2]));
    double n[3];
    normals->GetTuple(i, n);
    EXPECT_NEAR(n[0] * n[0] + n[1] * n[1] + n[2] * n[2], 1.0, 1e-5);
  }
  vtkDataArray* cells = copy->GetCellData()->GetArray("cell");
  ASSERT_NE(cells, nullptr);
  EXPECT_EQ(cells->GetTuple1(triangles - 1), static_cast<double>(triangles - 1));
  EXPECT_EQ(mesh->GetNumberOfPoints(), points) << "the input is left as it was";
  EXPECT_FALSE(copy->GetPolys()->IsStorage64Bit()) << "32-bit ids where the points fit";
}

TEST(ProvokingMesh, RefusesWhatIsNotTrianglesAndKeepsDegenerateOnesFinite)
{
  EXPECT_EQ(vtkShadeKitProvokingMesh::Build(nullptr), nullptr);
  vtkNew<vtkPolyData> empty;
  EXPECT_EQ(vtkShadeKitProvokingMesh::Build(empty), nullptr);

  vtkNew<vtkPoints> points;
  points->InsertNextPoint(0, 0, 0);
  points->InsertNextPoint(1, 0, 0);
  points->InsertNextPoint(1, 1, 0);
  points->InsertNextPoint(0, 1, 0);
  points->InsertNextPoint(2, 0, 0); // on the line through the first two: a zero-area triangle
  points->InsertNextPoint(std::numeric_limits<double>::quiet_NaN(), 0, 0);
  // A mesh of these points with the given polygons (and lines).
  const auto meshOf = [&](std::vector<std::vector<vtkIdType>> polygons, std::vector<std::vector<vtkIdType>> lines = {})
  {
    auto mesh = vtkSmartPointer<vtkPolyData>::New();
    mesh->SetPoints(points);
    vtkNew<vtkCellArray> polys, segments;
    for (const auto& p : polygons)
    {
      polys->InsertNextCell(static_cast<vtkIdType>(p.size()), p.data());
    }
    for (const auto& l : lines)
    {
      segments->InsertNextCell(static_cast<vtkIdType>(l.size()), l.data());
    }
    mesh->SetPolys(polys);
    mesh->SetLines(segments);
    return mesh;
  };
  EXPECT_EQ(vtkShadeKitProvokingMesh::Build(meshOf({ { 0, 1, 2, 3 } })), nullptr) << "a quad";
  EXPECT_EQ(vtkShadeKitProvokingMesh::Build(meshOf({ { 0, 1, 2 } }, { { 0, 3 } })), nullptr)
    << "a line beside the triangles";
  EXPECT_EQ(vtkShadeKitProvokingMesh::Build(meshOf({ { 0, 1, 2 }, { 0, 1, 99 } })), nullptr)
    << "a corner that is not one of the points";
  ASSERT_NE(vtkShadeKitProvokingMesh::Build(meshOf({ { 0, 1, 2 } })), nullptr) << "a triangle";

  // A zero-area triangle, one with a NaN corner, and a good one.
  vtkSmartPointer<vtkPolyData> degenerate = meshOf({ { 0, 1, 4 }, { 0, 5, 2 }, { 0, 1, 2 } });
  vtkSmartPointer<vtkPolyData> copy = vtkShadeKitProvokingMesh::Build(degenerate);
  ASSERT_NE(copy, nullptr);
  vtkDataArray* normals = copy->GetPointData()->GetArray(vtkShadeKitProvokingMesh::FaceNormalArrayName());
  for (vtkIdType c = 0; c < 2; ++c)
  {
    double n[3];
    normals->GetTuple(Triangle(copy, c)[2], n);
    EXPECT_EQ(n[0] * n[0] + n[1] * n[1] + n[2] * n[2], 0.0) << "cell " << c << ": no normal, and no NaN";
  }
  double n[3];
  normals->GetTuple(Triangle(copy, 2)[2], n);
  EXPECT_NEAR(n[2], 1.0, 1e-12);
  EXPECT_EQ(copy->GetPointData()->GetArray(vtkShadeKitProvokingMesh::FaceCentroidArrayName()), nullptr)
    << "the centroids only where asked";
  copy = vtkShadeKitProvokingMesh::Build(degenerate, true);
  ASSERT_NE(copy, nullptr);
  vtkDataArray* offsets = copy->GetPointData()->GetArray(vtkShadeKitProvokingMesh::FaceCentroidArrayName());
  ASSERT_NE(offsets, nullptr);
  double offset[3];
  offsets->GetTuple(Triangle(copy, 1)[2], offset);
  EXPECT_EQ(offset[0] * offset[0] + offset[1] * offset[1] + offset[2] * offset[2], 0.0) << "no NaN";
}

TEST(ProvokingMesh, CarriesTheOffsetToEachFacesCentroidWhereAsked)
{
  // A sphere of radius 1e-3 whose centre is 1e7 from the origin: the offsets from differences of
  // the corners, as exact as floats hold them, though the centroid itself in floats is not.
  vtkSmartPointer<vtkPolyData> mesh = Sphere(16);
  vtkNew<vtkPoints> far;
  far->SetDataTypeToDouble();
  for (vtkIdType i = 0; i < mesh->GetNumberOfPoints(); ++i)
  {
    double p[3];
    mesh->GetPoint(i, p);
    far->InsertNextPoint(1e7 + 1e-3 * p[0], -1e7 + 1e-3 * p[1], 1e-3 * p[2]);
  }
  mesh->SetPoints(far);
  vtkSmartPointer<vtkPolyData> copy = vtkShadeKitProvokingMesh::Build(mesh, true);
  ASSERT_NE(copy, nullptr);
  vtkDataArray* offsets = copy->GetPointData()->GetArray(vtkShadeKitProvokingMesh::FaceCentroidArrayName());
  ASSERT_NE(offsets, nullptr);
  ASSERT_EQ(offsets->GetNumberOfComponents(), 3);
  ASSERT_EQ(offsets->GetNumberOfTuples(), copy->GetNumberOfPoints());
  std::vector<char> provoking(static_cast<size_t>(copy->GetNumberOfPoints()), 0);
  for (vtkIdType t = 0; t < copy->GetNumberOfPolys(); ++t)
  {
    const auto corners = Triangle(copy, t);
    provoking[static_cast<size_t>(corners[2])] = 1;
    double p[3][3], offset[3];
    for (int k = 0; k < 3; ++k)
    {
      copy->GetPoint(corners[k], p[k]);
    }
    offsets->GetTuple(corners[2], offset);
    for (int c = 0; c < 3; ++c)
    {
      const double expected = ((p[0][c] - p[2][c]) + (p[1][c] - p[2][c])) / 3.0;
      EXPECT_NEAR(offset[c], expected, 1e-7 * 1e-3) << "triangle " << t;
    }
  }
  for (vtkIdType i = 0; i < copy->GetNumberOfPoints(); ++i)
  {
    if (!provoking[static_cast<size_t>(i)])
    {
      double offset[3];
      offsets->GetTuple(i, offset);
      EXPECT_EQ(offset[0] * offset[0] + offset[1] * offset[1] + offset[2] * offset[2], 0.0) << "point " << i;
    }
  }
}
