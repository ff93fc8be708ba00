/**
 * @class vtkShadeKitOpenImageIOWriter
 * @brief Writes a 2-D vtkImageData through OpenImageIO; the file extension picks the format.
 *
 * .png and .jpg are written as 8 bits per channel, .tif as 16 bits, .exr as 32-bit float (values
 * above 1 kept). Input scalars may be unsigned char (0-255) or float (0-1), with 1 to 4
 * components; VTK's bottom-up rows are flipped to the top-down order image files use. A float
 * image with a NaN or infinite sample is refused, never written. The file is written through
 * vtkShadeKitOutputFile (an exclusive temporary file in the target's folder, renamed into place
 * when complete), so an error leaves no file behind and a planted link is never written through.
 */
#ifndef vtkShadeKitOpenImageIOWriter_h
#define vtkShadeKitOpenImageIOWriter_h

#include "ShadeKitIOImageModule.h" // for the export macro
#include "vtkObject.h"
#include "vtkSmartPointer.h" // for the input

#include <string>

class vtkImageData;

class SHADEKITIOIMAGE_EXPORT vtkShadeKitOpenImageIOWriter : public vtkObject
{
public:
  static vtkShadeKitOpenImageIOWriter* New();
  vtkTypeMacro(vtkShadeKitOpenImageIOWriter, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  void SetInputData(vtkImageData* image);
  void SetFileName(const std::string& fileName) { this->FileName = fileName; }
  const std::string& GetFileName() const { return this->FileName; }

  /** Write the file. False with GetErrorMessage() set on error; then no file exists. */
  bool Write();
  const std::string& GetErrorMessage() const { return this->ErrorMessage; }

  /** True when the extension is one of .png .exr .tif .tiff .jpg .jpeg (case-insensitive). */
  static bool IsSupportedFileName(const std::string& fileName);

protected:
  vtkShadeKitOpenImageIOWriter() = default;
  ~vtkShadeKitOpenImageIOWriter() override = default;

private:
  vtkShadeKitOpenImageIOWriter(const vtkShadeKitOpenImageIOWriter&) = delete;
  void operator=(const vtkShadeKitOpenImageIOWriter&) = delete;

  vtkSmartPointer<vtkImageData> Input;
  std::string FileName;
  std::string ErrorMessage;
};

#endif
