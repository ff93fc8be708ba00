#include "vtkShadeKitProvokingMesh.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkFloatArray.h"
#include "vtkIdList.h"
#include "vtkIdTypeArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"

#include <array>
#include <cmath>
#include <vector>

//------------------------------------------------------------------------------
bool vtkShadeKitProvokingMesh::Accepts(vtkPolyData* mesh)
{
  return mesh && mesh->GetPoints() && mesh->GetNumberOfVerts() == 0 && mesh->GetNumberOfLines() == 0 &&
    mesh->GetNumberOfStrips() == 0 && mesh->GetNumberOfPolys() > 0 && mesh->GetPolys()->IsHomogeneous() == 3;
}

//------------------------------------------------------------------------------
vtkSmartPointer<vtkPolyData> vtkShadeKitProvokingMesh::Build(vtkPolyData* mesh)
{
  if (!Accepts(mesh))
  {
    return nullptr;
  }
  const vtkIdType points = mesh->GetNumberOfPoints();
  const vtkIdType triangles = mesh->GetNumberOfPolys();
  vtkCellArray* polys = mesh->GetPolys();
  // Greedily, in the triangles' order: the last corner (then the middle, then the first) that
  // provokes no triangle yet; else a copy of the last corner. Each kept as the new last corner.
  std::vector<char> provokes(static_cast<size_t>(points), 0);
  std::vector<std::array<vtkIdType, 3>> corners(static_cast<size_t>(triangles));
  vtkNew<vtkIdList> copiedFrom, copiedTo;
  vtkIdType next = points;
  for (vtkIdType t = 0; t < triangles; ++t)
  {
    vtkIdType count = 0;
    const vtkIdType* ids = nullptr;
    polys->GetCellAtId(t, count, ids);
    int chosen = -1;
    for (int k = 2; k >= 0 && chosen < 0; --k)
    {
      if (ids[k] >= 0 && ids[k] < points && !provokes[static_cast<size_t>(ids[k])])
      {
        chosen = k;
      }
    }
    std::array<vtkIdType, 3>& c = corners[static_cast<size_t>(t)];
    if (chosen < 0)
    {
      c = { ids[0], ids[1], next };
      copiedFrom->InsertNextId(ids[2]);
      copiedTo->InsertNextId(next++);
      continue;
    }
    provokes[static_cast<size_t>(ids[chosen])] = 1;
    c = { ids[(chosen + 1) % 3], ids[(chosen + 2) % 3], ids[chosen] };
  }

  auto copy = vtkSmartPointer<vtkPolyData>::New();
  vtkNew<vtkPoints> copyPoints;
  copyPoints->SetDataType(mesh->GetPoints()->GetDataType());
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

  vtkNew<vtkFloatArray> faceNormals;
  faceNormals->SetName(FaceNormalArrayName());
  faceNormals->SetNumberOfComponents(3);
  faceNormals->SetNumberOfTuples(next);
  faceNormals->Fill(0.0);
  vtkNew<vtkIdTypeArray> connectivity;
  connectivity->SetNumberOfValues(3 * triangles);
  for (vtkIdType t = 0; t < triangles; ++t)
  {
    const std::array<vtkIdType, 3>& c = corners[static_cast<size_t>(t)];
    double p[3][3];
    for (int k = 0; k < 3; ++k)
    {
      copyPoints->GetPoint(c[k], p[k]);
      connectivity->SetValue(3 * t + k, c[k]);
    }
    const double u[3] = { p[1][0] - p[0][0], p[1][1] - p[0][1], p[1][2] - p[0][2] };
    const double v[3] = { p[2][0] - p[0][0], p[2][1] - p[0][1], p[2][2] - p[0][2] };
    double n[3] = { u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0] };
    const double length = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
    if (length > 0.0 && std::isfinite(length))
    {
      faceNormals->SetTuple3(c[2], n[0] / length, n[1] / length, n[2] / length);
    }
  }
  pointData->AddArray(faceNormals);
  vtkNew<vtkCellArray> copyPolys;
  copyPolys->SetData(3, connectivity);
  copy->SetPolys(copyPolys);
  return copy;
}
