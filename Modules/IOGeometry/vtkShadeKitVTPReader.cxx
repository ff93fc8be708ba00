#include "vtkShadeKitVTPReader.h"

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

#include <expat.h>
#include <lz4.h>
#include <lzma.h>
#include <zlib.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <functional>
#include <map>
#include <string>
#include <vector>

vtkStandardNewMacro(vtkShadeKitVTPReader);

namespace
{
// --- The XML tree, as expat gives it --------------------------------------------------------
struct Element
{
  std::string Name;
  std::map<std::string, std::string> Attributes;
  std::string Text; // DataArray contents only
  size_t Line = 0;
  std::vector<size_t> Children;
};

struct Tree
{
  std::vector<Element> Elements;
  std::vector<size_t> Open;
  std::string Error;
  XML_Parser Parser = nullptr;
  static constexpr size_t MaximumDepth = 32;
  static constexpr size_t MaximumElements = 100000;
};

void XMLCALL Start(void* user, const XML_Char* name, const XML_Char** attributes)
{
  auto* tree = static_cast<Tree*>(user);
  if (!tree->Error.empty())
  {
    return;
  }
  if (tree->Open.size() >= Tree::MaximumDepth || tree->Elements.size() >= Tree::MaximumElements)
  {
    tree->Error = "the XML nests deeper than 32 elements or holds more than 100000";
    XML_StopParser(tree->Parser, XML_FALSE);
    return;
  }
  Element element;
  element.Name = name;
  element.Line = static_cast<size_t>(XML_GetCurrentLineNumber(tree->Parser));
  for (size_t i = 0; attributes[i] && attributes[i + 1]; i += 2)
  {
    element.Attributes[attributes[i]] = attributes[i + 1];
  }
  const size_t index = tree->Elements.size();
  if (!tree->Open.empty())
  {
    tree->Elements[tree->Open.back()].Children.push_back(index);
  }
  tree->Elements.push_back(std::move(element));
  tree->Open.push_back(index);
}

void XMLCALL End(void* user, const XML_Char*)
{
  auto* tree = static_cast<Tree*>(user);
  if (!tree->Open.empty())
  {
    tree->Open.pop_back();
  }
}

void XMLCALL Characters(void* user, const XML_Char* text, int length)
{
  auto* tree = static_cast<Tree*>(user);
  if (!tree->Open.empty() && tree->Elements[tree->Open.back()].Name == "DataArray")
  {
    tree->Elements[tree->Open.back()].Text.append(text, static_cast<size_t>(length));
  }
}

// --- Values -----------------------------------------------------------------------------------
struct ValueType
{
  const char* Name;
  size_t Size;
  bool Float;
  bool Signed;
};
const ValueType ValueTypes[] = { { "Int8", 1, false, true },   { "UInt8", 1, false, false },
                                 { "Int16", 2, false, true },  { "UInt16", 2, false, false },
                                 { "Int32", 4, false, true },  { "UInt32", 4, false, false },
                                 { "Int64", 8, false, true },  { "UInt64", 8, false, false },
                                 { "Float32", 4, true, true }, { "Float64", 8, true, true } };

const ValueType* FindType(const std::string& name)
{
  for (const ValueType& t : ValueTypes)
  {
    if (name == t.Name)
    {
      return &t;
    }
  }
  return nullptr;
}

double Decode(const unsigned char* p, const ValueType& type, bool swap)
{
  unsigned char bytes[8];
  for (size_t b = 0; b < type.Size; ++b)
  {
    bytes[b] = p[swap ? type.Size - 1 - b : b];
  }
  if (type.Float)
  {
    if (type.Size == 4)
    {
      float f;
      std::memcpy(&f, bytes, 4);
      return f;
    }
    double d;
    std::memcpy(&d, bytes, 8);
    return d;
  }
  std::uint64_t u = 0;
  std::memcpy(&u, bytes, type.Size);
  if (type.Signed && type.Size < 8 && (u >> (type.Size * 8 - 1)) != 0)
  {
    u |= ~std::uint64_t(0) << (type.Size * 8);
  }
  return type.Signed ? static_cast<double>(static_cast<std::int64_t>(u)) : static_cast<double>(u);
}

// Base64 as VTK writes it: the header and the data may be encoded separately, so '=' padding can
// end a group in the middle of the text; whitespace is ignored; anything else is an error.
// Decodes on demand, so that only what an array needs is decoded.
class Base64Stream
{
public:
  Base64Stream(const char* begin, const char* end)
    : P(begin)
    , End(end)
  {
  }

