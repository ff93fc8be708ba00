#include "vtkShadeKitLegacyVTKReader.h"

#include "vtkCellArray.h"
#include "vtkCellType.h"
#include "vtkDataSetSurfaceFilter.h"
#include "vtkDoubleArray.h"
#include "vtkFloatArray.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkShadeKitPolygonBuilder.h"
#include "vtkShadeKitTextScanner.h"
#include "vtkUnsignedCharArray.h"
#include "vtkUnstructuredGrid.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <functional>
#include <string>
#include <vector>

vtkStandardNewMacro(vtkShadeKitLegacyVTKReader);

namespace
{
struct ValueType
{
  const char* Name;
  size_t Size; // in a binary file (big-endian)
  bool Float;
  bool Signed;
};

const ValueType ValueTypes[] = {
  { "unsigned_char", 1, false, false }, { "char", 1, false, true },           { "unsigned_short", 2, false, false },
  { "short", 2, false, true },          { "unsigned_int", 4, false, false },  { "int", 4, false, true },
  { "unsigned_long", 8, false, false }, { "long", 8, false, true },           { "float", 4, true, true },
  { "double", 8, true, true },          { "vtkidtype", 8, false, true },      { "vtktypeint8", 1, false, true },
  { "vtktypeuint8", 1, false, false },  { "vtktypeint16", 2, false, true },   { "vtktypeuint16", 2, false, false },
  { "vtktypeint32", 4, false, true },   { "vtktypeuint32", 4, false, false }, { "vtktypeint64", 8, false, true },
  { "vtktypeuint64", 8, false, false }, { "vtktypefloat32", 4, true, true },  { "vtktypefloat64", 8, true, true }
};

std::string Lower(std::string s)
{
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}

const ValueType* FindType(const std::string& name)
{
  const std::string lower = Lower(name);
  for (const ValueType& t : ValueTypes)
  {
    if (lower == t.Name)
    {
      return &t;
    }
  }
  return nullptr;
}

// Each cell type a grid's surface may come from, with its number of points (0: any, at least
// Minimum). The others are refused rather than trusted.
struct CellSize
{
  int Type;
  int Points;
  int Minimum;
};
const CellSize CellSizes[] = { { VTK_VERTEX, 1, 1 },
                               { VTK_POLY_VERTEX, 0, 1 },
                               { VTK_LINE, 2, 2 },
                               { VTK_POLY_LINE, 0, 2 },
                               { VTK_TRIANGLE, 3, 3 },
                               { VTK_TRIANGLE_STRIP, 0, 3 },
                               { VTK_POLYGON, 0, 3 },
                               { VTK_PIXEL, 4, 4 },
                               { VTK_QUAD, 4, 4 },
                               { VTK_TETRA, 4, 4 },
                               { VTK_VOXEL, 8, 8 },
                               { VTK_HEXAHEDRON, 8, 8 },
                               { VTK_WEDGE, 6, 6 },
                               { VTK_PYRAMID, 5, 5 },
                               { VTK_PENTAGONAL_PRISM, 10, 10 },
                               { VTK_HEXAGONAL_PRISM, 12, 12 },
                               { VTK_QUADRATIC_EDGE, 3, 3 },
                               { VTK_QUADRATIC_TRIANGLE, 6, 6 },
                               { VTK_QUADRATIC_QUAD, 8, 8 },
                               { VTK_QUADRATIC_TETRA, 10, 10 },
                               { VTK_QUADRATIC_HEXAHEDRON, 20, 20 },
                               { VTK_QUADRATIC_WEDGE, 15, 15 },
                               { VTK_QUADRATIC_PYRAMID, 13, 13 } };

// Where the parse is, and how to read words, lines and values of either encoding there.
class Cursor
{
public:
  Cursor(const char* begin, const char* end)
    : P(begin)
    , End(end)
  {
  }

  bool Binary = false;

  size_t Line() const { return this->LineNumber; }
  size_t Remaining() const { return static_cast<size_t>(this->End - this->P); }

