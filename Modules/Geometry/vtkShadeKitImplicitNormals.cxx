#include "vtkShadeKitImplicitNormals.h"

#include "vtkShadeKitNormalFormulas.h"

#include "vtkDataArray.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkImplicitFunction.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"

#include <algorithm>
#include <cmath>

vtkStandardNewMacro(vtkShadeKitImplicitNormals);

using vtkShadeKitNormals::vec3;

namespace
{
// The gradient of a sampled field at grid node (i, j, k): central differences divided by the
// spacing of each axis, one-sided at the grid's faces.
vec3 NodeGradient(vtkDataArray* f, const int dims[3], const double spacing[3], int i, int j, int k)
{
  const auto value = [&](int x, int y, int z)
  { return f->GetComponent((static_cast<vtkIdType>(z) * dims[1] + y) * dims[0] + x, 0); };
  const int at[3] = { i, j, k };
  double g[3];
  for (int axis = 0; axis < 3; ++axis)
  {
    int lo[3] = { i, j, k }, hi[3] = { i, j, k };
    lo[axis] = std::max(0, at[axis] - 1);
    hi[axis] = std::min(dims[axis] - 1, at[axis] + 1);
    const int steps = hi[axis] - lo[axis];
    g[axis] = steps > 0 ? (value(hi[0], hi[1], hi[2]) - value(lo[0], lo[1], lo[2])) / (steps * spacing[axis]) : 0.0;
  }
  return vec3(g[0], g[1], g[2]);
}

// The node gradients interpolated trilinearly at p; zero outside the grid.
vec3 FieldGradient(vtkImageData* field, const double p[3])
{
  int dims[3];
  field->GetDimensions(dims);
  const double* spacing = field->GetSpacing();
  const double* origin = field->GetOrigin();
  vtkDataArray* f = field->GetPointData()->GetScalars();
  int cell[3];
  double t[3];
  for (int a = 0; a < 3; ++a)
  {
    const double x = (p[a] - origin[a]) / spacing[a];
    if (!(x >= 0.0 && x <= dims[a] - 1))
    {
      return vec3(0.0);
    }
    cell[a] = std::min(static_cast<int>(x), std::max(0, dims[a] - 2));
    t[a] = dims[a] > 1 ? x - cell[a] : 0.0;
  }
  vec3 sum(0.0);
  for (int corner = 0; corner < 8; ++corner)
  {
    const int o[3] = { corner & 1, (corner >> 1) & 1, (corner >> 2) & 1 };
    double w = 1;
    int n[3];
    for (int a = 0; a < 3; ++a)
    {
      w *= o[a] ? t[a] : 1 - t[a];
      n[a] = std::min(cell[a] + o[a], dims[a] - 1);
    }
    if (w > 0)
    {
      sum += NodeGradient(f, dims, spacing, n[0], n[1], n[2]) * w;
    }
  }
  return sum;
}
} // namespace

void vtkShadeKitImplicitNormals::SetImplicitFunction(vtkImplicitFunction* function)
{
  this->Function = function;
  this->Modified();
}

void vtkShadeKitImplicitNormals::SetField(vtkImageData* field)
{
  this->Field = field;
  this->Modified();
}

vtkMTimeType vtkShadeKitImplicitNormals::GetMTime()
{
  vtkMTimeType t = this->Superclass::GetMTime();
  t = this->Function ? std::max(t, this->Function->GetMTime()) : t;
  return this->Field ? std::max(t, this->Field->GetMTime()) : t;
}

int vtkShadeKitImplicitNormals::RequestData(vtkInformation*, vtkInformationVector** inputVector,
                                            vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0]);
  vtkPolyData* output = vtkPolyData::GetData(outputVector);
  this->ZeroGradients = 0;
  if (!this->Function && (!this->Field || !this->Field->GetPointData()->GetScalars()))
  {
    vtkErrorMacro(<< "needs an implicit function or a field with scalars");
    return 0;
  }
  if (this->Field && !this->Function)
  {
    const double* s = this->Field->GetSpacing();
    if (!(s[0] > 0 && s[1] > 0 && s[2] > 0))
    {
      vtkErrorMacro(<< "the field's spacing must be positive on every axis, not " << s[0] << " " << s[1] << " "
                    << s[2]);
      return 0;
    }
  }
  output->ShallowCopy(input);
  vtkDataArray* previous = input->GetPointData()->GetNormals();
  vtkNew<vtkFloatArray> normals;
  normals->SetName("Normals");
  normals->SetNumberOfComponents(3);
  normals->SetNumberOfTuples(input->GetNumberOfPoints());
  const double sign = this->InvertGradient ? -1.0 : 1.0;
  for (vtkIdType i = 0; i < input->GetNumberOfPoints(); ++i)
  {
    double p[3];
    input->GetPoint(i, p);
    vec3 g;
    if (this->Function)
    {
      double d[3];
      this->Function->FunctionGradient(p, d);
      g = vec3(d[0], d[1], d[2]);
    }
    else
    {
      g = FieldGradient(this->Field, p);
    }
    const double length = vtkShadeKitGeometry::length(g);
    vec3 n;
    if (length > 0.0 && std::isfinite(length))
    {
      n = g * (sign / length);
    }
    else
    {
      ++this->ZeroGradients;
      double kept[3] = { 0, 0, 1 };
      if (previous)
      {
        previous->GetTuple(i, kept);
      }
      n = vec3(kept[0], kept[1], kept[2]);
    }
    normals->SetTuple3(i, n.x, n.y, n.z);
  }
  output->GetPointData()->SetNormals(normals);
  return 1;
}

void vtkShadeKitImplicitNormals::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "InvertGradient: " << this->InvertGradient << "\n";
}
