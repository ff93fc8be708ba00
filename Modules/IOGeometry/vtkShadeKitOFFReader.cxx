#include "vtkShadeKitOFFReader.h"

#include "vtkCellArray.h"
#include "vtkDoubleArray.h"
#include "vtkFloatArray.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkShadeKitPolygonBuilder.h"
#include "vtkShadeKitTextScanner.h"

#include <algorithm>
#include <vector>

vtkStandardNewMacro(vtkShadeKitOFFReader);

namespace
{
// OFF's data is a stream of words across lines; these read the next one or say why not.
using Status = vtkShadeKitTextScanner::NumberStatus;
} // namespace

//------------------------------------------------------------------------------
bool vtkShadeKitOFFReader::Parse(const char* data, size_t size, vtkPolyData* output)
{
  vtkShadeKitTextScanner text(data, data + size);
  text.SetCommentCharacter('#');
  std::string_view word;
  if (!text.Token(word))
  {
    return this->FailAt(text.GetLine(), "empty file (expected an OFF header)");
  }
  const std::string keyword(word.substr(0, 32));
  if (keyword.size() < 3 || keyword.compare(keyword.size() - 3, 3, "OFF") != 0 ||
      keyword.find_first_not_of("CNOFF") != std::string::npos)
  {
    return this->FailAt(text.GetLine(), "not an OFF file (header '" + keyword + "')");
  }
  const bool hasNormals = keyword.find('N') != std::string::npos;
  long long counts[3] = { -1, -1, 0 };
  for (int i = 0; i < 3; ++i)
  {
    const bool have = text.Token(word);
    if (!have && i == 2)
    {
      break;
    }
    if (i == 0 && have && word == "BINARY")
    {
      return this->FailAt(text.GetLine(), "binary OFF is not supported");
    }
    const Status status = have ? vtkShadeKitTextScanner::ParseInteger(word, counts[i]) : Status::Missing;
    if (status != Status::Ok || counts[i] < 0)
    {
      return this->FailAt(text.GetLine(), "expected 'vertices faces edges' counts >= 0");
    }
  }
  const long long vertexCount = counts[0], faceCount = counts[1];
  // Before allocating: a vertex or a face takes at least two characters of what follows (a
  // file that ends early is reported where it ends, below); memory is reserved only for what the
  // text can hold, "0 0 0\n" a vertex and "3 0 1 2\n" a face.
  const size_t remaining = text.GetRemainingBytes();
  if (static_cast<unsigned long long>(vertexCount) > remaining / 2 ||
      static_cast<unsigned long long>(faceCount) > remaining / 2)
  {
    return this->FailAt(text.GetLine(),
                        "the header declares " + std::to_string(vertexCount) + " vertices and " +
                          std::to_string(faceCount) + " faces, more than the " + std::to_string(remaining) +
                          " bytes after it can hold");
  }

  vtkNew<vtkDoubleArray> coordinates;
  coordinates->SetNumberOfComponents(3);
  coordinates->Allocate(3 * std::min<vtkIdType>(vertexCount, static_cast<vtkIdType>(remaining / 6 + 1)));
  vtkNew<vtkFloatArray> normals;
  normals->SetName("Normals");
  normals->SetNumberOfComponents(3);
  auto number = [&](double& value, const std::string& what)
  {
    const Status status = text.Token(word) ? vtkShadeKitTextScanner::ParseDouble(word, value) : Status::Missing;
    if (status == Status::Missing)
    {
      return this->FailAt(text.GetLastWordLine(), "the file ends inside " + what);
    }
    if (status != Status::Ok)
    {
      return this->FailAt(text.GetLine(), what + ": " + vtkShadeKitTextScanner::Describe(status, word));
    }
    if (!FitsFloat(value))
    {
      return this->FailAt(text.GetLine(),
                          what + ": '" + std::string(word.substr(0, 32)) + "' is beyond the range of a float");
    }
    return true;
  };
  // Vertices are one per line: a line may hold colours after them, which are skipped.
  for (long long i = 0; i < vertexCount; ++i)
  {
    if (!text.Token(word))
    {
      return this->FailAt(text.GetLastWordLine(),
                          "file ends after " + std::to_string(i) + " of " + std::to_string(vertexCount) + " vertices");
    }
    double p[3] = { 0, 0, 0 }, n[3] = { 0, 0, 0 };
    const std::string what = "vertex " + std::to_string(i);
    const Status first = vtkShadeKitTextScanner::ParseDouble(word, p[0]);
    if (first != Status::Ok)
    {
      return this->FailAt(text.GetLine(), what + ": " + vtkShadeKitTextScanner::Describe(first, word));
    }
    if (!FitsFloat(p[0]))
    {
      return this->FailAt(text.GetLine(),
                          what + ": '" + std::string(word.substr(0, 32)) + "' is beyond the range of a float");
    }
    if (!number(p[1], what) || !number(p[2], what) ||
        (hasNormals &&
         (!number(n[0], what + " normal") || !number(n[1], what + " normal") || !number(n[2], what + " normal"))))
    {
      return false;
    }
    text.RestOfLine(); // a colour, or anything else after the vertex, is skipped
    coordinates->InsertNextTypedTuple(p);
    if (hasNormals)
    {
      normals->InsertNextTuple(n);
    }
  }
  vtkShadeKitPolygonBuilder faces(static_cast<std::uint64_t>(vertexCount));
  const size_t facesRoom = std::min<size_t>(static_cast<size_t>(faceCount), text.GetRemainingBytes() / 8 + 1);
  faces.Reserve(facesRoom, facesRoom * 3);
  std::vector<vtkIdType> ids;
  for (long long f = 0; f < faceCount; ++f)
  {
    long long n = 0;
    if (!text.Token(word))
    {
      return this->FailAt(text.GetLastWordLine(),
                          "file ends after " + std::to_string(f) + " of " + std::to_string(faceCount) + " faces");
    }
    if (vtkShadeKitTextScanner::ParseInteger(word, n) != Status::Ok || n < 0)
    {
      return this->FailAt(text.GetLine(), "expected a vertex count for face " + std::to_string(f));
    }
    if (n < 3)
    {
      return this->FailAt(text.GetLine(),
                          "face " + std::to_string(f) + " has " + std::to_string(n) +
                            " corners; a face needs at least 3");
    }
    if (static_cast<unsigned long long>(n) > text.GetRemainingBytes() / 2 + 1)
    {
      return this->FailAt(text.GetLine(),
                          "face " + std::to_string(f) + " declares " + std::to_string(n) +
                            " corners, more than the rest of the file holds");
    }
    ids.resize(static_cast<size_t>(n));
    for (long long k = 0; k < n; ++k)
    {
      long long id = -1;
      if (!text.Token(word) || vtkShadeKitTextScanner::ParseInteger(word, id) != Status::Ok)
      {
        return this->FailAt(text.GetLine(),
                            "face " + std::to_string(f) + " lists fewer than " + std::to_string(n) + " vertices");
      }
      if (id < 0 || id >= vertexCount)
      {
        return this->FailAt(text.GetLine(),
                            "face " + std::to_string(f) + " refers to vertex " + std::to_string(id) + ", outside 0.." +
                              std::to_string(vertexCount - 1));
      }
      ids[static_cast<size_t>(k)] = static_cast<vtkIdType>(id);
    }
    faces.Add(ids.data(), ids.size());
    text.RestOfLine(); // a face's colour may follow its corners
  }
  Assemble(output, coordinates, faces, nullptr, hasNormals ? normals.Get() : nullptr, nullptr);
  return true;
}
