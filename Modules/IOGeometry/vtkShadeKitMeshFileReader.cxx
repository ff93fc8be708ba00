#include "vtkShadeKitMeshFileReader.h"

#include "vtkShadeKitAlgorithmErrors.h"

#include "vtkCallbackCommand.h"
#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkExecutive.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkShadeKitGLTFReader.h"
#include "vtkShadeKitInputFile.h"
#include "vtkShadeKitLegacyVTKReader.h"
#include "vtkShadeKitOBJReader.h"
#include "vtkShadeKitOFFReader.h"
#include "vtkShadeKitPLYReader.h"
#include "vtkShadeKitSTLReader.h"
#include "vtkShadeKitVTPReader.h"
#include "vtksys/SystemTools.hxx"

#include <algorithm>
#include <cctype>
#include <cfloat>
#include <cmath>
#include <cstring>
#include <new>

vtkStandardNewMacro(vtkShadeKitMeshFileReader);

namespace
{
// "mesh.OBJ" -> "obj"
std::string LowerExtension(const std::string& fileName)
{
  const std::string ext = vtksys::SystemTools::GetFilenameLastExtension(fileName);
  return ext.empty() ? ext : vtksys::SystemTools::LowerCase(ext.substr(1));
}

const char* const KnownExtensions[] = { "vtp", "vtk", "stl", "ply", "obj", "off", "gltf", "glb" };

// Offsets start at 0, never decrease, end at the connectivity's size; ids lie in [0, points).
template <typename Id>
bool CheckCells(const Id* offsets, vtkIdType offsetCount, const Id* ids, vtkIdType idCount, vtkIdType points,
                vtkIdType minimum, const char* what, std::string& problem)
{
  if (offsetCount < 1 || offsets[0] != 0 || offsets[offsetCount - 1] != idCount)
  {
    problem = std::string("its ") + what + " have inconsistent offsets";
    return false;
  }
  for (vtkIdType c = 0; c + 1 < offsetCount; ++c)
  {
    const Id begin = offsets[c], end = offsets[c + 1];
    if (end < begin || end > idCount)
    {
      problem = std::string("its ") + what + " have inconsistent offsets at cell " + std::to_string(c);
      return false;
    }
    if (end - begin < minimum)
    {
      problem = std::string(what) + " " + std::to_string(c) + " has " + std::to_string(end - begin) +
        " points; it needs at least " + std::to_string(minimum);
      return false;
    }
    for (Id k = begin; k < end; ++k)
    {
      if (ids[k] < 0 || ids[k] >= points)
      {
        problem = std::string(what) + " " + std::to_string(c) + " refers to point " + std::to_string(ids[k]) +
          ", outside 0.." + std::to_string(points - 1);
        return false;
      }
    }
  }
  return true;
}

bool CheckCellArray(vtkCellArray* cells, vtkIdType points, vtkIdType minimum, const char* what, std::string& problem)
{
  if (!cells || cells->GetNumberOfCells() == 0)
  {
    return true;
  }
  if (cells->IsStorage64Bit())
  {
    return CheckCells(cells->GetOffsetsArray64()->GetPointer(0), cells->GetOffsetsArray64()->GetNumberOfValues(),
                      cells->GetConnectivityArray64()->GetPointer(0),
                      cells->GetConnectivityArray64()->GetNumberOfValues(), points, minimum, what, problem);
  }
  return CheckCells(cells->GetOffsetsArray32()->GetPointer(0), cells->GetOffsetsArray32()->GetNumberOfValues(),
                    cells->GetConnectivityArray32()->GetPointer(0),
                    cells->GetConnectivityArray32()->GetNumberOfValues(), points, minimum, what, problem);
}

bool CheckPoints(vtkPoints* points, std::string& problem)
{
  vtkDataArray* data = points ? points->GetData() : nullptr;
  if (!data || data->GetNumberOfComponents() != 3)
  {
    problem = "the mesh has no points";
    return false;
  }
  const vtkIdType count = data->GetNumberOfTuples();
  for (vtkIdType i = 0; i < count; ++i)
  {
    double p[3];
    data->GetTuple(i, p);
    for (double x : p)
    {
      if (!std::isfinite(x))
      {
        problem = "vertex " + std::to_string(i) + " has a NaN or infinite coordinate";
        return false;
      }
      if (std::fabs(x) > static_cast<double>(FLT_MAX))
      {
        problem = "vertex " + std::to_string(i) + " has a coordinate beyond the range of a float";
        return false;
      }
    }
  }
  return true;
}

// Every attribute array holds a tuple for each element it describes.
bool CheckAttributes(vtkFieldData* data, vtkIdType needed, const char* what, std::string& problem)
{
  for (int a = 0; data && a < data->GetNumberOfArrays(); ++a)
  {
    vtkAbstractArray* array = data->GetAbstractArray(a);
    if (array && array->GetNumberOfTuples() < needed)
    {
      problem = std::string(what) + " array '" + (array->GetName() ? array->GetName() : "") + "' has " +
        std::to_string(array->GetNumberOfTuples()) + " tuples for " + std::to_string(needed) + " " + what + "s";
      return false;
    }
  }
  return true;
}

bool CheckFinite(vtkDataArray* array, const char* what, std::string& problem)
{
  if (!array)
  {
    return true;
  }
  const vtkIdType tuples = array->GetNumberOfTuples();
  const int components = array->GetNumberOfComponents();
  for (vtkIdType i = 0; i < tuples; ++i)
  {
    for (int c = 0; c < components; ++c)
    {
      const double v = array->GetComponent(i, c);
      if (!std::isfinite(v) || std::fabs(v) > static_cast<double>(FLT_MAX))
      {
        problem = std::string(what) + " of point " + std::to_string(i) + " is NaN, infinite or beyond a float's range";
        return false;
      }
    }
  }
  return true;
}

} // namespace

