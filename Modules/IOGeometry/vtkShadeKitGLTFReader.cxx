#include "vtkShadeKitGLTFReader.h"

#include "vtkCellArray.h"
#include "vtkFloatArray.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkShadeKitInputFile.h"
#include "vtkShadeKitPolygonBuilder.h"

#include <nlohmann/json.hpp>

// tinygltf as a library of this module: no image decoding (textures are OpenImageIO's job), no
// file access of its own (every read goes through the callbacks below), nlohmann's JSON.
#define TINYGLTF_IMPLEMENTATION
#define TINYGLTF_NO_STB_IMAGE
#define TINYGLTF_NO_STB_IMAGE_WRITE
#define TINYGLTF_NO_EXTERNAL_IMAGE
#define TINYGLTF_NO_INCLUDE_JSON
#define TINYGLTF_NO_FS
#include <tiny_gltf.h>

#include <array>
#include <cmath>
#include <cstring>
#include <limits>
#include <vector>

vtkStandardNewMacro(vtkShadeKitGLTFReader);

namespace
{
using Matrix = std::array<double, 16>; // column-major, as glTF writes it

const Matrix Identity = { 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1 };

Matrix Multiply(const Matrix& a, const Matrix& b)
{
  Matrix m{};
  for (int c = 0; c < 4; ++c)
  {
    for (int r = 0; r < 4; ++r)
    {
      double sum = 0;
      for (int k = 0; k < 4; ++k)
      {
        sum += a[k * 4 + r] * b[c * 4 + k];
      }
      m[c * 4 + r] = sum;
    }
  }
  return m;
}

// The node's local matrix: `matrix`, or translation * rotation * scale.
bool LocalMatrix(const tinygltf::Node& node, Matrix& m, std::string& problem)
{
  auto finite = [](const std::vector<double>& v)
  {
    for (double x : v)
    {
      if (!std::isfinite(x))
      {
        return false;
      }
    }
    return true;
  };
  if (!finite(node.matrix) || !finite(node.translation) || !finite(node.rotation) || !finite(node.scale))
  {
    problem = "has a non-finite transform";
    return false;
  }
  if (!node.matrix.empty())
  {
    if (node.matrix.size() != 16)
    {
      problem = "has a matrix of " + std::to_string(node.matrix.size()) + " numbers (expected 16)";
      return false;
    }
    std::copy(node.matrix.begin(), node.matrix.end(), m.begin());
    return true;
  }
  if ((!node.translation.empty() && node.translation.size() != 3) ||
      (!node.rotation.empty() && node.rotation.size() != 4) || (!node.scale.empty() && node.scale.size() != 3))
  {
    problem = "has a translation, rotation or scale of the wrong length";
    return false;
  }
  double t[3] = { 0, 0, 0 }, q[4] = { 0, 0, 0, 1 }, s[3] = { 1, 1, 1 };
  std::copy(node.translation.begin(), node.translation.end(), t);
  std::copy(node.rotation.begin(), node.rotation.end(), q);
  std::copy(node.scale.begin(), node.scale.end(), s);
  const double length = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
  if (length > 0)
  {
    for (double& c : q)
    {
      c /= length;
    }
  }
  const double x = q[0], y = q[1], z = q[2], w = q[3];
  const double r[9] = { 1 - 2 * (y * y + z * z), 2 * (x * y + z * w),     2 * (x * z - y * w),       // column 0
                        2 * (x * y - z * w),     1 - 2 * (x * x + z * z), 2 * (y * z + x * w),       // column 1
                        2 * (x * z + y * w),     2 * (y * z - x * w),     1 - 2 * (x * x + y * y) }; // column 2
  m = Identity;
  for (int c = 0; c < 3; ++c)
  {
    for (int row = 0; row < 3; ++row)
    {
      m[c * 4 + row] = r[c * 3 + row] * s[c];
    }
  }
  m[12] = t[0];
  m[13] = t[1];
  m[14] = t[2];
  return true;
}

size_t ComponentSize(int componentType)
{
  switch (componentType)
  {
    case TINYGLTF_COMPONENT_TYPE_BYTE:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
      return 1;
    case TINYGLTF_COMPONENT_TYPE_SHORT:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT:
      return 2;
    case TINYGLTF_COMPONENT_TYPE_INT:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT:
    case TINYGLTF_COMPONENT_TYPE_FLOAT:
      return 4;
    default:
      return 0;
  }
}

int ComponentCount(int type)
{
  switch (type)
  {
    case TINYGLTF_TYPE_SCALAR:
      return 1;
    case TINYGLTF_TYPE_VEC2:
      return 2;
    case TINYGLTF_TYPE_VEC3:
      return 3;
    case TINYGLTF_TYPE_VEC4:
      return 4;
    default:
      return 0;
  }
}

// The bytes of one accessor, checked: where its elements start, their stride and count.
struct AccessorView
{
  const unsigned char* First = nullptr;
  size_t Stride = 0;
  size_t Count = 0;
  int ComponentType = 0;
  int Components = 0;
};

bool ViewAccessor(const tinygltf::Model& model, int index, const char* role, AccessorView& view, std::string& problem)
{
  const std::string name = std::string(role) + " accessor " + std::to_string(index);
  if (index < 0 || static_cast<size_t>(index) >= model.accessors.size())
  {
    problem = name + " does not exist (the file has " + std::to_string(model.accessors.size()) + ")";
    return false;
  }
  const tinygltf::Accessor& accessor = model.accessors[static_cast<size_t>(index)];
  if (accessor.sparse.isSparse)
  {
    problem = name + " is sparse (not supported)";
    return false;
  }
  const size_t componentSize = ComponentSize(accessor.componentType);
  const int components = ComponentCount(accessor.type);
  if (componentSize == 0 || components == 0)
  {
    problem = name + " has an unsupported type or component type";
    return false;
  }
  if (accessor.bufferView < 0 || static_cast<size_t>(accessor.bufferView) >= model.bufferViews.size())
  {
    problem = name + " refers to buffer view " + std::to_string(accessor.bufferView) + ", which does not exist";
    return false;
  }
  const tinygltf::BufferView& bufferView = model.bufferViews[static_cast<size_t>(accessor.bufferView)];
  if (bufferView.buffer < 0 || static_cast<size_t>(bufferView.buffer) >= model.buffers.size())
  {
    problem = "buffer view " + std::to_string(accessor.bufferView) + " refers to buffer " +
      std::to_string(bufferView.buffer) + ", which does not exist";
    return false;
  }
  const tinygltf::Buffer& buffer = model.buffers[static_cast<size_t>(bufferView.buffer)];
  const size_t bufferSize = buffer.data.size();
  if (bufferView.byteOffset > bufferSize || bufferView.byteLength > bufferSize - bufferView.byteOffset)
  {
    problem = "buffer view " + std::to_string(accessor.bufferView) + " (bytes " +
      std::to_string(bufferView.byteOffset) + " + " + std::to_string(bufferView.byteLength) +
      ") runs past the end of buffer " + std::to_string(bufferView.buffer) + " (" + std::to_string(bufferSize) +
      " bytes)";
    return false;
  }
  const size_t element = componentSize * static_cast<size_t>(components);
  const size_t stride = bufferView.byteStride ? bufferView.byteStride : element;
  if (stride < element || stride % componentSize != 0)
  {
    problem = "buffer view " + std::to_string(accessor.bufferView) + " has a byte stride of " + std::to_string(stride) +
      ", too small or misaligned for " + name + " (" + std::to_string(element) + " bytes an element)";
    return false;
  }
  if (accessor.count == 0)
  {
    problem = name + " has no elements";
    return false;
  }
  // byteOffset + stride * (count - 1) + element <= byteLength, without overflow.
  const size_t room = bufferView.byteLength;
  if (accessor.byteOffset > room || element > room - accessor.byteOffset ||
      (accessor.count - 1) > (room - accessor.byteOffset - element) / stride)
  {
    problem = name + " (" + std::to_string(accessor.count) + " elements of " + std::to_string(element) +
      " bytes, stride " + std::to_string(stride) + ", from byte " + std::to_string(accessor.byteOffset) +
      ") runs past the end of its buffer view (" + std::to_string(room) + " bytes)";
    return false;
  }
  view.First = buffer.data.data() + bufferView.byteOffset + accessor.byteOffset;
  view.Stride = stride;
  view.Count = accessor.count;
  view.ComponentType = accessor.componentType;
  view.Components = components;
  return true;
}

// Floats of a FLOAT accessor with `components` components: POSITION, NORMAL, TEXCOORD_0.
bool ReadFloats(const tinygltf::Model& model, int index, const char* role, int components, std::vector<float>& values,
                std::string& problem)
{
  AccessorView view;
  if (!ViewAccessor(model, index, role, view, problem))
  {
    return false;
  }
  if (view.ComponentType != TINYGLTF_COMPONENT_TYPE_FLOAT || view.Components != components)
  {
    problem = std::string(role) + " accessor " + std::to_string(index) + " must hold " + std::to_string(components) +
      "-component floats";
    return false;
  }
  values.resize(view.Count * static_cast<size_t>(components));
  for (size_t i = 0; i < view.Count; ++i)
  {
    std::memcpy(&values[i * static_cast<size_t>(components)], view.First + i * view.Stride,
                sizeof(float) * static_cast<size_t>(components));
  }
  return true;
}

bool ReadIndices(const tinygltf::Model& model, int index, size_t vertices, std::vector<std::uint32_t>& values,
                 std::string& problem)
{
  AccessorView view;
  if (!ViewAccessor(model, index, "indices", view, problem))
  {
    return false;
  }
  if (view.Components != 1 ||
      (view.ComponentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE &&
       view.ComponentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT &&
       view.ComponentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT))
  {
    problem = "indices accessor " + std::to_string(index) + " must hold unsigned byte, short or int scalars";
    return false;
  }
  values.resize(view.Count);
  for (size_t i = 0; i < view.Count; ++i)
  {
    const unsigned char* p = view.First + i * view.Stride;
    std::uint32_t v = 0;
    if (view.ComponentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE)
    {
      v = *p;
    }
    else if (view.ComponentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT)
    {
      std::uint16_t s;
      std::memcpy(&s, p, 2);
      v = s;
    }
    else
    {
      std::memcpy(&v, p, 4);
    }
    if (v >= vertices)
    {
      problem = "indices accessor " + std::to_string(index) + ": index " + std::to_string(i) + " is " +
        std::to_string(v) + ", but the primitive has " + std::to_string(vertices) + " vertices";
      return false;
    }
    values[i] = v;
  }
  return true;
}

// --- tinygltf's file callbacks: every buffer it loads comes through the reader ---------------
bool BufferExists(const std::string& path, void* reader)
{
  return static_cast<vtkShadeKitGLTFReader*>(reader)->BufferExists(path);
}

std::string SamePath(const std::string& path, void*)
{
  return path;
}

bool ReadBuffer(std::vector<unsigned char>* out, std::string* err, const std::string& path, void* reader)
{
  std::string contents, problem;
  if (!static_cast<vtkShadeKitGLTFReader*>(reader)->ReadBuffer(path, contents, problem))
  {
    if (err)
    {
      *err = problem;
    }
    return false;
  }
  out->assign(contents.begin(), contents.end());
  return true;
}

bool NeverWrite(std::string* err, const std::string&, const std::vector<unsigned char>&, void*)
{
  if (err)
  {
    *err = "ShadeKit does not write glTF files";
  }
  return false;
}

// Images are not decoded here (nor read from files): textures come through OpenImageIO.
bool KeepImageUndecoded(tinygltf::Image*, const int, std::string*, std::string*, int, int, const unsigned char*, int,
                        void*)
{
  return true;
}

// tinygltf's first message line, with any long data URI it quotes cut short.
std::string FirstLine(const std::string& text)
{
  std::string line = text.substr(0, text.find('\n'));
  while (!line.empty() && (line.back() == '\r' || line.back() == ' '))
  {
    line.pop_back();
  }
  for (size_t at = line.find("data:"); at != std::string::npos; at = line.find("data:", at + 5))
  {
    size_t end = at;
    while (end < line.size() && line[end] != ' ' && line[end] != '\'')
    {
      ++end;
    }
    if (end - at > 40)
    {
      line.replace(at, end - at, line.substr(at, 32) + "... (" + std::to_string(end - at) + " characters)");
    }
  }
  return line;
}

// The size of the data a base64 data URI holds, or -1 when it is not valid base64.
long long DataURIBytes(const std::string& uri)
{
  const size_t comma = uri.find(',');
  if (comma == std::string::npos || uri.rfind(";base64", comma) == std::string::npos)
  {
    return -1;
  }
  size_t characters = 0, padding = 0;
  for (size_t i = comma + 1; i < uri.size(); ++i)
  {
    const char c = uri[i];
    const bool digit =
      (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '+' || c == '/';
    if (c == '=')
    {
      ++padding;
    }
    else if (!digit || padding > 0)
    {
      return -1;
    }
    ++characters;
  }
  if (characters % 4 != 0 || padding > 2)
  {
    return -1;
  }
  return static_cast<long long>(characters / 4 * 3 - padding);
}

// Before tinygltf: each buffer's data URI against its byteLength, so that the message says which
// is wrong (tinygltf says only that the URI failed to decode, and quotes all of it).
bool CheckDataURIs(const char* text, size_t size, std::string& problem)
{
  const nlohmann::json root = nlohmann::json::parse(text, text + size, nullptr, false);
  if (root.is_discarded() || !root.is_object())
  {
    return true; // tinygltf reports the syntax
  }
  const auto buffers = root.find("buffers");
  if (buffers == root.end() || !buffers->is_array())
  {
    return true;
  }
  for (size_t i = 0; i < buffers->size(); ++i)
  {
    const nlohmann::json& buffer = (*buffers)[i];
    if (!buffer.is_object() || !buffer.contains("uri") || !buffer["uri"].is_string())
    {
      continue;
    }
    const std::string& uri = buffer["uri"].get_ref<const std::string&>();
    if (uri.compare(0, 5, "data:") != 0)
    {
      continue;
    }
    const long long bytes = DataURIBytes(uri);
    if (bytes < 0)
    {
      problem = "buffer " + std::to_string(i) + ": its data URI is not valid base64 (only base64 data URIs are read)";
      return false;
    }
    if (buffer.contains("byteLength") && buffer["byteLength"].is_number_unsigned() &&
        buffer["byteLength"].get<unsigned long long>() > static_cast<unsigned long long>(bytes))
    {
      problem = "buffer " + std::to_string(i) + " declares byteLength " +
        std::to_string(buffer["byteLength"].get<unsigned long long>()) + ", but its data URI holds " +
        std::to_string(bytes) + " bytes";
      return false;
    }
  }
  return true;
}
} // namespace

//------------------------------------------------------------------------------
bool vtkShadeKitGLTFReader::BufferExists(const std::string& written) const
{
  // tinygltf tries the URI as written, then prefixed with "./": the same file, also when the
  // URI is absolute ("./" + "/etc/passwd").
  const std::string path = written.compare(0, 2, "./") == 0 ? written.substr(2) : written;
  std::string resolved, problem;
  if (!this->ResolveNamedFile(path, resolved, problem))
  {
    this->BufferProblem = "'" + path + "': " + problem;
    return false;
  }
  return true;
}

//------------------------------------------------------------------------------
bool vtkShadeKitGLTFReader::ReadBuffer(const std::string& written, std::string& contents, std::string& problem) const
{
  const std::string path = written.compare(0, 2, "./") == 0 ? written.substr(2) : written;
  std::string resolved;
  if (!this->ResolveNamedFile(path, resolved, problem) ||
      !vtkShadeKitInputFile::Read(resolved, "glTF buffer", vtkShadeKitInputFile::MeshLimit, contents, problem))
  {
    this->BufferProblem = "'" + path + "': " + problem;
    return false;
  }
  return true;
}

//------------------------------------------------------------------------------
bool vtkShadeKitGLTFReader::TakeMaterial(const tinygltf::Model& model, int index, const std::string& where)
{
  // The first drawn primitive's material, as an OBJ's first used one: its base colour texture,
  // when it is an image file read with TEXCOORD_0 (an embedded data: image is not read).
  if (index < 0 || static_cast<size_t>(index) >= model.materials.size())
  {
    return true;
  }
  this->Material.Present = true;
  this->Material.Name = model.materials[static_cast<size_t>(index)].name;
  const tinygltf::TextureInfo& base = model.materials[static_cast<size_t>(index)].pbrMetallicRoughness.baseColorTexture;
  if (base.index < 0 || base.texCoord != 0)
  {
    return true;
  }
  if (static_cast<size_t>(base.index) >= model.textures.size() ||
      model.textures[static_cast<size_t>(base.index)].source < 0 ||
      static_cast<size_t>(model.textures[static_cast<size_t>(base.index)].source) >= model.images.size())
  {
    return this->Fail(where + "its material's base colour texture " + std::to_string(base.index) +
                      " does not exist or has no image");
  }
  const std::string& uri =
    model.images[static_cast<size_t>(model.textures[static_cast<size_t>(base.index)].source)].uri;
  if (uri.empty() || uri.compare(0, 5, "data:") == 0)
  {
    return true;
  }
  std::string resolved, problem;
  if (!this->ResolveNamedFile(tinygltf::dlib::urldecode(uri), resolved, problem) ||
      !vtkShadeKitInputFile::Check(resolved, "texture image", vtkShadeKitInputFile::ImageLimit, problem))
  {
    return this->Fail(where + "its base colour texture '" + uri + "': " + problem);
  }
  this->Material.DiffuseMap = resolved;
  return true;
}

//------------------------------------------------------------------------------
bool vtkShadeKitGLTFReader::Parse(const char* data, size_t size, vtkPolyData* output)
{
  if (size == 0)
  {
    return this->Fail("the file is empty (expected glTF)");
  }
  if (size >= std::numeric_limits<unsigned int>::max())
  {
    return this->Fail("glTF files of 4 GiB or more are not supported");
  }
  this->BufferProblem.clear();
  const bool binary = size >= 4 && std::memcmp(data, "glTF", 4) == 0;
  const std::string extension = this->FileName.size() >= 4 ? this->FileName.substr(this->FileName.size() - 4) : "";
  if (!binary && (extension == ".glb" || extension == ".GLB"))
  {
    return this->Fail("not a GLB file: it does not start with 'glTF'");
  }
  const char* jsonText = data;
  size_t jsonSize = size;
  if (binary)
  {
    std::uint32_t header[5] = { 0, 0, 0, 0, 0 };
    if (size < 20)
    {
      return this->Fail("a GLB file of " + std::to_string(size) + " bytes is too short for its 20-byte header");
    }
    std::memcpy(header, data, 20);
    if (header[1] != 2)
    {
      return this->Fail("GLB version " + std::to_string(header[1]) + " (ShadeKit reads glTF 2.0, GLB version 2)");
    }
    if (header[2] > size || header[3] > size - 20 || header[4] != 0x4E4F534Au)
    {
      return this->Fail("its GLB header declares " + std::to_string(header[2]) + " bytes and a JSON chunk of " +
                        std::to_string(header[3]) + " for a file of " + std::to_string(size));
    }
    jsonText = data + 20;
    jsonSize = header[3];
  }
  std::string problem;
  if (!CheckDataURIs(jsonText, jsonSize, problem))
  {
    return this->Fail(problem);
  }
  tinygltf::TinyGLTF loader;
  tinygltf::FsCallbacks callbacks{ &::BufferExists, &SamePath, &::ReadBuffer, &NeverWrite, this };
  loader.SetFsCallbacks(callbacks);
  loader.SetImageLoader(&KeepImageUndecoded, nullptr);
  tinygltf::Model model;
  std::string error, warning;
  bool loaded = false;
  try
  {
    // Base folder "": tinygltf hands URIs to the callbacks as written, which resolve them
    // against this file's folder.
    loaded = binary
      ? loader.LoadBinaryFromMemory(&model, &error, &warning, reinterpret_cast<const unsigned char*>(data),
                                    static_cast<unsigned int>(size), "")
      : loader.LoadASCIIFromString(&model, &error, &warning, data, static_cast<unsigned int>(size), "");
  }
  catch (const std::bad_alloc&)
  {
    throw;
  }
  catch (const std::exception& e)
  {
    error = e.what();
  }
  if (!loaded)
  {
    return this->Fail(this->BufferProblem.empty() ? "invalid glTF: " + FirstLine(error.empty() ? warning : error)
                                                  : "cannot read its buffer " + this->BufferProblem);
  }
  // Images are not read; but one outside the allowed folders is refused now, before textures are.
  for (size_t i = 0; i < model.images.size(); ++i)
  {
    const std::string& uri = model.images[i].uri;
    if (!uri.empty() && uri.compare(0, 5, "data:") != 0)
    {
      std::string resolved, refusal;
      const std::string decoded = tinygltf::dlib::urldecode(uri);
      if (!this->ResolveNamedFile(decoded, resolved, refusal) && refusal.find("refused") != std::string::npos)
      {
        return this->Fail("image " + std::to_string(i) + " '" + uri + "': " + refusal);
      }
    }
  }

  // --- The node hierarchy: a forest, checked before it is walked ---------------------------
  const size_t nodeCount = model.nodes.size();
  std::vector<long long> parent(nodeCount, -1);
  for (size_t n = 0; n < nodeCount; ++n)
  {
    for (int child : model.nodes[n].children)
    {
      if (child < 0 || static_cast<size_t>(child) >= nodeCount)
      {
        return this->Fail("node " + std::to_string(n) + " has child " + std::to_string(child) +
                          ", which does not exist");
      }
      if (parent[static_cast<size_t>(child)] >= 0 || static_cast<size_t>(child) == n)
      {
        return this->Fail("node " + std::to_string(child) + " has more than one parent (or is its own child)");
      }
      parent[static_cast<size_t>(child)] = static_cast<long long>(n);
    }
  }
  {
    // With one parent each, a cycle is a chain of parents that returns to where it started.
    std::vector<char> state(nodeCount, 0); // 0 unseen, 1 on the current chain, 2 known acyclic
    for (size_t start = 0; start < nodeCount; ++start)
    {
      long long n = static_cast<long long>(start);
      std::vector<size_t> chain;
      while (n >= 0 && state[static_cast<size_t>(n)] == 0)
      {
        state[static_cast<size_t>(n)] = 1;
        chain.push_back(static_cast<size_t>(n));
        n = parent[static_cast<size_t>(n)];
      }
      if (n >= 0 && state[static_cast<size_t>(n)] == 1)
      {
        return this->Fail("the node hierarchy has a cycle through node " + std::to_string(n));
      }
      for (size_t c : chain)
      {
        state[c] = 2;
      }
    }
  }
  std::vector<int> roots;
  if (!model.scenes.empty())
  {
    const int sceneIndex = model.defaultScene >= 0 ? model.defaultScene : 0;
    if (static_cast<size_t>(sceneIndex) >= model.scenes.size())
    {
      return this->Fail("the default scene " + std::to_string(sceneIndex) + " does not exist");
    }
    roots = model.scenes[static_cast<size_t>(sceneIndex)].nodes;
    for (int r : roots)
    {
      if (r < 0 || static_cast<size_t>(r) >= nodeCount)
      {
        return this->Fail("scene " + std::to_string(sceneIndex) + " names node " + std::to_string(r) +
                          ", which does not exist");
      }
      if (parent[static_cast<size_t>(r)] >= 0)
      {
        return this->Fail("scene " + std::to_string(sceneIndex) + " names node " + std::to_string(r) +
                          ", which is another node's child");
      }
    }
  }
  else
  {
    for (size_t n = 0; n < nodeCount; ++n)
    {
      if (parent[n] < 0)
      {
        roots.push_back(static_cast<int>(n));
      }
    }
  }

  // --- Walk the nodes, gathering each mesh's triangles in world coordinates ----------------
  problem.clear();
  vtkNew<vtkFloatArray> points, normals, textures;
  points->SetNumberOfComponents(3);
  normals->SetNumberOfComponents(3);
  normals->SetName("Normals");
  textures->SetNumberOfComponents(2);
  textures->SetName("TCoords");
  bool everyHasNormals = true, everyHasTextures = true;
  vtkShadeKitPolygonBuilder faces(static_cast<std::uint64_t>(MaximumVertices));
  std::vector<std::pair<int, Matrix>> stack;
  for (auto it = roots.rbegin(); it != roots.rend(); ++it)
  {
    stack.emplace_back(*it, Identity);
  }
  std::vector<float> position, normal, texture;
  std::vector<std::uint32_t> indices;
  while (!stack.empty())
  {
    const auto [nodeIndex, parentMatrix] = stack.back();
    stack.pop_back();
    const tinygltf::Node& node = model.nodes[static_cast<size_t>(nodeIndex)];
    Matrix local;
    if (!LocalMatrix(node, local, problem))
    {
      return this->Fail("node " + std::to_string(nodeIndex) + " " + problem);
    }
    const Matrix world = Multiply(parentMatrix, local);
    for (auto child = node.children.rbegin(); child != node.children.rend(); ++child)
    {
      stack.emplace_back(*child, world);
    }
    if (node.mesh < 0)
    {
      continue;
    }
    if (static_cast<size_t>(node.mesh) >= model.meshes.size())
    {
      return this->Fail("node " + std::to_string(nodeIndex) + " refers to mesh " + std::to_string(node.mesh) +
                        ", which does not exist");
    }
    // Normals transform by the cofactor matrix (the inverse transpose times the determinant);
    // cofactor[c * 3 + r] is the cofactor of row r, column c.
    const double* m = world.data();
    const double cofactor[9] = { m[5] * m[10] - m[6] * m[9], m[6] * m[8] - m[4] * m[10], m[4] * m[9] - m[5] * m[8],
                                 m[9] * m[2] - m[10] * m[1], m[10] * m[0] - m[8] * m[2], m[8] * m[1] - m[9] * m[0],
                                 m[1] * m[6] - m[2] * m[5],  m[2] * m[4] - m[0] * m[6],  m[0] * m[5] - m[1] * m[4] };
    const double determinant = m[0] * cofactor[0] + m[4] * cofactor[3] + m[8] * cofactor[6];
    const bool mirrored = determinant < 0;
    const tinygltf::Mesh& mesh = model.meshes[static_cast<size_t>(node.mesh)];
    for (size_t p = 0; p < mesh.primitives.size(); ++p)
    {
      const tinygltf::Primitive& primitive = mesh.primitives[p];
      const std::string where = "mesh " + std::to_string(node.mesh) + ", primitive " + std::to_string(p) + ": ";
      const int mode = primitive.mode < 0 ? TINYGLTF_MODE_TRIANGLES : primitive.mode;
      if (mode != TINYGLTF_MODE_TRIANGLES && mode != TINYGLTF_MODE_TRIANGLE_STRIP && mode != TINYGLTF_MODE_TRIANGLE_FAN)
      {
        continue; // points and lines have no surface to shade
      }
      const auto positionAttribute = primitive.attributes.find("POSITION");
      if (positionAttribute == primitive.attributes.end())
      {
        return this->Fail(where + "has no POSITION attribute");
      }
      if (!ReadFloats(model, positionAttribute->second, "POSITION", 3, position, problem))
      {
        return this->Fail(where + problem);
      }
      const size_t vertices = position.size() / 3;
      const auto normalAttribute = primitive.attributes.find("NORMAL");
      const bool hasNormals = normalAttribute != primitive.attributes.end();
      if (hasNormals && !ReadFloats(model, normalAttribute->second, "NORMAL", 3, normal, problem))
      {
        return this->Fail(where + problem);
      }
      const auto textureAttribute = primitive.attributes.find("TEXCOORD_0");
      const bool hasTextures = textureAttribute != primitive.attributes.end();
      if (hasTextures && !ReadFloats(model, textureAttribute->second, "TEXCOORD_0", 2, texture, problem))
      {
        return this->Fail(where + problem);
      }
      if (!this->Material.Present && !this->TakeMaterial(model, primitive.material, where))
      {
        return false;
      }
      if ((hasNormals && normal.size() / 3 != vertices) || (hasTextures && texture.size() / 2 != vertices))
      {
        return this->Fail(where + "its attributes have different counts");
      }
      if (primitive.indices >= 0)
      {
        if (!ReadIndices(model, primitive.indices, vertices, indices, problem))
        {
          return this->Fail(where + problem);
        }
      }
      else
      {
        indices.resize(vertices);
        for (size_t i = 0; i < vertices; ++i)
        {
          indices[i] = static_cast<std::uint32_t>(i);
        }
      }
      const vtkIdType base = points->GetNumberOfTuples();
      if (base + static_cast<long long>(vertices) > MaximumVertices)
      {
        return this->Fail("the scene expands to more than " + std::to_string(MaximumVertices) + " vertices");
      }
      everyHasNormals = everyHasNormals && hasNormals;
      everyHasTextures = everyHasTextures && hasTextures;
      for (size_t v = 0; v < vertices; ++v)
      {
        const float* x = &position[v * 3];
        double world3[3];
        for (int r = 0; r < 3; ++r)
        {
          world3[r] = m[r] * x[0] + m[4 + r] * x[1] + m[8 + r] * x[2] + m[12 + r];
          if (!std::isfinite(world3[r]) || !FitsFloat(world3[r]))
          {
            return this->Fail(where + "vertex " + std::to_string(v) +
                              " has a NaN, infinite or out-of-range coordinate");
          }
        }
        points->InsertNextTuple(world3);
        double n[3] = { 0, 0, 0 };
        if (hasNormals)
        {
          const float* given = &normal[v * 3];
          double length = 0;
          for (int r = 0; r < 3; ++r)
          {
            n[r] = (cofactor[0 * 3 + r] * given[0] + cofactor[1 * 3 + r] * given[1] + cofactor[2 * 3 + r] * given[2]) *
              (mirrored ? -1.0 : 1.0);
            length += n[r] * n[r];
          }
          length = std::sqrt(length);
          if (!std::isfinite(length))
          {
            return this->Fail(where + "vertex " + std::to_string(v) + " has a NaN or infinite normal");
          }
          for (double& c : n)
          {
            c = length > 0 ? c / length : 0.0;
          }
        }
        normals->InsertNextTuple(n);
        const double t[2] = { hasTextures ? texture[v * 2] : 0.0, hasTextures ? texture[v * 2 + 1] : 0.0 };
        textures->InsertNextTuple(t);
      }
      auto add = [&](std::uint32_t a, std::uint32_t b, std::uint32_t c)
      {
        const vtkIdType ids[3] = { base + a, base + (mirrored ? c : b), base + (mirrored ? b : c) };
        faces.Add(ids, 3);
      };
      if (mode == TINYGLTF_MODE_TRIANGLES)
      {
        for (size_t i = 0; i + 2 < indices.size(); i += 3)
        {
          add(indices[i], indices[i + 1], indices[i + 2]);
        }
      }
      else if (mode == TINYGLTF_MODE_TRIANGLE_STRIP)
      {
        for (size_t i = 0; i + 2 < indices.size(); ++i)
        {
          // Every other triangle of a strip is wound the other way.
          if (i % 2 == 0)
          {
            add(indices[i], indices[i + 1], indices[i + 2]);
          }
          else
          {
            add(indices[i + 1], indices[i], indices[i + 2]);
          }
        }
      }
      else
      {
        for (size_t i = 1; i + 1 < indices.size(); ++i)
        {
          add(indices[0], indices[i], indices[i + 1]);
        }
      }
    }
  }
  if (points->GetNumberOfTuples() == 0)
  {
    return this->Fail("the scene has no triangle meshes");
  }
  Assemble(output, points, faces, nullptr, everyHasNormals ? normals.Get() : nullptr,
           everyHasTextures ? textures.Get() : nullptr);
  return true;
}