  // Decodes until `out` holds at least `bytes` bytes; false if the text ends first or is invalid.
  bool Fill(std::vector<unsigned char>& out, size_t bytes)
  {
    int group[4];
    int filled = 0, padding = 0;
    while (out.size() < bytes)
    {
      if (this->P >= this->End)
      {
        return false;
      }
      const char c = *this->P++;
      if (c == ' ' || c == '\n' || c == '\r' || c == '\t')
      {
        continue;
      }
      if (c == '=')
      {
        if (filled < 2)
        {
          return false;
        }
        group[filled++] = 0;
        ++padding;
      }
      else
      {
        const int v = Value(c);
        if (v < 0 || padding > 0)
        {
          return false;
        }
        group[filled++] = v;
      }
      if (filled == 4)
      {
        const unsigned bits = static_cast<unsigned>(group[0] << 18 | group[1] << 12 | group[2] << 6 | group[3]);
        const unsigned char decoded[3] = { static_cast<unsigned char>(bits >> 16),
                                           static_cast<unsigned char>(bits >> 8), static_cast<unsigned char>(bits) };
        out.insert(out.end(), decoded, decoded + 3 - padding);
        filled = 0;
        padding = 0;
      }
    }
    return true;
  }

private:
  static int Value(char c)
  {
    if (c >= 'A' && c <= 'Z')
      return c - 'A';
    if (c >= 'a' && c <= 'z')
      return c - 'a' + 26;
    if (c >= '0' && c <= '9')
      return c - '0' + 52;
    if (c == '+')
      return 62;
    if (c == '/')
      return 63;
    return -1;
  }

  const char* P;
  const char* End;
};

// The encoding of one file: byte order, header width, compressor; where appended data starts.
struct Encoding
{
  bool Swap = false;
  size_t HeaderSize = 4;
  std::string Compressor;
  const char* Appended = nullptr; // the byte after '_'
  const char* AppendedEnd = nullptr;
  bool AppendedBase64 = false;
  size_t InputSize = 0;
};

// The bytes one array's header and data occupy, from `at`: a header (uncompressed: its byte
// count; compressed: blocks, block size, last block size, each block's compressed size), then the
// data. `expected` bytes must come out.
class BinaryBlock
{
public:
  BinaryBlock(const Encoding& encoding, std::string& problem)
    : Format(encoding)
    , Problem(problem)
  {
  }

  // Raw bytes [at, end): header and data together.
  bool FromRaw(const unsigned char* at, const unsigned char* end, size_t expected, std::vector<unsigned char>& out)
  {
    std::vector<std::uint64_t> header;
    size_t offset = 0;
    if (!this->ReadHeader(at, end, header, offset))
    {
      return false;
    }
    return this->Expand(header, at + offset, end, expected, out);
  }

