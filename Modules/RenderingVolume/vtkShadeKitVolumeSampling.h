/**
 * @file vtkShadeKitVolumeSampling.h
 * @brief The automatic choice for volumes: the sample distance and interpolation that meet an
 * error budget at the least cost, and the error measure it and the bench share.
 *
 * No closed form says how far a ray-cast image is from the exact integral for an arbitrary grid
 * and transfer function, so the choice measures it: it renders a small preview of the same view
 * with every candidate (sample distances of 2, 1, 1/2 and 1/4 of the smallest voxel spacing, with
 * nearest, trilinear and tricubic interpolation) and a reference at 1/8 of the spacing with
 * tricubic interpolation, and picks the cheapest candidate whose preview error is within the
 * budget; if none is, the most accurate one. Cost is the preview's measured time, so the choice
 * sees what each candidate really costs here (tricubic's 64 voxel reads, pre-integration's
 * tables). The preview is at most PreviewSide pixels on its longer side: the error being
 * predicted is along the rays (sampling and interpolation), which the image's resolution does
 * not change.
 */
#ifndef vtkShadeKitVolumeSampling_h
#define vtkShadeKitVolumeSampling_h

#include "ShadeKitRenderingVolumeModule.h" // for the export macro
#include "vtkShadeKitVolumeRayCaster.h"

#include <vector>

namespace vtkShadeKitVolumeSampling
{
namespace caster = vtkShadeKitVolumeRayCaster;

constexpr int PreviewSide = 96;

/** One candidate and what its preview measured. */
struct Estimate
{
  double SampleDistance = 0.0;
  caster::Interpolation Interpolation = caster::Interpolation::Trilinear;
  double Error = 0.0;   // RMSE against the preview's reference (ImageError)
  double Seconds = 0.0; // the preview's ray-casting time
};

struct Choice
{
  caster::Settings Chosen;         // the base settings with the chosen distance and interpolation
  double EstimatedError = 0.0;     // the chosen candidate's preview error
  bool WithinBudget = false;       // false: no candidate met it; the most accurate was taken
  double Seconds = 0.0;            // the whole choice's cost (every preview and the reference)
  std::vector<Estimate> Estimates; // every candidate, in the order tried
};

/**
 * The error of a ray-cast image against a reference of the same size: the RMSE of the
 * premultiplied colour (the image over black, as a window shows it) over the pixels where
 * either image is not empty (alpha above half an 8-bit level), so that a volume's footprint
 * counts and the background around it does not dilute the error. 0 when both are empty.
 */
SHADEKITRENDERINGVOLUME_EXPORT double ImageError(const std::vector<float>& rgba, const std::vector<float>& reference);

/**
 * Chooses for `view` (its size and depth are replaced by the preview's, which has no depth) the
 * sample distance and interpolation of `base` that meet `budget`; `voxel` is the smallest voxel
 * spacing in the frame's units.
 */
SHADEKITRENDERINGVOLUME_EXPORT Choice Choose(const caster::Grid& grid, const caster::TransferFunction& transfer,
                                             const caster::Settings& base, const caster::View& view,
                                             const caster::Lighting& lighting, double voxel, double budget);
} // namespace vtkShadeKitVolumeSampling

#endif
