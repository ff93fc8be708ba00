/**
 * @class vtkShadeKitIsotropicRemeshing
 * @brief Isotropic remeshing with CGAL (Polygon_mesh_processing::isotropic_remeshing): near-
 * equilateral triangles of a target edge length, for the speed/accuracy study's tessellations.
 *
 * Sharp edges (where faces turn by more than FeatureAngle) are kept as constraints, so a CAD
 * part keeps its creases. Where CGAL cannot make a mesh of the input, the filter falls back to
 * midpoint subdivision until the mean edge is no longer than the target (no coarsening) and
 * GetFallbackReason() says why; it is empty when CGAL did the work.
 */
#ifndef vtkShadeKitIsotropicRemeshing_h
#define vtkShadeKitIsotropicRemeshing_h

#include "ShadeKitGeometryModule.h" // for the export macro
#include "vtkPolyDataAlgorithm.h"

#include <string>

class SHADEKITGEOMETRY_EXPORT vtkShadeKitIsotropicRemeshing : public vtkPolyDataAlgorithm
{
public:
  static vtkShadeKitIsotropicRemeshing* New();
  vtkTypeMacro(vtkShadeKitIsotropicRemeshing, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /** The edge length to reach, in the mesh's units (> 0; required). */
  vtkSetMacro(TargetEdgeLength, double);
  vtkGetMacro(TargetEdgeLength, double);
  /** Remeshing iterations (default 3). */
  vtkSetClampMacro(NumberOfIterations, int, 1, 100);
  vtkGetMacro(NumberOfIterations, int);
  /** Edges sharper than this (degrees, default 60) are kept; 180: none is. */
  vtkSetClampMacro(FeatureAngle, double, 0.0, 180.0);
  vtkGetMacro(FeatureAngle, double);

  const std::string& GetFallbackReason() const { return this->FallbackReason; }

protected:
  vtkShadeKitIsotropicRemeshing() = default;
  ~vtkShadeKitIsotropicRemeshing() override = default;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  double TargetEdgeLength = 0.0;
  int NumberOfIterations = 3;
  double FeatureAngle = 60.0;
  std::string FallbackReason;

private:
  vtkShadeKitIsotropicRemeshing(const vtkShadeKitIsotropicRemeshing&) = delete;
  void operator=(const vtkShadeKitIsotropicRemeshing&) = delete;
};

#endif