  // Base64 text [at, end): the header and the data, decoded as far as they reach.
  bool FromBase64(const char* at, const char* end, size_t expected, std::vector<unsigned char>& out)
  {
    const size_t h = this->Format.HeaderSize;
    const bool compressed = !this->Format.Compressor.empty();
    Base64Stream text(at, end);
    std::vector<unsigned char> bytes;
    if (!text.Fill(bytes, compressed ? 3 * h : h))
    {
      return this->Fail("a binary array's header is not valid base64 or is cut short");
    }
    std::vector<std::uint64_t> header;
    std::uint64_t need = h;
    if (compressed)
    {
      const std::uint64_t blocks = this->HeaderValue(bytes.data());
      if (blocks > expected + 1)
      {
        return this->Fail("a compressed array declares " + std::to_string(blocks) + " blocks");
      }
      need = (3 + blocks) * h;
      if (!text.Fill(bytes, static_cast<size_t>(need)))
      {
        return this->Fail("a compressed array's header is cut short");
      }
      std::uint64_t data = 0;
      for (std::uint64_t b = 0; b < blocks; ++b)
      {
        const std::uint64_t size = this->HeaderValue(bytes.data() + (3 + b) * h);
        if (size > static_cast<std::uint64_t>(end - at))
        {
          return this->Fail("compressed block " + std::to_string(b) + " is larger than the text holding it");
        }
        data += size;
      }
      need += data;
    }
    else
    {
      const std::uint64_t data = this->HeaderValue(bytes.data());
      if (data != expected)
      {
        return this->Fail("a binary array holds " + std::to_string(data) + " bytes where its counts need " +
                          std::to_string(expected));
      }
      need += data;
    }
    if (need > static_cast<std::uint64_t>(end - at) || !text.Fill(bytes, static_cast<size_t>(need)))
    {
      return this->Fail("a binary array's data is not valid base64 or is cut short");
    }
    return this->FromRaw(bytes.data(), bytes.data() + bytes.size(), expected, out);
  }

private:
  bool Fail(const std::string& problem)
  {
    this->Problem = problem;
    return false;
  }

  std::uint64_t HeaderValue(const unsigned char* p) const
  {
    unsigned char bytes[8] = { 0 };
    for (size_t b = 0; b < this->Format.HeaderSize; ++b)
    {
      bytes[b] = p[this->Format.Swap ? this->Format.HeaderSize - 1 - b : b];
    }
    std::uint64_t v = 0;
    std::memcpy(&v, bytes, 8);
    return v;
  }

  bool ReadHeader(const unsigned char* at, const unsigned char* end, std::vector<std::uint64_t>& header, size_t& offset)
  {
    const size_t h = this->Format.HeaderSize;
    const size_t available = static_cast<size_t>(end - at);
    if (this->Format.Compressor.empty())
    {
      if (available < h)
      {
        return this->Fail("the file ends inside a binary array's header");
      }
      header = { this->HeaderValue(at) };
      offset = h;
      return true;
    }
    if (available < 3 * h)
    {
      return this->Fail("the file ends inside a compressed array's header");
    }
    const std::uint64_t blocks = this->HeaderValue(at);
    if (blocks > (available - 3 * h) / h)
    {
      return this->Fail("a compressed array declares " + std::to_string(blocks) +
                        " blocks, more than its header holds");
    }
    header.resize(static_cast<size_t>(3 + blocks));
    for (size_t i = 0; i < header.size(); ++i)
    {
      header[i] = this->HeaderValue(at + i * h);
    }
    offset = header.size() * h;
    return true;
  }

