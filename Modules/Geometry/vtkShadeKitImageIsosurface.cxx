#include "vtkShadeKitImageIsosurface.h"

#include "vtkShadeKitCGALIsosurface.h"
#include "vtkShadeKitImplicitNormals.h"
#include "vtkShadeKitPolyDataNormals.h"

#include "vtkAppendPolyData.h"
#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkFloatArray.h"
#include "vtkFlyingEdges3D.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkMarchingCubes.h"
#include "vtkMath.h"
#include "vtkMatrix3x3.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkReverseSense.h"
#include "vtkSmartPointer.h"
#include "vtkWindowedSincPolyDataFilter.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <iterator>
#include <limits>
#include <set>
#include <sstream>

vtkStandardNewMacro(vtkShadeKitImageIsosurface);

namespace
{
namespace Iso = vtkShadeKitCGALIsosurface;

// The grid on which surfaces are extracted: the image's dimensions and spacing, no origin, no
// direction (both applied afterwards), and the given node values.
vtkSmartPointer<vtkImageData> Grid(const int dims[3], const double spacing[3], vtkDataArray* values)
{
  auto grid = vtkSmartPointer<vtkImageData>::New();
  grid->SetDimensions(dims);
  grid->SetSpacing(spacing);
  grid->SetOrigin(0.0, 0.0, 0.0);
  grid->GetPointData()->SetScalars(values);
  return grid;
}

// The marching-cubes family's triangles on `grid`; both filters orient them out of {f > iso},
// towards the smaller values.
vtkSmartPointer<vtkPolyData> Contour(vtkImageData* grid, int method, double iso)
{
  vtkSmartPointer<vtkPolyDataAlgorithm> filter;
  if (method == vtkShadeKitImageIsosurface::FLYING_EDGES)
  {
    vtkNew<vtkFlyingEdges3D> fe;
    fe->SetValue(0, iso);
    fe->ComputeNormalsOff();
    fe->ComputeGradientsOff();
    fe->ComputeScalarsOff();
    filter = fe;
  }
  else
  {
    vtkNew<vtkMarchingCubes> mc;
    mc->SetValue(0, iso);
    mc->ComputeNormalsOff();
    mc->ComputeGradientsOff();
    mc->ComputeScalarsOff();
    filter = mc;
  }
  filter->SetInputData(grid);
  filter->Update();
  auto out = vtkSmartPointer<vtkPolyData>::New();
  out->SetPoints(filter->GetOutput()->GetPoints());
  out->SetPolys(filter->GetOutput()->GetPolys());
  return out;
}

vtkSmartPointer<vtkPolyData> ToPolyData(const Iso::Surface& surface)
{
  auto out = vtkSmartPointer<vtkPolyData>::New();
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  const vtkIdType n = static_cast<vtkIdType>(surface.Points.size() / 3);
  points->SetNumberOfPoints(n);
  for (vtkIdType i = 0; i < n; ++i)
  {
    points->SetPoint(i, &surface.Points[3 * i]);
  }
  vtkNew<vtkCellArray> polys;
  for (std::size_t t = 0; t + 2 < surface.Triangles.size(); t += 3)
  {
    const vtkIdType tri[3] = { static_cast<vtkIdType>(surface.Triangles[t]),
                               static_cast<vtkIdType>(surface.Triangles[t + 1]),
                               static_cast<vtkIdType>(surface.Triangles[t + 2]) };
    polys->InsertNextCell(3, tri);
  }
  out->SetPoints(points);
  out->SetPolys(polys);
  return out;
}

// The 0/1 indicator of one label.
vtkSmartPointer<vtkFloatArray> Indicator(vtkDataArray* labels, int label)
{
  auto out = vtkSmartPointer<vtkFloatArray>::New();
  out->SetName("Indicator");
  out->SetNumberOfTuples(labels->GetNumberOfTuples());
  for (vtkIdType i = 0; i < labels->GetNumberOfTuples(); ++i)
  {
    out->SetValue(i, labels->GetComponent(i, 0) == label ? 1.0f : 0.0f);
  }
  return out;
}

std::string Join(const std::vector<int>& values)
{
  std::ostringstream s;
  for (std::size_t i = 0; i < values.size(); ++i)
  {
    s << (i ? ", " : "") << values[i];
  }
  return s.str();
}
} // namespace

void vtkShadeKitImageIsosurface::AddLabel(int label)
{
  if (std::find(this->Labels.begin(), this->Labels.end(), label) == this->Labels.end())
  {
    this->Labels.push_back(label);
    this->Modified();
  }
}

