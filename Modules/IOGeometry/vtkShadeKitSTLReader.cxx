#include "vtkShadeKitSTLReader.h"

#include "vtkCellArray.h"
#include "vtkFloatArray.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkShadeKitPolygonBuilder.h"
#include "vtkShadeKitTextScanner.h"

#include <array>
#include <cstdint>
#include <cstring>
#include <unordered_map>

vtkStandardNewMacro(vtkShadeKitSTLReader);

namespace
{
constexpr size_t HeaderBytes = 84;
constexpr size_t TriangleBytes = 50;

// Merges vertices with equal coordinates (-0 and 0 are equal), as vtkMergePoints would.
class VertexMerger
{
public:
  explicit VertexMerger(vtkFloatArray* coordinates)
    : Coordinates(coordinates)
  {
  }

  vtkIdType Insert(const float p[3])
  {
    Key key;
    for (int i = 0; i < 3; ++i)
    {
      const float v = p[i] == 0.0f ? 0.0f : p[i];
      std::memcpy(&key[i], &v, sizeof(float));
    }
    const auto found = this->Ids.find(key);
    if (found != this->Ids.end())
    {
      return found->second;
    }
    const vtkIdType id = this->Coordinates->GetNumberOfTuples();
    this->Coordinates->InsertNextTypedTuple(p);
    this->Ids.emplace(key, id);
    return id;
  }

private:
  using Key = std::array<std::uint32_t, 3>;
  struct Hash
  {
    size_t operator()(const Key& k) const
    {
      return (static_cast<size_t>(k[0]) * 73856093u) ^ (static_cast<size_t>(k[1]) * 19349663u) ^
        (static_cast<size_t>(k[2]) * 83492791u);
    }
  };
  vtkFloatArray* Coordinates;
  std::unordered_map<Key, vtkIdType, Hash> Ids;
};

void AddTriangle(VertexMerger& merger, vtkShadeKitPolygonBuilder& faces, const float corners[3][3])
{
  vtkIdType ids[3];
  for (int c = 0; c < 3; ++c)
  {
    ids[c] = merger.Insert(corners[c]);
  }
  if (ids[0] != ids[1] && ids[1] != ids[2] && ids[0] != ids[2])
  {
    faces.Add(ids, 3);
  }
}

bool StartsWithSolid(const char* data, size_t size)
{
  size_t i = 0;
  while (i < size && (data[i] == ' ' || data[i] == '\t' || data[i] == '\r' || data[i] == '\n'))
  {
    ++i;
  }
  return size - i >= 5 && std::strncmp(data + i, "solid", 5) == 0;
}

} // namespace

//------------------------------------------------------------------------------
bool vtkShadeKitSTLReader::Parse(const char* data, size_t size, vtkPolyData* output)
{
  if (size == 0)
  {
    return this->Fail("the file is empty (expected an STL mesh)");
  }
  if (size >= HeaderBytes)
  {
    std::uint32_t declared = 0;
    std::memcpy(&declared, data + 80, 4); // little-endian, as the format says
    if (size == HeaderBytes + TriangleBytes * static_cast<std::uint64_t>(declared))
    {
      return this->ParseBinary(data, size, output);
    }
    if (!StartsWithSolid(data, size))
    {
      return this->Fail("binary STL header declares " + std::to_string(declared) + " triangles (" +
                        std::to_string(HeaderBytes + TriangleBytes * static_cast<std::uint64_t>(declared)) +
                        " bytes), but the file has " + std::to_string(size) + " bytes (room for " +
                        std::to_string((size - HeaderBytes) / TriangleBytes) + ")");
    }
  }
  if (!StartsWithSolid(data, size))
  {
    return this->Fail("not an STL file: " + std::to_string(size) +
                      " bytes, too short for a binary STL and not starting with 'solid'");
  }
  if (this->ParseText(data, size, output))
  {
    return true;
  }
  if (size >= HeaderBytes)
  {
    // Binary STL headers may start with "solid" too: say why it is neither.
    std::uint32_t declared = 0;
    std::memcpy(&declared, data + 80, 4);
    this->ErrorMessage += " (nor is it a binary STL: its header would declare " + std::to_string(declared) +
      " triangles for " + std::to_string(size) + " bytes)";
  }
  return false;
}

