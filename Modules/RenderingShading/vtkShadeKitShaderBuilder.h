/**
 * @class vtkShadeKitShaderBuilder
 * @brief Assembles the lighting GLSL of one feature key from the chunks of glsl/, and the
 * uniform values that go with it.
 *
 * LightingSource() is the variant's `#define`s (vtkShadeKitShaderFeatures::Defines()), the shared
 * formulas of ShadeKit::Lighting, the declarations of the uniforms it reads
 * (vtkShadeKitShaderFeatures::UniformTable()) and the chunks of LightingChunks(), whole GLSL
 * files whose code for each feature is guarded by `#if SK_HAS_...`: the compiler drops what
 * the key leaves out. It defines `vec3 sk_shade(vec3 P, vec3 N, vec3 V)` and, for the stage the
 * variant lights in, sk_vertex_colours (Gouraud), sk_face_colours (flat) or sk_fragment_colour.
 * Variants are built once per key and cached. Uniforms() lists the declared uniforms with values
 * from the light model, the lights (in the coordinates P is given in: eye coordinates in the
 * mapper) and the material.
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
                                       const std::vector<vtkShadeKitLight>& lights, const vtkShadeKitMaterial& material,
                                       double ambientCoefficient = 1.0, double diffuseCoefficient = 1.0);

  /**
   * The declarations of the uniforms a variant reads (and of the globals its caller sets), part
   * of Preamble(); alone, for code that reads a uniform without the lighting code (constant
   * shading's colour).
   */
  static std::string Declarations(const vtkShadeKitShaderFeatures& features);

  /**
   * What comes before the chunks in LightingSource(): the variant's #defines, the formulas and
   * the declarations of the uniforms it reads.
   */
  static std::string Preamble(const vtkShadeKitShaderFeatures& features);

  /** The chunks of glsl/ in a variant, in order: each uses only what comes before it. */
  static const std::vector<const char*>& LightingChunks();

  /** How many variants have been built so far (each key once). */
  static std::size_t CachedVariants();
};

#endif
