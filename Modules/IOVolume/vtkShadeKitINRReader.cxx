#include "vtkShadeKitINRReader.h"

#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkStreamingDemandDrivenPipeline.h"

#include <CGAL/Image_3.h>

#include <cmath>
#include <cstring>

vtkStandardNewMacro(vtkShadeKitINRReader);

struct vtkShadeKitINRReader::Image
{
  CGAL::Image_3 Data;
  int ScalarType = VTK_VOID;
};

namespace
{
int ScalarTypeOf(const _image* image)
{
  const bool isSigned = image->sign == SGN_SIGNED;
  if (image->wordKind == WK_FLOAT)
  {
    return image->wdim == 4 ? VTK_FLOAT : image->wdim == 8 ? VTK_DOUBLE : VTK_VOID;
  }
  if (image->wordKind != WK_FIXED)
  {
    return VTK_VOID;
  }
  switch (image->wdim)
  {
    case 1:
      return isSigned ? VTK_SIGNED_CHAR : VTK_UNSIGNED_CHAR;
    case 2:
      return isSigned ? VTK_SHORT : VTK_UNSIGNED_SHORT;
    case 4:
      return isSigned ? VTK_INT : VTK_UNSIGNED_INT;
    default:
      return VTK_VOID;
  }
}
} // namespace

vtkShadeKitINRReader::vtkShadeKitINRReader()
{
  this->SetNumberOfInputPorts(0);
}

vtkShadeKitINRReader::~vtkShadeKitINRReader() = default;

int vtkShadeKitINRReader::RequestInformation(vtkInformation*, vtkInformationVector**,
                                             vtkInformationVector* outputVector)
{
  this->ErrorMessage.clear();
  this->Read.reset();
  const auto fail = [&](const std::string& problem)
  {
    this->ErrorMessage = this->FileName + ": " + problem;
    vtkErrorMacro(<< this->ErrorMessage);
    this->Read.reset();
    return 0;
  };
  auto image = std::make_unique<Image>();
  if (this->FileName.empty() || !image->Data.read(this->FileName))
  {
    return fail("CGAL's ImageIO cannot read it as an image");
  }
  const _image* header = image->Data.image();
  image->ScalarType = ScalarTypeOf(header);
  if (image->ScalarType == VTK_VOID)
  {
    return fail("voxels of " + std::to_string(header->wdim) + " bytes of this kind are not supported");
  }
  const double spacing[3] = { header->vx, header->vy, header->vz };
  for (int k = 0; k < 3; ++k)
  {
    if (!(spacing[k] > 0.0) || !std::isfinite(spacing[k]))
    {
      return fail("voxel size " + std::to_string(spacing[k]) + " along axis " + std::to_string(k) +
                  " is not a positive number");
    }
  }
  const std::size_t dims[3] = { header->xdim, header->ydim, header->zdim };
  for (std::size_t d : dims)
  {
    if (d == 0 || d > 4096)
    {
      return fail("a size of " + std::to_string(d) + " voxels is not from 1 to 4096");
    }
  }
  vtkInformation* info = outputVector->GetInformationObject(0);
  const int extent[6] = { 0, int(dims[0]) - 1, 0, int(dims[1]) - 1, 0, int(dims[2]) - 1 };
  info->Set(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), extent, 6);
  info->Set(vtkDataObject::SPACING(), spacing, 3);
  const double origin[3] = { header->tx, header->ty, header->tz };
  info->Set(vtkDataObject::ORIGIN(), origin, 3);
  vtkDataObject::SetPointDataActiveScalarInfo(info, image->ScalarType, static_cast<int>(header->vdim));
  this->Read = std::move(image);
  return 1;
}

int vtkShadeKitINRReader::RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkImageData* output = vtkImageData::GetData(outputVector);
  if (!this->Read)
  {
    output->Initialize();
    return 0;
  }
  const _image* header = this->Read->Data.image();
  output->SetDimensions(int(header->xdim), int(header->ydim), int(header->zdim));
  output->SetSpacing(header->vx, header->vy, header->vz);
  output->SetOrigin(header->tx, header->ty, header->tz);
  output->AllocateScalars(this->Read->ScalarType, static_cast<int>(header->vdim));
  std::memcpy(output->GetScalarPointer(), header->data,
              header->xdim * header->ydim * header->zdim * header->vdim * header->wdim);
  output->GetPointData()->GetScalars()->SetName("ImageScalars");
  return 1;
}

void vtkShadeKitINRReader::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << this->FileName << "\n";
}
