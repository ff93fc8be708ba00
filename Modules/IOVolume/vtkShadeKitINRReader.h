/**
 * @class vtkShadeKitINRReader
 * @brief Reads an INR image (.inr, .inr.gz) with CGAL's ImageIO (CGAL::Image_3) into
 * vtkImageData: its voxel sizes as spacing, its translation as origin, its scalar type kept
 * (8, 16 and 32-bit integers, float, double; one or more components).
 *
 * A file CGAL cannot read, a voxel size that is zero, negative or not finite, or a size beyond
 * 4096 voxels a side is an error (GetErrorMessage(), naming the file) and an empty output.
 */
#ifndef vtkShadeKitINRReader_h
#define vtkShadeKitINRReader_h

#include "ShadeKitIOVolumeModule.h" // for the export macro
#include "vtkImageAlgorithm.h"

#include <memory>
#include <string>

class SHADEKITIOVOLUME_EXPORT vtkShadeKitINRReader : public vtkImageAlgorithm
{
public:
  static vtkShadeKitINRReader* New();
  vtkTypeMacro(vtkShadeKitINRReader, vtkImageAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  vtkSetStdStringFromCharMacro(FileName);
  vtkGetCharFromStdStringMacro(FileName);

  /** Empty after a successful update, else what went wrong. */
  const std::string& GetErrorMessage() const { return this->ErrorMessage; }

protected:
  vtkShadeKitINRReader();
  ~vtkShadeKitINRReader() override;
  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

private:
  vtkShadeKitINRReader(const vtkShadeKitINRReader&) = delete;
  void operator=(const vtkShadeKitINRReader&) = delete;

  struct Image; // the CGAL image read by RequestInformation
  std::unique_ptr<Image> Read;
  std::string FileName;
  std::string ErrorMessage;
};

#endif
