#include "vtkOFFReader.h"

#include "vtkCellArray.h"
#include "vtkFloatArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"

#include <fstream>
#include <sstream>
#include <vector>

vtkStandardNewMacro(vtkOFFReader);

namespace
{
// Reads the next line that holds data (OFF allows '#' comments and blank lines anywhere).
bool NextDataLine(std::istream& in, std::string& line, int& lineNumber)
{
  while (std::getline(in, line))
  {
    ++lineNumber;
    const size_t hash = line.find('#');
    if (hash != std::string::npos)
    {
      line.erase(hash);
    }
    if (line.find_first_not_of(" \t\r") != std::string::npos)
    {
      return true;
    }
  }
  return false;
}
} // namespace

vtkOFFReader::vtkOFFReader()
{
  this->SetNumberOfInputPorts(0);
}

int vtkOFFReader::RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector* outputs)
{
  vtkPolyData* output = vtkPolyData::GetData(outputs);
  this->ErrorMessage.clear();
  int lineNumber = 0;
  auto fail = [&](const std::string& problem) {
    this->ErrorMessage = this->FileName + ":" + std::to_string(lineNumber) + ": " + problem;
    vtkErrorMacro(<< this->ErrorMessage);
    output->Initialize();
    return 0;
  };
  std::ifstream in(this->FileName);
  if (!in)
  {
    return fail("cannot open the file");
  }
  std::string line;
  if (!NextDataLine(in, line, lineNumber))
  {
    return fail("empty file (expected an OFF header)");
  }
  std::istringstream header(line);
  std::string keyword;
  header >> keyword;
  if (keyword.size() < 3 || keyword.compare(keyword.size() - 3, 3, "OFF") != 0 ||
    keyword.find_first_not_of("CNOFF") != std::string::npos)
  {
    return fail("not an OFF file (header '" + keyword + "'; binary OFF is not supported)");
  }
  const bool hasNormals = keyword.find('N') != std::string::npos;
  long long vertexCount = -1, faceCount = -1, edgeCount = 0;
  if (!(header >> vertexCount))
  {
    if (!NextDataLine(in, line, lineNumber))
    {
      return fail("missing the vertex and face counts");
    }
    header.clear();
    header.str(line);
    header >> vertexCount;
  }
  if (!(header >> faceCount) || vertexCount < 0 || faceCount < 0)
  {
    return fail("expected 'vertices faces [edges]' counts");
  }
  header >> edgeCount;
  // Refuse absurd counts before allocating: each vertex needs at least 6 bytes of text.
  if (vertexCount > (1LL << 31) || faceCount > (1LL << 31))
  {
    return fail("absurd vertex or face count");
  }

  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(vertexCount);
  vtkNew<vtkFloatArray> normals;
  normals->SetName("Normals");
  normals->SetNumberOfComponents(3);
  if (hasNormals)
  {
    normals->SetNumberOfTuples(vertexCount);
  }
  for (long long i = 0; i < vertexCount; ++i)
  {
    if (!NextDataLine(in, line, lineNumber))
    {
      return fail("file ends after " + std::to_string(i) + " of " + std::to_string(vertexCount) +
        " vertices");
    }
    std::istringstream values(line);
    double p[3], n[3] = { 0, 0, 0 };
    if (!(values >> p[0] >> p[1] >> p[2]) || (hasNormals && !(values >> n[0] >> n[1] >> n[2])))
    {
      return fail(std::string("expected ") + (hasNormals ? "6" : "3") + " numbers for vertex " +
        std::to_string(i));
    }
    points->SetPoint(i, p);
    if (hasNormals)
    {
      normals->SetTuple(i, n);
    }
  }
  vtkNew<vtkCellArray> polygons;
  std::vector<vtkIdType> ids;
  for (long long f = 0; f < faceCount; ++f)
  {
    if (!NextDataLine(in, line, lineNumber))
    {
      return fail("file ends after " + std::to_string(f) + " of " + std::to_string(faceCount) + " faces");
    }
    std::istringstream values(line);
    long long n = 0;
    if (!(values >> n) || n < 1)
    {
      return fail("expected a vertex count for face " + std::to_string(f));
    }
    ids.resize(static_cast<size_t>(n));
    for (long long k = 0; k < n; ++k)
    {
      long long id = -1;
      if (!(values >> id))
      {
        return fail("face " + std::to_string(f) + " lists fewer than " + std::to_string(n) + " vertices");
      }
      if (id < 0 || id >= vertexCount)
      {
        return fail("face " + std::to_string(f) + " refers to vertex " + std::to_string(id) +
          ", outside 0.." + std::to_string(vertexCount - 1));
      }
      ids[static_cast<size_t>(k)] = static_cast<vtkIdType>(id);
    }
    polygons->InsertNextCell(static_cast<vtkIdType>(n), ids.data());
  }
  output->SetPoints(points);
  output->SetPolys(polygons);
  if (hasNormals)
  {
    output->GetPointData()->SetNormals(normals);
  }
  return 1;
}

void vtkOFFReader::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << this->FileName << "\n";
}
