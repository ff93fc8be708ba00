/**
 * @class vtkShadeKitVolumeRayCastMapper
 * @brief A drop-in vtkVolumeMapper that ray casts on the CPU over all cores and lights its samples
 * with ShadeKit's lighting core: the same lights, material terms and reflection models as
 * ShadeKit's surfaces.
 *
 * It reads what VTK's volume mappers read: the input vtkImageData (spacing, origin and direction
 * matrix), the vtkVolume's matrix, and the vtkVolumeProperty's colour (RGB or grey) and scalar
 * opacity functions, ScalarOpacityUnitDistance, Shade, Ambient, Diffuse, Specular, SpecularPower,
 * InterpolationType and IsoSurfaceValues; the blend modes composite, maximum, minimum, average
 * and isosurface. Additive and slice blending are not drawn (an error message says so).
 *
 * Rays stop at the depth of what the window already holds (opaque surfaces drawn before the
 * volume), so meshes and volumes mix; the image is then blended over the window
 * (premultiplied alpha). In isosurface mode the hit's depth is written too, so that geometry
 * drawn afterwards is hidden behind the surface.
 *
 * Sampling is fixed, never adjusted to a frame rate: SampleDistance is in world units (0: half the
 * smallest voxel spacing), uniform along every ray whatever the spacing and the view. ShadeKit's
 * own knobs: tricubic interpolation, pre-integrated transfer functions, jittered ray starts,
 * volumetric shadows with Henyey-Greenstein scattering, and the two exact accelerations (early
 * ray termination, empty-space skipping), each of which can be switched off to measure it.
 */
#ifndef vtkShadeKitVolumeRayCastMapper_h
#define vtkShadeKitVolumeRayCastMapper_h

#include "ShadeKitRenderingVolumeModule.h" // for the export macro
#include "vtkShadeKitLightingModel.h"      // for the light model
#include "vtkShadeKitMaterial.h"           // for the reflection model
#include "vtkShadeKitVolumeRayCaster.h"    // for the image and counts of the last render
#include "vtkShadeKitVolumeSampling.h"     // for the automatic choice
#include "vtkVolumeMapper.h"

#include <memory>
#include <string>

