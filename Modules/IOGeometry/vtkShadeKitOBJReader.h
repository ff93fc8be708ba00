/**
 * @class vtkShadeKitOBJReader
 * @brief Wavefront OBJ: positions, normals, texture coordinates, polygons, and the material.
 *
 * `v`, `vn`, `vt` and `f` (corners `v`, `v/t`, `v//n`, `v/t/n`; negative indices count back from
 * the last element defined) are read; `l`, `p`, groups and smoothing groups are ignored. A corner
 * refers to elements defined before it: an index of 0, beyond those defined or before the first
 * is an error naming the line. Each distinct (position, texture coordinate, normal) corner
 * becomes one point, so a seam keeps its two normals and smooth regions stay connected. Normals
 * and texture coordinates are kept when every point has them. Coordinates must be finite and
 * within a float's range (`nan`, `1e400` and `1e300` are refused).
 *
 * The first `mtllib` and `usemtl` give the material (Ka Kd Ks Ke Ns d Tr), read from the library
 * next to the file where the path policy allows.
 */
#ifndef vtkShadeKitOBJReader_h
#define vtkShadeKitOBJReader_h

#include "ShadeKitIOGeometryModule.h" // for the export macro
#include "vtkShadeKitMeshReader.h"

class SHADEKITIOGEOMETRY_EXPORT vtkShadeKitOBJReader : public vtkShadeKitMeshReader
{
public:
  static vtkShadeKitOBJReader* New();
  vtkTypeMacro(vtkShadeKitOBJReader, vtkShadeKitMeshReader);

  /** Read the material library the file names (on by default). */
  void SetReadMaterial(bool read)
  {
    this->ReadMaterial = read;
    this->Modified();
  }

protected:
  vtkShadeKitOBJReader() = default;
  ~vtkShadeKitOBJReader() override = default;

  bool Parse(const char* data, size_t size, vtkPolyData* output) override;

private:
  vtkShadeKitOBJReader(const vtkShadeKitOBJReader&) = delete;
  void operator=(const vtkShadeKitOBJReader&) = delete;

  bool ParseMaterialLibrary(const std::string& reference, const std::string& used, size_t libraryLine);

  bool ReadMaterial = true;
};

#endif