//------------------------------------------------------------------------------
bool vtkShadeKitMeshFileReader::IsMeshFileName(const std::string& fileName)
{
  const std::string ext = LowerExtension(fileName);
  return std::any_of(std::begin(KnownExtensions), std::end(KnownExtensions),
                     [&ext](const char* known) { return ext == known; });
}

//------------------------------------------------------------------------------
bool vtkShadeKitMeshFileReader::CheckReadable(const std::string& fileName, std::string& problem)
{
  if (!IsMeshFileName(fileName))
  {
    problem = fileName + ": unknown mesh format '." + LowerExtension(fileName) +
      "' (known: .vtp .vtk .stl .ply .obj .off .gltf .glb)";
    return false;
  }
  return vtkShadeKitInputFile::Check(fileName, "mesh file", vtkShadeKitInputFile::MeshLimit, problem);
}

//------------------------------------------------------------------------------
void vtkShadeKitMeshFileReader::SetPathPolicy(const vtkShadeKitPathPolicy& policy)
{
  this->Policy = policy;
  this->HasPolicy = true;
}

//------------------------------------------------------------------------------
bool vtkShadeKitMeshFileReader::Read()
{
  this->Output = nullptr;
  this->Material = FileMaterial();
  this->ErrorMessage.clear();
  if (!IsMeshFileName(this->FileName))
  {
    return CheckReadable(this->FileName, this->ErrorMessage);
  }
  std::string contents;
  if (!vtkShadeKitInputFile::Read(this->FileName, "mesh file", vtkShadeKitInputFile::MeshLimit, contents,
                                  this->ErrorMessage))
  {
    return false;
  }
  return this->ReadBuffer(contents.data(), contents.size());
}

//------------------------------------------------------------------------------
bool vtkShadeKitMeshFileReader::ReadBuffer(const char* data, size_t size)
{
  this->Output = nullptr;
  this->Material = FileMaterial();
  this->ErrorMessage.clear();
  if (!IsMeshFileName(this->FileName))
  {
    return CheckReadable(this->FileName, this->ErrorMessage);
  }
  bool ok = false;
  try
  {
    ok = this->Parse(data, size);
  }
  catch (const std::bad_alloc&)
  {
    this->ErrorMessage = this->FileName + ": the mesh does not fit in memory";
  }
  catch (const std::exception& e)
  {
    this->ErrorMessage = this->FileName + ": cannot read the mesh: " + e.what();
  }
  if (!ok)
  {
    this->Output = nullptr;
    this->Material = FileMaterial();
  }
  return ok;
}

