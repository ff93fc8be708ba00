#include "vtkShadeKitPLYReader.h"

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
#include "vtkUnsignedCharArray.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <vector>

vtkStandardNewMacro(vtkShadeKitPLYReader);

namespace
{
enum class Encoding
{
  Ascii,
  Little,
  Big
};

enum class Kind
{
  Int8,
  UInt8,
  Int16,
  UInt16,
  Int32,
  UInt32,
  Float32,
  Float64
};

struct TypeName
{
  const char* Name;
  Kind Type;
  size_t Size;
};

const TypeName Types[] = { { "char", Kind::Int8, 1 },      { "int8", Kind::Int8, 1 },
                           { "uchar", Kind::UInt8, 1 },    { "uint8", Kind::UInt8, 1 },
                           { "short", Kind::Int16, 2 },    { "int16", Kind::Int16, 2 },
                           { "ushort", Kind::UInt16, 2 },  { "uint16", Kind::UInt16, 2 },
                           { "int", Kind::Int32, 4 },      { "int32", Kind::Int32, 4 },
                           { "uint", Kind::UInt32, 4 },    { "uint32", Kind::UInt32, 4 },
                           { "float", Kind::Float32, 4 },  { "float32", Kind::Float32, 4 },
                           { "double", Kind::Float64, 8 }, { "float64", Kind::Float64, 8 } };

const TypeName* FindType(std::string_view name)
{
  for (const TypeName& t : Types)
  {
    if (name == t.Name)
    {
      return &t;
    }
  }
  return nullptr;
}

bool IsFloat(Kind k)
{
  return k == Kind::Float32 || k == Kind::Float64;
}

struct Property
{
  std::string Name;
  const TypeName* Type = nullptr;      // the value, or a list's items
  const TypeName* CountType = nullptr; // lists only
};

struct Element
{
  std::string Name;
  std::uint64_t Count = 0;
  size_t Line = 0;
  std::vector<Property> Properties;
};

// Reads binary values of either byte order, never past End.
struct BinaryCursor
{
  const unsigned char* Position;
  const unsigned char* Begin;
  const unsigned char* End;
  bool Swap;

  bool Read(const TypeName& type, double& value)
  {
    if (static_cast<size_t>(this->End - this->Position) < type.Size)
    {
      return false;
    }
    unsigned char bytes[8];
    for (size_t i = 0; i < type.Size; ++i)
    {
      bytes[i] = this->Position[this->Swap ? type.Size - 1 - i : i];
    }
    this->Position += type.Size;
    switch (type.Type)
    {
      case Kind::Int8:
      {
        std::int8_t v;
        std::memcpy(&v, bytes, 1);
        value = v;
        break;
      }
      case Kind::UInt8:
      {
        value = bytes[0];
        break;
      }
      case Kind::Int16:
      {
        std::int16_t v;
        std::memcpy(&v, bytes, 2);
        value = v;
        break;
      }
      case Kind::UInt16:
      {
        std::uint16_t v;
        std::memcpy(&v, bytes, 2);
        value = v;
        break;
      }
      case Kind::Int32:
      {
        std::int32_t v;
        std::memcpy(&v, bytes, 4);
        value = v;
        break;
      }
      case Kind::UInt32:
      {
        std::uint32_t v;
        std::memcpy(&v, bytes, 4);
        value = v;
        break;
      }
      case Kind::Float32:
      {
        float v;
        std::memcpy(&v, bytes, 4);
        value = v;
        break;
      }
      case Kind::Float64:
      {
        std::memcpy(&value, bytes, 8);
        break;
      }
    }
    return true;
  }
  size_t Offset() const { return static_cast<size_t>(this->Position - this->Begin); }
};
} // namespace

