/**
 * @class vtkShadeKitLegacyVTKReader
 * @brief VTK's legacy .vtk format (ASCII and binary), POLYDATA and UNSTRUCTURED_GRID, checked.
 *
 * Written because VTK's own legacy readers crash on malformed files (a null stream in
 * vtkDataReader::ReadString, allocations sized by whatever a header declares). Points of any
 * numeric type; POLYGONS and TRIANGLE_STRIPS (VERTICES and LINES are skipped: nothing to shade) in
 * both the classic layout ("n size" then "k id id ...") and the 5.1 layout (OFFSETS and
 * CONNECTIVITY arrays); for an unstructured grid, CELLS and CELL_TYPES, each cell checked against
 * its type's number of points, reduced to its surface by VTK's vtkDataSetSurfaceFilter once valid.
 * POINT_DATA NORMALS and 2-D TEXTURE_COORDINATES are kept; every other attribute (SCALARS and
 * their LOOKUP_TABLE, COLOR_SCALARS, VECTORS, TENSORS, FIELD arrays, METADATA, CELL_DATA) is
 * skipped by its declared size. Every count is checked against the bytes that remain before
 * anything is allocated, every id against the points. Other data sets (structured points, grids)
 * are refused with that reason.
 */
#ifndef vtkShadeKitLegacyVTKReader_h
#define vtkShadeKitLegacyVTKReader_h

#include "ShadeKitIOGeometryModule.h" // for the export macro
#include "vtkShadeKitMeshReader.h"

class SHADEKITIOGEOMETRY_EXPORT vtkShadeKitLegacyVTKReader : public vtkShadeKitMeshReader
{
public:
  static vtkShadeKitLegacyVTKReader* New();
  vtkTypeMacro(vtkShadeKitLegacyVTKReader, vtkShadeKitMeshReader);

protected:
  vtkShadeKitLegacyVTKReader() = default;
  ~vtkShadeKitLegacyVTKReader() override = default;

  bool Parse(const char* data, size_t size, vtkPolyData* output) override;

private:
  vtkShadeKitLegacyVTKReader(const vtkShadeKitLegacyVTKReader&) = delete;
  void operator=(const vtkShadeKitLegacyVTKReader&) = delete;
};

#endif
