#include "vtkMeshFileReader.h"

#include "vtkCallbackCommand.h"
#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkCellType.h"
#include "vtkDataArray.h"
#include "vtkDataSetSurfaceFilter.h"
#include "vtkExecutive.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkPolyDataReader.h"
#include "vtkRectilinearGrid.h"
#include "vtkRectilinearGridReader.h"
#include "vtkShadeKitGLTFReader.h"
#include "vtkShadeKitInputFile.h"
#include "vtkShadeKitOBJReader.h"
#include "vtkShadeKitOFFReader.h"
#include "vtkShadeKitPLYReader.h"
#include "vtkShadeKitSTLReader.h"
#include "vtkStructuredGrid.h"
#include "vtkStructuredGridReader.h"
#include "vtkStructuredPointsReader.h"
#include "vtkUnsignedCharArray.h"
#include "vtkUnstructuredGrid.h"
#include "vtkUnstructuredGridReader.h"
#include "vtkXMLPolyDataReader.h"
#include "vtksys/SystemTools.hxx"

#include <algorithm>
#include <cctype>
#include <cfloat>
#include <cmath>
#include <cstring>
#include <limits>
#include <new>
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
    this->Command->SetCallback([](vtkObject*, unsigned long event, void* self, void* message) {
      auto* catcher = static_cast<ErrorCatcher*>(self);
      if (catcher->First.empty() && message && event == vtkCommand::ErrorEvent)
      {
        std::string text = static_cast<const char*>(message);
        // VTK prefixes messages with "ERROR: In file, line N\nvtkClass (0x...): "; keep the text.
        const size_t cut = text.find("): ");
        catcher->First = cut == std::string::npos ? text : text.substr(cut + 3);
        std::replace(catcher->First.begin(), catcher->First.end(), '\n', ' ');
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

// Each cell type the surface filter may meet, with its number of points (0: any, at least
// `Minimum`). Others (polyhedra, higher order) are refused rather than trusted.
struct CellTypeSize
{
  int Type;
  vtkIdType Points;
  vtkIdType Minimum;
};
const CellTypeSize CellSizes[] = { { VTK_VERTEX, 1, 1 }, { VTK_POLY_VERTEX, 0, 1 }, { VTK_LINE, 2, 2 },
  { VTK_POLY_LINE, 0, 2 }, { VTK_TRIANGLE, 3, 3 }, { VTK_TRIANGLE_STRIP, 0, 3 }, { VTK_POLYGON, 0, 3 },
  { VTK_PIXEL, 4, 4 }, { VTK_QUAD, 4, 4 }, { VTK_TETRA, 4, 4 }, { VTK_VOXEL, 8, 8 }, { VTK_HEXAHEDRON, 8, 8 },
  { VTK_WEDGE, 6, 6 }, { VTK_PYRAMID, 5, 5 }, { VTK_PENTAGONAL_PRISM, 10, 10 }, { VTK_HEXAGONAL_PRISM, 12, 12 },
  { VTK_QUADRATIC_EDGE, 3, 3 }, { VTK_QUADRATIC_TRIANGLE, 6, 6 }, { VTK_QUADRATIC_QUAD, 8, 8 },
  { VTK_QUADRATIC_TETRA, 10, 10 }, { VTK_QUADRATIC_HEXAHEDRON, 20, 20 }, { VTK_QUADRATIC_WEDGE, 15, 15 },
  { VTK_QUADRATIC_PYRAMID, 13, 13 } };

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
      cells->GetConnectivityArray64()->GetPointer(0), cells->GetConnectivityArray64()->GetNumberOfValues(), points,
      minimum, what, problem);
  }
  return CheckCells(cells->GetOffsetsArray32()->GetPointer(0), cells->GetOffsetsArray32()->GetNumberOfValues(),
    cells->GetConnectivityArray32()->GetPointer(0), cells->GetConnectivityArray32()->GetNumberOfValues(), points,
    minimum, what, problem);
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

// Checks a non-polygonal data set before the surface filter walks its cells.
bool ValidateDataSet(vtkDataSet* data, std::string& problem)
{
  const vtkIdType points = data->GetNumberOfPoints();
  if (auto* grid = vtkUnstructuredGrid::SafeDownCast(data))
  {
    if (!CheckPoints(grid->GetPoints(), problem))
    {
      return false;
    }
    vtkCellArray* cells = grid->GetCells();
    vtkUnsignedCharArray* types = grid->GetCellTypesArray();
    const vtkIdType count = cells ? cells->GetNumberOfCells() : 0;
    if (count > 0 && (!types || types->GetNumberOfValues() != count))
    {
      problem = "its cell types do not match its cells";
      return false;
    }
    if (!CheckCellArray(cells, points, 1, "cell", problem))
    {
      return false;
    }
    for (vtkIdType c = 0; c < count; ++c)
    {
      const int type = types->GetValue(c);
      const vtkIdType size = cells->GetCellSize(c);
      const auto* entry = std::find_if(std::begin(CellSizes), std::end(CellSizes),
        [type](const CellTypeSize& s) { return s.Type == type; });
      if (entry == std::end(CellSizes))
      {
        problem = "cell " + std::to_string(c) + " has type " + std::to_string(type) + ", which ShadeKit does not read";
        return false;
      }
      if ((entry->Points > 0 && size != entry->Points) || size < entry->Minimum)
      {
        problem = "cell " + std::to_string(c) + " of type " + std::to_string(type) + " has " + std::to_string(size) +
          " points (expected " + std::to_string(entry->Points > 0 ? entry->Points : entry->Minimum) + ")";
        return false;
      }
    }
  }
  else if (auto* structured = vtkStructuredGrid::SafeDownCast(data))
  {
    int dims[3];
    structured->GetDimensions(dims);
    if (!CheckPoints(structured->GetPoints(), problem))
    {
      return false;
    }
    if (static_cast<long long>(dims[0]) * dims[1] * dims[2] != points)
    {
      problem = "its dimensions do not match its points";
      return false;
    }
  }
  else if (auto* rectilinear = vtkRectilinearGrid::SafeDownCast(data))
  {
    int dims[3];
    rectilinear->GetDimensions(dims);
    vtkDataArray* axes[3] = { rectilinear->GetXCoordinates(), rectilinear->GetYCoordinates(),
      rectilinear->GetZCoordinates() };
    for (int a = 0; a < 3; ++a)
    {
      if (!axes[a] || axes[a]->GetNumberOfTuples() != dims[a] || !CheckFinite(axes[a], "a coordinate", problem))
      {
        problem = problem.empty() ? "its coordinates do not match its dimensions" : problem;
        return false;
      }
    }
  }
  else if (!vtkImageData::SafeDownCast(data))
  {
    problem = std::string("holds a ") + data->GetClassName() + ", which ShadeKit does not read";
    return false;
  }
  return CheckAttributes(data->GetPointData(), points, "point", problem) &&
    CheckAttributes(data->GetCellData(), data->GetNumberOfCells(), "cell", problem);
}

// The text of a legacy file's line starting at `p` (up to 200 characters), for its keywords.
std::string LineAt(const char* p, const char* end)
{
  const char* stop = p;
  while (stop < end && *stop != '\n' && stop - p < 200)
  {
    ++stop;
  }
  return std::string(p, stop);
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
  return vtkShadeKitInputFile::Check(fileName, "mesh file", vtkShadeKitInputFile::MeshLimit, problem);
}

//------------------------------------------------------------------------------
void vtkMeshFileReader::SetPathPolicy(const vtkShadeKitPathPolicy& policy)
{
  this->Policy = policy;
  this->HasPolicy = true;
}

//------------------------------------------------------------------------------
bool vtkMeshFileReader::Read()
{
  this->Output = nullptr;
  this->Material = FileMaterial();
  this->ErrorMessage.clear();
  if (!IsMeshFileName(this->FileName))
  {
    return CheckReadable(this->FileName, this->ErrorMessage);
  }
  std::string contents;
  if (!vtkShadeKitInputFile::Read(this->FileName, "mesh file", vtkShadeKitInputFile::MeshLimit, contents, this->ErrorMessage))
  {
    return false;
  }
  return this->ReadBuffer(contents.data(), contents.size());
}

//------------------------------------------------------------------------------
bool vtkMeshFileReader::ReadBuffer(const char* data, size_t size)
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
bool vtkMeshFileReader::CheckLegacyCounts(const char* data, size_t size, std::string& problem)
{
  // Keywords followed by counts of values; each value takes at least one byte of the file.
  struct Keyword
  {
    const char* Name;
    int Numbers;    // how many counts follow
    int Multiplier; // values per counted item (POINTS: 3 coordinates)
  };
  const Keyword keywords[] = { { "POINTS", 1, 3 }, { "VERTICES", 2, 1 }, { "LINES", 2, 1 }, { "POLYGONS", 2, 1 },
    { "TRIANGLE_STRIPS", 2, 1 }, { "CELLS", 2, 1 }, { "CELL_TYPES", 1, 1 }, { "POINT_DATA", 1, 1 },
    { "CELL_DATA", 1, 1 }, { "X_COORDINATES", 1, 1 }, { "Y_COORDINATES", 1, 1 }, { "Z_COORDINATES", 1, 1 },
    { "LOOKUP_TABLE", 0, 4 }, { "COLOR_SCALARS", 0, 1 } };
  const char* end = data + size;
  for (const char* p = data; p < end;)
  {
    const std::string line = LineAt(p, end);
    std::istringstream words(line);
    std::string word;
    words >> word;
    for (const Keyword& k : keywords)
    {
      if (word != k.Name)
      {
        continue;
      }
      if (k.Numbers == 0) // LOOKUP_TABLE name n, COLOR_SCALARS name n
      {
        std::string name;
        words >> name;
      }
      for (int i = 0; i < std::max(k.Numbers, 1); ++i)
      {
        long long count = 0;
        if (!(words >> count))
        {
          break;
        }
        if (count < 0 || static_cast<unsigned long long>(count) > size / static_cast<unsigned long long>(k.Multiplier))
        {
          problem = "'" + line.substr(0, 60) + "' declares " + std::to_string(count) + " items, more than the file's " +
            std::to_string(size) + " bytes can hold";
          return false;
        }
      }
    }
    if (word == "DIMENSIONS")
    {
      long long d[3] = { 0, 0, 0 };
      words >> d[0] >> d[1] >> d[2];
      // An image's points take no bytes at all: its size is bounded instead (2^27 points).
      if (d[0] < 1 || d[1] < 1 || d[2] < 1 || d[0] > (1 << 27) || d[1] > (1 << 27) || d[2] > (1 << 27) ||
        d[0] * d[1] * d[2] > (1ll << 27))
      {
        problem = "'" + line.substr(0, 60) + "': dimensions must be at least 1 and at most 2^27 points in all";
        return false;
      }
    }
    const void* next = std::memchr(p, '\n', static_cast<size_t>(end - p));
    p = next ? static_cast<const char*>(next) + 1 : end;
  }
  return true;
}

//------------------------------------------------------------------------------
bool vtkMeshFileReader::Parse(const char* data, size_t size)
{
  const std::string ext = LowerExtension(this->FileName);
  ErrorCatcher errors;
  vtkSmartPointer<vtkDataObject> result;
  if (ext == "vtp" || ext == "vtk")
  {
    vtkSmartPointer<vtkAlgorithm> reader;
    if (ext == "vtp")
    {
      auto xml = vtkSmartPointer<vtkXMLPolyDataReader>::New();
      xml->ReadFromInputStringOn();
      xml->SetInputString(std::string(data, size));
      reader = xml;
    }
    else
    {
      std::string problem;
      if (size > static_cast<size_t>(std::numeric_limits<int>::max()))
      {
        this->ErrorMessage = this->FileName + ": legacy VTK files of 2 GiB or more are not supported";
        return false;
      }
      if (!CheckLegacyCounts(data, size, problem))
      {
        this->ErrorMessage = this->FileName + ": " + problem;
        return false;
      }
      // The data set type is on the header's fourth line: "DATASET POLYDATA".
      std::istringstream header(std::string(data, std::min<size_t>(size, 4096)));
      std::string line, dataset;
      for (int i = 0; i < 4 && std::getline(header, line); ++i)
      {
        if (i == 0 && line.rfind("# vtk DataFile", 0) != 0)
        {
          this->ErrorMessage = this->FileName + ": not a legacy VTK file (no '# vtk DataFile' header)";
          return false;
        }
        if (i == 3)
        {
          std::istringstream words(line);
          std::string keyword;
          words >> keyword >> dataset;
          if (keyword != "DATASET")
          {
            dataset.clear();
          }
        }
      }
      vtkSmartPointer<vtkDataReader> legacy;
      if (dataset == "POLYDATA") legacy = vtkSmartPointer<vtkPolyDataReader>::New();
      else if (dataset == "UNSTRUCTURED_GRID") legacy = vtkSmartPointer<vtkUnstructuredGridReader>::New();
      else if (dataset == "STRUCTURED_GRID") legacy = vtkSmartPointer<vtkStructuredGridReader>::New();
      else if (dataset == "STRUCTURED_POINTS") legacy = vtkSmartPointer<vtkStructuredPointsReader>::New();
      else if (dataset == "RECTILINEAR_GRID") legacy = vtkSmartPointer<vtkRectilinearGridReader>::New();
      else
      {
        this->ErrorMessage = this->FileName + ": holds no data set ShadeKit reads (line 4: '" +
          line.substr(0, 40) + "'; expected DATASET POLYDATA, UNSTRUCTURED_GRID, STRUCTURED_GRID, "
                               "STRUCTURED_POINTS or RECTILINEAR_GRID)";
        return false;
      }
      legacy->ReadFromInputStringOn();
      legacy->SetBinaryInputString(data, static_cast<int>(size));
      reader = legacy;
    }
    errors.Watch(reader);
    reader->Update();
    if (!errors.First.empty())
    {
      this->ErrorMessage = this->FileName + ": " + errors.First;
      return false;
    }
    result = reader->GetOutputDataObject(0);
  }
  else
  {
    vtkSmartPointer<vtkShadeKitMeshReader> reader;
    vtkShadeKitOBJReader* obj = nullptr;
    if (ext == "stl") reader = vtkSmartPointer<vtkShadeKitSTLReader>::New();
    else if (ext == "ply") reader = vtkSmartPointer<vtkShadeKitPLYReader>::New();
    else if (ext == "off") reader = vtkSmartPointer<vtkShadeKitOFFReader>::New();
    else if (ext == "obj")
    {
      auto objReader = vtkSmartPointer<vtkShadeKitOBJReader>::New();
      obj = objReader;
      reader = objReader;
    }
    else reader = vtkSmartPointer<vtkShadeKitGLTFReader>::New();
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
    if (obj)
    {
      this->Material = obj->GetMaterial();
    }
    result = reader->GetOutputDataObject(0);
  }

  vtkSmartPointer<vtkPolyData> mesh = vtkPolyData::SafeDownCast(result);
  std::string problem;
  if (!mesh && vtkDataSet::SafeDownCast(result))
  {
    auto* dataset = vtkDataSet::SafeDownCast(result);
    if (!ValidateDataSet(dataset, problem))
    {
      this->ErrorMessage = this->FileName + ": " + problem;
      return false;
    }
    vtkNew<vtkDataSetSurfaceFilter> surface;
    surface->SetInputData(dataset);
    errors.Watch(surface);
    surface->Update();
    mesh = surface->GetOutput();
  }
  if (!mesh)
  {
    this->ErrorMessage = this->FileName + ": holds no surface data (" +
      (result ? result->GetClassName() : std::string("nothing")) + ")";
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
bool vtkMeshFileReader::Validate(vtkPolyData* mesh, std::string& problem)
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
