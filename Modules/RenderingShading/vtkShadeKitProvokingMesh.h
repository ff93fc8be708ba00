/**
 * @class vtkShadeKitProvokingMesh
 * @brief A copy of a triangle mesh in which every triangle has a vertex of its own as its
 * provoking (last) vertex, carrying the triangle's normal.
 *
 * Flat shading lights each triangle once. OpenGL gives a `flat` varying the value of a
 * triangle's provoking vertex, so if no two triangles share that vertex, the vertex shader can
 * light each triangle once, at that vertex, with the face's normal: the per-vertex pipeline,
 * with its vertex reuse, instead of a geometry shader, which a software rasteriser runs at a
 * cost per triangle. A closed mesh has about twice as many triangles as vertices, so the copy
 * adds about one vertex per original vertex.
 *
 * The copy is the same surface: the same points (first, in their order, then the added copies),
 * the same triangles in the same order (so that primitive IDs, cell data and picking by cell
 * are unchanged), each one's corners rotated cyclically (the same orientation), every point
 * array copied to the added points, and the array FaceNormalArrayName(): at a triangle's
 * provoking vertex, its unit normal (from its corners, in double precision), zero at a vertex
 * that provokes no triangle (and for a triangle of zero area, which draws nothing).
 *
 * Where the colour also depends on where the face is lit (point and spot lights, a local
 * viewer), Build(mesh, true) adds FaceCentroidArrayName(): at a triangle's provoking vertex, the
 * vector from that vertex to the triangle's centroid (in double precision, stored as floats),
 * zero elsewhere. An offset rather than the centroid itself, so that the vertex shader can add
 * it to the position VTK uploaded (shifted and scaled for precision far from the origin) after
 * scaling it alike, with no loss of precision far from the origin.
 */
#ifndef vtkShadeKitProvokingMesh_h
#define vtkShadeKitProvokingMesh_h

#include "ShadeKitRenderingShadingModule.h" // for the export macro
#include "vtkSmartPointer.h"                // for the return value

class vtkPolyData;

class SHADEKITRENDERINGSHADING_EXPORT vtkShadeKitProvokingMesh
{
public:
  /**
   * The copy of `mesh`, or nullptr where the mesh is not made of triangles alone (vertices,
   * lines, strips or polygons of other sizes) or has none. `centroids`: add the array
   * FaceCentroidArrayName().
   */
  static vtkSmartPointer<vtkPolyData> Build(vtkPolyData* mesh, bool centroids = false);
  /** Whether Build() accepts `mesh`: triangles and nothing else. */
  static bool Accepts(vtkPolyData* mesh);
  static const char* FaceNormalArrayName() { return "vtkShadeKitFaceNormal"; }
  static const char* FaceCentroidArrayName() { return "vtkShadeKitFaceCentroidOffset"; }
};

#endif
