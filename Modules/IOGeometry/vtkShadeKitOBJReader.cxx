#include "vtkShadeKitOBJReader.h"

#include "vtkCellArray.h"
#include "vtkFloatArray.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkShadeKitInputFile.h"
#include "vtkShadeKitPolygonBuilder.h"
#include "vtkShadeKitTextScanner.h"

#include <array>
#include <cmath>
#include <unordered_map>
#include <vector>

vtkStandardNewMacro(vtkShadeKitOBJReader);

namespace
{
// One face corner: indices (0-based, -1 when absent) into the positions, texture coordinates
// and normals read so far.
struct Corner
{
  long long Position = -1, Texture = -1, Normal = -1;
  bool operator==(const Corner& o) const
  {
    return this->Position == o.Position && this->Texture == o.Texture && this->Normal == o.Normal;
  }
};

struct CornerHash
{
  size_t operator()(const Corner& c) const
  {
    return static_cast<size_t>(c.Position) * 2654435761u ^ static_cast<size_t>(c.Texture + 1) * 40503u ^
      static_cast<size_t>(c.Normal + 1) * 97u;
  }
};

// Distinct corners become points: most positions pair with one (texture, normal) only, so the
// first pairing of each position is kept in a flat array and only the others in a hash map.
class CornerPoints
{
public:
  vtkIdType Find(const Corner& c, bool& isNew)
  {
    if (static_cast<size_t>(c.Position) >= this->First.size())
    {
      this->First.resize(static_cast<size_t>(c.Position) + 1);
    }
    Entry& first = this->First[static_cast<size_t>(c.Position)];
    isNew = false;
    if (first.Id < 0)
    {
      first = { c, this->Count };
      isNew = true;
      return this->Count++;
    }
    if (first.Key == c)
    {
      return first.Id;
    }
    const auto found = this->Others.find(c);
    if (found != this->Others.end())
    {
      return found->second;
    }
    this->Others.emplace(c, this->Count);
    isNew = true;
    return this->Count++;
  }

private:
  struct Entry
  {
    Corner Key;
    vtkIdType Id = -1;
  };
  std::vector<Entry> First;
  std::unordered_map<Corner, vtkIdType, CornerHash> Others;
  vtkIdType Count = 0;
};
} // namespace

