#include "vtkShadeKitVolumeSampling.h"

#include <algorithm>
#include <chrono>
#include <cmath>

namespace vtkShadeKitVolumeSampling
{
namespace
{
// The candidates, coarsest first, as fractions of the smallest voxel spacing.
constexpr double Distances[] = { 2.0, 1.0, 0.5, 0.25 };
constexpr caster::Interpolation Interpolations[] = { caster::Interpolation::Nearest, caster::Interpolation::Trilinear,
                                                     caster::Interpolation::Tricubic };
constexpr double ReferenceDistance = 0.125;
// A pixel counts as covered above half an 8-bit level of opacity.
constexpr double Covered = 0.5 / 255.0;

double Seconds(std::chrono::steady_clock::time_point since)
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - since).count();
}
} // namespace

double ImageError(const std::vector<float>& rgba, const std::vector<float>& reference)
{
  const size_t n = std::min(rgba.size(), reference.size()) / 4;
  double sum = 0.0;
  size_t counted = 0;
  for (size_t p = 0; p < n; ++p)
  {
    if (rgba[4 * p + 3] <= Covered && reference[4 * p + 3] <= Covered)
    {
      continue;
    }
    for (size_t c = 0; c < 3; ++c)
    {
      const double d = static_cast<double>(rgba[4 * p + c]) - reference[4 * p + c];
      sum += d * d;
    }
    ++counted;
  }
  return counted ? std::sqrt(sum / (3.0 * counted)) : 0.0;
}

Choice Choose(const caster::Grid& grid, const caster::TransferFunction& transfer, const caster::Settings& base,
              const caster::View& view, const caster::Lighting& lighting, double voxel, double budget)
{
  const auto start = std::chrono::steady_clock::now();
  // The same projection at a smaller size: DeviceToFrame maps normalised coordinates, which do
  // not depend on the pixel count.
  caster::View preview = view;
  const double scale = std::min(1.0, static_cast<double>(PreviewSide) / std::max(view.Width, view.Height));
  preview.Width = std::max(1, static_cast<int>(std::lround(view.Width * scale)));
  preview.Height = std::max(1, static_cast<int>(std::lround(view.Height * scale)));
  preview.Depth = nullptr;

  caster::Settings reference = base;
  reference.SampleDistance = ReferenceDistance * voxel;
  reference.Interpolation = caster::Interpolation::Tricubic;
  reference.Jitter = false;
  const caster::Image exact = caster::Render(grid, transfer, reference, preview, lighting);

  Choice choice;
  const Estimate* best = nullptr;     // the cheapest within the budget
  const Estimate* accurate = nullptr; // the most accurate, if none is within it
  choice.Estimates.reserve(std::size(Distances) * std::size(Interpolations));
  for (caster::Interpolation interpolation : Interpolations)
  {
    for (double fraction : Distances)
    {
      caster::Settings candidate = base;
      candidate.SampleDistance = fraction * voxel;
      candidate.Interpolation = interpolation;
      const auto began = std::chrono::steady_clock::now();
      const caster::Image image = caster::Render(grid, transfer, candidate, preview, lighting);
      Estimate estimate;
      estimate.Seconds = Seconds(began);
      estimate.SampleDistance = candidate.SampleDistance;
      estimate.Interpolation = interpolation;
      estimate.Error = ImageError(image.RGBA, exact.RGBA);
      choice.Estimates.push_back(estimate);
      // Finer distances of one interpolation only cost more: stop at the first that meets it.
      if (estimate.Error <= budget)
      {
        break;
      }
    }
  }
  for (const Estimate& e : choice.Estimates)
  {
    if (e.Error <= budget && (!best || e.Seconds < best->Seconds))
    {
      best = &e;
    }
    if (!accurate || e.Error < accurate->Error)
    {
      accurate = &e;
    }
  }
  const Estimate& picked = best ? *best : *accurate;
  choice.Chosen = base;
  choice.Chosen.SampleDistance = picked.SampleDistance;
  choice.Chosen.Interpolation = picked.Interpolation;
  choice.EstimatedError = picked.Error;
  choice.WithinBudget = best != nullptr;
  choice.Seconds = Seconds(start);
  return choice;
}
} // namespace vtkShadeKitVolumeSampling
