/**
 * @file vtkShadeKitVolumeRayCaster.h
 * @brief Ray casting of a scalar grid without VTK types: the algorithm behind
 * vtkShadeKitVolumeRayCastMapper, and the reference its tests and the bench measure.
 *
 * Everything is in one frame, the camera's (eye coordinates, as the lighting core's lights from
 * vtkShadeKitVTKAdapter::LightsOf): the grid carries the matrix from voxel indices to that frame
 * (spacing, the image's direction matrix, its origin, the volume's placement and the view), so
 * that sampling is uniform in physical space whatever the spacing and the view, and gradients
 * are taken by central differences in index space and carried to the frame by the inverse
 * transpose of that matrix (spacing-aware, right for anisotropic and oblique voxels).
 *
 * One call renders one image: for each pixel a ray from the near to the far plane, clipped to
 * the grid's box and to the opaque depth already in the window, sampled at SampleDistance
 * (lengths in the frame's units), classified by the transfer functions, shaded by the lighting
 * core and composited front to back. Rows are spread over all cores (vtkSMPTools).
 */
#ifndef vtkShadeKitVolumeRayCaster_h
#define vtkShadeKitVolumeRayCaster_h

#include "ShadeKitRenderingVolumeModule.h" // for the export macro
#include "vtkShadeKitLight.h"
#include "vtkShadeKitLightingEquation.h"
#include "vtkShadeKitLightingModel.h"
#include "vtkShadeKitMaterial.h"

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace vtkShadeKitVolumeRayCaster
{
/** A view of one scalar grid (not copied): x varies fastest. */
struct Grid
{
  std::array<int, 3> Dimensions{ { 0, 0, 0 } }; // points along i, j, k; each >= 1
  const float* Scalars = nullptr;               // Dimensions[0] * [1] * [2] values, none NaN
  // Optional: the same values as bytes, when they are all whole numbers in 0 .. 255 (a label map,
  // an 8-bit CT): the composite trilinear march reads them instead, a quarter of the memory
  // traffic, for the same image.
  const std::uint8_t* Bytes = nullptr;
  // Row-major 4x4: frame point = IndexToFrame * (i, j, k, 1). Affine (last row 0 0 0 1).
  std::array<double, 16> IndexToFrame{ { 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1 } };
  // The scalars' modification count (e.g. the array's MTime), or 0. Non-zero: Render may reuse
  // what it derived from the scalars (the empty-space blocks' ranges; the zero-opacity cells for
  // the same opacity table) when a later render names the same Scalars, Dimensions and Version;
  // the caller changes Version when the values change. 0: nothing is reused.
  std::uint64_t Version = 0;
};

/**
 * The transfer functions as tables over [Range[0], Range[1]], equally spaced, the first entry at
 * Range[0] and the last at Range[1]; a scalar outside the range takes the nearest end (as
 * vtkColorTransferFunction and vtkPiecewiseFunction clamp). Opacity is the opacity of a slab
 * UnitDistance thick (vtkVolumeProperty's ScalarOpacityUnitDistance), so that a sample
 * SampleDistance long has opacity 1 - (1 - a)^(SampleDistance / UnitDistance). Between entries
 * the tables are interpolated linearly (the corrected opacity table is corrected per entry, then
 * interpolated). Range[0] < Range[1], both finite.
 */
struct TransferFunction
{
  std::array<double, 2> Range{ { 0.0, 1.0 } };
  std::vector<std::array<float, 3>> Colour; // linear RGB; at least 2 entries
  std::vector<float> Opacity;               // in [0, 1]; at least 2 entries
  double UnitDistance = 1.0;                // > 0
};

enum class Mode
{
  Composite, // emission-absorption, front to back
  Maximum,   // maximum intensity projection
  Minimum,   // minimum intensity projection
  Average,   // the mean along the ray inside the grid (X-ray); Value() is the line integral
  Isosurface // the first crossing of IsoValue by the interpolated field, refined to the crossing;
             // opaque (alpha 1), coloured by the transfer function's colour at IsoValue
};

enum class Interpolation
{
  Nearest,
  Trilinear,
  Tricubic // Catmull-Rom over 4 x 4 x 4 voxels: interpolating, no prefilter (the .cxx says why)
};

/** How the rays march; every member is a speed/accuracy knob or an exact acceleration. */
struct Settings
{
  vtkShadeKitVolumeRayCaster::Mode Mode = Mode::Composite;
  vtkShadeKitVolumeRayCaster::Interpolation Interpolation = Interpolation::Trilinear;
  double SampleDistance = 1.0; // > 0, in frame units
  bool PreIntegrated = false;  // Composite: segment colours from pre-integrated tables (Engel et al.)
  bool Shade = false;          // light samples (and Isosurface hits) by the lighting core
  double IsoValue = 0.0;       // Isosurface
  bool Jitter = false;         // offset each ray's first sample by a random fraction of a step
  std::uint32_t Seed = 1;      // the jitter's, so that a render is repeatable
  // Exact accelerations: the image they give is the image without them (to within
  // TerminationOpacity's remainder for early termination).
  bool EarlyTermination = true;
  double TerminationOpacity = 0.999;
  bool EmptySpaceSkipping = true;
  // Volumetric shadows: a shadow ray from each shaded sample towards each light, through the
  // grid, at ShadowSampleDistance; light reaching the sample is scaled by the transmittance.
  bool Shadows = false;
  double ShadowSampleDistance = 0.0; // <= 0: SampleDistance
  // Scattering: the share of each light's contribution given by a Henyey-Greenstein phase
  // function of anisotropy g (0 isotropic, > 0 forward) instead of the surface reflection model.
  double ScatteringBlend = 0.0; // [0, 1]
  double Anisotropy = 0.0;      // (-1, 1)
};

/** The camera: how a pixel's ray is made, and the depth already drawn there. */
struct View
{
  int Width = 0, Height = 0;
  // Row-major 4x4 from normalised device coordinates (x, y, z in [-1, 1], OpenGL's) to the frame
  // (the inverse of the projection), so that a pixel centre's ray runs from z = -1 to z = 1.
  std::array<double, 16> DeviceToFrame{ { 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1 } };
  // Optional: the window's depth in [0, 1] per pixel (row 0 at the bottom, as glReadPixels),
  // Width * Height values; a ray ends where opaque geometry is. Null: nothing drawn.
  const float* Depth = nullptr;
};

/**
 * The lights, material and lighting model of the lighting core, in the frame. A sample of
 * transfer-function colour c is lit as vtkShadeKitLightingEquation::Evaluate lights a surface of
 * material Material with Ambient and Diffuse multiplied by c (Specular, Emission and the rest
 * kept), normal minus the gradient, at the sample's point, seen from Viewer. Material.Opacity
 * is not used (the transfer function's opacity is).
 */
struct Lighting
{
  vtkShadeKitLightingModel Model;
  std::vector<vtkShadeKitLight> Lights;
  vtkShadeKitMaterial Material;
  // The frame is the camera's: the eye at its origin, looking down -z.
  vtkShadeKitLightingEquation::Viewer Viewer{ { 0.0, 0.0, 0.0 }, { 0.0, 0.0, 1.0 } };
};

/** One rendered image; row 0 at the bottom. */
struct Image
{
  int Width = 0, Height = 0;
  std::vector<float> RGBA;  // premultiplied by alpha, 4 per pixel, front-to-back composited
  std::vector<float> Value; // per pixel: the mode's scalar (maximum, minimum, line integral,
                            // the iso crossing's value) or NaN where the ray missed the grid
                            // (or the surface); always NaN in Composite
  std::vector<float> Depth; // window depth of the first opaque-enough point (Isosurface hit, or
                            // where Composite's opacity passed TerminationOpacity), else 1
};

/** What a render did, for the bench and the tests of the exact accelerations. */
struct Counts
{
  std::int64_t Rays = 0;           // rays that met the grid
  std::int64_t Samples = 0;        // samples classified
  std::int64_t SkippedSamples = 0; // samples not taken by empty-space skipping
  std::int64_t TerminatedRays = 0; // rays stopped by early termination
  std::int64_t ShadowSamples = 0;
};

/**
 * Checks `grid`, `transfer`, `settings` and `view`; an empty string when they can be rendered,
 * else what is wrong (a zero dimension, a singular matrix, a sample distance that is not a
 * positive finite number, tables that are too short or hold NaN...).
 */
SHADEKITRENDERINGVOLUME_EXPORT std::string Check(const Grid& grid, const TransferFunction& transfer,
                                                 const Settings& settings, const View& view);

/** Renders; Check() must have returned an empty string. */
SHADEKITRENDERINGVOLUME_EXPORT Image Render(const Grid& grid, const TransferFunction& transfer,
                                            const Settings& settings, const View& view, const Lighting& lighting,
                                            Counts* counts = nullptr);
/** The same into `image`, whose buffers are reused when they have the right size (a mapper
 * rendering frame after frame). */
SHADEKITRENDERINGVOLUME_EXPORT void Render(const Grid& grid, const TransferFunction& transfer, const Settings& settings,
                                           const View& view, const Lighting& lighting, Image& image,
                                           Counts* counts = nullptr);

// The pieces of Render's shading, exposed so that the tests compare them with the lighting core
// and with their analytic values.

/**
 * The colour Render gives a sample of transfer-function colour `colour` at frame point `point`
 * with frame gradient `gradient`, through the same per-render hoisted invariants; `transmittance`
 * (one per light, or null for 1) scales each light's diffuse, specular and scattering terms, and
 * settings.ScatteringBlend / Anisotropy mix in the phase function. With no transmittance and no
 * blend it equals vtkShadeKitLightingEquation::Evaluate(...).Total() as Lighting's comment says.
 */
SHADEKITRENDERINGVOLUME_EXPORT std::array<double, 3> ShadeSample(const Lighting& lighting, const Settings& settings,
                                                                 const std::array<double, 3>& colour,
                                                                 const std::array<double, 3>& point,
                                                                 const std::array<double, 3>& gradient,
                                                                 const double* transmittance = nullptr);

/**
 * The Henyey-Greenstein phase function (1 - g^2) / (4 pi (1 + g^2 - 2 g cos)^1.5), per steradian:
 * it integrates to 1 over the sphere, and its mean cosine is g. The scattering term of a light is
 * 4 pi times it times the light's diffuse colour times the (coloured) material diffuse colour, so
 * that g = 0 is as bright as a Lambertian surface lit head-on; cos is the angle between the
 * light's travel direction and the direction to the viewer (g > 0 is bright looking at the light).
 */
SHADEKITRENDERINGVOLUME_EXPORT double HenyeyGreenstein(double cosTheta, double g);

/**
 * The transmittance exp(-integral sigma) from frame point `point` to `light` through the grid,
 * sampled every ShadowSampleDistance (or SampleDistance) with settings' interpolation, with
 * sigma = -ln(1 - a) / UnitDistance from the uncorrected opacity table (a capped below 1).
 */
SHADEKITRENDERINGVOLUME_EXPORT double Transmittance(const Grid& grid, const TransferFunction& transfer,
                                                    const Settings& settings, const vtkShadeKitLight& light,
                                                    const std::array<double, 3>& point);
} // namespace vtkShadeKitVolumeRayCaster

#endif
