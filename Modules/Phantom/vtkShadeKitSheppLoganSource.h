/**
 * @class vtkShadeKitSheppLoganSource
 * @brief Samples the 3-D modified Shepp-Logan phantom (vtkShadeKitSheppLoganPhantom) into a
 * vtkImageData of float densities, "Density", over all cores (vtkSMPTools).
 *
 * Voxel (i, j, k) holds the phantom at the physical point VTK's index-to-physical mapping gives,
 * Origin + DirectionMatrix * (i sx, j sy, k sz) (vtkImageData::TransformIndexToPhysicalPoint),
 * so that a renderer that honours the direction matrix shows the same physical phantom whatever
 * the spacing (anisotropic allowed) and the direction. With Supersampling n > 1 each voxel is the
 * mean of n^3 samples spread evenly over its cell, index (i, j, k) +- 1/2 (partial volume: the
 * isosurfaces of the image then converge to the ellipsoids as the voxels shrink). With CenterGrid
 * (the default) the origin is chosen so that the grid's centre is the phantom's centre; otherwise
 * Origin is used as given.
 *
 * A spacing that is zero, negative or not finite, a dimension below 1 or above 65536, more than
 * MaximumVoxels voxels (refused before anything is allocated), a singular or non-finite direction
 * matrix, a half-size that is not a positive number, a supersampling outside 1..32: an error
 * (GetErrorMessage()) and an empty output.
 */
#ifndef vtkShadeKitSheppLoganSource_h
#define vtkShadeKitSheppLoganSource_h

#include "ShadeKitPhantomModule.h" // for the export macro
#include "vtkImageAlgorithm.h"
#include "vtkShadeKitSheppLoganPhantom.h" // for the phantom it samples

#include <string>

class SHADEKITPHANTOM_EXPORT vtkShadeKitSheppLoganSource : public vtkImageAlgorithm
{
public:
  static vtkShadeKitSheppLoganSource* New();
  vtkTypeMacro(vtkShadeKitSheppLoganSource, vtkImageAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /** Points along i, j, k (default 128 each). */
  vtkSetVector3Macro(Dimensions, int);
  vtkGetVector3Macro(Dimensions, int);
  /** Physical distance between points along i, j, k (default 1.5625: 128 of them span 200). */
  vtkSetVector3Macro(Spacing, double);
  vtkGetVector3Macro(Spacing, double);
  /** The physical point of index (0, 0, 0) when CenterGrid is off. */
  vtkSetVector3Macro(Origin, double);
  vtkGetVector3Macro(Origin, double);
  /** Put the grid's centre on the phantom's centre (default on), ignoring Origin. */
  vtkSetMacro(CenterGrid, bool);
  vtkGetMacro(CenterGrid, bool);
  vtkBooleanMacro(CenterGrid, bool);
  /** Row-major 3x3, the image's direction matrix (default identity). */
  void SetDirectionMatrix(const double elements[9]);
  const double* GetDirectionMatrix() const { return this->DirectionMatrix; }

  /** [-1, 1]^3 maps to PhantomCentre +- HalfSize (default 100, centre 0). */
  vtkSetMacro(HalfSize, double);
  vtkGetMacro(HalfSize, double);
  vtkSetVector3Macro(PhantomCentre, double);
  vtkGetVector3Macro(PhantomCentre, double);
  /** The phantom's amplitudes (default Modified). */
  void SetAmplitudes(vtkShadeKitSheppLoganPhantom::Amplitudes amplitudes);
  vtkShadeKitSheppLoganPhantom::Amplitudes GetAmplitudes() const { return this->Amplitudes; }

  /** n^3 samples per voxel (default 1: the point at the voxel's centre). */
  vtkSetMacro(Supersampling, int);
  vtkGetMacro(Supersampling, int);

  /** The largest image allowed, in voxels (default 2^30: 4 GiB of floats). */
  vtkSetMacro(MaximumVoxels, vtkIdType);
  vtkGetMacro(MaximumVoxels, vtkIdType);

  /** The phantom these settings sample (throws std::invalid_argument for a bad half-size). */
  vtkShadeKitSheppLoganPhantom GetPhantom() const;
  /** The origin the output has: Origin, or the centred one. */
  void GetOutputOrigin(double origin[3]) const;

  /** Empty after a successful update, else what is wrong with the settings. */
  const std::string& GetErrorMessage() const { return this->ErrorMessage; }

protected:
  vtkShadeKitSheppLoganSource();
  ~vtkShadeKitSheppLoganSource() override = default;
  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

private:
  vtkShadeKitSheppLoganSource(const vtkShadeKitSheppLoganSource&) = delete;
  void operator=(const vtkShadeKitSheppLoganSource&) = delete;

  // Empty when the settings can be sampled, else the problem.
  std::string CheckSettings() const;

  int Dimensions[3] = { 128, 128, 128 };
  double Spacing[3] = { 1.5625, 1.5625, 1.5625 };
  double Origin[3] = { 0.0, 0.0, 0.0 };
  bool CenterGrid = true;
  double DirectionMatrix[9] = { 1, 0, 0, 0, 1, 0, 0, 0, 1 };
  double HalfSize = 100.0;
  double PhantomCentre[3] = { 0.0, 0.0, 0.0 };
  vtkShadeKitSheppLoganPhantom::Amplitudes Amplitudes = vtkShadeKitSheppLoganPhantom::Amplitudes::Modified;
  int Supersampling = 1;
  vtkIdType MaximumVoxels = vtkIdType(1) << 30;
  std::string ErrorMessage;
};

#endif
