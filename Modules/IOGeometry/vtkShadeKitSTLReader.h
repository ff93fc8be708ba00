/**
 * @class vtkShadeKitSTLReader
 * @brief STL, binary or ASCII, with every count and coordinate checked.
 *
 * A binary STL is 84 bytes of header and count and 50 bytes per triangle: a file is read as
 * binary when its size is exactly what its count says, and a count that disagrees with the size
 * is an error that gives both (VTK's reader believes the count). Otherwise the file must be ASCII
 * STL (`solid`, `facet normal`, `outer loop`, three `vertex` lines, `endloop`, `endfacet`,
 * `endsolid`; several solids allowed). Coincident vertices are merged and triangles that merging
 * leaves with a repeated corner are dropped, as VTK's reader does; facet normals are ignored
 * (ShadeKit computes its own).
 */
#ifndef vtkShadeKitSTLReader_h
#define vtkShadeKitSTLReader_h

#include "ShadeKitIOGeometryModule.h" // for the export macro
#include "vtkShadeKitMeshReader.h"

class SHADEKITIOGEOMETRY_EXPORT vtkShadeKitSTLReader : public vtkShadeKitMeshReader
{
public:
  static vtkShadeKitSTLReader* New();
  vtkTypeMacro(vtkShadeKitSTLReader, vtkShadeKitMeshReader);

protected:
  vtkShadeKitSTLReader() = default;
  ~vtkShadeKitSTLReader() override = default;

  bool Parse(const char* data, size_t size, vtkPolyData* output) override;

private:
  vtkShadeKitSTLReader(const vtkShadeKitSTLReader&) = delete;
  void operator=(const vtkShadeKitSTLReader&) = delete;

  bool ParseBinary(const char* data, size_t size, vtkPolyData* output);
  bool ParseText(const char* data, size_t size, vtkPolyData* output);
};

#endif
