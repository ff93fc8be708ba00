/**
 * @class vtkShadeKitShadingPredictor
 * @brief The error each shading model is expected to make on a mesh, known before rendering,
 * and the automatic choice within an error budget (vtkShadeKitPolyDataMapper's Auto model).
 *
 * The error is the RMSE over the object's pixels (colours in [0, 1], the worst channel),
 * against the lighting equation on the exact surface. The model, from what is known up front:
 * - delta: the mesh's mean normal deviation, the largest angle between two vertex normals of a
 *   triangle, averaged over the triangles (radians);
 * - D: the largest diffuse term (material times light, worst channel), S the largest specular
 *   one, over the lights; L the number of lights;
 * - n: the highlight's sharpness as a Phong exponent: the shininess (Phong reflection), a
 *   quarter of it (Blinn: N.H turns half as fast), 2 / alpha^2 - 2 for Cook-Torrance (alpha the
 *   GGX width, roughness squared);
 * - f = sin^2(acos(0.5^(1/n))): the share of the visible disc inside the highlight's half
 *   maximum.
 * Phong is taken as exact (0). Gouraud loses up to S (1 - cos(delta/2)^n) at a highlight that
 * falls between vertices and D delta^2 / 8 in the diffuse term:
 *   E_gouraud = sqrt((D delta^2 / 8)^2 + L f (S (1 - cos(delta / 2)^n))^2).
 * Flat loses D sin(delta / 2) / sqrt(3) across each face and the highlight's share:
 *   E_flat = sqrt((D sin(delta / 2) / sqrt(3))^2 + L f S^2).
 * Constant loses the whole variation of the lighting: E_constant = 0.3 D + sqrt(L f) S.
 * Every model also pays for the tessellation's silhouette, the polygon against the smooth
 * outline: with the object's radius r in pixels, a face's chord falls s = r (1 - cos(delta/2))
 * inside the arc (2/3 s on average), so about 2 pi r (2/3 s) of its pixels are wrong by the edge's
 * colour c (the ambient terms and a little diffuse, at least 0.1):
 *   E_silhouette = c sqrt(w / (pi r^2 + w)), w = (4 pi / 3) r s,
 * added in quadrature to each model's error (SilhouetteError()).
 * The choice takes the cheapest model, in the order constant, Gouraud, flat, Phong (their cost
 * measured by shadekit bench), whose predicted error is within the budget; Phong otherwise.
 */
#ifndef vtkShadeKitShadingPredictor_h
#define vtkShadeKitShadingPredictor_h

#include "ShadeKitRenderingShadingModule.h" // for the export macro
#include "vtkShadeKitShaderFeatures.h"

#include <array>
#include <vector>

class vtkActor;
class vtkPolyData;
class vtkRenderer;

class SHADEKITRENDERINGSHADING_EXPORT vtkShadeKitShadingPredictor
{
public:
  using Shading = vtkShadeKitShaderFeatures::Shading;

  /**
   * The predicted RMSE of constant, flat, Gouraud and Phong shading, in that order;
   * `radiusPixels` the object's bounding radius on screen (0: no silhouette term), `ambient` the
   * largest ambient term (global and lights' ambient times the material's).
   */
  static std::array<double, 4> PredictErrors(const vtkShadeKitMaterial& material,
                                             const std::vector<vtkShadeKitLight>& lights, double normalDeviation,
                                             double radiusPixels = 0.0, double ambient = 0.0);

  /** E_silhouette above. */
  static double SilhouetteError(double normalDeviation, double radiusPixels, double edgeColour);

  /** The cheapest model whose predicted error is at most `budget`. */
  static Shading Choose(const std::array<double, 4>& errors, double budget);

  /** delta above: the mean over triangles of the largest angle between their vertex normals. */
  static double MeanNormalDeviation(vtkPolyData* mesh);

  /**
   * r above: the radius, in pixels, of the sphere inscribed in `actor`'s bounding box as
   * `renderer`'s camera shows it (0 when the renderer has no size yet, or the actor no geometry).
   */
  static double ScreenRadius(vtkActor* actor, vtkRenderer* renderer);
};

#endif
