#include "vtkShadeKitSheppLoganSource.h"

#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkSMPTools.h"
#include "vtkStreamingDemandDrivenPipeline.h"

#include <cmath>
#include <string>

vtkStandardNewMacro(vtkShadeKitSheppLoganSource);

vtkShadeKitSheppLoganSource::vtkShadeKitSheppLoganSource()
{
  this->SetNumberOfInputPorts(0);
}

void vtkShadeKitSheppLoganSource::SetDirectionMatrix(const double elements[9])
{
  for (int k = 0; k < 9; ++k)
  {
    this->DirectionMatrix[k] = elements[k];
  }
  this->Modified();
}

void vtkShadeKitSheppLoganSource::SetAmplitudes(vtkShadeKitSheppLoganPhantom::Amplitudes amplitudes)
{
  if (this->Amplitudes != amplitudes)
  {
    this->Amplitudes = amplitudes;
    this->Modified();
  }
}

vtkShadeKitSheppLoganPhantom vtkShadeKitSheppLoganSource::GetPhantom() const
{
  return vtkShadeKitSheppLoganPhantom(this->Amplitudes, this->HalfSize,
                                      { { this->PhantomCentre[0], this->PhantomCentre[1], this->PhantomCentre[2] } });
}

void vtkShadeKitSheppLoganSource::GetOutputOrigin(double origin[3]) const
{
  for (int r = 0; r < 3; ++r)
  {
    origin[r] = this->Origin[r];
  }
  if (!this->CenterGrid)
  {
    return;
  }
  // The grid's centre, index (n - 1) / 2, on the phantom's centre.
  for (int r = 0; r < 3; ++r)
  {
    origin[r] = this->PhantomCentre[r];
    for (int c = 0; c < 3; ++c)
    {
      origin[r] -= this->DirectionMatrix[3 * r + c] * 0.5 * (this->Dimensions[c] - 1) * this->Spacing[c];
    }
  }
}

std::string vtkShadeKitSheppLoganSource::CheckSettings() const
{
  const char* axis = "ijk";
  double voxels = 1.0;
  for (int c = 0; c < 3; ++c)
  {
    if (!(this->Spacing[c] > 0.0) || !std::isfinite(this->Spacing[c]))
    {
      return std::string("the spacing along ") + axis[c] + " (" + std::to_string(this->Spacing[c]) +
        ") is not a positive finite number";
    }
    if (this->Dimensions[c] < 1 || this->Dimensions[c] > 65536)
    {
      return std::string("the dimension along ") + axis[c] + " (" + std::to_string(this->Dimensions[c]) +
        ") is not from 1 to 65536";
    }
    voxels *= this->Dimensions[c];
  }
  if (voxels > static_cast<double>(this->MaximumVoxels))
  {
    return std::to_string(this->Dimensions[0]) + " x " + std::to_string(this->Dimensions[1]) + " x " +
      std::to_string(this->Dimensions[2]) + " = " + std::to_string(static_cast<long long>(voxels)) +
      " voxels exceed the maximum of " + std::to_string(this->MaximumVoxels);
  }
  const double* m = this->DirectionMatrix;
  for (int k = 0; k < 9; ++k)
  {
    if (!std::isfinite(m[k]))
    {
      return "the direction matrix is not finite";
    }
  }
  const double det =
    m[0] * (m[4] * m[8] - m[5] * m[7]) - m[1] * (m[3] * m[8] - m[5] * m[6]) + m[2] * (m[3] * m[7] - m[4] * m[6]);
  if (!(std::abs(det) > 1e-12))
  {
    return "the direction matrix is singular";
  }
  if (!this->CenterGrid &&
      !(std::isfinite(this->Origin[0]) && std::isfinite(this->Origin[1]) && std::isfinite(this->Origin[2])))
  {
    return "the origin is not finite";
  }
  if (this->Supersampling < 1 || this->Supersampling > 32)
  {
    return "the supersampling " + std::to_string(this->Supersampling) + " is not from 1 to 32";
  }
  const std::string phantom =
    vtkShadeKitSheppLoganPhantom::Check(vtkShadeKitSheppLoganPhantom::Table(this->Amplitudes), this->HalfSize,
                                        { { this->PhantomCentre[0], this->PhantomCentre[1], this->PhantomCentre[2] } });
  return phantom;
}

