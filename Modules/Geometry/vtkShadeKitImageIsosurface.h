/**
 * @class vtkShadeKitImageIsosurface
 * @brief The isosurface of a scalar vtkImageData as a triangle mesh with normals, for
 * vtkShadeKitPolyDataMapper: surface rendering of a CT/MR grid or of a segmentation.
 *
 * Three extractions, to compare their cost and error:
 * - FLYING_EDGES: vtkFlyingEdges3D (marching cubes' triangles, computed edge by edge, threaded);
 * - MARCHING_CUBES: vtkMarchingCubes (the classic case table, points merged by a locator);
 * - CGAL_MESHER: CGAL's Mesh_3 on the image (Labeled_mesh_domain_3's grey or labelled image
 *   domain), the boundary facets of the restricted Delaunay triangulation, refined until their
 *   angles are at least CGALFacetAngle and their size and distance to the surface within
 *   CGALFacetSize and CGALFacetDistance voxels (times the smallest spacing). Well-shaped
 *   triangles, where marching cubes gives slivers; slower. Outside the grid the field counts as
 *   below the iso value, so CGAL's surface is closed where marching cubes' stops at the grid.
 *
 * Grey mode (default): the surface f = IsoValue of the first (only) scalar component. Label mode
 * (LabelMode on, a segmentation: integer labels, 0 the background): one closed surface per label
 * (those added with AddLabel, or else every non-zero label present), with a "Label" cell array
 * saying whose each triangle is. FLYING_EDGES and MARCHING_CUBES extract each label as the 0.5
 * level of its 0/1 indicator image (not vtkDiscreteFlyingEdges3D, which VTK 9.1 has: the
 * indicator gives each label its own closed surface and a field for the gradient normals); the
 * mesher uses the labelled image domain.
 *
 * Smoothing (off by default): vtkWindowedSincPolyDataFilter, SmoothingIterations with
 * SmoothingPassBand, normalised coordinates, no boundary, feature-edge or non-manifold
 * smoothing: it removes the staircases of binary labels and thick slices.
 *
 * Normals ("Normals", point data), pointing out of the region above the iso value (out of the
 * label's region): MESH_NORMALS by vtkShadeKitPolyDataNormals (corner-angle weights, no
 * splitting); GRADIENT_NORMALS by vtkShadeKitImplicitNormals: minus the field's gradient
 * (central differences divided by each axis' spacing, one-sided at the grid's faces),
 * interpolated trilinearly at the vertex; where that gradient is zero (a plateau) the vertex
 * keeps its mesh normal (GetZeroGradients() counts them). In label mode the field is the
 * label's indicator, itself a staircase: there the mesh normals of the smoothed surface are the
 * better ones (balls 10 to 12 voxels in radius: about 4 degrees from the analytic normal,
 * against 13 for the gradient), while on a smooth grey field the gradient wins (0.2 against 1.5
 * degrees on a sphere 5.6 voxels in radius). The triangles are oriented as the normals.
 *
 * The image's origin, spacing and direction matrix are all honoured: the surface is extracted
 * on the grid at index * spacing and then mapped by p = origin + D p', its normals by D^-T
 * (renormalised), since VTK 9.1's contour filters ignore the direction; a reflecting D
 * (negative determinant) also has the triangles' winding reversed, to stay outward.
 *
 * Errors (no input, no scalars, several components, NaN or infinite scalars, a dimension below
 * 2, non-positive or non-finite spacing, a singular or non-finite direction, a NaN iso value,
 * non-integer labels, a CGAL failure) make the output empty and are named by
 * GetErrorMessage(), empty when the last update succeeded. An empty surface is not an error
 * (an iso value outside the scalar range, no label): GetEmptyOutput() is then true and
 * GetEmptyMessage() says why.
 */
#ifndef vtkShadeKitImageIsosurface_h
#define vtkShadeKitImageIsosurface_h

#include "ShadeKitGeometryModule.h" // for the export macro
#include "vtkPolyDataAlgorithm.h"

#include <string> // for the messages
#include <vector> // for the labels

