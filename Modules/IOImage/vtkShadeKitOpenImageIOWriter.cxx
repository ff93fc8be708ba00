#include "vtkShadeKitOpenImageIOWriter.h"

#include "vtkDataArray.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkShadeKitOutputFile.h"
#include "vtkShadeKitStderrCapture.h"

#include "vtksys/SystemTools.hxx"

#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imageio.h>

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
  const OIIO::TypeDesc sampleType = bytes ? OIIO::TypeDesc::UINT8 : OIIO::TypeDesc::FLOAT;
  const OIIO::stride_t pixelBytes = static_cast<OIIO::stride_t>(channels) * sampleType.size();
  const OIIO::stride_t rowBytes = pixelBytes * width;
  const char* lastRow = static_cast<const char*>(samples->GetVoidPointer(0)) + rowBytes * (height - 1);

  OIIO::TypeDesc format = OIIO::TypeDesc::UINT8;
  if (ext == "exr")
  {
    format = OIIO::TypeDesc::FLOAT;
  }
  else if (ext == "tif" || ext == "tiff")
  {
    format = OIIO::TypeDesc::UINT16;
  }
  OIIO::ImageSpec spec(width, height, written, format);
  spec.attribute("Software", "ShadeKit");
  // The colours are what the window shows, not premultiplied by alpha: without this OpenImageIO
  // would divide them by alpha on the way into a PNG wherever alpha is below 1.
  spec.attribute("oiio:UnassociatedAlpha", 1);

  // An exclusive temporary file beside the target, written through an IOProxy where the format
  // supports one (so OpenImageIO never opens a path itself), renamed into place when complete.
  vtkShadeKitOutputFile file;
  std::string problem;
  if (!file.Open(this->FileName, problem))
  {
    this->ErrorMessage = problem;
    return false;
  }
  auto out = OIIO::ImageOutput::create(this->FileName);
  if (!out)
  {
    this->ErrorMessage = this->FileName + ": OpenImageIO cannot write ." + ext + ": " + OIIO::geterror();
    return false;
  }
  OIIO::Filesystem::IOFile proxy(file.GetStream(), OIIO::Filesystem::IOProxy::Write);
  if (out->supports("ioproxy"))
  {
    out->set_ioproxy(&proxy);
  }
  vtkShadeKitStderrCapture quiet; // the format libraries' own messages
  bool ok = out->open(file.GetTemporaryPath(), spec) && out->write_image(sampleType, lastRow, pixelBytes, -rowBytes);
  std::string why = ok ? "" : out->geterror();
  ok = out->close() && ok;
  if (!ok)
  {
    this->ErrorMessage = this->FileName + ": cannot write the image" + (why.empty() ? "" : ": " + why);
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
