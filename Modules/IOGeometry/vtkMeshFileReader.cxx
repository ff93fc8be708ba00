#include "vtkMeshFileReader.h"

#include "vtkAlgorithm.h"
#include "vtkCallbackCommand.h"
#include "vtkCompositeDataGeometryFilter.h"
#include "vtkDataSet.h"
#include "vtkDataSetSurfaceFilter.h"
#include "vtkExecutive.h"
#include "vtkGLTFReader.h"
#include "vtkGenericDataObjectReader.h"
#include "vtkNew.h"
#include "vtkOBJReader.h"
#include "vtkOFFReader.h"
#include "vtkObjectFactory.h"
#include "vtkPLYReader.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSTLReader.h"
#include "vtkXMLPolyDataReader.h"
#include "vtksys/SystemTools.hxx"

#include <sys/stat.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <fstream>
#include <sstream>

vtkStandardNewMacro(vtkMeshFileReader);

namespace
{
// "mesh.OBJ" -> "obj"
std::string LowerExtension(const std::string& fileName)
{
  const std::string ext = vtksys::SystemTools::GetFilenameLastExtension(fileName);
  return ext.empty() ? ext : vtksys::SystemTools::LowerCase(ext.substr(1));
}

const char* const KnownExtensions[] = { "vtp", "vtk", "stl", "ply", "obj", "off", "gltf", "glb" };

// Collects the first error a VTK algorithm (or its executive) reports, instead of printing it.
struct ErrorCatcher
{
  std::string First;
  vtkNew<vtkCallbackCommand> Command;

  ErrorCatcher()
  {
    this->Command->SetClientData(this);
    this->Command->SetCallback([](vtkObject*, unsigned long, void* self, void* message) {
      auto* catcher = static_cast<ErrorCatcher*>(self);
      if (catcher->First.empty() && message)
      {
        std::string text = static_cast<const char*>(message);
        // VTK prefixes messages with "ERROR: In file, line N\nvtkClass (0x...): "; keep the text.
        const size_t cut = text.find("): ");
        catcher->First = cut == std::string::npos ? text : text.substr(cut + 3);
        while (!catcher->First.empty() && std::isspace(static_cast<unsigned char>(catcher->First.back())))
        {
          catcher->First.pop_back();
        }
      }
    });
  }

  void Watch(vtkAlgorithm* algorithm)
  {
    algorithm->AddObserver(vtkCommand::ErrorEvent, this->Command);
    algorithm->AddObserver(vtkCommand::WarningEvent, this->Command);
    algorithm->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, this->Command);
  }
};

std::string Trim(const std::string& s)
{
  const size_t a = s.find_first_not_of(" \t\r");
  const size_t b = s.find_last_not_of(" \t\r");
  return a == std::string::npos ? "" : s.substr(a, b - a + 1);
}
} // namespace

//------------------------------------------------------------------------------
bool vtkMeshFileReader::IsMeshFileName(const std::string& fileName)
{
  const std::string ext = LowerExtension(fileName);
  return std::any_of(std::begin(KnownExtensions), std::end(KnownExtensions),
    [&ext](const char* known) { return ext == known; });
}

//------------------------------------------------------------------------------
bool vtkMeshFileReader::CheckReadable(const std::string& fileName, std::string& problem)
{
  if (!IsMeshFileName(fileName))
  {
    problem = fileName + ": unknown mesh format '." + LowerExtension(fileName) +
      "' (known: .vtp .vtk .stl .ply .obj .off .gltf .glb)";
    return false;
  }
  struct stat info;
  if (stat(fileName.c_str(), &info) != 0)
  {
    problem = fileName + ": cannot read the mesh file: " + std::strerror(errno);
    return false;
  }
  if (!S_ISREG(info.st_mode))
  {
    problem = fileName + ": cannot read the mesh file: not a regular file";
    return false;
  }
  std::ifstream probe(fileName, std::ios::binary);
  if (!probe)
  {
    problem = fileName + ": cannot read the mesh file: permission denied";
    return false;
  }
  return true;
}

