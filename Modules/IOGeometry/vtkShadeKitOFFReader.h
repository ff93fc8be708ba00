/**
 * @class vtkOFFReader
 * @brief Reads Object File Format (OFF) meshes: ASCII "OFF", "COFF", "NOFF" and "CNOFF" headers.
 *
 * Vertices become points, faces become polygons; NOFF normals become point normals. Per-face or
 * per-vertex colours are skipped. A malformed file gives an error naming the file, the line and
 * the problem (GetErrorMessage()), and an empty output.
 */
#ifndef vtkOFFReader_h
#define vtkOFFReader_h

#include "ShadeKitIOGeometryModule.h" // for the export macro
#include "vtkPolyDataAlgorithm.h"

#include <string>

class SHADEKITIOGEOMETRY_EXPORT vtkOFFReader : public vtkPolyDataAlgorithm
{
public:
  static vtkOFFReader* New();
  vtkTypeMacro(vtkOFFReader, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  vtkSetStdStringFromCharMacro(FileName);
  vtkGetCharFromStdStringMacro(FileName);

  /** Empty after a successful read. */
  const std::string& GetErrorMessage() const { return this->ErrorMessage; }

protected:
  vtkOFFReader();
  ~vtkOFFReader() override = default;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

private:
  vtkOFFReader(const vtkOFFReader&) = delete;
  void operator=(const vtkOFFReader&) = delete;

  std::string FileName;
  std::string ErrorMessage;
};

#endif
