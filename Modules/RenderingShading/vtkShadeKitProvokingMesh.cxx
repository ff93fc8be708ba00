#include "vtkShadeKitProvokingMesh.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkFloatArray.h"
#include "vtkIdList.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkTypeInt32Array.h"
#include "vtkTypeInt64Array.h"

#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

//------------------------------------------------------------------------------
bool vtkShadeKitProvokingMesh::Accepts(vtkPolyData* mesh)
{
  return mesh && mesh->GetPoints() && mesh->GetNumberOfVerts() == 0 && mesh->GetNumberOfLines() == 0 &&
    mesh->GetNumberOfStrips() == 0 && mesh->GetNumberOfPolys() > 0 && mesh->GetPolys()->IsHomogeneous() == 3;
}

namespace
{
// Greedily, in the triangles' order: the last corner (then the middle, then the first) that
// provokes no triangle yet; else a copy of the last corner, appended after the points. Each kept
// as the new last corner, in `out` (3 a triangle). False where a corner is not a point.
template <typename Id>
bool RotateCorners(vtkCellArray* polys, vtkIdType points, Id* out, vtkIdList* copiedFrom, vtkIdList* copiedTo)
{
  std::vector<char> provokes(static_cast<size_t>(points), 0);
  vtkIdType next = points;
  for (vtkIdType t = 0; t < polys->GetNumberOfCells(); ++t, out += 3)
  {
    vtkIdType count = 0;
    const vtkIdType* ids = nullptr;
    polys->GetCellAtId(t, count, ids);
    int chosen = -1;
    for (int k = 2; k >= 0; --k)
    {
      if (ids[k] < 0 || ids[k] >= points)
      {
        return false;
      }
      chosen = chosen < 0 && !provokes[static_cast<size_t>(ids[k])] ? k : chosen;
    }
    if (chosen < 0)
    {
      out[0] = static_cast<Id>(ids[0]);
      out[1] = static_cast<Id>(ids[1]);
      out[2] = static_cast<Id>(next);
      copiedFrom->InsertNextId(ids[2]);
      copiedTo->InsertNextId(next++);
      continue;
    }
    provokes[static_cast<size_t>(ids[chosen])] = 1;
    for (int k = 0; k < 3; ++k)
    {
      out[k] = static_cast<Id>(ids[(chosen + 1 + k) % 3]);
    }
  }
  return true;
}
} // namespace

//------------------------------------------------------------------------------
vtkSmartPointer<vtkPolyData> vtkShadeKitProvokingMesh::Build(vtkPolyData* mesh, bool centroids)
{
  if (!Accepts(mesh))
  {
    return nullptr;
  }
  const vtkIdType points = mesh->GetNumberOfPoints();
  const vtkIdType triangles = mesh->GetNumberOfPolys();
  // 32-bit ids where the copy's points fit (at most twice the triangles): half the memory.
  vtkSmartPointer<vtkDataArray> connectivity;
  vtkNew<vtkIdList> copiedFrom, copiedTo;
  bool valid = false;
  if (points + triangles < std::numeric_limits<std::int32_t>::max())
  {
    auto ids = vtkSmartPointer<vtkTypeInt32Array>::New();
    ids->SetNumberOfValues(3 * triangles);
    valid = RotateCorners(mesh->GetPolys(), points, ids->GetPointer(0), copiedFrom, copiedTo);
    connectivity = ids;
  }
  else
  {
    auto ids = vtkSmartPointer<vtkTypeInt64Array>::New();
    ids->SetNumberOfValues(3 * triangles);
    valid = RotateCorners(mesh->GetPolys(), points, ids->GetPointer(0), copiedFrom, copiedTo);
    connectivity = ids;
  }
  if (!valid)
  {
    return nullptr; // a corner that is not one of the points
  }
  const vtkIdType total = points + copiedTo->GetNumberOfIds();

  auto copy = vtkSmartPointer<vtkPolyData>::New();
  vtkNew<vtkPoints> copyPoints;
  copyPoints->DeepCopy(mesh->GetPoints());
  copyPoints->GetData()->InsertTuples(copiedTo, copiedFrom, mesh->GetPoints()->GetData());
  copy->SetPoints(copyPoints);
  vtkPointData* pointData = copy->GetPointData();
  pointData->DeepCopy(mesh->GetPointData());
  for (int a = 0; a < pointData->GetNumberOfArrays(); ++a)
  {
    pointData->GetAbstractArray(a)->InsertTuples(copiedTo, copiedFrom, mesh->GetPointData()->GetAbstractArray(a));
  }
  copy->GetCellData()->ShallowCopy(mesh->GetCellData());
  copy->GetFieldData()->ShallowCopy(mesh->GetFieldData());
  vtkNew<vtkCellArray> copyPolys;
  copyPolys->SetData(3, connectivity);
  copy->SetPolys(copyPolys);

  // Each triangle's unit normal at its last vertex, from its corners in double precision, and
  // where asked the offset from that vertex to its centroid.
  const auto perPoint = [total](const char* name)
  {
    auto array = vtkSmartPointer<vtkFloatArray>::New();
    array->SetName(name);
    array->SetNumberOfComponents(3);
    array->SetNumberOfTuples(total);
    array->Fill(0.0);
    return array;
  };
  const auto faceNormals = perPoint(FaceNormalArrayName());
  const auto centroidOffsets = centroids ? perPoint(FaceCentroidArrayName()) : nullptr;
  for (vtkIdType t = 0; t < triangles; ++t)
  {
    vtkIdType count = 0;
    const vtkIdType* c = nullptr;
    copyPolys->GetCellAtId(t, count, c);
    double p[3][3];
    for (int k = 0; k < 3; ++k)
    {
      copyPoints->GetPoint(c[k], p[k]);
    }
    const double u[3] = { p[1][0] - p[0][0], p[1][1] - p[0][1], p[1][2] - p[0][2] };
    const double v[3] = { p[2][0] - p[0][0], p[2][1] - p[0][1], p[2][2] - p[0][2] };
    const double n[3] = { u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0] };
    const double length = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
    if (length > 0.0 && std::isfinite(length))
    {
      faceNormals->SetTuple3(c[2], n[0] / length, n[1] / length, n[2] / length);
    }
    if (centroidOffsets)
    {
      // (p0 + p1 + p2) / 3 - p2, from differences: no loss for a small triangle far from the
      // origin. (Zero, as the normal, where a corner is not finite: such a face draws nothing.)
      double offset[3];
      for (int k = 0; k < 3; ++k)
      {
        offset[k] = ((p[0][k] - p[2][k]) + (p[1][k] - p[2][k])) / 3.0;
      }
      if (std::isfinite(offset[0]) && std::isfinite(offset[1]) && std::isfinite(offset[2]))
      {
        centroidOffsets->SetTuple(c[2], offset);
      }
    }
  }
  pointData->AddArray(faceNormals);
  if (centroidOffsets)
  {
    pointData->AddArray(centroidOffsets);
  }
  return copy;
}
