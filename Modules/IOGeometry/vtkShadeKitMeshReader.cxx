#include "vtkShadeKitMeshReader.h"

#include "vtkCellArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkShadeKitInputFile.h"
#include "vtkShadeKitPolygonBuilder.h"

#include <cfloat>
#include <cmath>
#include <new>

//------------------------------------------------------------------------------
vtkShadeKitMeshReader::vtkShadeKitMeshReader()
{
  this->SetNumberOfInputPorts(0);
}

//------------------------------------------------------------------------------
void vtkShadeKitMeshReader::SetFileName(const std::string& fileName)
{
  if (fileName != this->FileName)
  {
    this->FileName = fileName;
    this->Modified();
  }
}

//------------------------------------------------------------------------------
void vtkShadeKitMeshReader::SetInputBuffer(const char* data, size_t size)
{
  this->Buffer = data;
  this->BufferSize = data ? size : 0;
  this->Modified();
}

//------------------------------------------------------------------------------
void vtkShadeKitMeshReader::SetPathPolicy(const vtkShadeKitPathPolicy& policy)
{
  this->Policy = policy;
  this->HasPolicy = true;
  this->Modified();
}

//------------------------------------------------------------------------------
bool vtkShadeKitMeshReader::Fail(const std::string& problem)
{
  this->ErrorMessage = this->FileName + ": " + problem;
  return false;
}

//------------------------------------------------------------------------------
bool vtkShadeKitMeshReader::FailAt(size_t line, const std::string& problem)
{
  this->ErrorMessage = this->FileName + ":" + std::to_string(line) + ": " + problem;
  return false;
}

//------------------------------------------------------------------------------
void vtkShadeKitMeshReader::Assemble(vtkPolyData* output, vtkDataArray* coordinates, vtkShadeKitPolygonBuilder& faces,
                                     vtkShadeKitPolygonBuilder* strips, vtkDataArray* normals, vtkDataArray* textures)
{
  vtkNew<vtkPoints> points;
  points->SetData(coordinates);
  output->SetPoints(points);
  output->SetPolys(faces.Finish());
  if (strips && strips->GetNumberOfFaces() > 0)
  {
    output->SetStrips(strips->Finish());
  }
  if (normals && coordinates->GetNumberOfTuples() > 0)
  {
    output->GetPointData()->SetNormals(normals);
  }
  if (textures && coordinates->GetNumberOfTuples() > 0)
  {
    output->GetPointData()->SetTCoords(textures);
  }
}

//------------------------------------------------------------------------------
bool vtkShadeKitMeshReader::FitsFloat(double value)
{
  return std::fabs(value) <= static_cast<double>(FLT_MAX);
}

//------------------------------------------------------------------------------
bool vtkShadeKitMeshReader::ResolveNamedFile(const std::string& reference, std::string& path,
                                             std::string& problem) const
{
  const std::string folder = vtkShadeKitPathPolicy::FolderOf(this->FileName);
  if (this->HasPolicy)
  {
    return this->Policy.Resolve(reference, folder, path, problem);
  }
  vtkShadeKitPathPolicy own;
  own.AddRoot(folder, "the mesh's folder");
  return own.Resolve(reference, folder, path, problem);
}

//------------------------------------------------------------------------------
bool vtkShadeKitMeshReader::ReadNamedFile(const std::string& reference, const char* what, std::uint64_t limit,
                                          std::string& path, std::string& contents)
{
  std::string problem;
  if (!this->ResolveNamedFile(reference, path, problem) ||
      !vtkShadeKitInputFile::Read(path, what, limit, contents, problem))
  {
    return this->Fail(std::string("its ") + what + " '" + reference + "': " + problem);
  }
  return true;
}

//------------------------------------------------------------------------------
int vtkShadeKitMeshReader::RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector* outputs)
{
  vtkPolyData* output = vtkPolyData::GetData(outputs);
  this->ErrorMessage.clear();
  this->Material = vtkShadeKitFileMaterial();
  bool ok = false;
  try
  {
    if (this->Buffer)
    {
      ok = this->Parse(this->Buffer, this->BufferSize, output);
    }
    else
    {
      std::string contents, problem;
      ok = vtkShadeKitInputFile::Read(this->FileName, "mesh file", vtkShadeKitInputFile::MeshLimit, contents, problem)
        ? this->Parse(contents.data(), contents.size(), output)
        : (this->ErrorMessage = problem, false);
    }
  }
  catch (const std::bad_alloc&)
  {
    ok = this->Fail("the mesh does not fit in memory");
  }
  if (!ok)
  {
    if (this->ErrorMessage.empty())
    {
      this->Fail("cannot read the mesh");
    }
    output->Initialize();
    vtkErrorMacro(<< this->ErrorMessage);
    return 0;
  }
  return 1;
}

//------------------------------------------------------------------------------
void vtkShadeKitMeshReader::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << this->FileName << "\n";
  os << indent << "InputBuffer: " << (this->Buffer ? std::to_string(this->BufferSize) + " bytes" : "none") << "\n";
}