//------------------------------------------------------------------------------
bool vtkShadeKitOBJReader::Parse(const char* data, size_t size, vtkPolyData* output)
{
  this->Material = vtkShadeKitFileMaterial();
  vtkShadeKitTextScanner text(data, data + size);
  text.SetCommentCharacter('#');
  std::vector<float> positions, normals, textures; // as read: 3, 3 and 2 per element
  vtkNew<vtkFloatArray> points, pointNormals, pointTextures;
  points->SetNumberOfComponents(3);
  pointNormals->SetNumberOfComponents(3);
  pointNormals->SetName("Normals");
  pointTextures->SetNumberOfComponents(2);
  pointTextures->SetName("TCoords");
  bool everyPointHasNormal = true, everyPointHasTexture = true;
  CornerPoints cornerPoints;
  vtkShadeKitPolygonBuilder faces(size / 2 + 1); // a vertex takes at least "v 0 0 0"
  std::string library, used;
  size_t libraryLine = 0;
  std::string_view word;
  std::vector<vtkIdType> face;

  // Up to `allowed` numbers on the line, at least `minimum`; the first `keep` are stored (padded
  // with zeros: "vt u" has v = 0).
  auto readNumbers = [&](std::vector<float>& into, int minimum, int keep, int allowed, const char* what)
  {
    const size_t line = text.GetLine();
    int got = 0;
    std::string_view token;
    while (got < allowed && text.Word(token))
    {
      double value = 0;
      const auto status = vtkShadeKitTextScanner::ParseDouble(token, value);
      if (status != vtkShadeKitTextScanner::NumberStatus::Ok)
      {
        return this->FailAt(line, std::string(what) + ": " + vtkShadeKitTextScanner::Describe(status, token));
      }
      if (!FitsFloat(value))
      {
        return this->FailAt(
          line, std::string(what) + ": '" + std::string(token.substr(0, 32)) + "' is beyond the range of a float");
      }
      if (got < keep)
      {
        into.push_back(static_cast<float>(value));
      }
      ++got;
    }
    if (got < minimum)
    {
      return this->FailAt(
        line, std::string(what) + " needs " + std::to_string(minimum) + " numbers, found " + std::to_string(got));
    }
    for (; got < keep; ++got)
    {
      into.push_back(0.0f);
    }
    return true;
  };
  // "v/t/n" -> corner; false with a message naming the line.
  auto parseCorner = [&](std::string_view token, Corner& corner)
  {
    const size_t line = text.GetLine();
    long long* const fields[] = { &corner.Position, &corner.Texture, &corner.Normal };
    const size_t counts[] = { positions.size() / 3, textures.size() / 2, normals.size() / 3 };
    const char* const names[] = { "vertex", "texture coordinate", "normal" };
    const char* const plurals[] = { "vertices", "texture coordinates", "normals" };
    size_t start = 0;
    for (int f = 0; f < 3; ++f)
    {
      const size_t slash = token.find('/', start);
      const std::string_view part =
        token.substr(start, slash == std::string_view::npos ? std::string_view::npos : slash - start);
      if (!part.empty())
      {
        long long index = 0;
        const auto status = vtkShadeKitTextScanner::ParseInteger(part, index);
        if (status != vtkShadeKitTextScanner::NumberStatus::Ok)
        {
          return this->FailAt(line,
                              "face corner '" + std::string(token.substr(0, 32)) +
                                "': " + vtkShadeKitTextScanner::Describe(status, part));
        }
        const long long defined = static_cast<long long>(counts[f]);
        if (index == 0)
        {
          return this->FailAt(line,
                              std::string("face corner '") + std::string(token.substr(0, 32)) + "': " + names[f] +
                                " index 0 (OBJ counts from 1)");
        }
        const long long resolved = index > 0 ? index - 1 : defined + index;
        if (resolved < 0 || resolved >= defined)
        {
          return this->FailAt(line,
                              std::string("face corner '") + std::string(token.substr(0, 32)) + "' refers to " +
                                names[f] + " " + std::to_string(index) + ", but " + std::to_string(defined) + " " +
                                (defined == 1 ? std::string(names[f]) + " is" : std::string(plurals[f]) + " are") +
                                " defined before this line");
        }
        *fields[f] = resolved;
      }
      else if (f == 0)
      {
        return this->FailAt(line, "face corner '" + std::string(token.substr(0, 32)) + "' has no vertex index");
      }
      if (slash == std::string_view::npos)
      {
        break;
      }
      start = slash + 1;
      if (f == 2)
      {
        return this->FailAt(line, "face corner '" + std::string(token.substr(0, 32)) + "' has more than 3 indices");
      }
    }
    return true;
  };

  for (bool more = !text.AtEnd(); more; more = text.NextLine())
  {
    if (!text.Word(word))
    {
      continue;
    }
    const size_t line = text.GetLine();
    if (word == "v")
    {
      if (!readNumbers(positions, 3, 3, 7, "vertex")) // x y z [w], or x y z r g b
      {
        return false;
      }
    }
    else if (word == "vn")
    {
      if (!readNumbers(normals, 3, 3, 3, "normal"))
      {
        return false;
      }
    }
    else if (word == "vt")
    {
      if (!readNumbers(textures, 1, 2, 3, "texture coordinate"))
      {
        return false;
      }
    }
    else if (word == "f")
    {
      face.clear();
      std::string_view token;
      while (text.Word(token))
      {
        Corner corner;
        if (!parseCorner(token, corner))
        {
          return false;
        }
        bool isNew = false;
        const vtkIdType id = cornerPoints.Find(corner, isNew);
        if (isNew)
        {
          const float noNormal[3] = { 0, 0, 0 }, noTexture[2] = { 0, 0 };
          points->InsertNextTypedTuple(&positions[static_cast<size_t>(corner.Position) * 3]);
          pointNormals->InsertNextTypedTuple(corner.Normal >= 0 ? &normals[static_cast<size_t>(corner.Normal) * 3]
                                                                : noNormal);
          pointTextures->InsertNextTypedTuple(corner.Texture >= 0 ? &textures[static_cast<size_t>(corner.Texture) * 2]
                                                                  : noTexture);
          everyPointHasNormal = everyPointHasNormal && corner.Normal >= 0;
          everyPointHasTexture = everyPointHasTexture && corner.Texture >= 0;
        }
        face.push_back(id);
      }
      if (face.size() < 3)
      {
        return this->FailAt(line, "a face with " + std::to_string(face.size()) + " corners; a face needs at least 3");
      }
      faces.Add(face.data(), face.size());
    }
    else if (word == "mtllib" && library.empty())
    {
      library = std::string(text.RestOfLine());
      libraryLine = line;
    }
    else if (word == "usemtl" && used.empty())
    {
      used = std::string(text.RestOfLine());
    }
    // Anything else (o, g, s, l, p, vp, curves...) is not a polygon: ignored.
  }

  if (positions.empty())
  {
    return this->Fail("no vertices ('v' lines): not an OBJ mesh");
  }
  Assemble(output, points, faces, nullptr, everyPointHasNormal ? pointNormals.Get() : nullptr,
           everyPointHasTexture ? pointTextures.Get() : nullptr);
  return library.empty() || !this->ReadMaterial || this->ParseMaterialLibrary(library, used, libraryLine);
}

