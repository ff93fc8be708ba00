/**
 * @class vtkShadeKitParametricSurface
 * @brief Tessellates a vtkParametricFunction P(u, v) with the lecture's normal dP/du x dP/dv:
 * analytic from the function's own derivatives where it has them (DerivativesAvailable), by
 * central differences in (u, v) otherwise or when asked.
 *
 * Where the cross product vanishes (a sphere's poles, where dP/du = 0) the normal is the limit
 * from inside the domain: the mean of the normals a small step away in v (and in u), never NaN;
 * GetDegeneratePoints() counts them. Triangles wind so that the normal is their front.
 */
#ifndef vtkShadeKitParametricSurface_h
#define vtkShadeKitParametricSurface_h

#include "ShadeKitGeometryModule.h" // for the export macro
#include "vtkPolyDataAlgorithm.h"
#include "vtkSmartPointer.h" // for the function

class vtkParametricFunction;

class SHADEKITGEOMETRY_EXPORT vtkShadeKitParametricSurface : public vtkPolyDataAlgorithm
{
public:
  static vtkShadeKitParametricSurface* New();
  vtkTypeMacro(vtkShadeKitParametricSurface, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  void SetParametricFunction(vtkParametricFunction* function);
  vtkParametricFunction* GetParametricFunction() const { return this->Function; }

  /** Samples in u and v (default 50 each, at least 2). */
  vtkSetClampMacro(UResolution, int, 2, 100000);
  vtkGetMacro(UResolution, int);
  vtkSetClampMacro(VResolution, int, 2, 100000);
  vtkGetMacro(VResolution, int);

  /** Central differences even where the function has analytic derivatives (default off). */
  vtkSetMacro(FiniteDifferences, bool);
  vtkGetMacro(FiniteDifferences, bool);
  vtkBooleanMacro(FiniteDifferences, bool);

  vtkGetMacro(DegeneratePoints, vtkIdType);

  vtkMTimeType GetMTime() override;

protected:
  vtkShadeKitParametricSurface();
  ~vtkShadeKitParametricSurface() override = default;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

private:
  vtkShadeKitParametricSurface(const vtkShadeKitParametricSurface&) = delete;
  void operator=(const vtkShadeKitParametricSurface&) = delete;

  vtkSmartPointer<vtkParametricFunction> Function;
  int UResolution = 50;
  int VResolution = 50;
  bool FiniteDifferences = false;
  vtkIdType DegeneratePoints = 0;
};

#endif
