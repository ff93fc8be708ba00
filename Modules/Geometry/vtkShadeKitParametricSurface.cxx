#include "vtkShadeKitParametricSurface.h"

#include "vtkShadeKitNormalFormulas.h"

#include "vtkCellArray.h"
#include "vtkFloatArray.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkParametricFunction.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"

#include <cmath>

vtkStandardNewMacro(vtkShadeKitParametricSurface);

using vtkShadeKitNormals::vec3;

vtkShadeKitParametricSurface::vtkShadeKitParametricSurface()
{
  this->SetNumberOfInputPorts(0);
}

void vtkShadeKitParametricSurface::SetParametricFunction(vtkParametricFunction* function)
{
  this->Function = function;
  this->Modified();
}

vtkMTimeType vtkShadeKitParametricSurface::GetMTime()
{
  const vtkMTimeType own = this->Superclass::GetMTime();
  return this->Function ? std::max(own, this->Function->GetMTime()) : own;
}

int vtkShadeKitParametricSurface::RequestData(vtkInformation*, vtkInformationVector**,
                                              vtkInformationVector* outputVector)
{
  vtkPolyData* output = vtkPolyData::GetData(outputVector);
  this->DegeneratePoints = 0;
  vtkParametricFunction* f = this->Function;
  if (!f || f->GetDimension() != 2)
  {
    vtkErrorMacro(<< "needs a two-dimensional vtkParametricFunction");
    return 0;
  }
  const double u0 = f->GetMinimumU(), u1 = f->GetMaximumU(), v0 = f->GetMinimumV(), v1 = f->GetMaximumV();
  const bool analytic = f->GetDerivativesAvailable() && !this->FiniteDifferences;
  const double hu = (u1 - u0) * 1e-5, hv = (v1 - v0) * 1e-5;
  const auto position = [&](double u, double v)
  {
    double uvw[3] = { u, v, 0 }, p[3], d[9];
    f->Evaluate(uvw, p, d);
    return vec3(p[0], p[1], p[2]);
  };
  // dP/du x dP/dv at (u, v), not normalised.
  const auto cross = [&](double u, double v)
  {
    double uvw[3] = { u, v, 0 }, p[3], d[9];
    f->Evaluate(uvw, p, d);
    vec3 du(d[0], d[1], d[2]), dv(d[3], d[4], d[5]);
    if (!analytic)
    {
      // Central differences, one-sided at the domain's ends.
      const double ua = std::max(u0, u - hu), ub = std::min(u1, u + hu);
      const double va = std::max(v0, v - hv), vb = std::min(v1, v + hv);
      du = (position(ub, v) - position(ua, v)) * (1.0 / (ub - ua));
      dv = (position(u, vb) - position(u, va)) * (1.0 / (vb - va));
    }
    return vtkShadeKitGeometry::cross(du, dv);
  };
  const int nu = this->UResolution, nv = this->VResolution;
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  vtkNew<vtkFloatArray> normals;
  normals->SetName("Normals");
  normals->SetNumberOfComponents(3);
  for (int j = 0; j < nv; ++j)
  {
    const double v = v0 + (v1 - v0) * j / (nv - 1);
    for (int i = 0; i < nu; ++i)
    {
      const double u = u0 + (u1 - u0) * i / (nu - 1);
      const vec3 p = position(u, v);
      vec3 n = cross(u, v);
      const double length = vtkShadeKitGeometry::length(n);
      if (!(length > 1e-12 * (1.0 + vtkShadeKitGeometry::dot(p, p))) || !std::isfinite(length))
      {
        // A degenerate point: the limit of the normal from nearby, inside the domain.
        ++this->DegeneratePoints;
        vec3 sum(0.0);
        const double steps[][2] = { { 0, 1 }, { 0, -1 }, { 1, 0 }, { -1, 0 } };
        for (const auto& s : steps)
        {
          const double uu = u + s[0] * (u1 - u0) * 1e-6, vv = v + s[1] * (v1 - v0) * 1e-6;
          if (uu >= u0 && uu <= u1 && vv >= v0 && vv <= v1)
          {
            const vec3 c = cross(uu, vv);
            const double l = vtkShadeKitGeometry::length(c);
            sum += l > 0.0 && std::isfinite(l) ? c * (1.0 / l) : vec3(0.0);
          }
        }
        n = sum;
      }
      const double l = vtkShadeKitGeometry::length(n);
      n = l > 0.0 && std::isfinite(l) ? n * (1.0 / l) : vec3(0.0, 0.0, 1.0);
      points->InsertNextPoint(p.x, p.y, p.z);
      normals->InsertNextTuple3(n.x, n.y, n.z);
    }
  }
  vtkNew<vtkCellArray> triangles;
  for (int j = 0; j + 1 < nv; ++j)
  {
    for (int i = 0; i + 1 < nu; ++i)
    {
      const vtkIdType a = j * nu + i, b = a + 1, c = a + nu + 1, d = a + nu;
      const vtkIdType t0[3] = { a, b, c }, t1[3] = { a, c, d };
      triangles->InsertNextCell(3, t0);
      triangles->InsertNextCell(3, t1);
    }
  }
  output->SetPoints(points);
  output->SetPolys(triangles);
  output->GetPointData()->SetNormals(normals);
  return 1;
}

void vtkShadeKitParametricSurface::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Resolution: " << this->UResolution << " x " << this->VResolution << "\n"
     << indent << "FiniteDifferences: " << this->FiniteDifferences << "\n";
}
