/**
 * @class vtkShadeKitVTKAdapter
 * @brief VTK's lights, properties and renderers as the lighting core's lights, materials and
 * lighting model: the one place where VTK's scene turns into the terms of OpenGL's equation.
 *
 * Used by vtkShadeKitPolyDataMapper for each draw, by shadekit bench for its reference images
 * and by the tests, so that all of them read a VTK scene the same way:
 * - a light that is switched on, in eye coordinates; its colours times its intensity; a
 *   positional light with a ConeAngle below 180 degrees is a spot (OpenGL's meaning);
 * - a property's colours times their coefficients, its SpecularPower as the shininess unless
 *   one is given (vtkProperty clamps it to 128), its opacity;
 * - the renderer's ambient as the global ambient, its TwoSidedLighting.
 */
#ifndef vtkShadeKitVTKAdapter_h
#define vtkShadeKitVTKAdapter_h

#include "ShadeKitRenderingShadingModule.h" // for the export macro
#include "vtkShadeKitLight.h"
#include "vtkShadeKitLightingModel.h"
#include "vtkShadeKitMaterial.h"

#include <vector>

class vtkLight;
class vtkMatrix4x4;
class vtkProperty;
class vtkRenderer;

class SHADEKITRENDERINGSHADING_EXPORT vtkShadeKitVTKAdapter
{
public:
  /** Directional, point or spot, as the core draws `light`. */
  static vtkShadeKitLight::Type KindOf(vtkLight* light);

  /** `light` in the coordinates `view` maps world coordinates to (the camera's: eye coordinates). */
  static vtkShadeKitLight LightOf(vtkLight* light, vtkMatrix4x4* view);

  /** The renderer's switched-on lights, in its order, in eye coordinates. */
  static std::vector<vtkShadeKitLight> LightsOf(vtkRenderer* renderer);

  /**
   * `base` (the reflection model and the physical parameters, which vtkProperty does not have)
   * with the colours, shininess and opacity of `property`; `shininess` >= 0 replaces the
   * property's SpecularPower.
   */
  static vtkShadeKitMaterial MaterialOf(vtkProperty* property, const vtkShadeKitMaterial& base,
                                        double shininess = -1.0);

  /** The renderer's global ambient and two-sided lighting; the rest as OpenGL's defaults. */
  static vtkShadeKitLightingModel LightingModelOf(vtkRenderer* renderer);
};

#endif
