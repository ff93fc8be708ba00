#include "vtkShadeKitOpenImageIOReader.h"

#include "vtkShadeKitImageBackend.h"
#include "vtkShadeKitInputFile.h"
#include "vtkShadeKitStderrCapture.h"

#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkStringArray.h"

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
int ScalarTypeOf(vtkShadeKitImageBackend::Sample sample)
{
  return sample == vtkShadeKitImageBackend::Sample::UInt8 ? VTK_UNSIGNED_CHAR
    : sample == vtkShadeKitImageBackend::Sample::UInt16   ? VTK_UNSIGNED_SHORT
                                                          : VTK_FLOAT;
}

std::size_t BytesOf(vtkShadeKitImageBackend::Sample sample)
{
  return sample == vtkShadeKitImageBackend::Sample::UInt8 ? 1
    : sample == vtkShadeKitImageBackend::Sample::UInt16   ? 2
                                                          : 4;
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
  vtkShadeKitImageBackend* backend = vtkShadeKitImageBackend::Get(problem);
  if (!backend)
  {
    return false;
  }
  // libpng and others print their own errors before OpenImageIO returns them: kept, not printed.
  vtkShadeKitStderrCapture quiet;
  std::string reason;
  std::unique_ptr<vtkShadeKitImageBackend::Input> input = backend->Open(path, reason);
  if (!input)
  {
    return fail(reason.empty() ? std::string("not a readable image") : reason);
  }
  this->FormatName = input->FormatName();
  // The levels a multi-resolution file holds, then the one asked for.
  const int levels = input->CountLevels(64);
  this->MipLevels = levels;
  if (this->MipLevel >= levels)
  {
    return fail("MIP level " + std::to_string(this->MipLevel) + " asked for; the file has " + std::to_string(levels));
  }
  // The header first: a small file may declare an enormous image.
  vtkShadeKitImageBackend::Header spec;
  if (!input->ReadHeader(this->MipLevel, spec, reason))
  {
    return fail(reason.empty() ? std::string("cannot go to its MIP level") : reason);
  }
  const double samples = static_cast<double>(spec.Width) * spec.Height * std::max(spec.Depth, 1) * spec.Channels;
  if (spec.Width < 1 || spec.Height < 1 || spec.Channels < 1)
  {
    return fail("the header declares an empty image (" + std::to_string(spec.Width) + "x" +
                std::to_string(spec.Height) + ", " + std::to_string(spec.Channels) + " channels)");
  }
  if (spec.Depth > 1)
  {
    return fail("a 3-D image (" + std::to_string(spec.Depth) + " slices): read volumes as volumes");
  }
  if (spec.Channels > 4)
  {
    return fail("the image has " + std::to_string(spec.Channels) + " channels; 1 to 4 are read");
  }
  if (samples > MaximumSamples)
  {
    return fail("the image is " + std::to_string(spec.Width) + "x" + std::to_string(spec.Height) + " with " +
                std::to_string(spec.Channels) + " channels, more than is read (" +
                std::to_string(static_cast<long long>(MaximumSamples)) + " samples)");
  }
  this->FileSampleType = spec.StoredName;
  this->FileColorSpace = spec.ColorSpace;
  const int scalarType = ScalarTypeOf(spec.Stored);
  this->ColorSpace = ColourSpaceOf(this->FileColorSpace, scalarType == VTK_FLOAT);

  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(spec.Width, spec.Height, 1);
  image->AllocateScalars(scalarType, spec.Channels);
  vtkDataArray* scalars = image->GetPointData()->GetScalars();
  scalars->SetName("Pixels");
  // All at once, into VTK's bottom-up rows (a negative row stride from the last row), so that a
  // truncated or corrupt file fails here.
  const vtkShadeKitImageBackend::Sample as = spec.Stored;
  const std::ptrdiff_t pixel = static_cast<std::ptrdiff_t>(BytesOf(as)) * spec.Channels;
  const std::ptrdiff_t row = pixel * spec.Width;
  auto* last = static_cast<unsigned char*>(scalars->GetVoidPointer(0)) + row * (spec.Height - 1);
  if (!input->ReadPixels(this->MipLevel, spec.Channels, as, last, pixel, -row, reason))
  {
    return fail(reason.empty() ? std::string("the pixels cannot be read") : reason);
  }
  input.reset();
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