  // The next word, across lines.
  bool Word(std::string& word)
  {
    while (this->P < this->End && std::isspace(static_cast<unsigned char>(*this->P)))
    {
      this->LineNumber += *this->P == '\n' ? 1 : 0;
      ++this->P;
    }
    const char* start = this->P;
    while (this->P < this->End && !std::isspace(static_cast<unsigned char>(*this->P)))
    {
      ++this->P;
    }
    word.assign(start, this->P);
    return !word.empty();
  }

  // The rest of this line (the title, a METADATA line), and past its end.
  std::string Rest()
  {
    const char* start = this->P;
    while (this->P < this->End && *this->P != '\n')
    {
      ++this->P;
    }
    std::string line(start, static_cast<size_t>(std::min<ptrdiff_t>(this->P - start, 256)));
    this->SkipNewline();
    while (!line.empty() && (line.back() == '\r' || line.back() == ' ' || line.back() == '\t'))
    {
      line.pop_back();
    }
    return line;
  }

  // Past the end of a header line: binary data starts right after its '\n'.
  void EndLine()
  {
    while (this->P < this->End && *this->P != '\n' && std::isspace(static_cast<unsigned char>(*this->P)))
    {
      ++this->P;
    }
    this->SkipNewline();
  }

  // `count` values of `type`, each handed to `take`; false with `problem` if the file ends or a
  // word is not a number.
  bool Values(const ValueType& type, std::uint64_t count, const std::function<bool(double)>& take, std::string& problem)
  {
    if (this->Binary)
    {
      if (count > this->Remaining() / type.Size)
      {
        problem = "the file ends inside its data (" + std::to_string(count) + " values of " +
          std::to_string(type.Size) + " bytes declared, " + std::to_string(this->Remaining()) + " bytes left)";
        return false;
      }
      for (std::uint64_t i = 0; i < count; ++i)
      {
        unsigned char bytes[8];
        for (size_t b = 0; b < type.Size; ++b)
        {
          bytes[b] = static_cast<unsigned char>(this->P[type.Size - 1 - b]); // big-endian
        }
        this->P += type.Size;
        double value = 0;
        if (type.Float)
        {
          if (type.Size == 4)
          {
            float f;
            std::memcpy(&f, bytes, 4);
            value = f;
          }
          else
          {
            std::memcpy(&value, bytes, 8);
          }
        }
        else
        {
          std::uint64_t u = 0;
          std::memcpy(&u, bytes, type.Size);
          if (type.Signed && type.Size < 8 && (u >> (type.Size * 8 - 1)) != 0)
          {
            u |= ~std::uint64_t(0) << (type.Size * 8);
          }
          value = type.Signed ? static_cast<double>(static_cast<std::int64_t>(u)) : static_cast<double>(u);
        }
        if (!take(value))
        {
          return false;
        }
      }
      // A binary block ends with a newline before the next keyword.
      this->EndLine();
      return true;
    }
    if (count > this->Remaining() / 2 + 1)
    {
      problem = std::to_string(count) + " values declared, more than the " + std::to_string(this->Remaining()) +
        " bytes left can hold";
      return false;
    }
    std::string word;
    for (std::uint64_t i = 0; i < count; ++i)
    {
      if (!this->Word(word))
      {
        problem = "the file ends after " + std::to_string(i) + " of " + std::to_string(count) + " values";
        return false;
      }
      double value = 0;
      const auto status = vtkShadeKitTextScanner::ParseDouble(word, value);
      if (status != vtkShadeKitTextScanner::NumberStatus::Ok)
      {
        problem = "value " + std::to_string(i) + ": " + vtkShadeKitTextScanner::Describe(status, word);
        return false;
      }
      if (!type.Float && value != std::floor(value))
      {
        problem = "value " + std::to_string(i) + ": '" + word.substr(0, 32) + "' is not an integer";
        return false;
      }
      if (!take(value))
      {
        return false;
      }
    }
    return true;
  }

private:
  void SkipNewline()
  {
    if (this->P < this->End && *this->P == '\n')
    {
      ++this->P;
      ++this->LineNumber;
    }
  }

  const char* P;
  const char* End;
  size_t LineNumber = 1;
};
} // namespace

