#include "vtkShadeKitVolumeHeader.h"

#include <zlib.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <initializer_list>
#include <iterator>
#include <limits>
#include <sstream>
#include <vector>

namespace
{
std::string Lower(std::string text)
{
  std::transform(text.begin(), text.end(), text.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return text;
}

bool EndsWith(const std::string& text, const std::string& end)
{
  return text.size() >= end.size() && text.compare(text.size() - end.size(), end.size(), end) == 0;
}

bool Multiply(std::uint64_t a, std::uint64_t b, std::uint64_t& product)
{
  if (a != 0 && b > std::numeric_limits<std::uint64_t>::max() / a)
  {
    return false;
  }
  product = a * b;
  return true;
}

// A NIfTI-1 header's fields, in the byte order the file has.
struct NIfTIFields
{
  const unsigned char* Bytes;
  bool Swap;

  template <typename T>
  T Get(size_t offset) const
  {
    unsigned char raw[sizeof(T)];
    std::memcpy(raw, this->Bytes + offset, sizeof(T));
    if (this->Swap)
    {
      std::reverse(raw, raw + sizeof(T));
    }
    T value;
    std::memcpy(&value, raw, sizeof(T));
    return value;
  }
};

std::string Trim(const std::string& text)
{
  const size_t begin = text.find_first_not_of(" \t\r");
  if (begin == std::string::npos)
  {
    return "";
  }
  const size_t end = text.find_last_not_of(" \t\r");
  return text.substr(begin, end - begin + 1);
}

// "64" -> 64; false unless the whole text is one non-negative integer within `limit`.
bool ParseCount(const std::string& text, std::uint64_t limit, std::uint64_t& value)
{
  const std::string t = Trim(text);
  if (t.empty() || t.size() > 19 || !std::all_of(t.begin(), t.end(), [](unsigned char c) { return std::isdigit(c); }))
  {
    return false;
  }
  value = std::stoull(t);
  return value <= limit;
}

// Whitespace-separated numbers, all finite.
bool ParseNumbers(const std::string& text, std::vector<double>& values)
{
  std::istringstream in(text);
  in.imbue(std::locale::classic());
  values.clear();
  std::string word;
  while (in >> word)
  {
    char* end = nullptr;
    const double v = std::strtod(word.c_str(), &end);
    if (end == word.c_str() || *end != '\0')
    {
      return false;
    }
    values.push_back(v);
  }
  return true;
}

// A DICOM file's elements walked by their declared lengths, the values skipped unread: what
// vtk-dicom's parser will allocate is each length, so each must fit in what remains. The walk
// decodes each header as vtk-dicom does (its guess of the syntax, its group lengths of 4 bytes,
// its implicit fallback for a VR that is not text), so that both see the same elements.
class DICOMWalker
{
public:
  struct Syntax
  {
    bool Big = false;      // 1.2.840.10008.1.2.2
    bool Implicit = false; // 1.2.840.10008.1.2 (and two vendors' aliases), and UN sequences
  };
  static constexpr std::uint32_t Undefined = 0xFFFFFFFFu;
  static constexpr int MaximumDepth = 32;

  DICOMWalker(const std::string& path)
    : In(path, std::ios::binary)
  {
    this->In.seekg(0, std::ios::end);
    const std::streamoff end = this->In.tellg();
    this->Size = end > 0 ? static_cast<std::uint64_t>(end) : 0;
  }

  bool Walk(std::string& problem)
  {
    if (!this->In)
    {
      problem = "cannot open it";
      return false;
    }
    unsigned char head[132];
    std::uint64_t at = 0;
    if (this->Get(0, head, 132) && std::memcmp(head + 128, "DICM", 4) == 0)
    {
      at = 132;
    }
    else if (this->Get(0, head, 4) && std::memcmp(head, "DICM", 4) == 0)
    {
      at = 4; // the magic number where it does not belong, which vtk-dicom skips too
    }
    Syntax syntax;
    bool named = false;
    if (!this->WalkMetaGroup(at, syntax, named))
    {
      problem = this->Problem;
      return false;
    }
    unsigned char first[6];
    if (!named && this->Get(at, first, 6))
    {
      // vtk-dicom's guess without a transfer syntax: big endian if the first group is 0008 so
      // written, implicit if the first element has no valid VR.
      syntax.Big = first[0] == 0x00 && first[1] == 0x08;
      syntax.Implicit = !ValidVR(first + 4);
    }
    std::uint64_t next = 0;
    if (!this->WalkDataSet(at, this->Size, syntax, 0, false, next))
    {
      problem = this->Problem;
      return false;
    }
    return true;
  }

  std::string TransferSyntax; // the meta group's, empty without one

private:
  std::ifstream In;
  std::uint64_t Size = 0;
  std::string Problem;

  bool Get(std::uint64_t at, unsigned char* bytes, size_t count)
  {
    if (at + count > this->Size)
    {
      return false;
    }
    this->In.clear();
    this->In.seekg(static_cast<std::streamoff>(at));
    this->In.read(reinterpret_cast<char*>(bytes), static_cast<std::streamsize>(count));
    return static_cast<size_t>(this->In.gcount()) == count;
  }

  static std::uint16_t U16(const unsigned char* b, bool big)
  {
    return static_cast<std::uint16_t>(big ? (b[0] << 8) | b[1] : (b[1] << 8) | b[0]);
  }
  static std::uint32_t U32(const unsigned char* b, bool big)
  {
    return big ? (std::uint32_t(b[0]) << 24) | (std::uint32_t(b[1]) << 16) | (std::uint32_t(b[2]) << 8) | b[3]
               : (std::uint32_t(b[3]) << 24) | (std::uint32_t(b[2]) << 16) | (std::uint32_t(b[1]) << 8) | b[0];
  }

  static bool OneOf(const unsigned char* vr, std::initializer_list<const char*> names)
  {
    return std::any_of(names.begin(), names.end(), [&](const char* n) { return vr[0] == n[0] && vr[1] == n[1]; });
  }
  static bool ValidVR(const unsigned char* vr)
  {
    return OneOf(vr, { "AE", "AS", "AT", "CS", "DA", "DS", "DT", "FD", "FL", "IS", "LO", "LT",
                       "OB", "OD", "OF", "OL", "OV", "OW", "PN", "SH", "SL", "SQ", "SS", "ST",
                       "SV", "TM", "UC", "UI", "UL", "UN", "UR", "US", "UT", "UV" });
  }

  static std::string Tag(std::uint16_t group, std::uint16_t element)
  {
    char text[16];
    std::snprintf(text, sizeof(text), "(%04X,%04X)", group, element);
    return text;
  }

  bool TooLong(std::uint16_t group, std::uint16_t element, std::uint64_t at, std::uint64_t length,
               std::uint64_t valueAt, std::uint64_t end)
  {
    if (length <= end - valueAt)
    {
      return false;
    }
    this->Problem = "its DICOM element " + Tag(group, element) + " at byte " + std::to_string(at) + " declares " +
      std::to_string(length) + " bytes, but only " + std::to_string(end - valueAt) +
      (end == this->Size ? " remain in the file" : " remain in the sequence or item holding it") +
      " (it is corrupt or cut short)";
    return true;
  }

  // One element's header: its tag, its VR where it is explicit, its length and where its value
  // starts.
  struct Element
  {
    std::uint16_t Group = 0, Element = 0;
    unsigned char VR[2] = { 0, 0 };
    bool Explicit = false;
    std::uint32_t Length = 0;
    std::uint64_t ValueAt = 0;

    bool Is(const char* vr) const { return this->Explicit && this->VR[0] == vr[0] && this->VR[1] == vr[1]; }
  };

  enum class Read
  {
    End,     // fewer bytes than a header remain before `end` (vtk-dicom reports the file cut short)
    Element, // `e` is the next element
    Refused  // `Problem` says why
  };

  Read ReadElement(std::uint64_t at, std::uint64_t end, Syntax syntax, Element& e)
  {
    unsigned char raw[12];
    if (end - at < 8 || !this->Get(at, raw, 8))
    {
      return Read::End;
    }
    e.Group = U16(raw, syntax.Big);
    e.Element = U16(raw + 2, syntax.Big);
    e.VR[0] = raw[4];
    e.VR[1] = raw[5];
    e.ValueAt = at + 8;
    const auto text = [](unsigned char c) { return c >= 0x20 && c < 0x7f; };
    e.Explicit = !syntax.Implicit && e.Group != 0xFFFE && !(!ValidVR(raw + 4) && (!text(raw[4]) || !text(raw[5])));
    if (!e.Explicit)
    {
      // Implicit (or a VR that is not text, which vtk-dicom reads as implicit). In an implicit
      // syntax, and for items, vtk-dicom takes every group length as 4 bytes whatever the file
      // says; an explicit syntax's element with a VR that is not text keeps its declared length
      // (a fuzzed 306-byte file declared an undefined one there, and vtk-dicom asked for 4 GB).
      const bool groupLength = e.Element == 0x0000 && (syntax.Implicit || e.Group == 0xFFFE);
      e.Length = groupLength ? 4 : U32(raw + 4, syntax.Big);
      return Read::Element;
    }
    if (!ValidVR(raw + 4))
    {
      // vtk-dicom would take the VR from its dictionary, and with it the length's size.
      this->Problem = "its DICOM element " + Tag(e.Group, e.Element) + " at byte " + std::to_string(at) +
        " has an unknown value representation '" + std::string(reinterpret_cast<const char*>(raw + 4), 2) + "'";
      return Read::Refused;
    }
    if (!OneOf(raw + 4, { "OB", "OD", "OF", "OL", "OV", "OW", "SQ", "SV", "UC", "UN", "UR", "UT", "UV" }))
    {
      e.Length = U16(raw + 6, syntax.Big);
      return Read::Element;
    }
    if (end - at < 12 || !this->Get(at + 8, raw + 8, 4))
    {
      return Read::End;
    }
    e.Length = U32(raw + 8, syntax.Big);
    e.ValueAt = at + 12;
    return Read::Element;
  }

  // The file meta group (0002,xxxx), little endian, implicit if its first element has no valid
  // VR (as vtk-dicom reads it); its transfer syntax, if it names one, is the data set's.
  bool WalkMetaGroup(std::uint64_t& at, Syntax& syntax, bool& named)
  {
    unsigned char first[6];
    Syntax meta;
    meta.Implicit = this->Get(at, first, 6) && !ValidVR(first + 4);
    Element e;
    for (Read r; (r = this->ReadElement(at, this->Size, meta, e)) != Read::End && e.Group == 0x0002;)
    {
      if (r == Read::Refused)
      {
        return false;
      }
      if (e.Length == Undefined)
      {
        this->Problem = "its DICOM file meta element " + Tag(e.Group, e.Element) + " at byte " + std::to_string(at) +
          " has an undefined length";
        return false;
      }
      if (this->TooLong(e.Group, e.Element, at, e.Length, e.ValueAt, this->Size))
      {
        return false;
      }
      if (e.Element == 0x0010 && e.Length <= 64)
      {
        unsigned char uid[64];
        if (this->Get(e.ValueAt, uid, e.Length))
        {
          std::string name(reinterpret_cast<const char*>(uid), e.Length);
          name.erase(name.find_last_not_of(std::string(" \0", 2)) + 1);
          named = !name.empty();
          this->TransferSyntax = name;
          // vtk-dicom reads a deflated data set as it is, explicit little endian: so is it walked.
          syntax.Implicit = name == "1.2.840.10008.1.2" || name == "1.2.840.10008.1.20" || name == "1.2.840.113619.5.2";
          syntax.Big = name == "1.2.840.10008.1.2.2";
        }
      }
      at = e.ValueAt + e.Length;
    }
    return true;
  }

  // The elements in [at, end). With `untilDelimiter` (an item of undefined length) it ends at
  // the item's delimitation tag; `next` is where the walk stopped.
  bool WalkDataSet(std::uint64_t at, std::uint64_t end, Syntax syntax, int depth, bool untilDelimiter,
                   std::uint64_t& next)
  {
    Element e;
    for (Read r; (r = this->ReadElement(at, end, syntax, e)) != Read::End;)
    {
      if (r == Read::Refused)
      {
        return false;
      }
      if (e.Group == 0xFFFE)
      {
        if (e.Element == 0xE00D && untilDelimiter)
        {
          next = e.ValueAt;
          return this->DelimiterIsEmpty(e.Group, e.Element, at, e.Length);
        }
        if (e.Element == 0xE000 && e.Length == Undefined) // a stray item: vtk-dicom reads it as one
        {
          if (!this->Deeper(depth, at) || !this->WalkDataSet(e.ValueAt, end, syntax, depth + 1, true, at))
            return false;
          continue;
        }
      }
      const bool pixels = (e.Group == 0x7FE0 && e.Element == 0x0010) || e.Is("OB") || e.Is("OW");
      // An undefined-length UN is a sequence in implicit little endian, whatever the file's syntax.
      const Syntax inner = e.Is("UN") ? Syntax{ false, true } : syntax;
      if (e.Length == Undefined)
      {
        if (!this->Deeper(depth, at) || !this->WalkSequence(e.ValueAt, end, inner, depth + 1, pixels, at))
          return false;
        continue;
      }
      if (this->TooLong(e.Group, e.Element, at, e.Length, e.ValueAt, end))
      {
        return false;
      }
      // A sequence of defined length: explicitly SQ, or (implicit VR, or UN) a value that starts
      // with an item tag. Pixel data is never walked into: its bytes are samples.
      if (!pixels && (e.Is("SQ") || !e.Explicit || e.Is("UN")) && e.Length >= 8 &&
          this->StartsWithItem(e.ValueAt, e.Is("SQ") ? syntax : inner))
      {
        std::uint64_t ignored = 0;
        if (!this->Deeper(depth, at) ||
            !this->WalkSequence(e.ValueAt, e.ValueAt + e.Length, e.Is("SQ") ? syntax : inner, depth + 1, false,
                                ignored))
          return false;
      }
      at = e.ValueAt + e.Length;
    }
    if (at < end)
    {
      // Fewer bytes than an element's header: GDCM, the decoder of compressed pixel data, reads
      // on into them and asserts (a fuzzed file ended its data set with 7 bytes of a name).
      this->Problem = "its DICOM data set ends inside an element's header at byte " + std::to_string(at) + " (" +
        std::to_string(end - at) + " bytes left: the file is cut short or corrupt)";
      return false;
    }
    next = end;
    return true;
  }

  bool StartsWithItem(std::uint64_t at, Syntax syntax)
  {
    unsigned char raw[4];
    return this->Get(at, raw, 4) && U16(raw, syntax.Big) == 0xFFFE && U16(raw + 2, syntax.Big) == 0xE000;
  }

  // Items (FFFE,E000) up to the sequence delimitation (FFFE,E0DD) or `end`; each item is a data
  // set, or with `fragments` a piece of encapsulated pixel data skipped by its length.
  bool WalkSequence(std::uint64_t at, std::uint64_t end, Syntax syntax, int depth, bool fragments, std::uint64_t& next)
  {
    unsigned char raw[8];
    while (end - at >= 8 && this->Get(at, raw, 8))
    {
      const std::uint16_t group = U16(raw, syntax.Big), element = U16(raw + 2, syntax.Big);
      const std::uint32_t length = U32(raw + 4, syntax.Big);
      if (group == 0xFFFE && element == 0xE0DD)
      {
        next = at + 8;
        return this->DelimiterIsEmpty(group, element, at, length);
      }
      if (group != 0xFFFE || element != 0xE000)
      {
        this->Problem = "its DICOM sequence holds " + Tag(group, element) + " at byte " + std::to_string(at) +
          " where an item (FFFE,E000) must be (it is corrupt)";
        return false;
      }
      if (length == Undefined)
      {
        if (fragments)
        {
          this->Problem = "its DICOM pixel data fragment at byte " + std::to_string(at) + " has an undefined length";
          return false;
        }
        if (!this->WalkDataSet(at + 8, end, syntax, depth, true, at))
          return false;
        continue;
      }
      if (this->TooLong(group, element, at, length, at + 8, end))
      {
        return false;
      }
      std::uint64_t ignored = 0;
      if (!fragments && !this->WalkDataSet(at + 8, at + 8 + length, syntax, depth, false, ignored))
      {
        return false;
      }
      at += 8 + std::uint64_t(length);
    }
    next = end;
    return true;
  }

  // A delimitation item's length is 0 (PS3.5 7.5). GDCM allocates any other as a value: the
  // fuzzer's 3315-byte JPEG 2000 file ended its fragments with a 1.8 GB one.
  bool DelimiterIsEmpty(std::uint16_t group, std::uint16_t element, std::uint64_t at, std::uint32_t length)
  {
    if (length == 0)
    {
      return true;
    }
    this->Problem = "its DICOM delimitation item " + Tag(group, element) + " at byte " + std::to_string(at) +
      " declares a length of " + std::to_string(length) + " bytes (it must be 0: the file is corrupt)";
    return false;
  }

  bool Deeper(int depth, std::uint64_t at)
  {
    if (depth < MaximumDepth)
    {
      return true;
    }
    this->Problem = "its DICOM sequences are nested more than " + std::to_string(MaximumDepth) + " deep (at byte " +
      std::to_string(at) + ")";
    return false;
  }
};
} // namespace

//------------------------------------------------------------------------------
const char* vtkShadeKitVolumeHeader::FormatName(Format format)
{
  switch (format)
  {
    case NIfTI:
      return "NIfTI-1";
    case MetaImage:
      return "MetaImage";
    case INR:
      return "INR";
    case VTI:
      return "VTK XML image";
    case DICOM:
      return "DICOM";
    default:
      return "unknown";
  }
}

//------------------------------------------------------------------------------
vtkShadeKitVolumeHeader::Format vtkShadeKitVolumeHeader::Detect(const unsigned char* head, size_t size)
{
  if (size >= 348)
  {
    std::int32_t length;
    std::memcpy(&length, head, 4);
    const std::int32_t swapped = static_cast<std::int32_t>(__builtin_bswap32(static_cast<std::uint32_t>(length)));
    if ((length == 348 || swapped == 348) &&
        (std::memcmp(head + 344, "n+1\0", 4) == 0 || std::memcmp(head + 344, "ni1\0", 4) == 0))
    {
      return NIfTI;
    }
    if (length == 540 || swapped == 540) // NIfTI-2: recognised, to be refused by name
    {
      return NIfTI;
    }
  }
  const std::string text(reinterpret_cast<const char*>(head), std::min<size_t>(size, 512));
  if (text.rfind("#INRIMAGE-4#{", 0) == 0)
  {
    return INR;
  }
  const size_t first = text.find_first_not_of(" \t\r\n");
  if (first != std::string::npos &&
      (text.compare(first, 10, "ObjectType") == 0 || text.compare(first, 5, "NDims") == 0))
  {
    return MetaImage;
  }
  if (text.find("<VTKFile") != std::string::npos)
  {
    return VTI;
  }
  if (size >= 132 && std::memcmp(head + 128, "DICM", 4) == 0)
  {
    return DICOM;
  }
  return Unknown;
}

//------------------------------------------------------------------------------
vtkShadeKitVolumeHeader::Format vtkShadeKitVolumeHeader::FromExtension(const std::string& fileName)
{
  const std::string name = Lower(fileName);
  if (EndsWith(name, ".nii") || EndsWith(name, ".nii.gz"))
    return NIfTI;
  if (EndsWith(name, ".mha") || EndsWith(name, ".mhd"))
    return MetaImage;
  if (EndsWith(name, ".inr") || EndsWith(name, ".inr.gz"))
    return INR;
  if (EndsWith(name, ".vti"))
    return VTI;
  if (EndsWith(name, ".dcm") || EndsWith(name, ".dicom"))
    return DICOM;
  return Unknown;
}

//------------------------------------------------------------------------------
bool vtkShadeKitVolumeHeader::ReadHead(const std::string& path, size_t limit, std::string& head, bool& gzip,
                                       std::string& problem)
{
  head.clear();
  gzip = false;
  gzFile file = gzopen(path.c_str(), "rb");
  if (!file)
  {
    problem = "cannot open it";
    return false;
  }
  head.resize(limit);
  const int got = gzread(file, &head[0], static_cast<unsigned>(limit));
  gzip = gzdirect(file) == 0; // reliable once something was read
  int code = Z_OK;
  gzerror(file, &code);
  gzclose(file);
  if (got < 0 || (code != Z_OK && code != Z_BUF_ERROR))
  {
    problem = "it is not a readable gzip stream";
    return false;
  }
  head.resize(static_cast<size_t>(got));
  return true;
}

//------------------------------------------------------------------------------
bool vtkShadeKitVolumeHeader::GzipLength(const std::string& path, std::uint64_t atMost, std::uint64_t& length,
                                         std::string& problem)
{
  length = 0;
  gzFile file = gzopen(path.c_str(), "rb");
  if (!file)
  {
    problem = "cannot open it";
    return false;
  }
  std::vector<char> buffer(1 << 16);
  while (length < atMost)
  {
    const unsigned want = static_cast<unsigned>(std::min<std::uint64_t>(buffer.size(), atMost - length));
    const int got = gzread(file, buffer.data(), want);
    if (got <= 0)
    {
      break;
    }
    length += static_cast<std::uint64_t>(got);
  }
  int code = Z_OK;
  const char* text = gzerror(file, &code);
  const std::string message = text && *text ? text : "zlib error"; // gzclose frees it
  const bool stopped = length >= atMost;
  gzclose(file);
  if (code != Z_OK && !(stopped && code == Z_BUF_ERROR))
  {
    problem = "its gzip stream is corrupt or cut short (" + message + ") after " + std::to_string(length) +
      " decompressed bytes";
    return false;
  }
  return true;
}

//------------------------------------------------------------------------------
bool vtkShadeKitVolumeHeader::ZlibLength(const std::string& path, std::uint64_t offset, std::uint64_t atMost,
                                         std::uint64_t& length, std::string& problem)
{
  length = 0;
  std::ifstream in(path, std::ios::binary);
  in.seekg(static_cast<std::streamoff>(offset));
  if (!in)
  {
    problem = "cannot read its compressed data";
    return false;
  }
  z_stream stream{};
  if (inflateInit(&stream) != Z_OK)
  {
    problem = "zlib cannot start";
    return false;
  }
  std::vector<char> input(1 << 16), output(1 << 16);
  int code = Z_OK;
  while (code == Z_OK && length < atMost)
  {
    if (stream.avail_in == 0)
    {
      in.read(input.data(), static_cast<std::streamsize>(input.size()));
      stream.next_in = reinterpret_cast<Bytef*>(input.data());
      stream.avail_in = static_cast<uInt>(in.gcount());
      if (stream.avail_in == 0)
      {
        break; // the file ended before the stream did
      }
    }
    stream.next_out = reinterpret_cast<Bytef*>(output.data());
    stream.avail_out = static_cast<uInt>(output.size());
    code = inflate(&stream, Z_NO_FLUSH);
    length += output.size() - stream.avail_out;
  }
  inflateEnd(&stream);
  if (length < atMost && code != Z_STREAM_END)
  {
    problem =
      "its zlib-compressed data is corrupt or cut short after " + std::to_string(length) + " decompressed bytes";
    return false;
  }
  return true;
}

//------------------------------------------------------------------------------
bool vtkShadeKitVolumeHeader::Sizes::DataBytes(std::uint64_t& bytes) const
{
  std::uint64_t n = this->Components;
  return Multiply(n, this->ComponentBytes, n) && Multiply(n, this->Dimensions[0], n) &&
    Multiply(n, this->Dimensions[1], n) && Multiply(n, this->Dimensions[2], bytes);
}

//------------------------------------------------------------------------------
bool vtkShadeKitVolumeHeader::CheckDICOMLengths(const std::string& path, std::string& problem,
                                                std::string* transferSyntax)
{
  DICOMWalker walker(path);
  const bool ok = walker.Walk(problem);
  if (transferSyntax)
  {
    *transferSyntax = walker.TransferSyntax;
  }
  return ok;
}

//------------------------------------------------------------------------------
bool vtkShadeKitVolumeHeader::IsCompressedSyntax(const std::string& uid)
{
  static const char* const native[] = { "1.2.840.10008.1.2",      "1.2.840.10008.1.2.1", "1.2.840.10008.1.2.2",
                                        "1.2.840.10008.1.2.1.99", "1.2.840.10008.1.20",  "1.2.840.113619.5.2" };
  return !uid.empty() && std::none_of(std::begin(native), std::end(native), [&](const char* n) { return uid == n; });
}

//------------------------------------------------------------------------------
bool vtkShadeKitVolumeHeader::CheckSpacing(const double spacing[3], std::string& problem)
{
  for (int k = 0; k < 3; ++k)
  {
    if (!std::isfinite(spacing[k]) || !(spacing[k] > 0.0))
    {
      std::ostringstream text;
      text << "its voxel spacing along "
           << "xyz"[k] << " is " << spacing[k] << " (it must be a positive number)";
      problem = text.str();
      return false;
    }
  }
  return true;
}

//------------------------------------------------------------------------------
bool vtkShadeKitVolumeHeader::ParseNIfTI(const unsigned char* head, size_t size, Sizes& sizes, std::string& problem)
{
  sizes = Sizes();
  if (size < 348)
  {
    problem = "its NIfTI header is cut short (" + std::to_string(size) + " of 348 bytes)";
    return false;
  }
  std::int32_t length;
  std::memcpy(&length, head, 4);
  const bool swap = length != 348 && length != 540;
  const NIfTIFields h{ head, swap };
  length = h.Get<std::int32_t>(0);
  if (length == 540)
  {
    problem = "NIfTI-2 files are not supported (only NIfTI-1)";
    return false;
  }
  if (length != 348)
  {
    problem = "it is not a NIfTI-1 file (its header size is " + std::to_string(length) + ", not 348)";
    return false;
  }
  if (std::memcmp(head + 344, "ni1\0", 4) == 0)
  {
    problem = "NIfTI header and image pairs (.hdr/.img) are not supported (only single .nii files)";
    return false;
  }
  if (std::memcmp(head + 344, "n+1\0", 4) != 0)
  {
    problem = "it is not a NIfTI-1 file (no \"n+1\" magic; Analyze 7.5 is not read)";
    return false;
  }
  const int rank = h.Get<std::int16_t>(40);
  if (rank < 1 || rank > 7)
  {
    problem = "its NIfTI dimension count dim[0] is " + std::to_string(rank) + " (expected 1 to 7)";
    return false;
  }
  std::int64_t dims[8] = { 1, 1, 1, 1, 1, 1, 1, 1 };
  for (int k = 1; k <= rank; ++k)
  {
    dims[k] = h.Get<std::int16_t>(40 + 2 * k);
    if (dims[k] < 1)
    {
      problem = "its NIfTI size dim[" + std::to_string(k) + "] is " + std::to_string(dims[k]) + " (must be at least 1)";
      return false;
    }
  }
  if (dims[4] > 1 || dims[6] > 1 || dims[7] > 1)
  {
    problem = "it holds a series of volumes (dim[4] = " + std::to_string(dims[4]) +
      "): only one 3-D volume (with vector components in dim[5]) is read";
    return false;
  }
  // The voxel types VTK's reader handles, each with its size; anything else (VTK 9.1's reader
  // would go on with no scalar type) is refused here, and bitpix must agree.
  const int datatype = h.Get<std::int16_t>(70);
  const int bitpix = h.Get<std::int16_t>(72);
  const struct
  {
    int Code, Bits;
  } types[] = { { 2, 8 },    { 4, 16 },   { 8, 32 },    { 16, 32 },   { 64, 64 },  { 256, 8 },
                { 512, 16 }, { 768, 32 }, { 1024, 64 }, { 1280, 64 }, { 128, 24 }, { 2304, 32 } };
  const auto type = std::find_if(std::begin(types), std::end(types), [&](const auto& t) { return t.Code == datatype; });
  if (type == std::end(types))
  {
    problem = "its NIfTI datatype " + std::to_string(datatype) +
      " is not supported (integers, float32, float64, RGB24, RGBA32)";
    return false;
  }
  if (bitpix != type->Bits)
  {
    problem = "its NIfTI bitpix " + std::to_string(bitpix) + " does not match its datatype " +
      std::to_string(datatype) + " (" + std::to_string(type->Bits) + " bits)";
    return false;
  }
  const float offset = h.Get<float>(108);
  if (!std::isfinite(offset) || offset < 348 || offset > 1e9f)
  {
    problem = "its NIfTI data offset (vox_offset) is " + std::to_string(offset);
    return false;
  }
  for (int k = 0; k < 3; ++k)
  {
    sizes.Dimensions[k] = static_cast<std::uint64_t>(dims[k + 1]);
    sizes.Spacing[k] = h.Get<float>(76 + 4 * (k + 1));
  }
  sizes.Components = static_cast<std::uint64_t>(dims[5]);
  sizes.ComponentBytes = static_cast<std::uint64_t>(bitpix / 8);
  sizes.DataOffset = static_cast<std::uint64_t>(offset);
  // A 2-D image has no slice thickness to check.
  double spacing[3] = { sizes.Spacing[0], rank >= 2 ? sizes.Spacing[1] : 1.0, rank >= 3 ? sizes.Spacing[2] : 1.0 };
  return CheckSpacing(spacing, problem);
}

//------------------------------------------------------------------------------
bool vtkShadeKitVolumeHeader::ParseINR(const char* head, size_t size, Sizes& sizes, std::string& problem)
{
  sizes = Sizes();
  const std::string text(head, size);
  if (text.rfind("#INRIMAGE-4#{", 0) != 0)
  {
    problem = "it is not an INR image (no #INRIMAGE-4#{ header)";
    return false;
  }
  // The header ends with the first line that starts with "##}"; the voxels follow that line.
  const size_t mark = text.find("\n##}");
  const size_t newline = mark == std::string::npos ? mark : text.find('\n', mark + 1);
  if (newline == std::string::npos)
  {
    problem = "its INR header has no end (a line starting with ##})";
    return false;
  }
  const size_t end = mark + 1;
  sizes.DataOffset = newline + 1;
  // Read as CGAL's ImageIO reads it, so that only headers it accepts reach it (it leaks its list
  // of comment lines when it rejects a header after them): fields up to the first empty or '#'
  // line (the first line is the magic), keys exactly as written, lines of at most 256 bytes.
  std::istringstream lines(text.substr(0, end));
  std::string line, type, cpu;
  std::uint64_t bits = 0;
  bool haveX = false, haveY = false;
  std::getline(lines, line); // #INRIMAGE-4#{
  while (std::getline(lines, line))
  {
    if (line.size() > 256)
    {
      problem = "its INR header has a line longer than 256 bytes";
      return false;
    }
    if (line.empty() || line[0] == '#')
    {
      break;
    }
    const size_t equals = line.find('=');
    if (equals == std::string::npos)
    {
      continue;
    }
    const std::string key = line.substr(0, equals), value = Trim(line.substr(equals + 1));
    std::uint64_t count = 0;
    const auto count_of = [&](const char* what, std::uint64_t& target)
    {
      if (!ParseCount(value, 1ull << 40, count) || count == 0)
      {
        problem = std::string("its INR header's ") + what + " is '" + value + "' (expected a positive count)";
        return false;
      }
      target = count;
      return true;
    };
    if (key == "XDIM" && !(haveX = count_of("XDIM", sizes.Dimensions[0])))
      return false;
    if (key == "YDIM" && !(haveY = count_of("YDIM", sizes.Dimensions[1])))
      return false;
    if (key == "ZDIM" && !count_of("ZDIM", sizes.Dimensions[2]))
      return false;
    if (key == "VDIM" && !count_of("VDIM", sizes.Components))
      return false;
    if (key == "PIXSIZE")
    {
      // "32 bits"
      if (!ParseCount(value.substr(0, value.find(' ')), 64, bits) ||
          (bits != 8 && bits != 16 && bits != 32 && bits != 64) || value != std::to_string(bits) + " bits")
      {
        problem = "its INR header's PIXSIZE is '" + value + "'";
        return false;
      }
    }
    if (key == "TYPE")
    {
      type = value;
    }
    if (key == "CPU")
    {
      cpu = value;
    }
    if (key == "VX" || key == "VY" || key == "VZ")
    {
      std::vector<double> v;
      if (!ParseNumbers(value, v) || v.size() != 1)
      {
        problem = "its INR header's " + key + " is '" + value + "' (expected a number)";
        return false;
      }
      sizes.Spacing[key[1] - 'X'] = v[0];
    }
  }
  if (!haveX || !haveY)
  {
    problem = "its INR header does not give XDIM and YDIM";
    return false;
  }
  if (type != "float" && type != "signed fixed" && type != "unsigned fixed")
  {
    problem = "its INR header's TYPE is '" + type + "' (float, signed fixed or unsigned fixed)";
    return false;
  }
  if (cpu != "decm" && cpu != "alpha" && cpu != "pc" && cpu != "sun" && cpu != "sgi")
  {
    problem = "its INR header's CPU (byte order) is '" + cpu + "' (decm, alpha, pc, sun or sgi)";
    return false;
  }
  if (bits == 0)
  {
    bits = type == "float" ? 32 : 8;
  }
  sizes.ComponentBytes = bits / 8;
  return CheckSpacing(sizes.Spacing, problem);
}

//------------------------------------------------------------------------------
bool vtkShadeKitVolumeHeader::ParseMetaImage(const char* head, size_t size, Sizes& sizes, std::string& problem)
{
  sizes = Sizes();
  const std::string text(head, size);
  size_t position = 0;
  std::uint64_t rank = 0;
  bool haveDims = false, haveType = false, haveFile = false;
  std::vector<double> dims;
  while (position < text.size() && !haveFile)
  {
    size_t newline = text.find('\n', position);
    if (newline == std::string::npos)
    {
      newline = text.size();
    }
    const std::string line = text.substr(position, newline - position);
    position = std::min(text.size(), newline + 1);
    const size_t equals = line.find('=');
    if (Trim(line).empty())
    {
      continue;
    }
    if (equals == std::string::npos)
    {
      problem = "its MetaImage header has a line without '=': '" + Trim(line).substr(0, 60) + "'";
      return false;
    }
    const std::string key = Trim(line.substr(0, equals)), value = Trim(line.substr(equals + 1));
    std::vector<double> numbers;
    const bool numeric = ParseNumbers(value, numbers);
    if (key == "NDims")
    {
      if (!ParseCount(value, 100, rank) || rank < 1 || rank > 3)
      {
        problem = "its MetaImage NDims is '" + value + "' (only 1 to 3 dimensions are read)";
        return false;
      }
    }
    else if (key == "DimSize")
    {
      if (!numeric || numbers.empty() || numbers.size() > 3)
      {
        problem = "its MetaImage DimSize is '" + value + "'";
        return false;
      }
      dims = numbers;
      haveDims = true;
    }
    else if (key == "ElementSpacing" || key == "ElementSize")
    {
      if (!numeric || numbers.empty() || numbers.size() > 3)
      {
        problem = "its MetaImage " + key + " is '" + value + "'";
        return false;
      }
      if (key == "ElementSpacing" || sizes.Spacing[0] == 1.0) // ElementSpacing wins
      {
        std::copy(numbers.begin(), numbers.end(), sizes.Spacing);
      }
    }
    else if (key == "TransformMatrix" || key == "Rotation" || key == "Orientation")
    {
      if (!numeric || (numbers.size() != 9 && numbers.size() != rank * rank))
      {
        problem = "its MetaImage " + key + " is '" + value + "' (expected NDims x NDims numbers)";
        return false;
      }
      if (numbers.size() == 9)
      {
        // MetaIO lists the direction of axis 0 first (ITK's convention): a column-major matrix.
        for (int r = 0; r < 3; ++r)
          for (int c = 0; c < 3; ++c)
            sizes.Direction[3 * r + c] = numbers[static_cast<size_t>(3 * c + r)];
        sizes.HasDirection = true;
      }
    }
    else if (key == "ElementNumberOfChannels")
    {
      if (!ParseCount(value, 4096, sizes.Components) || sizes.Components == 0)
      {
        problem = "its MetaImage ElementNumberOfChannels is '" + value + "'";
        return false;
      }
    }
    else if (key == "ElementType")
    {
      const struct
      {
        const char* Name;
        std::uint64_t Bytes;
      } types[] = { { "MET_CHAR", 1 },  { "MET_UCHAR", 1 },  { "MET_SHORT", 2 },     { "MET_USHORT", 2 },
                    { "MET_INT", 4 },   { "MET_UINT", 4 },   { "MET_LONG", 4 },      { "MET_ULONG", 4 },
                    { "MET_FLOAT", 4 }, { "MET_DOUBLE", 8 }, { "MET_LONG_LONG", 8 }, { "MET_ULONG_LONG", 8 } };
      haveType = false;
      for (const auto& t : types)
      {
        if (value == t.Name)
        {
          sizes.ComponentBytes = t.Bytes;
          haveType = true;
        }
      }
      if (!haveType)
      {
        problem = "its MetaImage ElementType '" + value + "' is not supported";
        return false;
      }
    }
    else if (key == "CompressedData")
    {
      sizes.Compressed = Lower(value) == "true";
    }
    else if (key == "HeaderSize")
    {
      std::uint64_t skip = 0;
      if (ParseCount(value, 1ull << 40, skip))
      {
        sizes.DataOffset = skip;
      }
    }
    else if (key == "ElementDataFile")
    {
      haveFile = true;
      if (value != "LOCAL" && value != "Local" && value != "local")
      {
        if (value.empty() || value.find('/') != std::string::npos || value == "LIST" || value == "." || value == ".." ||
            value.find('%') != std::string::npos || value.find(' ') != std::string::npos)
        {
          problem = "its MetaImage ElementDataFile '" + value +
            "' is not supported (LOCAL, or one file name in the header's folder)";
          return false;
        }
        sizes.DataFile = value;
      }
      else
      {
        sizes.DataOffset = position;
      }
    }
  }
  if (!haveFile)
  {
    problem = "its MetaImage header has no ElementDataFile line (it must end the header)";
    return false;
  }
  if (!haveDims || !haveType || rank == 0 || dims.size() != rank)
  {
    problem = "its MetaImage header does not give NDims, DimSize (one per dimension) and ElementType";
    return false;
  }
  for (size_t k = 0; k < dims.size(); ++k)
  {
    if (!(dims[k] >= 1) || dims[k] > 1e12 || dims[k] != std::floor(dims[k]))
    {
      problem = "its MetaImage DimSize along " + std::string(1, "xyz"[k]) + " is not a positive whole number";
      return false;
    }
    sizes.Dimensions[k] = static_cast<std::uint64_t>(dims[k]);
  }
  double spacing[3] = { sizes.Spacing[0], rank >= 2 ? sizes.Spacing[1] : 1.0, rank >= 3 ? sizes.Spacing[2] : 1.0 };
  return CheckSpacing(spacing, problem);
}