  bool Expand(const std::vector<std::uint64_t>& header, const unsigned char* data, const unsigned char* end,
              size_t expected, std::vector<unsigned char>& out)
  {
    const size_t available = static_cast<size_t>(end - data);
    if (this->Format.Compressor.empty())
    {
      if (header[0] != expected)
      {
        return this->Fail("a binary array holds " + std::to_string(header[0]) + " bytes where its counts need " +
                          std::to_string(expected));
      }
      if (expected > available)
      {
        return this->Fail("a binary array's " + std::to_string(expected) + " bytes run past the end of the file");
      }
      out.assign(data, data + expected);
      return true;
    }
    const std::uint64_t blocks = header[0], blockSize = header[1], lastSize = header[2];
    if (blocks > 0 && (blockSize == 0 || lastSize > blockSize || blocks - 1 > expected / blockSize))
    {
      return this->Fail("a compressed array has inconsistent block sizes");
    }
    const std::uint64_t total = blocks == 0 ? 0 : (blocks - 1) * blockSize + (lastSize ? lastSize : blockSize);
    if (total != expected)
    {
      return this->Fail("a compressed array expands to " + std::to_string(total) + " bytes where its counts need " +
                        std::to_string(expected));
    }
    out.resize(expected);
    size_t from = 0, to = 0;
    for (std::uint64_t b = 0; b < blocks; ++b)
    {
      const std::uint64_t compressed = header[3 + b];
      const size_t size = static_cast<size_t>(b + 1 == blocks && lastSize ? lastSize : blockSize);
      if (compressed > available - from)
      {
        return this->Fail("compressed block " + std::to_string(b) + " runs past the end of the data");
      }
      if (!this->Inflate(data + from, static_cast<size_t>(compressed), out.data() + to, size))
      {
        return this->Fail("compressed block " + std::to_string(b) + " does not decompress to its " +
                          std::to_string(size) + " bytes (" + this->Format.Compressor + ")");
      }
      from += static_cast<size_t>(compressed);
      to += size;
    }
    return true;
  }

  // Exactly `size` bytes out of `length` compressed ones, or false.
  bool Inflate(const unsigned char* in, size_t length, unsigned char* out, size_t size) const
  {
    const std::string& c = this->Format.Compressor;
    if (c == "vtkZLibDataCompressor")
    {
      uLongf produced = static_cast<uLongf>(size);
      return uncompress(out, &produced, in, static_cast<uLong>(length)) == Z_OK && produced == size;
    }
    if (c == "vtkLZ4DataCompressor")
    {
      if (length > 0x7fffffff || size > 0x7fffffff)
      {
        return false;
      }
      return LZ4_decompress_safe(reinterpret_cast<const char*>(in), reinterpret_cast<char*>(out),
                                 static_cast<int>(length), static_cast<int>(size)) == static_cast<int>(size);
    }
    if (c == "vtkLZMADataCompressor")
    {
      std::uint64_t memory = 64ull << 20;
      size_t inPosition = 0, outPosition = 0;
      return lzma_stream_buffer_decode(&memory, 0, nullptr, in, &inPosition, length, out, &outPosition, size) ==
        LZMA_OK &&
        outPosition == size;
    }
    return false;
  }

  const Encoding& Format;
  std::string& Problem;
};

const Element* Child(const Tree& tree, const Element& parent, const std::string& name)
{
  for (size_t c : parent.Children)
  {
    if (tree.Elements[c].Name == name)
    {
      return &tree.Elements[c];
    }
  }
  return nullptr;
}

std::string Attribute(const Element& element, const std::string& name, const std::string& fallback = "")
{
  const auto it = element.Attributes.find(name);
  return it == element.Attributes.end() ? fallback : it->second;
}

bool Count(const Element& element, const std::string& name, std::uint64_t& value, std::string& problem)
{
  const std::string text = Attribute(element, name, "0");
  long long v = -1;
  if (vtkShadeKitTextScanner::ParseInteger(text, v) != vtkShadeKitTextScanner::NumberStatus::Ok || v < 0)
  {
    problem = element.Name + " " + name + "=\"" + text.substr(0, 32) + "\": expected a count >= 0";
    return false;
  }
  value = static_cast<std::uint64_t>(v);
  return true;
}
} // namespace