//------------------------------------------------------------------------------
bool vtkShadeKitLegacyVTKReader::Parse(const char* data, size_t size, vtkPolyData* output)
{
  Cursor in(data, data + size);
  const std::string version = in.Rest();
  if (version.rfind("# vtk DataFile Version", 0) != 0)
  {
    return this->FailAt(1, "not a legacy VTK file (the first line must be '# vtk DataFile Version x.y')");
  }
  in.Rest(); // the title
  std::string word, dataset;
  if (!in.Word(word) || (Lower(word) != "ascii" && Lower(word) != "binary"))
  {
    return this->FailAt(in.Line(), "expected ASCII or BINARY on the third line");
  }
  in.Binary = Lower(word) == "binary";
  if (!in.Word(word) || Lower(word) != "dataset" || !in.Word(dataset))
  {
    return this->FailAt(in.Line(), "expected 'DATASET POLYDATA' or 'DATASET UNSTRUCTURED_GRID'");
  }
  dataset = Lower(dataset);
  if (dataset != "polydata" && dataset != "unstructured_grid")
  {
    return this->FailAt(in.Line(),
                        "DATASET " + dataset.substr(0, 40) +
                          ": ShadeKit reads legacy POLYDATA and UNSTRUCTURED_GRID files (meshes)");
  }
  const bool grid = dataset == "unstructured_grid";

  std::string problem;
  auto fail = [&](size_t line, const std::string& what) { return this->FailAt(line, what); };
  // "KEYWORD n type": a count and a value type, checked.
  auto count = [&](const char* what, std::uint64_t& n)
  {
    const size_t line = in.Line();
    long long value = -1;
    if (!in.Word(word) ||
        vtkShadeKitTextScanner::ParseInteger(word, value) != vtkShadeKitTextScanner::NumberStatus::Ok || value < 0)
    {
      return fail(line, std::string(what) + ": expected a count >= 0");
    }
    n = static_cast<std::uint64_t>(value);
    return true;
  };
  auto type = [&](const char* what, const ValueType*& t)
  {
    const size_t line = in.Line();
    if (!in.Word(word) || !(t = FindType(word)))
    {
      return fail(line, std::string(what) + ": unknown data type '" + word.substr(0, 32) + "'");
    }
    return true;
  };
  auto skip = [&](const ValueType& t, std::uint64_t n, const char* what)
  {
    const size_t line = in.Line();
    if (!in.Values(
          t, n, [](double) { return true; }, problem))
    {
      return fail(line, std::string(what) + ": " + problem);
    }
    return true;
  };

  vtkSmartPointer<vtkDataArray> coordinates;
  std::uint64_t pointCount = 0;
  bool havePoints = false;
  vtkShadeKitPolygonBuilder polys(size), strips(size);
  std::vector<vtkIdType> cellIds; // a grid's cells, as read
  std::vector<std::uint64_t> cellOffsets{ 0 };
  std::vector<unsigned char> cellTypes; // a grid's CELL_TYPES
  vtkNew<vtkFloatArray> normals, textures;
  normals->SetName("Normals");
  textures->SetName("TCoords");
  bool haveNormals = false, haveTextures = false;
  std::string attributes; // "point" or "cell" after POINT_DATA / CELL_DATA
  std::uint64_t attributeCount = 0;

  // A cell section: classic ("n size" and "k id id ...") or 5.1 (OFFSETS and CONNECTIVITY).
  auto readCells = [&](const std::string section, int minimum, vtkShadeKitPolygonBuilder* into)
  {
    // (`section` is a copy: reading counts overwrites `word`, which the callers pass.)
    const std::string& keyword = section;
    const size_t line = in.Line();
    std::uint64_t n = 0, total = 0;
    if (!count(keyword.c_str(), n) || !count(keyword.c_str(), total))
    {
      return false;
    }
    if (!havePoints)
    {
      return fail(line, keyword + " before POINTS");
    }
    in.EndLine();
    std::vector<std::uint64_t> offsets;
    std::vector<double> ids;
    const ValueType* int32 = FindType("int");
    // Peek: a 5.1 file names its OFFSETS next.
    Cursor peek = in;
    std::string next;
    const bool modern = peek.Word(next) && Lower(next) == "offsets";
    if (modern)
    {
      const ValueType* offsetType = nullptr;
      const ValueType* idType = nullptr;
      in.Word(next);
      if (!type("OFFSETS", offsetType))
      {
        return false;
      }
      in.EndLine();
      if (n > in.Remaining() || total > in.Remaining())
      {
        return fail(line, keyword + " declares more values than the file holds");
      }
      offsets.reserve(static_cast<size_t>(n));
      if (!in.Values(
            *offsetType, n,
            [&](double v)
            {
              offsets.push_back(v < 0 || v > 1e18 ? ~std::uint64_t(0) : static_cast<std::uint64_t>(v));
              return true;
            },
            problem))
      {
        return fail(line, keyword + " OFFSETS: " + problem);
      }
      if (!in.Word(next) || Lower(next) != "connectivity" || !type("CONNECTIVITY", idType))
      {
        return fail(in.Line(), keyword + ": expected CONNECTIVITY after its OFFSETS");
      }
      in.EndLine();
      ids.reserve(static_cast<size_t>(total));
      if (!in.Values(
            *idType, total,
            [&](double v)
            {
              ids.push_back(v);
              return true;
            },
            problem))
      {
        return fail(line, keyword + " CONNECTIVITY: " + problem);
      }
      if (offsets.empty() || offsets.front() != 0 || offsets.back() != ids.size())
      {
        return fail(line, keyword + ": OFFSETS must start at 0 and end at the CONNECTIVITY's size");
      }
    }
    else
    {
      // Classic: `total` ints, a count then that many ids for each of the n cells.
      if (total > in.Remaining() / (in.Binary ? 4 : 2) + 1 || n > total)
      {
        return fail(
          line, keyword + " " + std::to_string(n) + " " + std::to_string(total) + ": more values than the file holds");
      }
      std::vector<double> values;
      values.reserve(static_cast<size_t>(total));
      if (!in.Values(
            *int32, total,
            [&](double v)
            {
              values.push_back(v);
              return true;
            },
            problem))
      {
        return fail(line, keyword + ": " + problem);
      }
      offsets.push_back(0);
      size_t at = 0;
      for (std::uint64_t c = 0; c < n; ++c)
      {
        if (at >= values.size() || values[at] < 0 || values[at] > static_cast<double>(values.size() - at - 1))
        {
          return fail(line, keyword + ": cell " + std::to_string(c) + " declares more points than its section holds");
        }
        const size_t k = static_cast<size_t>(values[at]);
        ids.insert(ids.end(), values.begin() + static_cast<ptrdiff_t>(at + 1),
                   values.begin() + static_cast<ptrdiff_t>(at + 1 + k));
        at += 1 + k;
        offsets.push_back(ids.size());
      }
      if (at != values.size())
      {
        return fail(line,
                    keyword + ": " + std::to_string(n) + " cells take " + std::to_string(at) + " values, not " +
                      std::to_string(total));
      }
    }
    for (size_t c = 0; c + 1 < offsets.size(); ++c)
    {
      if (offsets[c + 1] < offsets[c] || offsets[c + 1] > ids.size())
      {
        return fail(line, keyword + ": the offsets of cell " + std::to_string(c) + " are out of order");
      }
      const std::uint64_t k = offsets[c + 1] - offsets[c];
      if (into && k < static_cast<std::uint64_t>(minimum))
      {
        return fail(line,
                    keyword + ": cell " + std::to_string(c) + " has " + std::to_string(k) +
                      " points; it needs at least " + std::to_string(minimum));
      }
      for (std::uint64_t i = offsets[c]; i < offsets[c + 1]; ++i)
      {
        if (ids[i] < 0 || ids[i] >= static_cast<double>(pointCount))
        {
          return fail(line,
                      keyword + ": cell " + std::to_string(c) + " refers to point " +
                        vtkShadeKitTextScanner::FormatNumber(ids[i]) + ", outside 0.." +
                        std::to_string(static_cast<long long>(pointCount) - 1));
        }
        if (into)
        {
          into->AddCorner(static_cast<vtkIdType>(ids[i]));
        }
        else if (grid)
        {
          cellIds.push_back(static_cast<vtkIdType>(ids[i]));
        }
      }
      if (into)
      {
        into->EndFace();
      }
      else if (grid)
      {
        cellOffsets.push_back(cellIds.size());
      }
    }
    return true;
  };

  while (in.Word(word))
  {
    const size_t line = in.Line();
    const std::string keyword = Lower(word);
    std::uint64_t n = 0;
    const ValueType* t = nullptr;
    if (keyword == "points")
    {
      if (havePoints)
      {
        return fail(line, "a second POINTS section");
      }
      if (!count("POINTS", n) || !type("POINTS", t))
      {
        return false;
      }
      in.EndLine();
      if (n > in.Remaining() / (in.Binary ? t->Size * 3 : 6) + 1)
      {
        return fail(line,
                    "POINTS " + std::to_string(n) + ": more points than the " + std::to_string(in.Remaining()) +
                      " bytes that follow can hold");
      }
      if (t->Size == 8 && t->Float)
      {
        coordinates = vtkSmartPointer<vtkDoubleArray>::New();
      }
      else
      {
        coordinates = vtkSmartPointer<vtkFloatArray>::New();
      }
      coordinates->SetNumberOfComponents(3);
      coordinates->SetNumberOfTuples(static_cast<vtkIdType>(n));
      std::uint64_t i = 0;
      if (!in.Values(
            *t, n * 3,
            [&](double v)
            {
              if (!std::isfinite(v) || !FitsFloat(v))
              {
                problem = "vertex " + std::to_string(i / 3) + " has a NaN, infinite or out-of-range coordinate";
                return false;
              }
              coordinates->SetComponent(static_cast<vtkIdType>(i / 3), static_cast<int>(i % 3), v);
              ++i;
              return true;
            },
            problem))
      {
        return fail(line, "POINTS: " + problem);
      }
      pointCount = n;
      havePoints = true;
    }
    else if (keyword == "polygons" || keyword == "triangle_strips")
    {
      if (grid)
      {
        return fail(line, word + " in an unstructured grid");
      }
      if (!readCells(word, 3, keyword == "polygons" ? &polys : &strips))
      {
        return false;
      }
    }
    else if (keyword == "vertices" || keyword == "lines")
    {
      if (!readCells(word, 1, nullptr)) // read and checked, not kept: nothing to shade
      {
        return false;
      }
    }
    else if (keyword == "cells")
    {
      if (!grid)
      {
        return fail(line, "CELLS outside an unstructured grid");
      }
      if (!readCells("CELLS", 1, nullptr))
      {
        return false;
      }
    }
    else if (keyword == "cell_types")
    {
      if (!count("CELL_TYPES", n))
      {
        return false;
      }
      in.EndLine();
      if (n != cellOffsets.size() - 1)
      {
        return fail(line,
                    "CELL_TYPES " + std::to_string(n) + " for " + std::to_string(cellOffsets.size() - 1) + " cells");
      }
      cellTypes.clear();
      if (!in.Values(
            *FindType("int"), n,
            [&](double v)
            {
              const int typeId = v >= 0 && v <= 255 ? static_cast<int>(v) : -1;
              const size_t c = cellTypes.size();
              const std::uint64_t points = cellOffsets[c + 1] - cellOffsets[c];
              const auto* entry = std::find_if(std::begin(CellSizes), std::end(CellSizes),
                                               [typeId](const CellSize& s) { return s.Type == typeId; });
              if (v < 0 || v > 255 || entry == std::end(CellSizes))
              {
                problem = "cell " + std::to_string(c) + " has type " + vtkShadeKitTextScanner::FormatNumber(v) +
                  ", which ShadeKit does not read";
                return false;
              }
              if ((entry->Points > 0 && points != static_cast<std::uint64_t>(entry->Points)) ||
                  points < static_cast<std::uint64_t>(entry->Minimum))
              {
                problem = "cell " + std::to_string(c) + " of type " + std::to_string(typeId) + " has " +
                  std::to_string(points) + " points (expected " +
                  std::to_string(entry->Points > 0 ? entry->Points : entry->Minimum) + ")";
                return false;
              }
              cellTypes.push_back(static_cast<unsigned char>(typeId));
              return true;
            },
            problem))
      {
        return fail(line, "CELL_TYPES: " + problem);
      }
    }
    else if (keyword == "point_data" || keyword == "cell_data")
    {
      if (!count(word.c_str(), attributeCount))
      {
        return false;
      }
      attributes = keyword == "point_data" ? "point" : "cell";
      if (attributes == "point" && havePoints && attributeCount != pointCount)
      {
        return fail(line,
                    "POINT_DATA " + std::to_string(attributeCount) + " for " + std::to_string(pointCount) + " points");
      }
    }
    else if (keyword == "normals" || keyword == "vectors" || keyword == "tensors" || keyword == "tensors6" ||
             keyword == "texture_coordinates" || keyword == "scalars" || keyword == "color_scalars" ||
             keyword == "lookup_table" || keyword == "field")
    {
      std::string name;
      if (!in.Word(name))
      {
        return fail(line, word + " without a name");
      }
      if (attributes.empty() && keyword != "field")
      {
        return fail(line, word + " before POINT_DATA or CELL_DATA");
      }
      const std::uint64_t elements = attributeCount;
      if (keyword == "field")
      {
        std::uint64_t arrays = 0;
        if (!count("FIELD", arrays))
        {
          return false;
        }
        for (std::uint64_t a = 0; a < arrays; ++a)
        {
          std::string arrayName;
          std::uint64_t components = 0, tuples = 0;
          if (!in.Word(arrayName))
          {
            return fail(in.Line(), "FIELD " + name + ": the file ends before array " + std::to_string(a));
          }
          if (arrayName == "NULL_ARRAY")
          {
            continue;
          }
          if (!count("FIELD array", components) || !count("FIELD array", tuples) || !type("FIELD array", t))
          {
            return false;
          }
          in.EndLine();
          if (components > 0 && tuples > in.Remaining() / components + 1)
          {
            return fail(in.Line(),
                        "FIELD array " + arrayName.substr(0, 32) + " declares more values than the file holds");
          }
          if (!skip(*t, components * tuples, "FIELD array"))
          {
            return false;
          }
        }
        continue;
      }
      int components = 3;
      if (keyword == "tensors")
        components = 9;
      if (keyword == "tensors6")
        components = 6;
      if (keyword == "texture_coordinates" || keyword == "scalars" || keyword == "color_scalars" ||
          keyword == "lookup_table")
      {
        std::uint64_t value = 0;
        if (keyword == "scalars")
        {
          if (!type("SCALARS", t))
          {
            return false;
          }
          // An optional component count, then LOOKUP_TABLE name on the next line.
          Cursor peek = in;
          std::string next;
          long long c = 1;
          if (peek.Word(next) &&
              vtkShadeKitTextScanner::ParseInteger(next, c) == vtkShadeKitTextScanner::NumberStatus::Ok)
          {
            in.Word(next);
            if (c < 1 || c > 4)
            {
              return fail(line, "SCALARS " + name.substr(0, 32) + ": 1 to 4 components, not " + std::to_string(c));
            }
          }
          components = static_cast<int>(c);
          if (!in.Word(next) || Lower(next) != "lookup_table" || !in.Word(next))
          {
            return fail(in.Line(), "SCALARS " + name.substr(0, 32) + ": expected LOOKUP_TABLE after it");
          }
          in.EndLine();
          if (!skip(*t, elements * static_cast<std::uint64_t>(components), "SCALARS"))
          {
            return false;
          }
          continue;
        }
        if (!count(word.c_str(), value))
        {
          return false;
        }
        if (keyword == "texture_coordinates")
        {
          if (value < 1 || value > 3 || !type("TEXTURE_COORDINATES", t))
          {
            return fail(line, "TEXTURE_COORDINATES: 1 to 3 dimensions and a data type expected");
          }
          components = static_cast<int>(value);
        }
        else
        {
          // COLOR_SCALARS name m (m values an element); LOOKUP_TABLE name n (n colours): bytes in
          // binary, floats in ASCII.
          const std::uint64_t items = keyword == "lookup_table" ? value : elements;
          const std::uint64_t each = keyword == "lookup_table" ? 4 : value;
          in.EndLine();
          if (each > 0 && items > in.Remaining() / each + 1)
          {
            return fail(line, word + " declares more values than the file holds");
          }
          if (!skip(in.Binary ? *FindType("unsigned_char") : *FindType("float"), items * each, word.c_str()))
          {
            return false;
          }
          continue;
        }
      }
      else if (!type(word.c_str(), t))
      {
        return false;
      }
      in.EndLine();
      const bool keepNormals = keyword == "normals" && attributes == "point" && !haveNormals;
      const bool keepTextures =
        keyword == "texture_coordinates" && attributes == "point" && components == 2 && !haveTextures;
      vtkFloatArray* keep = keepNormals ? normals.Get() : keepTextures ? textures.Get() : nullptr;
      if (keep)
      {
        if (elements > in.Remaining() + 1)
        {
          return fail(line, word + " declares more values than the file holds");
        }
        keep->SetNumberOfComponents(components);
        keep->SetNumberOfTuples(static_cast<vtkIdType>(elements));
        std::uint64_t i = 0;
        if (!in.Values(
              *t, elements * static_cast<std::uint64_t>(components),
              [&](double v)
              {
                if (!std::isfinite(v) || !FitsFloat(v))
                {
                  problem = "value " + std::to_string(i) + " is NaN, infinite or beyond a float's range";
                  return false;
                }
                keep->SetValue(static_cast<vtkIdType>(i++), static_cast<float>(v));
                return true;
              },
              problem))
        {
          return fail(line, word + ": " + problem);
        }
        haveNormals = haveNormals || keepNormals;
        haveTextures = haveTextures || keepTextures;
      }
      else if (!skip(*t, elements * static_cast<std::uint64_t>(components), word.c_str()))
      {
        return false;
      }
    }
    else if (keyword == "metadata")
    {
      // 5.1 files: lines of metadata until an empty one.
      in.EndLine();
      while (in.Remaining() > 0)
      {
        const std::string text = in.Rest();
        if (text.find_first_not_of(" \t\r") == std::string::npos)
        {
          break;
        }
      }
    }
    else
    {
      return fail(line, "unknown keyword '" + word.substr(0, 32) + "'");
    }
  }
  if (!havePoints)
  {
    return this->Fail("no POINTS section");
  }
  vtkNew<vtkPoints> points;
  points->SetData(coordinates);
  if (grid)
  {
    if (cellTypes.size() != cellOffsets.size() - 1)
    {
      return this->Fail("its CELLS have no CELL_TYPES");
    }
    // Valid now (every id in range, every cell its type's size): VTK's surface filter takes it.
    vtkNew<vtkUnstructuredGrid> mesh;
    mesh->SetPoints(points);
    vtkNew<vtkCellArray> cells;
    vtkNew<vtkIdTypeArray> offsetArray, idArray;
    offsetArray->SetNumberOfValues(static_cast<vtkIdType>(cellOffsets.size()));
    for (size_t i = 0; i < cellOffsets.size(); ++i)
    {
      offsetArray->SetValue(static_cast<vtkIdType>(i), static_cast<vtkIdType>(cellOffsets[i]));
    }
    idArray->SetNumberOfValues(static_cast<vtkIdType>(cellIds.size()));
    std::copy(cellIds.begin(), cellIds.end(), idArray->GetPointer(0));
    cells->SetData(offsetArray, idArray);
    vtkNew<vtkUnsignedCharArray> types;
    types->SetNumberOfValues(static_cast<vtkIdType>(cellTypes.size()));
    std::copy(cellTypes.begin(), cellTypes.end(), types->GetPointer(0));
    mesh->SetCells(types, cells);
    if (haveNormals)
    {
      mesh->GetPointData()->SetNormals(normals);
    }
    vtkNew<vtkDataSetSurfaceFilter> surface;
    surface->SetInputData(mesh);
    surface->Update();
    output->ShallowCopy(surface->GetOutput());
    return true;
  }
  Assemble(output, coordinates, polys, &strips, haveNormals ? normals.Get() : nullptr,
           haveTextures ? textures.Get() : nullptr);
  return true;
}
