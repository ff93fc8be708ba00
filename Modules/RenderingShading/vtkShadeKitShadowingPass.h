/**
 * @class vtkShadeKitShadowingPass
 * @brief A render pass that tells ShadeKit's mapper how much of each light reaches a fragment.
 *
 * The mapper's lighting multiplies each light's diffuse and specular terms by a shadow factor
 * (1 lit, 0 in shadow). A pass of this kind, found among an actor's render passes, declares what
 * its factors need in the fragment shader (PreReplaceShaderValues, keeping `//VTK::Light::Dec`)
 * and gives, for the renderer's i-th light, a GLSL expression of the factor, evaluated where the
 * mapper lights the fragment; `vertexVC` (the fragment's position in view coordinates) is
 * defined there. vtkShadeKitShadowMapPass is one; VTK's vtkShadowMapPass is read by the mapper
 * directly.
 */
#ifndef vtkShadeKitShadowingPass_h
#define vtkShadeKitShadowingPass_h

#include "ShadeKitRenderingShadingModule.h" // for the export macro
#include "vtkOpenGLRenderPass.h"

#include <string>

class SHADEKITRENDERINGSHADING_EXPORT vtkShadeKitShadowingPass : public vtkOpenGLRenderPass
{
public:
  vtkTypeMacro(vtkShadeKitShadowingPass, vtkOpenGLRenderPass);

  /** The shadow factor of the renderer's `lightIndex`-th light (counting lights switched off),
   * or an empty string where that light casts no shadow. */
  virtual std::string GetShadowFactor(int lightIndex) const = 0;

protected:
  vtkShadeKitShadowingPass() = default;
  ~vtkShadeKitShadowingPass() override = default;

private:
  vtkShadeKitShadowingPass(const vtkShadeKitShadowingPass&) = delete;
  void operator=(const vtkShadeKitShadowingPass&) = delete;
};

#endif