class SHADEKITRENDERINGVOLUME_EXPORT vtkShadeKitVolumeRayCastMapper : public vtkVolumeMapper
{
public:
  static vtkShadeKitVolumeRayCastMapper* New();
  vtkTypeMacro(vtkShadeKitVolumeRayCastMapper, vtkVolumeMapper);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /** The distance between samples along a ray, in world units; 0 (the default): half the
   * smallest voxel spacing. */
  vtkSetClampMacro(SampleDistance, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(SampleDistance, double);

  /** The automatic choice: the sample distance and interpolation that meet ErrorBudget (an RMSE
   * of the premultiplied colour over the volume's footprint) at the least cost, chosen from
   * previews (vtkShadeKitVolumeSampling) when the input, the property or the mapper change;
   * SampleDistance and Tricubic are then ignored. */
  vtkSetMacro(AutomaticSampling, bool);
  vtkGetMacro(AutomaticSampling, bool);
  vtkBooleanMacro(AutomaticSampling, bool);
  vtkSetClampMacro(ErrorBudget, double, 1e-6, 1.0);
  vtkGetMacro(ErrorBudget, double);
  /** What the last automatic choice measured and picked. */
  const vtkShadeKitVolumeSampling::Choice& GetLastChoice() const;

  /** Tricubic interpolation instead of the property's nearest or linear. */
  vtkSetMacro(Tricubic, bool);
  vtkGetMacro(Tricubic, bool);
  vtkBooleanMacro(Tricubic, bool);

  /** Pre-integrated transfer functions for composite blending (Engel et al.). */
  vtkSetMacro(PreIntegrated, bool);
  vtkGetMacro(PreIntegrated, bool);
  vtkBooleanMacro(PreIntegrated, bool);

  /** A per-ray random offset of the first sample against wood-grain artefacts; repeatable for a
   * seed. */
  vtkSetMacro(Jitter, bool);
  vtkGetMacro(Jitter, bool);
  vtkBooleanMacro(Jitter, bool);
  vtkSetMacro(Seed, unsigned int);
  vtkGetMacro(Seed, unsigned int);

  /** The exact accelerations, on by default; off only to measure what they save. */
  vtkSetMacro(EarlyTermination, bool);
  vtkGetMacro(EarlyTermination, bool);
  vtkBooleanMacro(EarlyTermination, bool);
  vtkSetMacro(EmptySpaceSkipping, bool);
  vtkGetMacro(EmptySpaceSkipping, bool);
  vtkBooleanMacro(EmptySpaceSkipping, bool);

  /** Volumetric shadows: a shadow ray per shaded sample towards each light. */
  vtkSetMacro(Shadows, bool);
  vtkGetMacro(Shadows, bool);
  vtkBooleanMacro(Shadows, bool);
  /** The share of each light given by the Henyey-Greenstein phase function, in [0, 1]. */
  vtkSetClampMacro(ScatteringBlend, double, 0.0, 1.0);
  vtkGetMacro(ScatteringBlend, double);
  /** The phase function's anisotropy g, in (-1, 1): 0 isotropic, > 0 forward scattering. */
  vtkSetClampMacro(Anisotropy, double, -0.99, 0.99);
  vtkGetMacro(Anisotropy, double);

  /** The reflection model of shaded samples (vtkVolumeProperty has none): Blinn by default. */
  void SetReflection(vtkShadeKitMaterial::Reflection model);
  vtkShadeKitMaterial::Reflection GetReflection() const { return this->Reflection; }

  /** The light model (global ambient, local viewer, two-sided, attenuation convention); without
   * one, the renderer's ambient and two-sided lighting with OpenGL's defaults, as
   * vtkShadeKitVTKAdapter::LightingModelOf reads them. */
  void SetLightingModel(const vtkShadeKitLightingModel& model);

  /** Empty after a successful render, else why nothing was drawn. */
  const std::string& GetErrorMessage() const { return this->ErrorMessage; }

  /** The last render's image (RGBA, Value, Depth), what it counted, and its ray-casting time. */
  const vtkShadeKitVolumeRayCaster::Image& GetLastImage() const;
  const vtkShadeKitVolumeRayCaster::Counts& GetLastCounts() const;
  double GetLastRayCastSeconds() const { return this->LastRayCastSeconds; }

  /** Builds the ray caster's inputs for `ren` and `vol` and renders without drawing: what the bench
   * and the tests use to get the image of a view without a window's 8 bits. False (and
   * GetErrorMessage()) when the input or the property cannot be rendered. */
  bool RenderImage(vtkRenderer* ren, vtkVolume* vol, const float* depth);

  void Render(vtkRenderer* ren, vtkVolume* vol) override;
  void ReleaseGraphicsResources(vtkWindow* window) override;

protected:
  vtkShadeKitVolumeRayCastMapper();
  ~vtkShadeKitVolumeRayCastMapper() override;

private:
  vtkShadeKitVolumeRayCastMapper(const vtkShadeKitVolumeRayCastMapper&) = delete;
  void operator=(const vtkShadeKitVolumeRayCastMapper&) = delete;

  double SampleDistance = 0.0;
  bool AutomaticSampling = false;
  double ErrorBudget = 0.01;
  bool Tricubic = false;
  bool PreIntegrated = false;
  bool Jitter = false;
  unsigned int Seed = 1;
  bool EarlyTermination = true;
  bool EmptySpaceSkipping = true;
  bool Shadows = false;
  double ScatteringBlend = 0.0;
  double Anisotropy = 0.0;
  vtkShadeKitMaterial::Reflection Reflection = vtkShadeKitMaterial::Reflection::Blinn;
  bool HasLightingModel = false;
  vtkShadeKitLightingModel LightingModel;
  std::string ErrorMessage;
  double LastRayCastSeconds = 0.0;

  struct Internals; // the float copy of the scalars, the last image, the GL quad and textures
  std::unique_ptr<Internals> Internal;
};

#endif
