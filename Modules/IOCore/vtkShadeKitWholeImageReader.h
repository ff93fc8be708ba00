/**
 * @class vtkShadeKitWholeImageReader
 * @brief The pipeline side of ShadeKit's readers of whole images (volumes, pictures): the file
 * is read once, whole and checked, when the pipeline asks for its information, and handed out
 * as it is.
 *
 * A subclass reads its file in ReadWhole(). Its failure (or an exception, or memory running
 * out) becomes GetErrorMessage(), the file's name followed by the problem, reported through
 * vtkErrorMacro, with an empty output and a failed update: nothing partial ever leaves the
 * reader. Its success fixes the output's extent, spacing, origin, direction and scalar type.
 */
#ifndef vtkShadeKitWholeImageReader_h
#define vtkShadeKitWholeImageReader_h

#include "ShadeKitIOCoreModule.h" // for the export macro
#include "vtkImageAlgorithm.h"
#include "vtkSmartPointer.h" // for the image read

#include <string>

class vtkImageData;

class SHADEKITIOCORE_EXPORT vtkShadeKitWholeImageReader : public vtkImageAlgorithm
{
public:
  vtkTypeMacro(vtkShadeKitWholeImageReader, vtkImageAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  void SetFileName(const std::string& fileName);
  const std::string& GetFileName() const { return this->FileName; }

  /** Empty after a successful update, else what went wrong, starting with the file's name. */
  const std::string& GetErrorMessage() const { return this->ErrorMessage; }

protected:
  vtkShadeKitWholeImageReader();
  ~vtkShadeKitWholeImageReader() override;

  /** Reads FileName into `image`; false with `problem` (without the file's name) on failure. */
  virtual bool ReadWhole(vtkSmartPointer<vtkImageData>& image, std::string& problem) = 0;
  /** Clears what the subclass reports of the last read, before a read and after a failed one. */
  virtual void Forget() {}

  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

private:
  vtkShadeKitWholeImageReader(const vtkShadeKitWholeImageReader&) = delete;
  void operator=(const vtkShadeKitWholeImageReader&) = delete;

  std::string FileName;
  std::string ErrorMessage;
  vtkSmartPointer<vtkImageData> Image; // read by RequestInformation, handed out by RequestData
};

#endif
