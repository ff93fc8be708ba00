/**
 * @class vtkShadeKitShadowReference
 * @brief Exact shadows, the reference of the shadow maps: the umbra of a sphere for a point or
 * directional light, and how much of a disc light a straight edge hides.
 *
 * The umbra of a point source: a point is in it exactly when the segment (a ray, for a
 * directional light) from it to the light meets the sphere. The penumbra of a disc light of
 * radius a at height H over the receiver z = 0, parallel to it, behind the straight edge of a
 * half-plane occluder (x < edge) at height h: from a receiver point at x, the light's part with
 * q > x_L = x + (edge - x) H / h is visible, a circular segment of the disc; its share is
 * (acos(u) - u sqrt(1 - u^2)) / pi with u = (x_L - centre) / a. The penumbra so runs, by similar
 * triangles, over a width 2 a h / (H - h) of the receiver.
 */
#ifndef vtkShadeKitShadowReference_h
#define vtkShadeKitShadowReference_h

#include "ShadeKitPhantomModule.h" // for the export macro

class SHADEKITPHANTOM_EXPORT vtkShadeKitShadowReference
{
public:
  /** Whether p is in the sphere's umbra: `light` is the light's position, or for a directional
   * light (directional = true) the direction towards it. */
  static bool InSphereUmbra(const double p[3], const double light[3], bool directional, const double centre[3],
                            double radius);

  /** The visible share (0 to 1) of a disc light centred at x = lightX, of radius `radius`, at
   * height `lightHeight`, seen from the receiver point at x past the edge at x = edgeX of a
   * half-plane occluder x < edgeX at height `edgeHeight` (0 < edgeHeight < lightHeight). */
  static double DiscPastEdge(double x, double lightX, double radius, double lightHeight, double edgeHeight,
                             double edgeX = 0.0);

  /** The penumbra's width on the receiver: 2 radius h / (H - h). */
  static double PenumbraWidth(double radius, double lightHeight, double edgeHeight);
};

#endif