//------------------------------------------------------------------------------
bool vtkMeshFileReader::Read()
{
  this->Output = nullptr;
  this->Material = FileMaterial();
  this->ErrorMessage.clear();
  std::string problem;
  if (!CheckReadable(this->FileName, problem))
  {
    this->ErrorMessage = problem;
    return false;
  }
  const std::string ext = LowerExtension(this->FileName);
  ErrorCatcher errors;
  auto open = [this](auto reader) {
    reader->SetFileName(this->FileName.c_str());
    return vtkSmartPointer<vtkAlgorithm>(reader);
  };
  vtkSmartPointer<vtkAlgorithm> reader;
  vtkSmartPointer<vtkAlgorithm> last;
  if (ext == "vtp")
  {
    reader = open(vtkSmartPointer<vtkXMLPolyDataReader>::New());
  }
  else if (ext == "vtk")
  {
    reader = open(vtkSmartPointer<vtkGenericDataObjectReader>::New());
  }
  else if (ext == "stl")
  {
    reader = open(vtkSmartPointer<vtkSTLReader>::New());
  }
  else if (ext == "ply")
  {
    reader = open(vtkSmartPointer<vtkPLYReader>::New());
  }
  else if (ext == "obj")
  {
    reader = open(vtkSmartPointer<vtkOBJReader>::New());
  }
  else if (ext == "off")
  {
    reader = open(vtkSmartPointer<vtkOFFReader>::New());
  }
  else // gltf, glb: a multiblock of meshes, merged into one
  {
    reader = open(vtkSmartPointer<vtkGLTFReader>::New());
    auto merge = vtkSmartPointer<vtkCompositeDataGeometryFilter>::New();
    merge->SetInputConnection(reader->GetOutputPort());
    errors.Watch(merge);
    last = merge;
  }
  errors.Watch(reader);
  if (!last)
  {
    last = reader;
  }
  last->Update();

  vtkDataObject* data = last->GetOutputDataObject(0);
  vtkSmartPointer<vtkPolyData> mesh = vtkPolyData::SafeDownCast(data);
  if (!errors.First.empty())
  {
    // Our own readers already start their messages with the file (and line).
    const bool named = errors.First.compare(0, this->FileName.size(), this->FileName) == 0;
    this->ErrorMessage = named ? errors.First : this->FileName + ": " + errors.First;
    return false;
  }
  if (!mesh && vtkDataSet::SafeDownCast(data))
  {
    vtkNew<vtkDataSetSurfaceFilter> surface;
    surface->SetInputData(data);
    surface->Update();
    mesh = surface->GetOutput();
  }
  if (!mesh)
  {
    this->ErrorMessage = this->FileName + ": holds no surface data (" +
      (data ? data->GetClassName() : std::string("nothing")) + ")";
    return false;
  }
  if (mesh->GetNumberOfPoints() == 0)
  {
    this->ErrorMessage = this->FileName + ": the mesh is empty (no points; corrupt or not a mesh?)";
    return false;
  }
  if (mesh->GetNumberOfPolys() + mesh->GetNumberOfStrips() == 0)
  {
    this->ErrorMessage = this->FileName + ": the mesh has no faces to shade";
    return false;
  }
  vtkPoints* points = mesh->GetPoints();
  for (vtkIdType i = 0; i < points->GetNumberOfPoints(); ++i)
  {
    double p[3];
    points->GetPoint(i, p);
    if (!std::isfinite(p[0]) || !std::isfinite(p[1]) || !std::isfinite(p[2]))
    {
      this->ErrorMessage = this->FileName + ": vertex " + std::to_string(i) +
        " has a NaN or infinite coordinate";
      return false;
    }
  }
  if (ext == "obj" && !this->ReadMaterialLibrary())
  {
    return false;
  }
  this->Output = mesh;
  return true;
}

//------------------------------------------------------------------------------
// OBJ names its material library (`mtllib`) and the material of its faces (`usemtl`). ShadeKit
// gives one material per object: the first one used.
bool vtkMeshFileReader::ReadMaterialLibrary()
{
  std::ifstream obj(this->FileName);
  std::string line, library, used;
  while (std::getline(obj, line) && (library.empty() || used.empty()))
  {
    line = Trim(line);
    if (library.empty() && line.compare(0, 7, "mtllib ") == 0)
    {
      library = Trim(line.substr(7));
    }
    else if (used.empty() && line.compare(0, 7, "usemtl ") == 0)
    {
      used = Trim(line.substr(7));
    }
  }
  if (library.empty())
  {
    return true;
  }
  const size_t slash = this->FileName.find_last_of('/');
  const std::string path =
    (slash == std::string::npos ? std::string() : this->FileName.substr(0, slash + 1)) + library;
  std::ifstream mtl(path);
  if (!mtl)
  {
    this->ErrorMessage = this->FileName + ": cannot read its material library " + path;
    return false;
  }
  FileMaterial material;
  bool inWanted = false;
  int lineNumber = 0;
  while (std::getline(mtl, line))
  {
    ++lineNumber;
    std::istringstream words(Trim(line));
    std::string key;
    if (!(words >> key) || key[0] == '#')
    {
      continue;
    }
    if (key == "newmtl")
    {
      if (inWanted)
      {
        break; // the wanted material is complete
      }
      std::string name;
      std::getline(words, name);
      name = Trim(name);
      inWanted = used.empty() || name == used;
      if (inWanted)
      {
        material.Name = name;
        material.Present = true;
      }
      continue;
    }
    if (!inWanted)
    {
      continue;
    }
    auto readNumbers = [&](double* out, int count) {
      for (int i = 0; i < count; ++i)
      {
        if (!(words >> out[i]) || !std::isfinite(out[i]))
        {
          this->ErrorMessage = path + ":" + std::to_string(lineNumber) + ": '" + key +
            "' expects " + std::to_string(count) + " number" + (count > 1 ? "s" : "");
          return false;
        }
      }
      return true;
    };
    std::array<double, 3>* colour = nullptr;
    bool* has = nullptr;
    if (key == "Ka") { colour = &material.Ambient; has = &material.HasAmbient; }
    else if (key == "Kd") { colour = &material.Diffuse; has = &material.HasDiffuse; }
    else if (key == "Ks") { colour = &material.Specular; has = &material.HasSpecular; }
    else if (key == "Ke") { colour = &material.Emission; has = &material.HasEmission; }
    if (colour)
    {
      if (!readNumbers(colour->data(), 3))
      {
        return false;
      }
      *has = true;
    }
    else if (key == "Ns")
    {
      if (!readNumbers(&material.Shininess, 1))
      {
        return false;
      }
      material.HasShininess = true;
    }
    else if (key == "d" || key == "Tr")
    {
      double value = 1;
      if (!readNumbers(&value, 1))
      {
        return false;
      }
      material.Opacity = key == "d" ? value : 1.0 - value;
      material.HasOpacity = true;
    }
  }
  if (!material.Present && !used.empty())
  {
    this->ErrorMessage = this->FileName + ": material '" + used + "' is not in " + path;
    return false;
  }
  this->Material = material;
  return true;
}

//------------------------------------------------------------------------------
void vtkMeshFileReader::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << this->FileName << "\n";
}

//------------------------------------------------------------------------------
vtkPolyData* vtkMeshFileReader::GetOutput()
{
  return this->Output;
}