//------------------------------------------------------------------------------
bool vtkShadeKitPLYReader::Parse(const char* data, size_t size, vtkPolyData* output)
{
  if (size == 0)
  {
    return this->Fail("the file is empty (expected a PLY mesh)");
  }
  // --- Header -------------------------------------------------------------------------------
  vtkShadeKitTextScanner header(data, data + size);
  std::string_view word;
  if (!header.Word(word) || word != "ply" || !header.AtLineEnd())
  {
    return this->FailAt(1, "not a PLY file (the first line must be 'ply')");
  }
  Encoding encoding = Encoding::Ascii;
  bool haveFormat = false, ended = false;
  size_t headerLines = 0; // the body's first line follows them: its messages count from there
  std::vector<Element> elements;
  while (header.NextLine())
  {
    const size_t line = header.GetLine();
    if (!header.Word(word))
    {
      continue;
    }
    if (word == "comment" || word == "obj_info")
    {
      continue;
    }
    if (word == "end_header")
    {
      ended = true;
      headerLines = line;
      header.NextLine();
      break;
    }
    if (word == "format")
    {
      std::string_view name, version;
      header.Word(name);
      header.Word(version);
      if (name == "ascii")
        encoding = Encoding::Ascii;
      else if (name == "binary_little_endian")
        encoding = Encoding::Little;
      else if (name == "binary_big_endian")
        encoding = Encoding::Big;
      else
        return this->FailAt(line, "unknown PLY format '" + std::string(name.substr(0, 32)) + "'");
      if (version != "1.0")
      {
        return this->FailAt(line,
                            "unsupported PLY version '" + std::string(version.substr(0, 32)) + "' (expected 1.0)");
      }
      haveFormat = true;
    }
    else if (word == "element")
    {
      Element element;
      std::string_view name, count;
      header.Word(name);
      header.Word(count);
      long long n = -1;
      if (name.empty() || vtkShadeKitTextScanner::ParseInteger(count, n) != vtkShadeKitTextScanner::NumberStatus::Ok ||
          n < 0)
      {
        return this->FailAt(line, "expected 'element NAME COUNT' with a count >= 0");
      }
      element.Name = std::string(name);
      element.Count = static_cast<std::uint64_t>(n);
      element.Line = line;
      elements.push_back(element);
    }
    else if (word == "property")
    {
      if (elements.empty())
      {
        return this->FailAt(line, "a property before any element");
      }
      Property property;
      std::string_view type;
      header.Word(type);
      if (type == "list")
      {
        std::string_view countType, itemType;
        header.Word(countType);
        header.Word(itemType);
        property.CountType = FindType(countType);
        property.Type = FindType(itemType);
        if (!property.CountType || !property.Type || IsFloat(property.CountType->Type))
        {
          return this->FailAt(line, "expected 'property list COUNT_TYPE ITEM_TYPE NAME' with an integer count type");
        }
      }
      else
      {
        property.Type = FindType(type);
        if (!property.Type)
        {
          return this->FailAt(line, "unknown property type '" + std::string(type.substr(0, 32)) + "'");
        }
      }
      std::string_view name;
      if (!header.Word(name))
      {
        return this->FailAt(line, "a property without a name");
      }
      property.Name = std::string(name);
      elements.back().Properties.push_back(property);
    }
    else
    {
      return this->FailAt(line,
                          "unknown header line '" + std::string(word.substr(0, 32)) +
                            "' (the header must end with an 'end_header' line)");
    }
  }
  if (!ended)
  {
    return this->Fail("the header has no 'end_header' line");
  }
  if (!haveFormat)
  {
    return this->Fail("the header has no 'format' line");
  }
  const char* bodyStart = header.GetPosition();
  const size_t bodyBytes = static_cast<size_t>(data + size - bodyStart);

  // --- What the header promises, against what the body holds --------------------------------
  const Element* vertexElement = nullptr;
  const Element* faceElement = nullptr;
  std::uint64_t minimum = 0; // bytes the body needs at least
  for (const Element& element : elements)
  {
    std::uint64_t perEntry = 0;
    for (const Property& p : element.Properties)
    {
      perEntry += encoding == Encoding::Ascii ? 2 : (p.CountType ? p.CountType->Size : p.Type->Size);
    }
    if (perEntry > 0 && element.Count > (bodyBytes + 1) / perEntry)
    {
      return this->FailAt(element.Line,
                          "element '" + element.Name + "' declares " + std::to_string(element.Count) +
                            " entries, which need at least " + std::to_string(perEntry) + " bytes each, but only " +
                            std::to_string(bodyBytes) + " bytes follow the header");
    }
    minimum += perEntry * element.Count;
    if (minimum > bodyBytes + 1)
    {
      return this->FailAt(element.Line,
                          "the elements declared up to '" + element.Name + "' need at least " +
                            std::to_string(minimum) + " bytes, but only " + std::to_string(bodyBytes) +
                            " follow the header");
    }
    if (element.Name == "vertex" && !vertexElement)
    {
      vertexElement = &element;
    }
    else if (element.Name == "face" && !faceElement)
    {
      faceElement = &element;
    }
  }
  if (!vertexElement)
  {
    return this->Fail("no 'vertex' element in the header");
  }
  int xyz[3] = { -1, -1, -1 }, normal[3] = { -1, -1, -1 }, uv[2] = { -1, -1 };
  int rgba[4] = { -1, -1, -1, -1 }; // red, green, blue, alpha: 0 to 255 as integers, 0 to 1 as floats
  bool floatColour[4] = { false, false, false, false };
  bool doublePrecision = false;
  for (size_t i = 0; i < vertexElement->Properties.size(); ++i)
  {
    const Property& p = vertexElement->Properties[i];
    const char* const coordinateNames[] = { "x", "y", "z" };
    const char* const normalNames[] = { "nx", "ny", "nz" };
    for (int a = 0; a < 3; ++a)
    {
      if (p.Name == coordinateNames[a] && xyz[a] < 0)
      {
        if (p.CountType)
        {
          return this->FailAt(vertexElement->Line, "vertex property '" + p.Name + "' is a list, not a number");
        }
        xyz[a] = static_cast<int>(i);
        doublePrecision = doublePrecision || p.Type->Type == Kind::Float64;
      }
      if (p.Name == normalNames[a] && normal[a] < 0 && !p.CountType)
      {
        normal[a] = static_cast<int>(i);
      }
    }
    const char* const colourNames[] = { "red", "green", "blue", "alpha" };
    for (int a = 0; a < 4; ++a)
    {
      if (p.Name == colourNames[a] && rgba[a] < 0 && !p.CountType)
      {
        rgba[a] = static_cast<int>(i);
        floatColour[a] = IsFloat(p.Type->Type);
      }
    }
    // Texture coordinates under the names PLY writers use (Blender's s t, MeshLab's texture_u).
    for (int a = 0; a < 2; ++a)
    {
      const char* const names[][3] = { { "u", "s", "texture_u" }, { "v", "t", "texture_v" } };
      for (const char* name : names[a])
      {
        if (p.Name == name && uv[a] < 0 && !p.CountType)
        {
          uv[a] = static_cast<int>(i);
        }
      }
    }
  }
  if (xyz[0] < 0 || xyz[1] < 0 || xyz[2] < 0)
  {
    return this->FailAt(vertexElement->Line, "the 'vertex' element lacks one of the properties x, y, z");
  }
  const bool hasNormals = normal[0] >= 0 && normal[1] >= 0 && normal[2] >= 0;
  const bool hasTextures = uv[0] >= 0 && uv[1] >= 0;
  // Colours: red, green and blue together, alpha with them or not.
  const bool hasColours = rgba[0] >= 0 && rgba[1] >= 0 && rgba[2] >= 0;
  const int colourComponents = hasColours ? (rgba[3] >= 0 ? 4 : 3) : 0;
  int faceList = -1;
  if (faceElement)
  {
    for (size_t i = 0; i < faceElement->Properties.size(); ++i)
    {
      const Property& p = faceElement->Properties[i];
      if ((p.Name == "vertex_indices" || p.Name == "vertex_index") && faceList < 0)
      {
        if (!p.CountType || IsFloat(p.Type->Type))
        {
          return this->FailAt(faceElement->Line, "face property '" + p.Name + "' must be a list of integers");
        }
        faceList = static_cast<int>(i);
      }
    }
    if (faceList < 0)
    {
      return this->FailAt(faceElement->Line, "the 'face' element has no 'vertex_indices' list");
    }
  }

  // --- Body ---------------------------------------------------------------------------------
  const std::uint64_t vertexCount = vertexElement->Count;
  vtkSmartPointer<vtkDataArray> coordinates;
  if (doublePrecision)
  {
    coordinates = vtkSmartPointer<vtkDoubleArray>::New();
  }
  else
  {
    coordinates = vtkSmartPointer<vtkFloatArray>::New();
  }
  coordinates->SetNumberOfComponents(3);
  coordinates->SetNumberOfTuples(static_cast<vtkIdType>(vertexCount));
  vtkNew<vtkFloatArray> normals;
  normals->SetName("Normals");
  normals->SetNumberOfComponents(3);
  if (hasNormals)
  {
    normals->SetNumberOfTuples(static_cast<vtkIdType>(vertexCount));
  }
  vtkNew<vtkFloatArray> textures;
  textures->SetName("TCoords");
  textures->SetNumberOfComponents(2);
  if (hasTextures)
  {
    textures->SetNumberOfTuples(static_cast<vtkIdType>(vertexCount));
  }
  vtkNew<vtkUnsignedCharArray> colours;
  colours->SetName("Colors");
  colours->SetNumberOfComponents(std::max(colourComponents, 1));
  if (hasColours)
  {
    colours->SetNumberOfTuples(static_cast<vtkIdType>(vertexCount));
  }
  vtkShadeKitPolygonBuilder faces(vertexCount);
  if (faceElement)
  {
    // Triangles are the rule; the builder grows if they are not.
    const size_t indexBytes = encoding == Encoding::Ascii ? 2 : faceElement->Properties[faceList].Type->Size;
    const std::uint64_t cornersRoom = bodyBytes / indexBytes;
    faces.Reserve(static_cast<size_t>(faceElement->Count),
                  static_cast<size_t>(std::min<std::uint64_t>(faceElement->Count * 3, cornersRoom)));
  }

  vtkShadeKitTextScanner text(bodyStart, data + size);
  BinaryCursor binary{ reinterpret_cast<const unsigned char*>(bodyStart), reinterpret_cast<const unsigned char*>(data),
                       reinterpret_cast<const unsigned char*>(data + size), encoding == Encoding::Big };
  // What is being read, for messages (built only when one is needed).
  const Element* currentElement = nullptr;
  const Property* currentProperty = nullptr;
  std::uint64_t currentEntry = 0;
  auto where = [&]()
  { return currentElement->Name + " " + std::to_string(currentEntry) + ", property '" + currentProperty->Name + "'"; };
  auto position = [&]()
  {
    return encoding == Encoding::Ascii ? "line " + std::to_string(headerLines + text.GetLine())
                                       : "byte " + std::to_string(binary.Offset());
  };
  // One value of `type`: false with a message if it is missing or malformed.
  auto readValue = [&](const TypeName& type, double& value)
  {
    if (encoding != Encoding::Ascii)
    {
      if (!binary.Read(type, value))
      {
        return this->Fail("the file ends inside " + where() + " (" + position() + ")");
      }
      return true;
    }
    std::string_view token;
    if (!text.Token(token))
    {
      return this->Fail("the file ends inside " + where() + " (" + position() + ")");
    }
    if (IsFloat(type.Type))
    {
      const auto status = vtkShadeKitTextScanner::ParseDouble(token, value);
      if (status != vtkShadeKitTextScanner::NumberStatus::Ok)
      {
        return this->Fail(where() + " (" + position() + "): " + vtkShadeKitTextScanner::Describe(status, token));
      }
      return true;
    }
    long long integer = 0;
    const auto status = vtkShadeKitTextScanner::ParseInteger(token, integer);
    if (status != vtkShadeKitTextScanner::NumberStatus::Ok)
    {
      return this->Fail(where() + " (" + position() + "): " + vtkShadeKitTextScanner::Describe(status, token) +
                        " (an integer was expected)");
    }
    value = static_cast<double>(integer);
    return true;
  };

  std::vector<vtkIdType> corners;
  for (const Element& element : elements)
  {
    const bool isVertex = &element == vertexElement;
    const bool isFace = &element == faceElement;
    if (element.Properties.empty())
    {
      continue; // entries with no properties take no bytes
    }
    double vertex[3] = { 0, 0, 0 }, n[3] = { 0, 0, 0 }, t[2] = { 0, 0 }, c[4] = { 0, 0, 0, 255 };
    for (std::uint64_t e = 0; e < element.Count; ++e)
    {
      for (size_t pi = 0; pi < element.Properties.size(); ++pi)
      {
        const Property& p = element.Properties[pi];
        currentElement = &element;
        currentProperty = &p;
        currentEntry = e;
        double value = 0;
        if (!p.CountType)
        {
          if (!readValue(*p.Type, value))
          {
            return false;
          }
          if (isVertex)
          {
            for (int a = 0; a < 3; ++a)
            {
              if (static_cast<int>(pi) == xyz[a])
              {
                if (!std::isfinite(value) || !FitsFloat(value))
                {
                  return this->Fail("vertex " + std::to_string(e) +
                                    " has a NaN, infinite or out-of-range coordinate (" + position() + ")");
                }
                vertex[a] = value;
              }
              if (static_cast<int>(pi) == normal[a])
              {
                if (!std::isfinite(value) || !FitsFloat(value))
                {
                  return this->Fail("vertex " + std::to_string(e) + " has a NaN or infinite normal (" + position() +
                                    ")");
                }
                n[a] = value;
              }
            }
            for (int a = 0; a < 2; ++a)
            {
              if (static_cast<int>(pi) == uv[a])
              {
                if (!std::isfinite(value) || !FitsFloat(value))
                {
                  return this->Fail("vertex " + std::to_string(e) + " has a NaN or infinite texture coordinate (" +
                                    position() + ")");
                }
                t[a] = value;
              }
            }
            for (int a = 0; a < colourComponents; ++a)
            {
              if (static_cast<int>(pi) == rgba[a])
              {
                // As stored: 0 to 255, or 0 to 1 for a float property (scaled to bytes).
                const double most = floatColour[a] ? 1.0 : 255.0;
                if (!(value >= 0 && value <= most))
                {
                  return this->Fail("vertex " + std::to_string(e) + "'s " + p.Name + " is " +
                                    vtkShadeKitTextScanner::FormatNumber(value) + " (" + position() +
                                    "), outside 0 to " + (floatColour[a] ? "1" : "255"));
                }
                c[a] = std::round(value * 255.0 / most);
              }
            }
          }
          continue;
        }
        double count = 0;
        if (!readValue(*p.CountType, count))
        {
          return false;
        }
        if (count < 0)
        {
          return this->Fail(where() + " (" + position() + "): a list with a negative count (" +
                            std::to_string(static_cast<long long>(count)) + ")");
        }
        const bool indices = isFace && static_cast<int>(pi) == faceList;
        if (indices && count < 3)
        {
          return this->Fail("face " + std::to_string(e) + " has " + std::to_string(static_cast<long long>(count)) +
                            " corners (" + position() + "); a face needs at least 3");
        }
        const std::uint64_t items = static_cast<std::uint64_t>(count);
        const std::uint64_t itemBytes = encoding == Encoding::Ascii ? 2 : p.Type->Size;
        if (encoding != Encoding::Ascii && items > static_cast<std::uint64_t>(binary.End - binary.Position) / itemBytes)
        {
          return this->Fail(where() + " (" + position() + "): a list of " + std::to_string(items) +
                            " items runs past the end of the file");
        }
        if (indices)
        {
          corners.clear();
        }
        for (std::uint64_t k = 0; k < items; ++k)
        {
          if (!readValue(*p.Type, value))
          {
            return false;
          }
          if (indices)
          {
            if (value < 0 || value >= static_cast<double>(vertexCount))
            {
              return this->Fail("face " + std::to_string(e) + " refers to vertex " +
                                vtkShadeKitTextScanner::FormatNumber(value) + " (" + position() + "), outside 0.." +
                                std::to_string(static_cast<long long>(vertexCount) - 1));
            }
            corners.push_back(static_cast<vtkIdType>(value));
          }
        }
        if (indices)
        {
          faces.Add(corners.data(), corners.size());
        }
      }
      if (isVertex)
      {
        coordinates->SetTuple(static_cast<vtkIdType>(e), vertex);
        if (hasNormals)
        {
          normals->SetTuple(static_cast<vtkIdType>(e), n);
        }
        if (hasTextures)
        {
          textures->SetTuple(static_cast<vtkIdType>(e), t);
        }
        if (hasColours)
        {
          colours->SetTuple(static_cast<vtkIdType>(e), c);
        }
      }
    }
  }
  Assemble(output, coordinates, faces, nullptr, hasNormals ? normals.Get() : nullptr,
           hasTextures ? textures.Get() : nullptr);
  if (hasColours && vertexCount > 0)
  {
    output->GetPointData()->SetScalars(colours); // a scene draws them with material.vertex_colours
  }
  return true;
}