//------------------------------------------------------------------------------
// The first material the faces use (`usemtl`), or the library's first when none is named.
bool vtkShadeKitOBJReader::ParseMaterialLibrary(const std::string& reference, const std::string& used,
                                                size_t libraryLine)
{
  std::string path, contents, problem;
  if (!this->ResolveNamedFile(reference, path, problem) ||
      !vtkShadeKitInputFile::Read(path, "material library", vtkShadeKitInputFile::MaterialLimit, contents, problem))
  {
    return this->FailAt(libraryLine, "its material library '" + reference + "': " + problem);
  }
  vtkShadeKitTextScanner text(contents.data(), contents.data() + contents.size());
  text.SetCommentCharacter('#');
  vtkShadeKitFileMaterial material;
  bool inWanted = false;
  std::string_view key;
  for (bool more = !text.AtEnd(); more; more = text.NextLine())
  {
    if (!text.Word(key))
    {
      continue;
    }
    const size_t line = text.GetLine();
    if (key == "newmtl")
    {
      if (inWanted)
      {
        break; // the wanted material is complete
      }
      const std::string name(text.RestOfLine());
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
    auto readNumbers = [&](double* out, int count)
    {
      std::string_view token;
      for (int i = 0; i < count; ++i)
      {
        const auto status = text.Word(token) ? vtkShadeKitTextScanner::ParseDouble(token, out[i])
                                             : vtkShadeKitTextScanner::NumberStatus::Missing;
        if (status != vtkShadeKitTextScanner::NumberStatus::Ok || !FitsFloat(out[i]))
        {
          this->ErrorMessage = this->FileName + ":" + std::to_string(libraryLine) + ": its material library " + path +
            ":" + std::to_string(line) + ": '" + std::string(key) + "' expects " + std::to_string(count) +
            " finite number" + (count > 1 ? "s" : "");
          return false;
        }
      }
      return true;
    };
    std::array<double, 3>* colour = nullptr;
    bool* has = nullptr;
    if (key == "Ka")
    {
      colour = &material.Ambient;
      has = &material.HasAmbient;
    }
    else if (key == "Kd")
    {
      colour = &material.Diffuse;
      has = &material.HasDiffuse;
    }
    else if (key == "Ks")
    {
      colour = &material.Specular;
      has = &material.HasSpecular;
    }
    else if (key == "Ke")
    {
      colour = &material.Emission;
      has = &material.HasEmission;
    }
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
    else if (key == "map_Kd")
    {
      // Options (-s 1 1 1, -clamp on, ...) come first: the file is the last word.
      std::string_view word, last;
      while (text.Word(word))
      {
        last = word;
      }
      std::string resolved, refusal;
      if (last.empty() || !this->ResolveNamedFile(std::string(last), resolved, refusal) ||
          !vtkShadeKitInputFile::Check(resolved, "texture image", vtkShadeKitInputFile::ImageLimit, refusal))
      {
        this->ErrorMessage = this->FileName + ":" + std::to_string(libraryLine) + ": its material library " + path +
          ":" + std::to_string(line) + ": map_Kd " +
          (last.empty() ? "names no file" : "'" + std::string(last) + "': " + refusal);
        return false;
      }
      material.DiffuseMap = resolved;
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
    return this->FailAt(libraryLine, "material '" + used + "' is not in " + path);
  }
  this->Material = material;
  return true;
}