//------------------------------------------------------------------------------
bool vtkShadeKitSTLReader::ParseBinary(const char* data, size_t size, vtkPolyData* output)
{
  const size_t triangles = (size - HeaderBytes) / TriangleBytes;
  if (triangles == 0)
  {
    return this->Fail("the binary STL holds no triangles");
  }
  vtkNew<vtkFloatArray> coordinates;
  coordinates->SetNumberOfComponents(3);
  coordinates->Allocate(static_cast<vtkIdType>(triangles * 3 / 2 * 3));
  VertexMerger merger(coordinates);
  vtkShadeKitPolygonBuilder faces(triangles * 3);
  faces.Reserve(triangles, triangles * 3);
  for (size_t t = 0; t < triangles; ++t)
  {
    const char* record = data + HeaderBytes + t * TriangleBytes + 12; // after the facet normal
    float corners[3][3];
    std::memcpy(corners, record, sizeof(corners));
    for (int c = 0; c < 3; ++c)
    {
      for (int i = 0; i < 3; ++i)
      {
        if (!std::isfinite(corners[c][i]))
        {
          return this->Fail("triangle " + std::to_string(t) + ", vertex " + std::to_string(c) +
                            " has a NaN or infinite coordinate");
        }
      }
    }
    AddTriangle(merger, faces, corners);
  }
  Assemble(output, coordinates, faces, nullptr, nullptr, nullptr);
  return true;
}

//------------------------------------------------------------------------------
bool vtkShadeKitSTLReader::ParseText(const char* data, size_t size, vtkPolyData* output)
{
  vtkShadeKitTextScanner text(data, data + size);
  vtkNew<vtkFloatArray> coordinates;
  coordinates->SetNumberOfComponents(3);
  VertexMerger merger(coordinates);
  vtkShadeKitPolygonBuilder faces(size / 10 + 1); // a vertex takes at least "vertex 0 0 0"
  std::string_view word;
  size_t facets = 0;
  auto expect = [&](const char* keyword)
  {
    if (!text.Token(word))
    {
      return this->FailAt(text.GetLine(), std::string("the file ends where '") + keyword + "' was expected");
    }
    if (word != keyword)
    {
      return this->FailAt(text.GetLine(),
                          std::string("expected '") + keyword + "', found '" + std::string(word.substr(0, 32)) + "'");
    }
    return true;
  };
  auto number = [&](double& value, const char* what)
  {
    const bool have = text.Token(word);
    const auto status =
      have ? vtkShadeKitTextScanner::ParseDouble(word, value) : vtkShadeKitTextScanner::NumberStatus::Missing;
    if (status != vtkShadeKitTextScanner::NumberStatus::Ok)
    {
      return this->FailAt(text.GetLine(), std::string(what) + ": " + vtkShadeKitTextScanner::Describe(status, word));
    }
    if (!FitsFloat(value))
    {
      return this->FailAt(text.GetLine(),
                          std::string(what) + ": " + std::string(word) + " is beyond the range of a float");
    }
    return true;
  };
  bool inSolid = false;
  while (text.Token(word))
  {
    if (!inSolid)
    {
      if (word != "solid")
      {
        return this->FailAt(text.GetLine(), "expected 'solid', found '" + std::string(word.substr(0, 32)) + "'");
      }
      text.RestOfLine(); // the solid's name
      inSolid = true;
      continue;
    }
    if (word == "endsolid")
    {
      text.RestOfLine();
      inSolid = false;
      continue;
    }
    if (word != "facet")
    {
      return this->FailAt(text.GetLine(),
                          "expected 'facet' or 'endsolid', found '" + std::string(word.substr(0, 32)) + "'");
    }
    double ignored = 0;
    if (!expect("normal") || !number(ignored, "facet normal") || !number(ignored, "facet normal") ||
        !number(ignored, "facet normal") || !expect("outer") || !expect("loop"))
    {
      return false;
    }
    float corners[3][3];
    for (int c = 0; c < 3; ++c)
    {
      if (!expect("vertex"))
      {
        return false;
      }
      const std::string what = "facet " + std::to_string(facets) + ", vertex " + std::to_string(c);
      for (int i = 0; i < 3; ++i)
      {
        double value = 0;
        if (!number(value, what.c_str()))
        {
          return false;
        }
        corners[c][i] = static_cast<float>(value);
      }
    }
    if (!expect("endloop") || !expect("endfacet"))
    {
      return false;
    }
    AddTriangle(merger, faces, corners);
    ++facets;
  }
  if (inSolid)
  {
    return this->FailAt(text.GetLine(), "the file ends inside a solid (no 'endsolid')");
  }
  if (facets == 0)
  {
    return this->Fail("the STL holds no facets");
  }
  Assemble(output, coordinates, faces, nullptr, nullptr, nullptr);
  return true;
}
