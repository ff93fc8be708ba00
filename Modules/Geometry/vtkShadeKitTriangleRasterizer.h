/**
 * @class vtkShadeKitTriangleRasterizer
 * @brief Which triangle of a mesh covers each pixel's centre, and where: the CPU side of the
 * accuracy tests and of shadekit bench's references (the lighting core is then evaluated at the
 * exact point of the surface the GPU drew, or of a finer one).
 *
 * For each pixel of a width x height image seen through `composite` (world to clip
 * coordinates, as vtkCamera::GetCompositeProjectionTransformMatrix gives), the front-most
 * triangle whose interior holds the pixel's centre, its corners, and the barycentric coordinates
 * in screen space and perspective-corrected. Pixels within 1e-3 (barycentric) of an edge are left
 * out (Cell -1): there the rasteriser and this may rightly pick different triangles.
 */
#ifndef vtkShadeKitTriangleRasterizer_h
#define vtkShadeKitTriangleRasterizer_h

#include "ShadeKitGeometryModule.h" // for the export macro
#include "vtkType.h"

#include <array>
#include <vector>

class vtkMatrix4x4;
class vtkPolyData;

class SHADEKITGEOMETRY_EXPORT vtkShadeKitTriangleRasterizer
{
public:
  struct Hit
  {
    vtkIdType Cell = -1;
    std::array<vtkIdType, 3> Points{};
    std::array<double, 3> Screen{}, Perspective{};
    bool Ambiguous = false; // on an edge: left out, not empty
  };

  /** One hit per pixel, row by row from the bottom; the mesh's polygons must be triangles. */
  static std::vector<Hit> Rasterize(vtkPolyData* mesh, vtkMatrix4x4* composite, int width, int height);
};

#endif