//------------------------------------------------------------------------------
bool vtkShadeKitVTPReader::Parse(const char* data, size_t size, vtkPolyData* output)
{
  if (size == 0)
  {
    return this->Fail("the file is empty (expected VTK XML PolyData)");
  }
  // Everything up to <AppendedData ...> is XML; what follows its '_' is raw or base64 data.
  Encoding encoding;
  encoding.InputSize = size;
  std::string xml(data, size);
  const size_t appended = xml.find("<AppendedData");
  if (appended != std::string::npos)
  {
    const size_t close = xml.find('>', appended);
    const size_t underscore = close == std::string::npos ? close : xml.find('_', close);
    if (underscore == std::string::npos)
    {
      return this->Fail("<AppendedData> has no '_' before its data");
    }
    encoding.Appended = data + underscore + 1;
    encoding.AppendedEnd = data + size;
    xml.resize(close + 1);
    xml += "</AppendedData></VTKFile>";
  }
  Tree tree;
  tree.Parser = XML_ParserCreate(nullptr);
  XML_SetUserData(tree.Parser, &tree);
  XML_SetElementHandler(tree.Parser, &Start, &End);
  XML_SetCharacterDataHandler(tree.Parser, &Characters);
  const bool parsed = XML_Parse(tree.Parser, xml.data(), static_cast<int>(std::min<size_t>(xml.size(), 0x7fffffff)),
                                XML_TRUE) == XML_STATUS_OK;
  const size_t errorLine = static_cast<size_t>(XML_GetCurrentLineNumber(tree.Parser));
  const std::string errorText = parsed ? "" : XML_ErrorString(XML_GetErrorCode(tree.Parser));
  XML_ParserFree(tree.Parser);
  if (!tree.Error.empty())
  {
    return this->FailAt(errorLine, tree.Error);
  }
  if (!parsed || xml.size() > 0x7fffffff)
  {
    return this->FailAt(errorLine, "invalid XML: " + errorText);
  }
  if (tree.Elements.empty() || tree.Elements[0].Name != "VTKFile")
  {
    return this->Fail("not a VTK XML file (no <VTKFile>)");
  }
  const Element& root = tree.Elements[0];
  if (Attribute(root, "type") != "PolyData")
  {
    return this->Fail("<VTKFile type=\"" + Attribute(root, "type").substr(0, 32) +
                      "\">: ShadeKit reads PolyData (.vtp)");
  }
  const std::string order = Attribute(root, "byte_order", "LittleEndian");
  if (order != "LittleEndian" && order != "BigEndian")
  {
    return this->Fail("unknown byte_order '" + order.substr(0, 32) + "'");
  }
  encoding.Swap = order == "BigEndian";
  const std::string headerType = Attribute(root, "header_type", "UInt32");
  if (headerType != "UInt32" && headerType != "UInt64")
  {
    return this->Fail("unknown header_type '" + headerType.substr(0, 32) + "'");
  }
  encoding.HeaderSize = headerType == "UInt64" ? 8 : 4;
  encoding.Compressor = Attribute(root, "compressor");
  if (!encoding.Compressor.empty() && encoding.Compressor != "vtkZLibDataCompressor" &&
      encoding.Compressor != "vtkLZ4DataCompressor" && encoding.Compressor != "vtkLZMADataCompressor")
  {
    return this->Fail("unknown compressor '" + encoding.Compressor.substr(0, 40) + "'");
  }
  if (const Element* block = Child(tree, root, "AppendedData"))
  {
    const std::string kind = Attribute(*block, "encoding", "raw");
    if (kind != "raw" && kind != "base64")
    {
      return this->Fail("<AppendedData encoding=\"" + kind.substr(0, 32) + "\">: expected raw or base64");
    }
    encoding.AppendedBase64 = kind == "base64";
  }
  const Element* polyData = Child(tree, root, "PolyData");
  if (!polyData)
  {
    return this->Fail("no <PolyData> element");
  }

  std::string problem;
  // One DataArray's values, exactly `values` of them, each handed to `take`.
  auto readArray = [&](const Element& array, std::uint64_t values, int components,
                       const std::function<bool(std::uint64_t, double)>& take)
  {
    const std::string name = Attribute(array, "Name", "(unnamed)");
    const ValueType* type = FindType(Attribute(array, "type"));
    std::uint64_t declared = 1;
    if (!type)
    {
      return this->FailAt(array.Line,
                          "DataArray '" + name.substr(0, 40) + "': unknown type '" +
                            Attribute(array, "type").substr(0, 32) + "'");
    }
    if (array.Attributes.count("NumberOfComponents") && !Count(array, "NumberOfComponents", declared, problem))
    {
      return this->FailAt(array.Line, problem);
    }
    if (components > 0 && declared != static_cast<std::uint64_t>(components))
    {
      return this->FailAt(array.Line,
                          "DataArray '" + name.substr(0, 40) + "' has " + std::to_string(declared) +
                            " components (expected " + std::to_string(components) + ")");
    }
    const std::string format = Attribute(array, "format", "ascii");
    if (format == "ascii")
    {
      vtkShadeKitTextScanner text(array.Text.data(), array.Text.data() + array.Text.size());
      std::string_view word;
      if (values > array.Text.size() / 2 + 1)
      {
        return this->FailAt(array.Line,
                            "DataArray '" + name.substr(0, 40) + "' needs " + std::to_string(values) +
                              " values, more than its text holds");
      }
      for (std::uint64_t i = 0; i < values; ++i)
      {
        double v = 0;
        const auto status = text.Token(word) ? vtkShadeKitTextScanner::ParseDouble(word, v)
                                             : vtkShadeKitTextScanner::NumberStatus::Missing;
        if (status != vtkShadeKitTextScanner::NumberStatus::Ok)
        {
          return this->FailAt(
            array.Line,
            "DataArray '" + name.substr(0, 40) + "', value " + std::to_string(i) + ": " +
              (status == vtkShadeKitTextScanner::NumberStatus::Missing
                 ? "the array ends after " + std::to_string(i) + " of " + std::to_string(values) + " values"
                 : vtkShadeKitTextScanner::Describe(status, word)));
        }
        if (!take(i, v))
        {
          return this->FailAt(array.Line, "DataArray '" + name.substr(0, 40) + "': " + problem);
        }
      }
      if (text.Token(word))
      {
        return this->FailAt(array.Line,
                            "DataArray '" + name.substr(0, 40) + "' holds more than its " + std::to_string(values) +
                              " values");
      }
      return true;
    }
    if (values > encoding.InputSize * 256 / type->Size + 1024)
    {
      return this->FailAt(array.Line,
                          "DataArray '" + name.substr(0, 40) + "' would expand to more than 256 times the file");
    }
    const size_t expected = static_cast<size_t>(values * type->Size);
    std::vector<unsigned char> bytes;
    BinaryBlock block(encoding, problem);
    bool ok = false;
    if (format == "binary")
    {
      ok = block.FromBase64(array.Text.data(), array.Text.data() + array.Text.size(), expected, bytes);
    }
    else if (format == "appended")
    {
      long long offset = -1;
      if (!encoding.Appended ||
          vtkShadeKitTextScanner::ParseInteger(Attribute(array, "offset"), offset) !=
            vtkShadeKitTextScanner::NumberStatus::Ok ||
          offset < 0 || offset >= encoding.AppendedEnd - encoding.Appended)
      {
        return this->FailAt(
          array.Line, "DataArray '" + name.substr(0, 40) + "': its appended offset is missing or beyond the data");
      }
      const char* at = encoding.Appended + offset;
      ok = encoding.AppendedBase64
        ? block.FromBase64(at, encoding.AppendedEnd, expected, bytes)
        : block.FromRaw(reinterpret_cast<const unsigned char*>(at),
                        reinterpret_cast<const unsigned char*>(encoding.AppendedEnd), expected, bytes);
    }
    else
    {
      return this->FailAt(array.Line,
                          "DataArray '" + name.substr(0, 40) + "': unknown format '" + format.substr(0, 32) + "'");
    }
    if (!ok)
    {
      return this->FailAt(array.Line, "DataArray '" + name.substr(0, 40) + "': " + problem);
    }
    for (std::uint64_t i = 0; i < values; ++i)
    {
      if (!take(i, Decode(bytes.data() + i * type->Size, *type, encoding.Swap)))
      {
        return this->FailAt(array.Line, "DataArray '" + name.substr(0, 40) + "': " + problem);
      }
    }
    return true;
  };

  vtkNew<vtkFloatArray> coordinates, normals, textures;
  coordinates->SetNumberOfComponents(3);
  normals->SetNumberOfComponents(3);
  normals->SetName("Normals");
  textures->SetNumberOfComponents(2);
  textures->SetName("TCoords");
  bool everyHasNormals = true, everyHasTextures = true;
  vtkShadeKitPolygonBuilder polys(size * 256), strips(size * 256);
  size_t pieces = 0;
  for (size_t p : polyData->Children)
  {
    const Element& piece = tree.Elements[p];
    if (piece.Name != "Piece")
    {
      continue;
    }
    ++pieces;
    std::uint64_t points = 0, polyCount = 0, stripCount = 0;
    if (!Count(piece, "NumberOfPoints", points, problem) || !Count(piece, "NumberOfPolys", polyCount, problem) ||
        !Count(piece, "NumberOfStrips", stripCount, problem))
    {
      return this->FailAt(piece.Line, problem);
    }
    if (points > size * 256 / 12 + 1024 || polyCount > size * 256 + 1024 || stripCount > size * 256 + 1024)
    {
      return this->FailAt(piece.Line, "the piece declares more points or cells than the file can hold");
    }
    const vtkIdType base = coordinates->GetNumberOfTuples();
    const Element* pointsElement = Child(tree, piece, "Points");
    const Element* pointArray = pointsElement ? Child(tree, *pointsElement, "DataArray") : nullptr;
    if (points > 0 && !pointArray)
    {
      return this->FailAt(piece.Line, "a piece with " + std::to_string(points) + " points has no <Points> array");
    }
    if (pointArray)
    {
      coordinates->SetNumberOfTuples(base + static_cast<vtkIdType>(points));
      if (!readArray(*pointArray, points * 3, 3,
                     [&](std::uint64_t i, double v)
                     {
                       if (!std::isfinite(v) || !FitsFloat(v))
                       {
                         problem =
                           "vertex " + std::to_string(i / 3) + " has a NaN, infinite or out-of-range coordinate";
                         return false;
                       }
                       coordinates->SetValue(base * 3 + static_cast<vtkIdType>(i), static_cast<float>(v));
                       return true;
                     }))
      {
        return false;
      }
    }
    // Point data named as Normals and TCoords by <PointData>.
    const Element* pointData = Child(tree, piece, "PointData");
    bool pieceNormals = false, pieceTextures = false;
    if (pointData)
    {
      for (const auto& [attribute, array, components, pieceHas] :
           { std::make_tuple(std::string("Normals"), normals.Get(), 3, &pieceNormals),
             std::make_tuple(std::string("TCoords"), textures.Get(), 2, &pieceTextures) })
      {
        const std::string wanted = Attribute(*pointData, attribute);
        if (wanted.empty())
        {
          continue;
        }
        for (size_t c : pointData->Children)
        {
          const Element& candidate = tree.Elements[c];
          if (candidate.Name != "DataArray" || Attribute(candidate, "Name") != wanted)
          {
            continue;
          }
          vtkFloatArray* into = array;
          into->SetNumberOfTuples(base + static_cast<vtkIdType>(points));
          const int width = components;
          if (!readArray(candidate, points * static_cast<std::uint64_t>(width), width,
                         [&](std::uint64_t i, double v)
                         {
                           if (!std::isfinite(v) || !FitsFloat(v))
                           {
                             problem = "value " + std::to_string(i) + " is NaN, infinite or beyond a float's range";
                             return false;
                           }
                           into->SetValue(base * width + static_cast<vtkIdType>(i), static_cast<float>(v));
                           return true;
                         }))
          {
            return false;
          }
          *pieceHas = true;
          break;
        }
      }
    }
    everyHasNormals = everyHasNormals && pieceNormals;
    everyHasTextures = everyHasTextures && pieceTextures;
    // Polys and Strips: offsets (the end of each cell) and connectivity.
    for (const auto& [sectionName, cells, builder] : { std::make_tuple(std::string("Polys"), polyCount, &polys),
                                                       std::make_tuple(std::string("Strips"), stripCount, &strips) })
    {
      // (Structured bindings cannot be captured by a lambda in C++17.)
      const std::string section = sectionName;
      vtkShadeKitPolygonBuilder* into = builder;
      if (cells == 0)
      {
        continue;
      }
      const Element* cellElement = Child(tree, piece, section);
      const Element* offsetArray = nullptr;
      const Element* idArray = nullptr;
      for (size_t c : cellElement ? cellElement->Children : std::vector<size_t>())
      {
        const std::string n = Attribute(tree.Elements[c], "Name");
        offsetArray = n == "offsets" ? &tree.Elements[c] : offsetArray;
        idArray = n == "connectivity" ? &tree.Elements[c] : idArray;
      }
      if (!offsetArray || !idArray)
      {
        return this->FailAt(piece.Line, "<" + section + "> lacks its 'offsets' or 'connectivity' array");
      }
      std::vector<std::uint64_t> ends(static_cast<size_t>(cells));
      if (!readArray(*offsetArray, cells, 1,
                     [&](std::uint64_t i, double v)
                     {
                       if (v < 0 || v != std::floor(v) || v > 1e15 || (i > 0 && v < static_cast<double>(ends[i - 1])))
                       {
                         problem =
                           "offset " + std::to_string(i) + " is negative, not whole or smaller than the one before";
                         return false;
                       }
                       ends[i] = static_cast<std::uint64_t>(v);
                       return true;
                     }))
      {
        return false;
      }
      const std::uint64_t total = ends.back();
      size_t cell = 0;
      std::uint64_t inCell = 0;
      if (!readArray(*idArray, total, 1,
                     [&](std::uint64_t i, double v)
                     {
                       if (v < 0 || v >= static_cast<double>(points) || v != std::floor(v))
                       {
                         problem = "id " + std::to_string(i) + " is " + vtkShadeKitTextScanner::FormatNumber(v) +
                           ", outside the piece's " + std::to_string(points) + " points";
                         return false;
                       }
                       while (cell < ends.size() && i >= ends[cell])
                       {
                         ++cell; // (empty cells are caught below)
                       }
                       into->AddCorner(base + static_cast<vtkIdType>(v));
                       ++inCell;
                       if (i + 1 == ends[cell])
                       {
                         if (inCell < 3)
                         {
                           problem = section + " cell " + std::to_string(cell) + " has " + std::to_string(inCell) +
                             " points; it needs at least 3";
                           return false;
                         }
                         into->EndFace();
                         inCell = 0;
                       }
                       return true;
                     }))
      {
        return false;
      }
      if (into->GetNumberOfFaces() == 0 || (ends.front() < 3))
      {
        return this->FailAt(cellElement->Line, "<" + section + ">: a cell with fewer than 3 points");
      }
      for (size_t c = 1; c < ends.size(); ++c)
      {
        if (ends[c] - ends[c - 1] < 3)
        {
          return this->FailAt(cellElement->Line,
                              "<" + section + ">: cell " + std::to_string(c) + " has fewer than 3 points");
        }
      }
    }
  }
  if (pieces == 0)
  {
    return this->Fail("<PolyData> has no <Piece>");
  }
  Assemble(output, coordinates, polys, &strips, everyHasNormals ? normals.Get() : nullptr,
           everyHasTextures ? textures.Get() : nullptr);
  return true;
}
