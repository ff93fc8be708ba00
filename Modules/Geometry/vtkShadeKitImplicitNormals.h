/**
 * @class vtkShadeKitImplicitNormals
 * @brief Normals of an implicit surface f = c at its points: the gradient of f, the lecture's
 * n = (df/dx, df/dy, df/dz). Analytic from a vtkImplicitFunction (FunctionGradient), or from a
 * sampled scalar field (vtkImageData) by central differences that use the grid's spacing on
 * each axis (anisotropic voxels, as medical images have; one-sided at the grid's faces),
 * interpolated trilinearly at each point.
 *
 * The gradient points towards increasing f; InvertGradient turns it (an isosurface of CT
 * density, dense inside, then faces out). Where the gradient is zero (a plateau, a point
 * outside the grid) the point keeps the normal it had, or gets (0, 0, 1), never NaN;
 * GetZeroGradients() counts them.
 */
#ifndef vtkShadeKitImplicitNormals_h
#define vtkShadeKitImplicitNormals_h

#include "ShadeKitGeometryModule.h" // for the export macro
#include "vtkPolyDataAlgorithm.h"
#include "vtkSmartPointer.h" // for the function and the field

class vtkImageData;
class vtkImplicitFunction;

class SHADEKITGEOMETRY_EXPORT vtkShadeKitImplicitNormals : public vtkPolyDataAlgorithm
{
public:
  static vtkShadeKitImplicitNormals* New();
  vtkTypeMacro(vtkShadeKitImplicitNormals, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /** The analytic function; takes precedence over the field. */
  void SetImplicitFunction(vtkImplicitFunction* function);
  /** A sampled scalar field (its active point scalars, first component). */
  void SetField(vtkImageData* field);

  vtkSetMacro(InvertGradient, bool);
  vtkGetMacro(InvertGradient, bool);
  vtkBooleanMacro(InvertGradient, bool);

  vtkGetMacro(ZeroGradients, vtkIdType);

  vtkMTimeType GetMTime() override;

protected:
  vtkShadeKitImplicitNormals() = default;
  ~vtkShadeKitImplicitNormals() override = default;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

private:
  vtkShadeKitImplicitNormals(const vtkShadeKitImplicitNormals&) = delete;
  void operator=(const vtkShadeKitImplicitNormals&) = delete;

  vtkSmartPointer<vtkImplicitFunction> Function;
  vtkSmartPointer<vtkImageData> Field;
  bool InvertGradient = false;
  vtkIdType ZeroGradients = 0;
};

#endif
