#include "vtkShadeKitWholeImageReader.h"

#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkMatrix3x3.h"
#include "vtkStreamingDemandDrivenPipeline.h"

#include <exception>
#include <new>

vtkShadeKitWholeImageReader::vtkShadeKitWholeImageReader()
{
  this->SetNumberOfInputPorts(0);
}

vtkShadeKitWholeImageReader::~vtkShadeKitWholeImageReader() = default;

void vtkShadeKitWholeImageReader::SetFileName(const std::string& fileName)
{
  if (this->FileName != fileName)
  {
    this->FileName = fileName;
    this->Modified();
  }
}

int vtkShadeKitWholeImageReader::RequestInformation(vtkInformation*, vtkInformationVector**,
                                                    vtkInformationVector* outputVector)
{
  this->ErrorMessage.clear();
  this->Image = nullptr;
  this->Forget();
  std::string problem;
  bool ok = false;
  try
  {
    ok = this->ReadWhole(this->Image, problem);
  }
  catch (const std::bad_alloc&)
  {
    problem = "the file's contents do not fit in memory";
  }
  catch (const std::exception& e)
  {
    problem = std::string("cannot read the file: ") + e.what();
  }
  if (!ok || !this->Image)
  {
    this->ErrorMessage = this->FileName + ": " + (problem.empty() ? std::string("cannot read the file") : problem);
    this->Image = nullptr;
    this->Forget();
    vtkErrorMacro(<< this->ErrorMessage);
    return 0;
  }
  vtkInformation* info = outputVector->GetInformationObject(0);
  info->Set(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), this->Image->GetExtent(), 6);
  info->Set(vtkDataObject::SPACING(), this->Image->GetSpacing(), 3);
  info->Set(vtkDataObject::ORIGIN(), this->Image->GetOrigin(), 3);
  info->Set(vtkDataObject::DIRECTION(), this->Image->GetDirectionMatrix()->GetData(), 9);
  vtkDataObject::SetPointDataActiveScalarInfo(info, this->Image->GetScalarType(),
                                              this->Image->GetNumberOfScalarComponents());
  return 1;
}

int vtkShadeKitWholeImageReader::RequestData(vtkInformation*, vtkInformationVector**,
                                             vtkInformationVector* outputVector)
{
  vtkImageData* output = vtkImageData::GetData(outputVector);
  if (!this->Image)
  {
    output->Initialize();
    return 0;
  }
  output->ShallowCopy(this->Image);
  output->SetDirectionMatrix(this->Image->GetDirectionMatrix());
  return 1;
}

void vtkShadeKitWholeImageReader::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << this->FileName << "\n";
}
