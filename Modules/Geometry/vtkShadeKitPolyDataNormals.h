/**
 * @class vtkShadeKitPolyDataNormals
 * @brief Face and vertex normals as the lecture defines them, robust on degenerate meshes.
 *
 * Face normals by the triangle formula, Newell's plane equation, or the three-vertex formula
 * (kept to show where it fails); vertex normals as the average of the adjacent face normals,
 * weighted uniformly, by area or by corner angle. With a feature angle, a vertex is split where
 * the faces around it turn by more than that angle, so that a cube stays faceted. Faces are
 * first turned to a consistent orientation across manifold edges, and a closed mesh outwards.
 *
 * Degenerate input is counted, never turned into NaN: faces of zero area (decided by CGAL's
 * exact predicates) and faces touching a point with a NaN or infinite coordinate contribute to
 * no vertex normal; a repeated vertex in a face is dropped; an edge shared by more than two
 * faces (non-manifold) does not propagate orientation. A skipped face's normal is the mean of
 * its vertices' normals, and a vertex with no valid face has the normal (0, 0, 1): both unit
 * length. The counts are the filter's Get...() values after an update, and arrays of the same
 * names in the output's field data.
 *
 * Output: the polygons (re-oriented, and re-indexed where vertices were split), point normals
 * and (ComputeCellNormals) cell normals named "Normals", both active; other point and cell data
 * are passed, a split vertex copying its point's. Vertices, lines and strips pass unchanged.
 */
#ifndef vtkShadeKitPolyDataNormals_h
#define vtkShadeKitPolyDataNormals_h

#include "ShadeKitGeometryModule.h" // for the export macro
#include "vtkPolyDataAlgorithm.h"

class SHADEKITGEOMETRY_EXPORT vtkShadeKitPolyDataNormals : public vtkPolyDataAlgorithm
{
public:
  static vtkShadeKitPolyDataNormals* New();
  vtkTypeMacro(vtkShadeKitPolyDataNormals, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum FaceMethods
  {
    TRIANGLE = 0,
    NEWELL = 1,
    THREE_VERTEX = 2
  };
  enum Weightings
  {
    UNIFORM = 0,
    AREA = 1,
    ANGLE = 2
  };

  ///@{
  /** How each face's normal is computed (default NEWELL; for triangles all three agree). */
  vtkSetClampMacro(FaceMethod, int, TRIANGLE, THREE_VERTEX);
  vtkGetMacro(FaceMethod, int);
  ///@}

  ///@{
  /** How the faces around a vertex are weighted in its normal (default ANGLE). */
  vtkSetClampMacro(Weighting, int, UNIFORM, ANGLE);
  vtkGetMacro(Weighting, int);
  ///@}

  ///@{
  /**
   * Split vertices where adjacent faces turn by more than FeatureAngle degrees (default -1: no
   * splitting). 0 gives every face its own vertices (faceted); 180 never splits.
   */
  vtkSetMacro(FeatureAngle, double);
  vtkGetMacro(FeatureAngle, double);
  ///@}

  ///@{
  /** Orient faces consistently across manifold edges, and a closed mesh outwards (default on). */
  vtkSetMacro(Consistency, bool);
  vtkGetMacro(Consistency, bool);
  vtkBooleanMacro(Consistency, bool);
  ///@}

  ///@{
  /** Also output cell normals (default on). */
  vtkSetMacro(ComputeCellNormals, bool);
  vtkGetMacro(ComputeCellNormals, bool);
  vtkBooleanMacro(ComputeCellNormals, bool);
  ///@}

  ///@{
  /** What the last update found and skipped. */
  vtkGetMacro(DegenerateFaces, vtkIdType); // zero area: no normal of their own
  vtkGetMacro(NonFiniteFaces, vtkIdType);  // touching a NaN or infinite point
  vtkGetMacro(NonFinitePoints, vtkIdType);
  vtkGetMacro(RepeatedVertices, vtkIdType);      // dropped from their face
  vtkGetMacro(NonManifoldEdges, vtkIdType);      // shared by more than two faces
  vtkGetMacro(FlippedFaces, vtkIdType);          // re-oriented
  vtkGetMacro(VerticesWithoutNormal, vtkIdType); // no valid face: (0, 0, 1)
  vtkGetMacro(SplitVertices, vtkIdType);         // copies added at feature edges
  ///@}

protected:
  vtkShadeKitPolyDataNormals();
  ~vtkShadeKitPolyDataNormals() override = default;

  int RequestData(vtkInformation* request, vtkInformationVector** inputVector,
                  vtkInformationVector* outputVector) override;

  int FaceMethod = NEWELL;
  int Weighting = ANGLE;
  double FeatureAngle = -1.0;
  bool Consistency = true;
  bool ComputeCellNormals = true;

  vtkIdType DegenerateFaces = 0;
  vtkIdType NonFiniteFaces = 0;
  vtkIdType NonFinitePoints = 0;
  vtkIdType RepeatedVertices = 0;
  vtkIdType NonManifoldEdges = 0;
  vtkIdType FlippedFaces = 0;
  vtkIdType VerticesWithoutNormal = 0;
  vtkIdType SplitVertices = 0;

private:
  vtkShadeKitPolyDataNormals(const vtkShadeKitPolyDataNormals&) = delete;
  void operator=(const vtkShadeKitPolyDataNormals&) = delete;
};

#endif