class SHADEKITGEOMETRY_EXPORT vtkShadeKitImageIsosurface : public vtkPolyDataAlgorithm
{
public:
  static vtkShadeKitImageIsosurface* New();
  vtkTypeMacro(vtkShadeKitImageIsosurface, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum Methods
  {
    FLYING_EDGES = 0,
    MARCHING_CUBES = 1,
    CGAL_MESHER = 2
  };
  enum NormalMethods
  {
    MESH_NORMALS = 0,
    GRADIENT_NORMALS = 1
  };

  ///@{
  /** The extraction (default FLYING_EDGES). */
  vtkSetClampMacro(Method, int, FLYING_EDGES, CGAL_MESHER);
  vtkGetMacro(Method, int);
  ///@}

  ///@{
  /** The level extracted in grey mode (default 0). */
  vtkSetMacro(IsoValue, double);
  vtkGetMacro(IsoValue, double);
  ///@}

  ///@{
  /** A label map: one surface per label (default off). */
  vtkSetMacro(LabelMode, bool);
  vtkGetMacro(LabelMode, bool);
  vtkBooleanMacro(LabelMode, bool);
  ///@}

  ///@{
  /** The labels to extract in label mode; none added: every non-zero label present. */
  void AddLabel(int label);
  void RemoveAllLabels();
  const std::vector<int>& GetLabels() const { return this->Labels; }
  ///@}

  ///@{
  /** Windowed-sinc smoothing of the extracted surface (default off, 20 iterations, 0.1). */
  vtkSetMacro(Smoothing, bool);
  vtkGetMacro(Smoothing, bool);
  vtkBooleanMacro(Smoothing, bool);
  vtkSetClampMacro(SmoothingIterations, int, 1, 1000);
  vtkGetMacro(SmoothingIterations, int);
  vtkSetClampMacro(SmoothingPassBand, double, 0.001, 2.0);
  vtkGetMacro(SmoothingPassBand, double);
  ///@}

  ///@{
  /** How the point normals are computed (default MESH_NORMALS). */
  vtkSetClampMacro(NormalMethod, int, MESH_NORMALS, GRADIENT_NORMALS);
  vtkGetMacro(NormalMethod, int);
  ///@}

  ///@{
  /**
   * CGAL_MESHER's bounds: the smallest facet angle in degrees (default 30, at most 30 for the
   * refinement to end), the facet size and the facet distance in units of the smallest spacing
   * (defaults 2 and 0.25).
   */
  vtkSetClampMacro(CGALFacetAngle, double, 1.0, 30.0);
  vtkGetMacro(CGALFacetAngle, double);
  vtkSetClampMacro(CGALFacetSize, double, 0.1, 1000.0);
  vtkGetMacro(CGALFacetSize, double);
  vtkSetClampMacro(CGALFacetDistance, double, 0.01, 1000.0);
  vtkGetMacro(CGALFacetDistance, double);
  ///@}

  ///@{
  /** What the last update found. */
  const std::string& GetErrorMessage() const { return this->ErrorMessage; }
  vtkGetMacro(EmptyOutput, bool);
  const std::string& GetEmptyMessage() const { return this->EmptyMessage; }
  vtkGetMacro(ZeroGradients, vtkIdType); // GRADIENT_NORMALS: vertices that kept the mesh normal
  ///@}

protected:
  vtkShadeKitImageIsosurface() = default;
  ~vtkShadeKitImageIsosurface() override = default;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation* request, vtkInformationVector** inputVector,
                  vtkInformationVector* outputVector) override;

private:
  vtkShadeKitImageIsosurface(const vtkShadeKitImageIsosurface&) = delete;
  void operator=(const vtkShadeKitImageIsosurface&) = delete;

  int Method = FLYING_EDGES;
  double IsoValue = 0.0;
  bool LabelMode = false;
  std::vector<int> Labels;
  bool Smoothing = false;
  int SmoothingIterations = 20;
  double SmoothingPassBand = 0.1;
  int NormalMethod = MESH_NORMALS;
  double CGALFacetAngle = 30.0;
  double CGALFacetSize = 2.0;
  double CGALFacetDistance = 0.25;

  std::string ErrorMessage;
  bool EmptyOutput = false;
  std::string EmptyMessage;
  vtkIdType ZeroGradients = 0;
};

#endif