//------------------------------------------------------------------------------
bool vtkShadeKitMeshFileReader::Parse(const char* data, size_t size)
{
  const std::string ext = LowerExtension(this->FileName);
  vtkShadeKitAlgorithmErrors errors;
  vtkSmartPointer<vtkDataObject> result;
  {
    vtkSmartPointer<vtkShadeKitMeshReader> reader;
    if (ext == "stl")
      reader = vtkSmartPointer<vtkShadeKitSTLReader>::New();
    else if (ext == "vtk")
      reader = vtkSmartPointer<vtkShadeKitLegacyVTKReader>::New();
    else if (ext == "vtp")
      reader = vtkSmartPointer<vtkShadeKitVTPReader>::New();
    else if (ext == "ply")
      reader = vtkSmartPointer<vtkShadeKitPLYReader>::New();
    else if (ext == "off")
      reader = vtkSmartPointer<vtkShadeKitOFFReader>::New();
    else if (ext == "obj")
      reader = vtkSmartPointer<vtkShadeKitOBJReader>::New();
    else
      reader = vtkSmartPointer<vtkShadeKitGLTFReader>::New();
    reader->SetFileName(this->FileName);
    reader->SetInputBuffer(data, size);
    if (this->HasPolicy)
    {
      reader->SetPathPolicy(this->Policy);
    }
    errors.Watch(reader);
    reader->Update();
    if (!reader->GetErrorMessage().empty())
    {
      this->ErrorMessage = reader->GetErrorMessage();
      return false;
    }
    this->Material = reader->GetMaterial();
    result = reader->GetOutputDataObject(0);
  }

  vtkSmartPointer<vtkPolyData> mesh = vtkPolyData::SafeDownCast(result);
  std::string problem;
  if (!mesh)
  {
    this->ErrorMessage =
      this->FileName + ": holds no surface data (" + (result ? result->GetClassName() : std::string("nothing")) + ")";
    return false;
  }
  if (mesh->GetNumberOfPoints() == 0)
  {
    this->ErrorMessage = this->FileName + ": the mesh is empty (no points; corrupt or not a mesh?)";
    return false;
  }
  if (!Validate(mesh, problem))
  {
    this->ErrorMessage = this->FileName + ": " + problem;
    return false;
  }
  if (mesh->GetNumberOfPolys() + mesh->GetNumberOfStrips() == 0)
  {
    this->ErrorMessage = this->FileName + ": the mesh has no faces to shade";
    return false;
  }
  this->Output = mesh;
  return true;
}

//------------------------------------------------------------------------------
bool vtkShadeKitMeshFileReader::Validate(vtkPolyData* mesh, std::string& problem)
{
  if (!mesh || !CheckPoints(mesh->GetPoints(), problem))
  {
    return false;
  }
  const vtkIdType points = mesh->GetNumberOfPoints();
  if (!CheckCellArray(mesh->GetVerts(), points, 1, "vertex cell", problem) ||
      !CheckCellArray(mesh->GetLines(), points, 2, "line", problem) ||
      !CheckCellArray(mesh->GetPolys(), points, 3, "face", problem) ||
      !CheckCellArray(mesh->GetStrips(), points, 3, "triangle strip", problem))
  {
    return false;
  }
  return CheckAttributes(mesh->GetPointData(), points, "point", problem) &&
    CheckAttributes(mesh->GetCellData(), mesh->GetNumberOfCells(), "cell", problem) &&
    CheckFinite(mesh->GetPointData()->GetNormals(), "the normal", problem) &&
    CheckFinite(mesh->GetPointData()->GetTCoords(), "the texture coordinate", problem);
}

//------------------------------------------------------------------------------
void vtkShadeKitMeshFileReader::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << this->FileName << "\n";
}

//------------------------------------------------------------------------------
vtkPolyData* vtkShadeKitMeshFileReader::GetOutput()
{
  return this->Output;
}