void vtkShadeKitImageIsosurface::RemoveAllLabels()
{
  if (!this->Labels.empty())
  {
    this->Labels.clear();
    this->Modified();
  }
}

int vtkShadeKitImageIsosurface::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkImageData");
  return 1;
}

int vtkShadeKitImageIsosurface::RequestData(vtkInformation*, vtkInformationVector** inputVector,
                                            vtkInformationVector* outputVector)
{
  vtkImageData* image = vtkImageData::GetData(inputVector[0]);
  vtkPolyData* output = vtkPolyData::GetData(outputVector);
  output->Initialize();
  this->ErrorMessage.clear();
  this->EmptyOutput = false;
  this->EmptyMessage.clear();
  this->ZeroGradients = 0;
  const auto fail = [&](const std::string& why)
  {
    this->ErrorMessage = why;
    vtkErrorMacro(<< why);
    return 0;
  };

  // Validation: every problem is named before anything is extracted.
  if (!image)
  {
    return fail("no input image");
  }
  vtkDataArray* scalars = image->GetPointData()->GetScalars();
  if (!scalars)
  {
    return fail("the image has no point scalars");
  }
  if (scalars->GetNumberOfComponents() != 1)
  {
    return fail(std::string("the scalars '") + (scalars->GetName() ? scalars->GetName() : "") + "' have " +
                std::to_string(scalars->GetNumberOfComponents()) + " components; one is needed");
  }
  int dims[3];
  image->GetDimensions(dims);
  if (dims[0] < 2 || dims[1] < 2 || dims[2] < 2)
  {
    return fail("the image is " + std::to_string(dims[0]) + " x " + std::to_string(dims[1]) + " x " +
                std::to_string(dims[2]) + " points; an isosurface needs at least 2 on every axis");
  }
  if (scalars->GetNumberOfTuples() != image->GetNumberOfPoints())
  {
    return fail("the scalars have " + std::to_string(scalars->GetNumberOfTuples()) + " values for " +
                std::to_string(image->GetNumberOfPoints()) + " points");
  }
  double spacing[3];
  image->GetSpacing(spacing);
  for (int a = 0; a < 3; ++a)
  {
    if (!(spacing[a] > 0.0) || !std::isfinite(spacing[a]))
    {
      std::ostringstream s;
      s << "the spacing must be positive and finite on every axis, not " << spacing[0] << " " << spacing[1] << " "
        << spacing[2];
      return fail(s.str());
    }
  }
  const double* origin = image->GetOrigin();
  if (!std::isfinite(origin[0]) || !std::isfinite(origin[1]) || !std::isfinite(origin[2]))
  {
    return fail("the image's origin is not finite");
  }
  double direction[3][3];
  vtkMatrix3x3* dm = image->GetDirectionMatrix();
  bool finite = true;
  for (int r = 0; r < 3; ++r)
  {
    for (int c = 0; c < 3; ++c)
    {
      direction[r][c] = dm->GetElement(r, c);
      finite = finite && std::isfinite(direction[r][c]);
    }
  }
  if (!finite || !(std::abs(vtkMath::Determinant3x3(direction)) > 1e-12))
  {
    return fail("the image's direction matrix is singular or not finite");
  }
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  std::set<int> present; // the labels, in label mode
  double last = 0.0;     // runs of one label are inserted once
  for (vtkIdType i = 0; i < scalars->GetNumberOfTuples(); ++i)
  {
    const double v = scalars->GetComponent(i, 0);
    if (!std::isfinite(v))
    {
      return fail("the scalar at point " + std::to_string(i) + " is NaN or infinite");
    }
    if (this->LabelMode && (v != std::floor(v) || std::abs(v) > std::numeric_limits<std::int32_t>::max()))
    {
      std::ostringstream s;
      s << "label mode needs integer labels; point " << i << " has " << v;
      return fail(s.str());
    }
    if (this->LabelMode && (i == 0 || v != last))
    {
      present.insert(static_cast<int>(v));
      last = v;
    }
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
  if (!this->LabelMode && !std::isfinite(this->IsoValue))
  {
    return fail("the iso value is NaN or infinite");
  }

  // The surfaces to extract: the grey level, or each label's region.
  std::vector<int> labels = this->Labels;
  present.erase(0);
  if (this->LabelMode && labels.empty())
  {
    labels.assign(present.begin(), present.end());
  }
  const std::size_t count = this->LabelMode ? labels.size() : 1;
  std::vector<vtkSmartPointer<vtkImageData>> fields(count);
  std::vector<vtkSmartPointer<vtkPolyData>> surfaces(count);
  const double iso = this->LabelMode ? 0.5 : this->IsoValue;
  for (std::size_t s = 0; s < count; ++s)
  {
    fields[s] = Grid(dims, spacing, this->LabelMode ? Indicator(scalars, labels[s]).Get() : scalars);
  }

  const std::size_t nodes = static_cast<std::size_t>(image->GetNumberOfPoints());
  for (auto& surface : surfaces)
  {
    surface = vtkSmartPointer<vtkPolyData>::New();
  }
  if (this->Method == CGAL_MESHER && count > 0)
  {
    const double h = std::min({ spacing[0], spacing[1], spacing[2] });
    Iso::Criteria criteria;
    criteria.FacetAngle = this->CGALFacetAngle;
    criteria.FacetSize = this->CGALFacetSize * h;
    criteria.FacetDistance = this->CGALFacetDistance * h;
    std::string why;
    if (this->LabelMode)
    {
      // Labels not asked for are background, so that CGAL meshes only what is wanted.
      std::vector<std::int32_t> values(nodes);
      for (std::size_t i = 0; i < nodes; ++i)
      {
        const int v = static_cast<int>(scalars->GetComponent(static_cast<vtkIdType>(i), 0));
        values[i] = std::find(labels.begin(), labels.end(), v) != labels.end() ? v : 0;
      }
      // Only the labels present: CGAL is not asked to mesh an empty domain.
      std::vector<int> wanted;
      std::copy_if(labels.begin(), labels.end(), std::back_inserter(wanted),
                   [&](int label) { return present.count(label) > 0; });
      std::vector<Iso::Surface> meshed;
      if (!wanted.empty() && !Iso::MeshLabels(values.data(), dims, spacing, wanted, criteria, meshed, why))
      {
        return fail(why);
      }
      for (std::size_t s = 0, w = 0; s < count; ++s)
      {
        if (w < wanted.size() && wanted[w] == labels[s])
        {
          surfaces[s] = ToPolyData(meshed[w++]);
        }
      }
    }
    else
    {
      std::vector<float> values(nodes);
      for (std::size_t i = 0; i < nodes; ++i)
      {
        values[i] = static_cast<float>(scalars->GetComponent(static_cast<vtkIdType>(i), 0));
      }
      Iso::Surface meshed;
      if (hi > this->IsoValue && !Iso::MeshGray(values.data(), dims, spacing, this->IsoValue, criteria, meshed, why))
      {
        return fail(why);
      }
      surfaces[0] = ToPolyData(meshed);
    }
  }
  else
  {
    for (std::size_t s = 0; s < count; ++s)
    {
      surfaces[s] = Contour(fields[s], this->Method, iso);
    }
  }

  // Smoothing and normals on each surface, still on the grid's frame.
  vtkNew<vtkAppendPolyData> append;
  std::vector<int> emptyLabels;
  for (std::size_t s = 0; s < count; ++s)
  {
    vtkSmartPointer<vtkPolyData> surface = surfaces[s];
    if (surface->GetNumberOfPolys() == 0)
    {
      if (this->LabelMode)
      {
        emptyLabels.push_back(labels[s]);
      }
      continue;
    }
    if (this->Smoothing)
    {
      vtkNew<vtkWindowedSincPolyDataFilter> smooth;
      smooth->SetInputData(surface);
      smooth->SetNumberOfIterations(this->SmoothingIterations);
      smooth->SetPassBand(this->SmoothingPassBand);
      smooth->NormalizeCoordinatesOn();
      smooth->BoundarySmoothingOff();
      smooth->FeatureEdgeSmoothingOff();
      smooth->NonManifoldSmoothingOff();
      smooth->Update();
      surface = smooth->GetOutput();
    }
    vtkNew<vtkShadeKitPolyDataNormals> meshNormals;
    meshNormals->SetInputData(surface);
    meshNormals->SetWeighting(vtkShadeKitPolyDataNormals::ANGLE);
    meshNormals->SetFeatureAngle(-1.0);
    meshNormals->ConsistencyOff(); // the triangles are already oriented by the field
    meshNormals->ComputeCellNormalsOff();
    meshNormals->Update();
    surface = meshNormals->GetOutput();
    if (this->NormalMethod == GRADIENT_NORMALS)
    {
      vtkNew<vtkShadeKitImplicitNormals> gradient;
      gradient->SetInputData(surface);
      gradient->SetField(fields[s]);
      gradient->InvertGradientOn(); // out of the region above the iso value
      gradient->Update();
      this->ZeroGradients += gradient->GetZeroGradients();
      surface = gradient->GetOutput();
    }
    auto result = vtkSmartPointer<vtkPolyData>::New();
    result->SetPoints(surface->GetPoints());
    result->SetPolys(surface->GetPolys());
    result->GetPointData()->SetNormals(surface->GetPointData()->GetNormals());
    if (this->LabelMode)
    {
      vtkNew<vtkIntArray> label;
      label->SetName("Label");
      label->SetNumberOfTuples(result->GetNumberOfCells());
      label->FillValue(labels[s]);
      result->GetCellData()->AddArray(label);
    }
    append->AddInputData(result);
  }

  if (append->GetNumberOfInputConnections(0) == 0)
  {
    this->EmptyOutput = true;
    std::ostringstream s;
    if (!this->LabelMode)
    {
      s << "the iso value " << this->IsoValue << " gives no surface (the scalars range over [" << lo << ", " << hi
        << "])";
    }
    else if (labels.empty())
    {
      s << "the label map has no non-zero label";
    }
    else
    {
      s << "no surface for the labels " << Join(labels) << " (absent from the image)";
    }
    this->EmptyMessage = s.str();
    return 1;
  }
  if (!emptyLabels.empty())
  {
    this->EmptyMessage = "no surface for the labels " + Join(emptyLabels) + " (absent from the image)";
  }
  append->Update();
  output->ShallowCopy(append->GetOutput());
  if (vtkMath::Determinant3x3(direction) < 0.0)
  {
    // A reflecting direction turns the triangles inside out: turn them back, so that their
    // winding still agrees with the normals (which D^-T keeps right).
    vtkNew<vtkReverseSense> reverse;
    reverse->SetInputData(append->GetOutput());
    reverse->ReverseCellsOn();
    reverse->ReverseNormalsOff();
    reverse->Update();
    output->ShallowCopy(reverse->GetOutput());
  }

  // To the physical frame: p = origin + D p', normals by D^-T.
  vtkPoints* points = output->GetPoints();
  vtkNew<vtkPoints> placed;
  placed->SetDataType(points->GetDataType());
  placed->SetNumberOfPoints(points->GetNumberOfPoints());
  for (vtkIdType i = 0; i < points->GetNumberOfPoints(); ++i)
  {
    double p[3], q[3];
    points->GetPoint(i, p);
    vtkMath::Multiply3x3(direction, p, q);
    placed->SetPoint(i, q[0] + origin[0], q[1] + origin[1], q[2] + origin[2]);
  }
  output->SetPoints(placed);
  double inverse[3][3], normalMatrix[3][3];
  vtkMath::Invert3x3(direction, inverse);
  vtkMath::Transpose3x3(inverse, normalMatrix);
  vtkDataArray* normals = output->GetPointData()->GetNormals();
  vtkNew<vtkFloatArray> turned;
  turned->SetName("Normals");
  turned->SetNumberOfComponents(3);
  turned->SetNumberOfTuples(normals->GetNumberOfTuples());
  for (vtkIdType i = 0; i < normals->GetNumberOfTuples(); ++i)
  {
    double n[3], m[3];
    normals->GetTuple(i, n);
    vtkMath::Multiply3x3(normalMatrix, n, m);
    const double length = vtkMath::Norm(m);
    if (length > 0.0)
    {
      m[0] /= length, m[1] /= length, m[2] /= length;
    }
    turned->SetTuple(i, m);
  }
  output->GetPointData()->SetNormals(turned);
  return 1;
}

void vtkShadeKitImageIsosurface::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  static const char* methods[] = { "FlyingEdges", "MarchingCubes", "CGALMesher" };
  os << indent << "Method: " << methods[this->Method] << "\n";
  os << indent << "IsoValue: " << this->IsoValue << "\n";
  os << indent << "LabelMode: " << this->LabelMode << " (labels: " << Join(this->Labels) << ")\n";
  os << indent << "Smoothing: " << this->Smoothing << " (" << this->SmoothingIterations << " iterations, pass band "
     << this->SmoothingPassBand << ")\n";
  os << indent << "NormalMethod: " << (this->NormalMethod == MESH_NORMALS ? "Mesh" : "Gradient") << "\n";
  os << indent << "CGAL facets: angle " << this->CGALFacetAngle << ", size " << this->CGALFacetSize << ", distance "
     << this->CGALFacetDistance << " (in smallest spacings)\n";
  os << indent << "ErrorMessage: " << this->ErrorMessage << "\n";
}
