#include "vtkShadeKitOpenImageIOWriter.h"

#include "vtkDataArray.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkShadeKitImageBackend.h"
#include "vtkShadeKitOutputFile.h"
#include "vtkShadeKitStderrCapture.h"

#include "vtksys/SystemTools.hxx"

#include <cmath>
#include <cstdio>

vtkStandardNewMacro(vtkShadeKitOpenImageIOWriter);

namespace
{
// "image.PNG" -> "png"
std::string LowerExtension(const std::string& fileName)
{
  const std::string ext = vtksys::SystemTools::GetFilenameLastExtension(fileName);
  return ext.empty() ? ext : vtksys::SystemTools::LowerCase(ext.substr(1));
}
} // namespace

//------------------------------------------------------------------------------
void vtkShadeKitOpenImageIOWriter::SetInputData(vtkImageData* image)
{
  this->Input = image;
}

//------------------------------------------------------------------------------
bool vtkShadeKitOpenImageIOWriter::IsSupportedFileName(const std::string& fileName)
{
  const std::string ext = LowerExtension(fileName);
  return ext == "png" || ext == "exr" || ext == "tif" || ext == "tiff" || ext == "jpg" || ext == "jpeg";
}

//------------------------------------------------------------------------------
bool vtkShadeKitOpenImageIOWriter::Write()
{
  this->ErrorMessage.clear();
  const std::string ext = LowerExtension(this->FileName);
  if (!IsSupportedFileName(this->FileName))
  {
    this->ErrorMessage = this->FileName + ": unknown image format '." + ext + "' (known: .png .exr .tif .jpg)";
    return false;
  }
  vtkDataArray* scalars = this->Input ? this->Input->GetPointData()->GetScalars() : nullptr;
  if (!scalars)
  {
    this->ErrorMessage = this->FileName + ": no image to write";
    return false;
  }
  const int* dims = this->Input->GetDimensions();
  const int width = dims[0], height = dims[1];
  int channels = scalars->GetNumberOfComponents();
  if (dims[2] != 1 || width < 1 || height < 1 || channels < 1 || channels > 4)
  {
    this->ErrorMessage = this->FileName + ": expected a 2-D image with 1 to 4 components";
    return false;
  }
  // JPEG has no alpha: drop it rather than let the format decide.
  const int written = (ext == "jpg" || ext == "jpeg") && channels == 4 ? 3 : channels;

  // OpenImageIO reads the samples in place: a negative row stride starting at the last VTK row
  // flips bottom-up to top-down, and a pixel stride wider than the written channels drops alpha.
  // Float and unsigned char arrays (what render windows give) go as they are; others as float.
  vtkSmartPointer<vtkDataArray> samples = scalars;
  if (scalars->GetDataType() != VTK_FLOAT && scalars->GetDataType() != VTK_UNSIGNED_CHAR)
  {
    samples = vtkSmartPointer<vtkFloatArray>::New();
    samples->DeepCopy(scalars);
  }
  const bool bytes = samples->GetDataType() == VTK_UNSIGNED_CHAR;
  if (!bytes)
  {
    const float* values = static_cast<const float*>(samples->GetVoidPointer(0));
    const vtkIdType count = samples->GetNumberOfValues();
    vtkIdType bad = 0;
    for (vtkIdType i = 0; i < count; ++i)
    {
      bad += std::isfinite(values[i]) ? 0 : 1;
    }
    if (bad > 0)
    {
      this->ErrorMessage =
        this->FileName + ": the image has " + std::to_string(bad) + " NaN or infinite samples; it is not written";
      return false;
    }
  }
  using Sample = vtkShadeKitImageBackend::Sample;
  const Sample given = bytes ? Sample::UInt8 : Sample::Float;
  const std::ptrdiff_t pixelBytes = static_cast<std::ptrdiff_t>(channels) * (bytes ? 1 : 4);
  const std::ptrdiff_t rowBytes = pixelBytes * width;
  const char* lastRow = static_cast<const char*>(samples->GetVoidPointer(0)) + rowBytes * (height - 1);
  const Sample stored = ext == "exr" ? Sample::Float : ext == "tif" || ext == "tiff" ? Sample::UInt16 : Sample::UInt8;

  std::string problem;
  vtkShadeKitImageBackend* backend = vtkShadeKitImageBackend::Get(problem);
  if (!backend)
  {
    this->ErrorMessage = this->FileName + ": " + problem;
    return false;
  }
  // An exclusive temporary file beside the target, written through an IOProxy where the format
  // supports one (so OpenImageIO never opens a path itself), renamed into place when complete.
  vtkShadeKitOutputFile file;
  if (!file.Open(this->FileName, problem))
  {
    this->ErrorMessage = problem;
    return false;
  }
  vtkShadeKitImageBackend::Output output{ this->FileName, ext,     file.GetStream(), file.GetTemporaryPath(),
                                          width,          height,  written,          stored,
                                          given,          lastRow, pixelBytes,       -rowBytes };
  vtkShadeKitStderrCapture quiet; // the format libraries' own messages
  if (!backend->Write(output, problem))
  {
    this->ErrorMessage = this->FileName + ": " + problem;
    return false;
  }
  if (!file.Commit(problem))
  {
    this->ErrorMessage = problem;
    return false;
  }
  return true;
}

//------------------------------------------------------------------------------
void vtkShadeKitOpenImageIOWriter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << this->FileName << "\n";
}
