/**
 * @class vtkShadeKitWeightedTranslucentPass
 * @brief McGuire and Bavoil's weighted blended order-independent transparency: one pass, the
 * nearer fragments weighted more, approximate.
 *
 * VTK's vtkOrderIndependentTranslucentPass composites the weighted average of the translucent
 * colours, each weighted by its alpha only: sum(c a) / sum(a), times 1 - prod(1 - a). McGuire
 * and Bavoil (2013) weight each fragment also by its depth, so that what is in front counts more:
 * sum(c a w) / sum(a w), times 1 - prod(1 - a), with w(z) = clamp(1000 (1 - z)^3, 1, 1000) for
 * the fragment's window depth z (their depth-buffer weight, scaled to VTK's half-float targets:
 * 64 layers of weight 1000 stay finite, and a lone layer of alpha 0.01 is not lost to VTK's
 * 0.01 floor on sum(a w)). This subclass changes only what the fragments write; the targets,
 * the blending and the final composite are VTK's.
 */
#ifndef vtkShadeKitWeightedTranslucentPass_h
#define vtkShadeKitWeightedTranslucentPass_h

#include "ShadeKitRenderingTransparencyModule.h" // for the export macro
#include "vtkOrderIndependentTranslucentPass.h"

class SHADEKITRENDERINGTRANSPARENCY_EXPORT vtkShadeKitWeightedTranslucentPass
  : public vtkOrderIndependentTranslucentPass
{
public:
  static vtkShadeKitWeightedTranslucentPass* New();
  vtkTypeMacro(vtkShadeKitWeightedTranslucentPass, vtkOrderIndependentTranslucentPass);

  bool PostReplaceShaderValues(std::string& vertexShader, std::string& geometryShader, std::string& fragmentShader,
                               vtkAbstractMapper* mapper, vtkProp* prop) override;

protected:
  vtkShadeKitWeightedTranslucentPass() = default;
  ~vtkShadeKitWeightedTranslucentPass() override = default;

private:
  vtkShadeKitWeightedTranslucentPass(const vtkShadeKitWeightedTranslucentPass&) = delete;
  void operator=(const vtkShadeKitWeightedTranslucentPass&) = delete;
};

#endif
