/**
 * @class vtkShadeKitPLYReader
 * @brief PLY (ASCII, binary little- and big-endian) with its header checked against its body.
 *
 * Reads the `vertex` element's x, y, z (and nx, ny, nz when all three are there) and the `face`
 * element's `vertex_indices` (or `vertex_index`) list; every other element and property is
 * skipped by its declared type. Before anything is allocated, each element's count is checked
 * against the bytes that follow the header (an entry takes at least the sizes of its scalar
 * properties and list counts in binary, two characters a value in ASCII), so a header that
 * declares billions of vertices is refused at once. Every face must have at least three corners,
 * each an index of an existing vertex; coordinates must be finite and within a float's range.
 * Written instead of VTK's vtkPLYReader, which crashes or loops on such files.
 */
#ifndef vtkShadeKitPLYReader_h
#define vtkShadeKitPLYReader_h

#include "ShadeKitIOGeometryModule.h" // for the export macro
#include "vtkShadeKitMeshReader.h"

class SHADEKITIOGEOMETRY_EXPORT vtkShadeKitPLYReader : public vtkShadeKitMeshReader
{
public:
  static vtkShadeKitPLYReader* New();
  vtkTypeMacro(vtkShadeKitPLYReader, vtkShadeKitMeshReader);

protected:
  vtkShadeKitPLYReader() = default;
  ~vtkShadeKitPLYReader() override = default;

  bool Parse(const char* data, size_t size, vtkPolyData* output) override;

private:
  vtkShadeKitPLYReader(const vtkShadeKitPLYReader&) = delete;
  void operator=(const vtkShadeKitPLYReader&) = delete;
};

#endif
