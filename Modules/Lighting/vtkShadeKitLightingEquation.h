/**
 * @class vtkShadeKitLightingEquation
 * @brief The colour of a surface point, in double precision: the reference for every renderer.
 *
 * With the `opengl` convention, Blinn reflection and an infinite or local viewer, this is the
 * OpenGL 2.1 fixed-function lighting equation (section 2.14.1, equation 2.4):
 *
 *   c = e + a_cm a_cs + sum_i att_i spot_i (a_cm a_cli + max(N.L_i, 0) d_cm d_cli
 *                                            + f_i (N.H_i)^s s_cm s_cli)
 *
 * `lecture` attenuates only diffuse and specular; `phong` replaces (N.H)^s by (R.V)^s; `lambert`
 * drops the specular term; Cook-Torrance replaces it by F D G pi / (4 N.V) s_cm s_cli and scales
 * the diffuse term by (1 - F)(1 - metallic). The result is not clamped (see Clamp()); its alpha
 * is the material's opacity.
 */
#ifndef vtkShadeKitLightingEquation_h
#define vtkShadeKitLightingEquation_h

#include "ShadeKitLightingModule.h" // for the export macro
#include "vtkShadeKitLight.h"
#include "vtkShadeKitLightingModel.h"
#include "vtkShadeKitMaterial.h"

#include <vector>

class SHADEKITLIGHTING_EXPORT vtkShadeKitLightingEquation
{
public:
  using vec3 = vtkShadeKitGLSL::vec3;

  /** Where the surface is seen from. */
  struct Viewer
  {
    vec3 Position{ 0.0, 0.0, 1.0 };  // the eye, used with a local viewer
    vec3 Direction{ 0.0, 0.0, 1.0 }; // towards the eye (unit), used with an infinite viewer
  };

  /** The contribution of each term, for tests and for figures that show them apart. */
  struct Terms
  {
    vec3 Emission, Ambient, Diffuse, Specular;
    vec3 Total() const { return this->Emission + this->Ambient + this->Diffuse + this->Specular; }
  };

  /**
   * The colour at `point` with normal `normal` (any length; a zero normal is lit as facing the
   * viewer, so that degenerate triangles are never NaN). With TwoSided, a normal facing away
   * from the viewer is flipped and `back` (if given) is used.
   */
  static Terms Evaluate(const vtkShadeKitLightingModel& model, const std::vector<vtkShadeKitLight>& lights,
                        const vtkShadeKitMaterial& front, const vec3& point, const vec3& normal, const Viewer& viewer,
                        const vtkShadeKitMaterial* back = nullptr);

  /** The same, summed. */
  static vec3 Colour(const vtkShadeKitLightingModel& model, const std::vector<vtkShadeKitLight>& lights,
                     const vtkShadeKitMaterial& material, const vec3& point, const vec3& normal, const Viewer& viewer);

  /** OpenGL's clamp of a lit colour to [0, 1]; NaN stays NaN so that it is seen. */
  static vec3 Clamp(const vec3& colour);

  /**
   * The Blinn exponent whose highlight has the same width at half maximum as Phong's with
   * exponent n (the half vector turns half as fast as the reflected one): about 4n + 0.7.
   */
  static double BlinnExponentForPhong(double n);

  /**
   * The cosine of a light's spot cutoff, as the spot factor takes it: -1 for a cutoff of 180
   * degrees (no cone), which every direction passes.
   */
  static double CosCutoff(const vtkShadeKitLight& light);
};

#endif
