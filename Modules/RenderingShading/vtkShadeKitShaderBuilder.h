/**
 * @class vtkShadeKitShaderBuilder
 * @brief Assembles the lighting GLSL of one feature key from the chunks of glsl/, and the
 * uniform values that go with it.
 *
 * LightingSource() gives declarations (the variant's uniforms, the shared formulas of
 * ShadeKit::Lighting) and `vec3 sk_shade(vec3 P, vec3 N, vec3 V)`, the lighting equation for
 * exactly the features of the key: a chunk whose feature is absent is not in the text at all.
 * The mapper calls sk_shade per vertex (Gouraud) or per fragment (flat, Phong). Variants are
 * built once per key and cached. Uniforms() lists what the variant declares, with values from
 * the light model, the lights (in the coordinates P is given in: eye coordinates in the mapper)
 * and the material.
 */
#ifndef vtkShadeKitShaderBuilder_h
#define vtkShadeKitShaderBuilder_h

#include "ShadeKitRenderingShadingModule.h" // for the export macro
#include "vtkShadeKitShaderFeatures.h"

#include <string>
#include <vector>

class SHADEKITRENDERINGSHADING_EXPORT vtkShadeKitShaderBuilder
{
public:
  struct Uniform
  {
    std::string Name;
    int Components = 1;        // 1 (float) or 3 (vec3)
    std::vector<float> Values; // Components values per array element
  };

  /** The lighting code of a variant (cached by key). */
  static const std::string& LightingSource(const vtkShadeKitShaderFeatures& features);

  /** The uniforms LightingSource(features) declares, with their values. */
  static std::vector<Uniform> Uniforms(const vtkShadeKitShaderFeatures& features, const vtkShadeKitLightingModel& model,
                                       const std::vector<vtkShadeKitLight>& lights,
                                       const vtkShadeKitMaterial& material);

  /** How many variants have been built so far (each key once). */
  static std::size_t CachedVariants();
};

#endif