int vtkShadeKitSheppLoganSource::RequestInformation(vtkInformation*, vtkInformationVector**,
                                                    vtkInformationVector* outputVector)
{
  vtkInformation* info = outputVector->GetInformationObject(0);
  this->ErrorMessage = this->CheckSettings();
  if (!this->ErrorMessage.empty())
  {
    this->ErrorMessage = "vtkShadeKitSheppLoganSource: " + this->ErrorMessage;
    vtkErrorMacro(<< this->ErrorMessage);
    // RequestData will not run: empty the output of an earlier update here.
    if (vtkImageData* output = vtkImageData::GetData(info))
    {
      output->Initialize();
    }
    return 0;
  }
  const int extent[6] = { 0, this->Dimensions[0] - 1, 0, this->Dimensions[1] - 1, 0, this->Dimensions[2] - 1 };
  info->Set(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), extent, 6);
  info->Set(vtkDataObject::SPACING(), this->Spacing, 3);
  double origin[3];
  this->GetOutputOrigin(origin);
  info->Set(vtkDataObject::ORIGIN(), origin, 3);
  info->Set(vtkDataObject::DIRECTION(), this->DirectionMatrix, 9);
  vtkDataObject::SetPointDataActiveScalarInfo(info, VTK_FLOAT, 1);
  return 1;
}

int vtkShadeKitSheppLoganSource::RequestData(vtkInformation*, vtkInformationVector**,
                                             vtkInformationVector* outputVector)
{
  vtkImageData* output = vtkImageData::GetData(outputVector);
  output->Initialize();
  if (!this->ErrorMessage.empty())
  {
    return 0;
  }
  const int nx = this->Dimensions[0], ny = this->Dimensions[1], nz = this->Dimensions[2];
  double origin[3];
  this->GetOutputOrigin(origin);
  vtkNew<vtkFloatArray> density;
  density->SetName("Density");
  if (!density->SetNumberOfValues(vtkIdType(nx) * ny * nz))
  {
    this->ErrorMessage =
      "vtkShadeKitSheppLoganSource: cannot allocate " + std::to_string(vtkIdType(nx) * ny * nz) + " voxels";
    vtkErrorMacro(<< this->ErrorMessage);
    return 0;
  }
  const vtkShadeKitSheppLoganPhantom phantom = this->GetPhantom();
  const int n = this->Supersampling;
  const double* spacing = this->Spacing;
  const double* direction = this->DirectionMatrix;
  float* values = density->GetPointer(0);
  // One (j, k) row of voxels per task.
  vtkSMPTools::For(0, vtkIdType(ny) * nz,
                   [&](vtkIdType begin, vtkIdType end)
                   {
                     for (vtkIdType row = begin; row < end; ++row)
                     {
                       const int j = static_cast<int>(row % ny), k = static_cast<int>(row / ny);
                       for (int i = 0; i < nx; ++i)
                       {
                         double sum = 0.0;
                         for (int c = 0; c < n; ++c)
                         {
                           for (int b = 0; b < n; ++b)
                           {
                             for (int a = 0; a < n; ++a)
                             {
                               // Sample centres of an n^3 split of the cell, index +- 1/2.
                               const double di = (a + 0.5) / n - 0.5, dj = (b + 0.5) / n - 0.5,
                                            dk = (c + 0.5) / n - 0.5;
                               vtkShadeKitSheppLoganPhantom::Vec3 p;
                               vtkImageData::TransformContinuousIndexToPhysicalPoint(i + di, j + dj, k + dk, origin,
                                                                                     spacing, direction, p.data());
                               sum += phantom.Density(p);
                             }
                           }
                         }
                         values[row * nx + i] = static_cast<float>(n == 1 ? sum : sum / (double(n) * n * n));
                       }
                     }
                   });
  output->SetExtent(0, nx - 1, 0, ny - 1, 0, nz - 1);
  output->SetSpacing(this->Spacing);
  output->SetOrigin(origin);
  output->SetDirectionMatrix(this->DirectionMatrix);
  output->GetPointData()->SetScalars(density);
  return 1;
}

void vtkShadeKitSheppLoganSource::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Dimensions: " << this->Dimensions[0] << " x " << this->Dimensions[1] << " x " << this->Dimensions[2]
     << "\n"
     << indent << "Spacing: " << this->Spacing[0] << " " << this->Spacing[1] << " " << this->Spacing[2] << "\n"
     << indent << "CenterGrid: " << this->CenterGrid << "\n"
     << indent << "HalfSize: " << this->HalfSize << "\n"
     << indent << "Supersampling: " << this->Supersampling << "\n";
}
