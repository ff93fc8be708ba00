#include "vtkShadeKitOpenImageIOReader.h"

#include "vtkShadeKitInputFile.h"
#include "vtkShadeKitStderrCapture.h"

#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkStringArray.h"

#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <cctype>
#include <memory>

vtkStandardNewMacro(vtkShadeKitOpenImageIOReader);

namespace
{
// "sRGB" or "linear" from a file's declaration, or from its sample type when it has none.
std::string ColourSpaceOf(const std::string& declared, bool floating)
{
  std::string lower(declared);
  std::transform(lower.begin(), lower.end(), lower.begin(), [](unsigned char c) { return std::tolower(c); });
  if (lower.find("srgb") != std::string::npos || lower.find("rec709") != std::string::npos)
  {
    return "sRGB"; // Rec. 709's primaries with sRGB's curve, as OpenImageIO names PNG's and JPEG's
  }
  if (lower.find("linear") != std::string::npos || lower == "raw")
  {
    return "linear";
  }
  return floating ? "linear" : "sRGB";
}

// The VTK scalar type a stored sample type is read as: 8 and 16 bits as they are, else float.
int ScalarTypeOf(const OIIO::TypeDesc& format)
{
  return format.basetype == OIIO::TypeDesc::UINT8 ? VTK_UNSIGNED_CHAR
    : format.basetype == OIIO::TypeDesc::UINT16   ? VTK_UNSIGNED_SHORT
                                                  : VTK_FLOAT;
}
} // namespace

vtkShadeKitOpenImageIOReader::vtkShadeKitOpenImageIOReader() = default;

vtkShadeKitOpenImageIOReader::~vtkShadeKitOpenImageIOReader() = default;

void vtkShadeKitOpenImageIOReader::Forget()
{
  this->FormatName.clear();
  this->ColorSpace.clear();
  this->FileColorSpace.clear();
  this->FileSampleType.clear();
  this->MipLevels = 0;
}

void vtkShadeKitOpenImageIOReader::SetMipLevel(int level)
{
  level = std::max(level, 0);
  if (this->MipLevel != level)
  {
    this->MipLevel = level;
    this->Modified();
  }
}

bool vtkShadeKitOpenImageIOReader::ReadWhole(vtkSmartPointer<vtkImageData>& result, std::string& problem)
{
  const std::string& path = this->GetFileName();
  // A FIFO or a device would make OpenImageIO wait or read forever: regular files only.
  std::string unreadable;
  if (!vtkShadeKitInputFile::Check(path, "image", vtkShadeKitInputFile::ImageLimit, unreadable))
  {
    // Its message starts with the file's name already.
    problem = unreadable.rfind(path + ": ", 0) == 0 ? unreadable.substr(path.size() + 2) : unreadable;
    return false;
  }
  const auto fail = [&](const std::string& why)
  {
    problem = why;
    return false;
  };
  // libpng and others print their own errors before OpenImageIO returns them: kept, not printed.
  vtkShadeKitStderrCapture quiet;
  // The stored colours as they are: OpenImageIO would otherwise multiply them by alpha.
  OIIO::ImageSpec config;
  config.attribute("oiio:UnassociatedAlpha", 1);
  std::unique_ptr<OIIO::ImageInput> input = OIIO::ImageInput::open(path, &config);
  if (!input)
  {
    const std::string why = OIIO::geterror();
    return fail(why.empty() ? std::string("not a readable image") : why);
  }
  this->FormatName = input->format_name();
  // The levels a multi-resolution file holds, then the one asked for.
  int levels = 1;
  while (levels < 64 && input->seek_subimage(0, levels))
  {
    ++levels;
  }
  this->MipLevels = levels;
  if (this->MipLevel >= levels)
  {
    return fail("MIP level " + std::to_string(this->MipLevel) + " asked for; the file has " + std::to_string(levels));
  }
  if (!input->seek_subimage(0, this->MipLevel))
  {
    const std::string why = input->geterror();
    return fail(why.empty() ? std::string("cannot go to its MIP level") : why);
  }
  // The header first: a small file may declare an enormous image.
  const OIIO::ImageSpec spec = input->spec();
  const double samples = static_cast<double>(spec.width) * spec.height * std::max(spec.depth, 1) * spec.nchannels;
  if (spec.width < 1 || spec.height < 1 || spec.nchannels < 1)
  {
    return fail("the header declares an empty image (" + std::to_string(spec.width) + "x" +
                std::to_string(spec.height) + ", " + std::to_string(spec.nchannels) + " channels)");
  }
  if (spec.depth > 1)
  {
    return fail("a 3-D image (" + std::to_string(spec.depth) + " slices): read volumes as volumes");
  }
  if (spec.nchannels > 4)
  {
    return fail("the image has " + std::to_string(spec.nchannels) + " channels; 1 to 4 are read");
  }
  if (samples > MaximumSamples)
  {
    return fail("the image is " + std::to_string(spec.width) + "x" + std::to_string(spec.height) + " with " +
                std::to_string(spec.nchannels) + " channels, more than is read (" +
                std::to_string(static_cast<long long>(MaximumSamples)) + " samples)");
  }
  this->FileSampleType = spec.format.c_str();
  this->FileColorSpace = spec.get_string_attribute("oiio:ColorSpace");
  const int scalarType = ScalarTypeOf(spec.format);
  this->ColorSpace = ColourSpaceOf(this->FileColorSpace, scalarType == VTK_FLOAT);

  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(spec.width, spec.height, 1);
  image->AllocateScalars(scalarType, spec.nchannels);
  vtkDataArray* scalars = image->GetPointData()->GetScalars();
  scalars->SetName("Pixels");
  // All at once, into VTK's bottom-up rows (a negative row stride from the last row), so that a
  // truncated or corrupt file fails here.
  const OIIO::TypeDesc as = scalarType == VTK_UNSIGNED_CHAR ? OIIO::TypeDesc::UINT8
    : scalarType == VTK_UNSIGNED_SHORT                      ? OIIO::TypeDesc::UINT16
                                                            : OIIO::TypeDesc::FLOAT;
  const OIIO::stride_t pixel = static_cast<OIIO::stride_t>(as.size()) * spec.nchannels;
  const OIIO::stride_t row = pixel * spec.width;
  auto* last = static_cast<unsigned char*>(scalars->GetVoidPointer(0)) + row * (spec.height - 1);
  if (!input->read_image(0, this->MipLevel, 0, spec.nchannels, as, last, pixel, -row))
  {
    const std::string why = input->geterror();
    return fail(why.empty() ? std::string("the pixels cannot be read") : why);
  }
  input->close();
  vtkNew<vtkStringArray> colourSpace;
  colourSpace->SetName("ShadeKitColorSpace");
  colourSpace->InsertNextValue(this->ColorSpace);
  image->GetFieldData()->AddArray(colourSpace);
  result = image;
  return true;
}

void vtkShadeKitOpenImageIOReader::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "MipLevel: " << this->MipLevel << " of " << this->MipLevels << "\n"
     << indent << "ColorSpace: " << this->ColorSpace << "\n";
}
