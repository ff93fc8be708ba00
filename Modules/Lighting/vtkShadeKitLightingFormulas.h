/**
 * @file vtkShadeKitLightingFormulas.h
 * @brief glsl/shadekit_lighting.glsl compiled as C++, in double precision.
 *
 * The functions live in namespace vtkShadeKitGLSL (sk_attenuation, sk_spot, sk_lambert,
 * sk_phong_specular, sk_blinn_specular, sk_fresnel_exact, sk_fresnel_schlick, ...). The same file
 * is embedded in the shaders as source text (vtkShadeKitLightingFormulas::GLSLSource()).
 */
#ifndef vtkShadeKitLightingFormulas_h
#define vtkShadeKitLightingFormulas_h

#include "ShadeKitLightingModule.h" // for the export macro
#include "vtkShadeKitGLSLMath.h"

namespace vtkShadeKitGLSL
{
#define SK_INLINE inline
#include "glsl/shadekit_lighting.glsl"
#undef SK_INLINE
} // namespace vtkShadeKitGLSL

class SHADEKITLIGHTING_EXPORT vtkShadeKitLightingFormulas
{
public:
  /** The formulas as GLSL: `real` is float, SK_INLINE is empty. Ready to paste into a shader. */
  static const char* GLSLSource();
};

#endif
