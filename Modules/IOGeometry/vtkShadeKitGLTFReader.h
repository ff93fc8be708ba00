/**
 * @class vtkShadeKitGLTFReader
 * @brief glTF 2.0 (.gltf and .glb) through tinygltf: every mesh of the scene, placed by its nodes.
 *
 * tinygltf (Debian's libtinygltf-dev, compiled here without image decoding and without file
 * access of its own) parses the JSON and the GLB container; every buffer it loads goes through
 * this reader's callbacks, which resolve the URI against the file's folder, apply the path policy
 * and the size limit. Data URIs are decoded by tinygltf, and a GLB whose buffers are all data
 * URIs may omit its BIN chunk, as glTF 2.0 allows.
 *
 * Then everything VTK's glTF loader trusted is checked: accessor, buffer view and buffer indices;
 * each accessor's type, component type, count, offset and stride against its buffer view and its
 * buffer (with overflow-safe arithmetic); each index against the POSITION count; the node
 * hierarchy (one parent at most, no cycles, children that exist). The default scene's nodes are
 * walked with their matrices or TRS (a mirroring node reverses its triangles' winding); POSITION,
 * NORMAL (kept when every primitive has one) and TEXCOORD_0 of triangle, strip and fan primitives
 * are merged into one mesh. Points and lines are skipped; sparse accessors are refused.
 *
 * GetMaterial() is the first drawn primitive's material: its base colour texture's image file
 * (DiffuseMap), checked readable within the policy, when it is read with TEXCOORD_0. Embedded
 * (data:) images and other texture coordinate sets are not used.
 */
#ifndef vtkShadeKitGLTFReader_h
#define vtkShadeKitGLTFReader_h

#include "ShadeKitIOGeometryModule.h" // for the export macro
#include "vtkShadeKitMeshReader.h"

#include <string> // for messages

namespace tinygltf
{
class Model;
}

class SHADEKITIOGEOMETRY_EXPORT vtkShadeKitGLTFReader : public vtkShadeKitMeshReader
{
public:
  static vtkShadeKitGLTFReader* New();
  vtkTypeMacro(vtkShadeKitGLTFReader, vtkShadeKitMeshReader);

  /** At most this many vertices after instancing (a small file can instance a mesh many times). */
  static constexpr long long MaximumVertices = 1ll << 28;

  /** Reads a buffer a glTF file names (for tinygltf's callbacks). */
  bool ReadBuffer(const std::string& path, std::string& contents, std::string& problem) const;
  bool BufferExists(const std::string& path) const;

protected:
  vtkShadeKitGLTFReader() = default;
  ~vtkShadeKitGLTFReader() override = default;

  bool Parse(const char* data, size_t size, vtkPolyData* output) override;

private:
  vtkShadeKitGLTFReader(const vtkShadeKitGLTFReader&) = delete;
  bool TakeMaterial(const tinygltf::Model& model, int index, const std::string& where);
  void operator=(const vtkShadeKitGLTFReader&) = delete;

  mutable std::string BufferProblem; // why the last buffer could not be read
};

#endif
