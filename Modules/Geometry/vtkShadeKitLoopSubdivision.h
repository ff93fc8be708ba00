/**
 * @class vtkShadeKitLoopSubdivision
 * @brief Loop subdivision with CGAL (CGAL::Subdivision_method_3::Loop_subdivision): each pass
 * splits every triangle in four and smooths, a mesh four times as fine that approaches a smooth
 * limit surface. For the speed/accuracy study's tessellation levels.
 *
 * The input is repaired and oriented by CGAL first. Where CGAL cannot make a mesh of it
 * (non-manifold edges, inconsistent orientation), the filter falls back to
 * subdivision at edge midpoints (the same number of passes, no smoothing) and GetFallbackReason() says why; it is
 * empty when CGAL did the work. Output: polygons only (compute normals afterwards).
 */
#ifndef vtkShadeKitLoopSubdivision_h
#define vtkShadeKitLoopSubdivision_h

#include "ShadeKitGeometryModule.h" // for the export macro
#include "vtkPolyDataAlgorithm.h"

#include <string>

class SHADEKITGEOMETRY_EXPORT vtkShadeKitLoopSubdivision : public vtkPolyDataAlgorithm
{
public:
  static vtkShadeKitLoopSubdivision* New();
  vtkTypeMacro(vtkShadeKitLoopSubdivision, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /** Passes (default 1; each multiplies the triangles by 4), 0 to 6. */
  vtkSetClampMacro(NumberOfSubdivisions, int, 0, 6);
  vtkGetMacro(NumberOfSubdivisions, int);

  const std::string& GetFallbackReason() const { return this->FallbackReason; }

protected:
  vtkShadeKitLoopSubdivision() = default;
  ~vtkShadeKitLoopSubdivision() override = default;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  int NumberOfSubdivisions = 1;
  std::string FallbackReason;

private:
  vtkShadeKitLoopSubdivision(const vtkShadeKitLoopSubdivision&) = delete;
  void operator=(const vtkShadeKitLoopSubdivision&) = delete;
};

#endif
