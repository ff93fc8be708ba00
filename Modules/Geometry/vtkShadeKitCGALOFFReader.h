/**
 * @class vtkShadeKitCGALOFFReader
 * @brief Reads an OFF mesh with CGAL (CGAL::IO::read_OFF) into vtkPolyData polygons.
 *
 * The polygons are as the file gives them (CGAL reads OFF, COFF, NOFF and their comments); a
 * NaN or infinite coordinate, a face naming a missing vertex, or a file CGAL cannot parse is an
 * error (GetErrorMessage(), naming the file) and an empty output.
 */
#ifndef vtkShadeKitCGALOFFReader_h
#define vtkShadeKitCGALOFFReader_h

#include "ShadeKitGeometryModule.h" // for the export macro
#include "vtkPolyDataAlgorithm.h"

#include <string>

class SHADEKITGEOMETRY_EXPORT vtkShadeKitCGALOFFReader : public vtkPolyDataAlgorithm
{
public:
  static vtkShadeKitCGALOFFReader* New();
  vtkTypeMacro(vtkShadeKitCGALOFFReader, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  vtkSetStdStringFromCharMacro(FileName);
  vtkGetCharFromStdStringMacro(FileName);

  /** Empty after a successful update, else what went wrong. */
  const std::string& GetErrorMessage() const { return this->ErrorMessage; }

protected:
  vtkShadeKitCGALOFFReader();
  ~vtkShadeKitCGALOFFReader() override = default;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

private:
  vtkShadeKitCGALOFFReader(const vtkShadeKitCGALOFFReader&) = delete;
  void operator=(const vtkShadeKitCGALOFFReader&) = delete;

  std::string FileName;
  std::string ErrorMessage;
};

#endif
