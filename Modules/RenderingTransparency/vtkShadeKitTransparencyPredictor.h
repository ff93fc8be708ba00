/**
 * @class vtkShadeKitTransparencyPredictor
 * @brief The automatic choice of a transparency method: the cheapest whose predicted error fits
 * the budget.
 *
 * What decides the error is how many translucent layers a pixel holds. LayerEstimate() projects
 * each translucent actor's bounding box to the screen and counts, on a 64x64 grid over the
 * viewport, how many of those rectangles cover a cell; a flat actor counts once, any other twice
 * (a closed surface is crossed on its front and its back): exact for flat and convex objects, low
 * for concave ones seen through several folds.
 *
 * The choice (Choose):
 * - at most one layer: unsorted blending, exact when no two layers meet (and the cheapest);
 * - else the weighted blend when its predicted RMSE fits the budget: 0.007 per layer, fitted to
 *   shadekit bench's transparency study (RMSE 0.011, 0.022, 0.061 and 0.110 against the exact
 *   blend for 2, 4, 8 and 16 layers of contrasting colours);
 * - else the exact, sorted method.
 * Depth peeling is never chosen: it is as exact as the sorted method and was not faster in the
 * study beyond 4 layers.
 */
#ifndef vtkShadeKitTransparencyPredictor_h
#define vtkShadeKitTransparencyPredictor_h

#include "ShadeKitRenderingTransparencyModule.h" // for the export macro

class vtkRenderer;

class SHADEKITRENDERINGTRANSPARENCY_EXPORT vtkShadeKitTransparencyPredictor
{
public:
  enum class Choice
  {
    Unsorted,
    Weighted,
    Exact
  };

  /** The most translucent layers estimated over a pixel (0 without translucent actors). The
   * renderer must be in a window with a size, its camera placed. */
  static int LayerEstimate(vtkRenderer* renderer);
  /** The weighted blend's predicted RMSE for `layers` layers. */
  static double WeightedError(int layers);
  static Choice Choose(int layers, double budget);
  static const char* Name(Choice choice);
};

#endif
