/**
 * @class vtkShadeKitOFFReader
 * @brief Object File Format (OFF, COFF, NOFF, CNOFF) in ASCII, with line-numbered errors.
 *
 * The counts of the header are checked against the text that follows before anything is
 * allocated (memory is reserved only for what the text can hold), every face must have at least
 * three corners, each an existing vertex, and coordinates must be finite and within a float's
 * range.
 * Colours (anything after a vertex or a face on its line) are skipped; NOFF's normals are kept.
 * Points are stored in double precision, as the decimal text gives them (CGAL's meshes rely on
 * it). Binary OFF is refused with that reason.
 */
#ifndef vtkShadeKitOFFReader_h
#define vtkShadeKitOFFReader_h

#include "ShadeKitIOGeometryModule.h" // for the export macro
#include "vtkShadeKitMeshReader.h"

class SHADEKITIOGEOMETRY_EXPORT vtkShadeKitOFFReader : public vtkShadeKitMeshReader
{
public:
  static vtkShadeKitOFFReader* New();
  vtkTypeMacro(vtkShadeKitOFFReader, vtkShadeKitMeshReader);

protected:
  vtkShadeKitOFFReader() = default;
  ~vtkShadeKitOFFReader() override = default;

  bool Parse(const char* data, size_t size, vtkPolyData* output) override;

private:
  vtkShadeKitOFFReader(const vtkShadeKitOFFReader&) = delete;
  void operator=(const vtkShadeKitOFFReader&) = delete;
};

#endif
