#include "vtkShadeKitPolyDataNormals.h"

#include "vtkShadeKitNormalsCore.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkIdTypeArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"

#include <algorithm>
#include <type_traits>
#include <vector>

vtkStandardNewMacro(vtkShadeKitPolyDataNormals);

namespace
{
namespace Core = vtkShadeKitNormalsCore;

void AddCount(vtkFieldData* field, const char* name, vtkIdType value)
{
  vtkNew<vtkIdTypeArray> a;
  a->SetName(name);
  a->InsertNextValue(value);
  field->AddArray(a);
}

vtkSmartPointer<vtkFloatArray> NormalArray(vtkIdType tuples)
{
  auto a = vtkSmartPointer<vtkFloatArray>::New();
  a->SetName("Normals");
  a->SetNumberOfComponents(3);
  a->SetNumberOfTuples(tuples);
  return a;
}

// The input as the core's views (cells stored with ids of type Index, VTK's 32- or 64-bit
// storage); points that are neither float nor double are read into doubles. The core writes the
// normals into the output's arrays; the rest of the output is built from its result, sharing the
// input's points and cells when nothing is split or re-oriented.
template <typename Index>
Core::Counts Run(vtkPolyData* input, const Core::Settings& settings, vtkPolyData* output)
{
  using IdArray = vtkAOSDataArrayTemplate<Index>;
  vtkCellArray* polys = input->GetPolys();
  auto* offsetArray = static_cast<IdArray*>(polys->GetOffsetsArray());
  auto* idArray = static_cast<IdArray*>(polys->GetConnectivityArray());
  const Index pointCount = static_cast<Index>(input->GetNumberOfPoints());
  const Index faces = static_cast<Index>(polys->GetNumberOfCells());
  vtkDataArray* points = input->GetPoints()->GetData();
  // Cell normals only where they are output (no other cells beside the polygons).
  Core::Settings run = settings;
  run.CellNormals = settings.CellNormals && input->GetNumberOfCells() == faces;
  auto normals = NormalArray(pointCount);
  const auto cellNormals = run.CellNormals ? NormalArray(faces) : nullptr;
  Core::Result<Index> result;
  const auto compute = [&](const auto* coordinates)
  {
    using Real = std::remove_const_t<std::remove_pointer_t<decltype(coordinates)>>;
    Core::Mesh<Index, Real> mesh;
    mesh.Points = coordinates;
    mesh.PointCount = pointCount;
    mesh.Offsets = offsetArray->GetPointer(0);
    mesh.Ids = idArray->GetPointer(0);
    mesh.FaceCount = faces;
    result =
      Core::ComputeNormals(mesh, run, normals->GetPointer(0), cellNormals ? cellNormals->GetPointer(0) : nullptr);
  };
  if (auto* floats = vtkFloatArray::SafeDownCast(points))
  {
    compute(static_cast<const float*>(floats->GetPointer(0)));
  }
  else if (auto* doubles = vtkDoubleArray::SafeDownCast(points))
  {
    compute(static_cast<const double*>(doubles->GetPointer(0)));
  }
  else
  {
    std::vector<double> copy(3 * static_cast<size_t>(pointCount));
    for (Index i = 0; i < pointCount; ++i)
    {
      points->GetTuple(i, copy.data() + 3 * static_cast<size_t>(i));
    }
    compute(static_cast<const double*>(copy.data()));
  }

  vtkSmartPointer<vtkCellArray> outPolys = polys;
  if (!result.Ids.empty())
  {
    vtkNew<IdArray> outIds;
    outIds->SetNumberOfValues(static_cast<vtkIdType>(result.Ids.size()));
    std::copy(result.Ids.begin(), result.Ids.end(), outIds->GetPointer(0));
    std::vector<Index>().swap(result.Ids);
    outPolys = vtkSmartPointer<vtkCellArray>::New();
    outPolys->SetData(offsetArray, outIds);
  }

  // Points and point data: the input's, plus the copies of split vertices.
  vtkPointData* inPD = input->GetPointData();
  vtkPointData* outPD = output->GetPointData();
  outPD->CopyNormalsOff();
  const std::vector<Index>& copiedFrom = result.CopiedFrom;
  if (copiedFrom.empty())
  {
    output->SetPoints(input->GetPoints());
    outPD->PassData(inPD);
  }
  else
  {
    const vtkIdType total = pointCount + static_cast<vtkIdType>(copiedFrom.size());
    vtkNew<vtkPoints> outPoints;
    outPoints->SetDataType(input->GetPoints()->GetDataType());
    outPoints->SetNumberOfPoints(total);
    outPD->CopyAllocate(inPD, total);
    for (Index i = 0; i < pointCount; ++i)
    {
      outPoints->SetPoint(i, input->GetPoint(i));
      outPD->CopyData(inPD, i, i);
    }
    for (size_t k = 0; k < copiedFrom.size(); ++k)
    {
      const vtkIdType to = pointCount + static_cast<vtkIdType>(k);
      outPoints->SetPoint(to, input->GetPoint(copiedFrom[k]));
      outPD->CopyData(inPD, copiedFrom[k], to);
    }
    output->SetPoints(outPoints);
    // The input points' normals and the copies' (growing the array in place could double it).
    const auto all = NormalArray(total);
    std::copy(normals->GetPointer(0), normals->GetPointer(0) + 3 * pointCount, all->GetPointer(0));
    std::copy(result.CopyNormals.begin(), result.CopyNormals.end(), all->GetPointer(3 * pointCount));
    normals = all;
  }
  outPD->SetNormals(normals);
  output->SetVerts(input->GetVerts());
  output->SetLines(input->GetLines());
  output->SetPolys(outPolys);
  output->SetStrips(input->GetStrips());
  vtkCellData* outCD = output->GetCellData();
  outCD->CopyNormalsOff();
  outCD->PassData(input->GetCellData());
  if (cellNormals)
  {
    outCD->SetNormals(cellNormals);
  }
  return result.Count;
}
} // namespace

