/**
 * @class vtkShadeKitVTPReader
 * @brief VTK's XML PolyData (.vtp): every encoding VTK writes, every size checked against the file.
 *
 * Written because VTK's vtkXMLPolyDataReader leaks and trusts sizes on malformed files. The XML
 * is parsed by expat (with its entity-expansion protection), everything before <AppendedData>;
 * the appended block is read by offset. Arrays may be ascii, inline binary (base64) or appended
 * (raw or base64), uncompressed or compressed by zlib, LZ4 or LZMA (VTK's three compressors),
 * with 32- or 64-bit headers and either byte order. Each array's size must be exactly what its
 * piece's counts say (points x 3, cells + 1 offsets...): a compressed block that would expand
 * further is refused before it is decompressed. Read: Points, Polys and Strips (connectivity and
 * offsets), and the point data named as Normals and TCoords; Verts, Lines and other attributes
 * are skipped without being decoded. Several pieces are merged.
 */
#ifndef vtkShadeKitVTPReader_h
#define vtkShadeKitVTPReader_h

#include "ShadeKitIOGeometryModule.h" // for the export macro
#include "vtkShadeKitMeshReader.h"

class SHADEKITIOGEOMETRY_EXPORT vtkShadeKitVTPReader : public vtkShadeKitMeshReader
{
public:
  static vtkShadeKitVTPReader* New();
  vtkTypeMacro(vtkShadeKitVTPReader, vtkShadeKitMeshReader);

protected:
  vtkShadeKitVTPReader() = default;
  ~vtkShadeKitVTPReader() override = default;

  bool Parse(const char* data, size_t size, vtkPolyData* output) override;

private:
  vtkShadeKitVTPReader(const vtkShadeKitVTPReader&) = delete;
  void operator=(const vtkShadeKitVTPReader&) = delete;
};

#endif
