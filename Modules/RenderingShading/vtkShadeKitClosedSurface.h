/**
 * @class vtkShadeKitClosedSurface
 * @brief Whether a mesh's polygons close up into surfaces that each bound a volume, and which
 * way they face: what lets the mapper skip the faces no viewer outside can see.
 *
 * Seen from outside the volume a closed surface bounds, and with nothing cutting into it, every
 * face turned away from the viewer lies behind one turned towards it, so an opaque draw with the
 * depth test shows the same image without the faces turned away (back-face culling, the
 * classical hidden-surface shortcut before the z-buffer). That needs every component of the
 * surface to be closed and consistently oriented, all facing the same way:
 * - Closed and consistently oriented: every directed edge (a, b) of a polygon is met by exactly
 *   one (b, a) of another, and by no second (a, b); so no boundary, no edge of three faces, no
 *   face wound against its neighbours.
 * - Facing: each connected component's signed volume (from its polygons, fan-triangulated as
 *   VTK draws them) is positive (Outward: the faces' counter-clockwise side out) or negative
 *   (Inward), the same for all, and not negligible against the bounding box (a sheet drawn with
 *   both windings bounds nothing).
 *
 * Points are matched by id and, where that leaves edges unpaired, by position (exactly; -0 as 0),
 * so that faces meeting at duplicated points (a seam of texture coordinates, a cube with a
 * normal per face) close up too. A hash of the directed edges by position, summed each way,
 * rejects an open mesh in one pass with no memory; only a mesh that passes it is paired exactly,
 * and only one that fails by id is sorted by position. A surface that passes through itself can
 * hold a region wound the other way; such meshes are not told apart from the others (the
 * mapper's SetClosedSurfaceCulling(false) draws every face).
 *
 * Only the polygons are looked at; vertices, lines and strips are the caller's to judge.
 * Non-finite points or ids outside the points give None.
 */
#ifndef vtkShadeKitClosedSurface_h
#define vtkShadeKitClosedSurface_h

#include "ShadeKitRenderingShadingModule.h" // for the export macro

class vtkPolyData;

class SHADEKITRENDERINGSHADING_EXPORT vtkShadeKitClosedSurface
{
public:
  enum class Facing
  {
    None,    // not closed, mixed, or bounding no volume: every face may be seen
    Outward, // counter-clockwise faces out: from outside, the clockwise ones are hidden
    Inward   // the other way round
  };
  static Facing Classify(vtkPolyData* mesh);
};

#endif