//------------------------------------------------------------------------------
vtkShadeKitPolyDataNormals::vtkShadeKitPolyDataNormals() = default;

//------------------------------------------------------------------------------
int vtkShadeKitPolyDataNormals::RequestData(vtkInformation*, vtkInformationVector** inputVector,
                                            vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0]);
  vtkPolyData* output = vtkPolyData::GetData(outputVector);
  this->DegenerateFaces = this->NonFiniteFaces = this->NonFinitePoints = this->RepeatedVertices = 0;
  this->NonManifoldEdges = this->FlippedFaces = this->VerticesWithoutNormal = this->SplitVertices = 0;
  if (!input->GetPoints() || input->GetNumberOfPolys() == 0)
  {
    output->ShallowCopy(input);
    return 1;
  }
  Core::Settings settings;
  settings.Method = static_cast<vtkShadeKitNormals::FaceMethod>(this->FaceMethod);
  settings.Weights = static_cast<vtkShadeKitNormals::Weighting>(this->Weighting);
  settings.FeatureAngle = this->FeatureAngle;
  settings.Consistency = this->Consistency;
  settings.CellNormals = this->ComputeCellNormals;
  // 32-bit cells with more than 2^30 corners would collide with the core's copy mark: run them wide.
  vtkSmartPointer<vtkPolyData> wide;
  if (!input->GetPolys()->IsStorage64Bit() && input->GetPolys()->GetNumberOfConnectivityIds() >= (1 << 30))
  {
    wide = vtkSmartPointer<vtkPolyData>::New();
    wide->ShallowCopy(input);
    vtkNew<vtkCellArray> polys;
    polys->DeepCopy(input->GetPolys());
    polys->ConvertTo64BitStorage();
    wide->SetPolys(polys);
    input = wide;
  }
  const Core::Counts counts = input->GetPolys()->IsStorage64Bit() ? Run<vtkTypeInt64>(input, settings, output)
                                                                  : Run<vtkTypeInt32>(input, settings, output);
  this->DegenerateFaces = counts.DegenerateFaces;
  this->NonFiniteFaces = counts.NonFiniteFaces;
  this->NonFinitePoints = counts.NonFinitePoints;
  this->RepeatedVertices = counts.RepeatedVertices;
  this->NonManifoldEdges = counts.NonManifoldEdges;
  this->FlippedFaces = counts.FlippedFaces;
  this->VerticesWithoutNormal = counts.VerticesWithoutNormal;
  this->SplitVertices = counts.SplitVertices;
  output->GetFieldData()->PassData(input->GetFieldData());
  vtkFieldData* field = output->GetFieldData();
  AddCount(field, "DegenerateFaces", this->DegenerateFaces);
  AddCount(field, "NonFiniteFaces", this->NonFiniteFaces);
  AddCount(field, "NonFinitePoints", this->NonFinitePoints);
  AddCount(field, "RepeatedVertices", this->RepeatedVertices);
  AddCount(field, "NonManifoldEdges", this->NonManifoldEdges);
  AddCount(field, "FlippedFaces", this->FlippedFaces);
  AddCount(field, "VerticesWithoutNormal", this->VerticesWithoutNormal);
  AddCount(field, "SplitVertices", this->SplitVertices);
  return 1;
}

//------------------------------------------------------------------------------
void vtkShadeKitPolyDataNormals::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FaceMethod: " << this->FaceMethod << "\n"
     << indent << "Weighting: " << this->Weighting << "\n"
     << indent << "FeatureAngle: " << this->FeatureAngle << "\n"
     << indent << "Consistency: " << this->Consistency << "\n"
     << indent << "DegenerateFaces: " << this->DegenerateFaces << ", NonFiniteFaces: " << this->NonFiniteFaces
     << ", RepeatedVertices: " << this->RepeatedVertices << ", NonManifoldEdges: " << this->NonManifoldEdges << "\n";
}
