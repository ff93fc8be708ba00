#include "vtkShadeKitTextureCoordinates.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkFloatArray.h"
#include "vtkIdList.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"

#include <array>
#include <cmath>
#include <map>
#include <utility>
#include <vector>

vtkStandardNewMacro(vtkShadeKitTextureCoordinates);

namespace
{
constexpr double Pi = 3.14159265358979323846;

// The frame of a projection: the box's centre and lower corner, its extents, and which axis is
// the plane's normal or the cylinder's and sphere's axis (`axis`), with the two others (`a`, `b`)
// in right-handed order.
struct Frame
{
  double Centre[3], Lower[3], Extent[3];
  int Axis = 2, A = 0, B = 1;
};

Frame FrameOf(vtkPolyData* input, bool shortestIsAxis)
{
  Frame f;
  double bounds[6];
  input->GetBounds(bounds);
  for (int i = 0; i < 3; ++i)
  {
    f.Lower[i] = bounds[2 * i];
    f.Extent[i] = bounds[2 * i + 1] - bounds[2 * i];
    f.Centre[i] = 0.5 * (bounds[2 * i] + bounds[2 * i + 1]);
  }
  // Ties prefer z, then y: the order the axes are tried in.
  const int order[] = { 2, 1, 0 };
  f.Axis = 2;
  for (int axis : order)
  {
    const bool better = shortestIsAxis ? f.Extent[axis] < f.Extent[f.Axis] : f.Extent[axis] > f.Extent[f.Axis];
    f.Axis = better ? axis : f.Axis;
  }
  f.A = (f.Axis + 1) % 3;
  f.B = (f.Axis + 2) % 3;
  return f;
}

double Fraction(double value, double lower, double extent)
{
  return extent > 0 ? (value - lower) / extent : 0.5;
}

// The plain projection of one point; `onAxis` where the angle is undefined.
std::array<double, 2> Project(vtkShadeKitTextureCoordinates::Projection p, const Frame& f, const double x[3],
                              bool& onAxis)
{
  using P = vtkShadeKitTextureCoordinates::Projection;
  onAxis = false;
  if (p == P::Planar)
  {
    // The plane's normal is the axis; u and v along the two other sides, longest first.
    const bool aFirst = f.Extent[f.A] >= f.Extent[f.B];
    const int first = aFirst ? f.A : f.B, second = aFirst ? f.B : f.A;
    return { { Fraction(x[first], f.Lower[first], f.Extent[first]),
               Fraction(x[second], f.Lower[second], f.Extent[second]) } };
  }
  const double da = x[f.A] - f.Centre[f.A], db = x[f.B] - f.Centre[f.B], dz = x[f.Axis] - f.Centre[f.Axis];
  const double radial = std::hypot(da, db);
  const double scale = std::max({ f.Extent[0], f.Extent[1], f.Extent[2] });
  onAxis = !(radial > 1e-12 * scale);
  const double u = onAxis ? 0.0 : std::atan2(db, da) / (2 * Pi) + 0.5;
  if (p == P::Cylindrical)
  {
    return { { u, Fraction(x[f.Axis], f.Lower[f.Axis], f.Extent[f.Axis]) } };
  }
  // Spherical: the polar angle from the axis's lower end.
  return { { u, std::atan2(radial, -dz) / Pi } };
}
} // namespace

//------------------------------------------------------------------------------
void vtkShadeKitTextureCoordinates::SetProjection(Projection projection)
{
  this->Mapping = projection;
  this->Modified();
}

//------------------------------------------------------------------------------
int vtkShadeKitTextureCoordinates::RequestData(vtkInformation*, vtkInformationVector** inputVector,
                                               vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0]);
  vtkPolyData* output = vtkPolyData::GetData(outputVector);
  this->Problem.clear();
  this->DuplicatedPoints = 0;
  const vtkIdType n = input->GetNumberOfPoints();

  if (this->Mapping == Projection::Keep)
  {
    vtkDataArray* own = input->GetPointData()->GetTCoords();
    if (!own || own->GetNumberOfComponents() < 2)
    {
      this->Problem = "the mesh has no texture coordinates (give the texture 'coordinates': planar, cylindrical "
                      "or spherical)";
      vtkErrorMacro(<< this->Problem);
      return 0;
    }
    output->ShallowCopy(input);
    vtkNew<vtkFloatArray> scaled;
    scaled->SetName(own->GetName() ? own->GetName() : "TCoords");
    scaled->SetNumberOfComponents(2);
    scaled->SetNumberOfTuples(n);
    for (vtkIdType i = 0; i < n; ++i)
    {
      scaled->SetTuple2(i, own->GetComponent(i, 0) * this->Scale[0], own->GetComponent(i, 1) * this->Scale[1]);
    }
    output->GetPointData()->SetTCoords(scaled);
    return 1;
  }

  const Frame frame = FrameOf(input, this->Mapping == Projection::Planar);
  std::vector<std::array<double, 2>> plain(static_cast<size_t>(n));
  std::vector<char> onAxis(static_cast<size_t>(n), 0);
  for (vtkIdType i = 0; i < n; ++i)
  {
    double x[3];
    input->GetPoint(i, x);
    bool pole = false;
    plain[i] = Project(this->Mapping, frame, x, pole);
    onAxis[i] = pole ? 1 : 0;
  }

  // The output's points: the input's, then each (point, u) a polygon needs that the plain
  // projection does not give. The point data of a duplicate is its original's.
  vtkNew<vtkIdList> sources; // output point -> input point
  std::vector<std::array<double, 2>> coordinates;
  for (vtkIdType i = 0; i < n; ++i)
  {
    sources->InsertNextId(i);
    coordinates.push_back(plain[i]);
  }
  std::map<std::pair<vtkIdType, double>, vtkIdType> duplicates;
  const auto pointWithU = [&](vtkIdType original, double u) -> vtkIdType
  {
    if (u == plain[original][0])
    {
      return original;
    }
    auto [at, added] = duplicates.emplace(std::make_pair(original, u), static_cast<vtkIdType>(coordinates.size()));
    if (added)
    {
      sources->InsertNextId(original);
      coordinates.push_back({ { u, plain[original][1] } });
    }
    return at->second;
  };

  vtkNew<vtkCellArray> polys;
  const bool angular = this->Mapping != Projection::Planar;
  vtkNew<vtkIdList> corners;
  std::vector<double> u;
  for (vtkIdType c = 0; c < input->GetNumberOfPolys(); ++c)
  {
    input->GetPolys()->GetCellAtId(c, corners);
    const vtkIdType size = corners->GetNumberOfIds();
    u.assign(static_cast<size_t>(size), 0.0);
    double lowest = 2, highest = -1, sum = 0;
    int angled = 0;
    for (vtkIdType k = 0; k < size; ++k)
    {
      const vtkIdType id = corners->GetId(k);
      u[k] = plain[id][0];
      if (angular && !onAxis[id])
      {
        lowest = std::min(lowest, u[k]);
        highest = std::max(highest, u[k]);
      }
    }
    if (angular)
    {
      // Across the seam: the corners below one half go round once more.
      const bool crosses = highest - lowest > 0.5;
      for (vtkIdType k = 0; k < size; ++k)
      {
        if (!onAxis[corners->GetId(k)])
        {
          u[k] += crosses && u[k] < 0.5 ? 1.0 : 0.0;
          sum += u[k];
          ++angled;
        }
      }
      for (vtkIdType k = 0; k < size; ++k)
      {
        // A pole takes its polygon's mean angle (a polygon all on the axis keeps 0).
        u[k] = onAxis[corners->GetId(k)] && angled > 0 ? sum / angled : u[k];
      }
    }
    for (vtkIdType k = 0; k < size; ++k)
    {
      corners->SetId(k, pointWithU(corners->GetId(k), u[k]));
    }
    polys->InsertNextCell(corners);
  }

  const vtkIdType total = static_cast<vtkIdType>(coordinates.size());
  this->DuplicatedPoints = total - n;
  vtkNew<vtkPoints> points;
  points->SetDataType(input->GetPoints() ? input->GetPoints()->GetDataType() : VTK_FLOAT);
  points->SetNumberOfPoints(total);
  output->GetPointData()->CopyAllocate(input->GetPointData(), total);
  for (vtkIdType i = 0; i < total; ++i)
  {
    points->SetPoint(i, input->GetPoint(sources->GetId(i)));
    output->GetPointData()->CopyData(input->GetPointData(), sources->GetId(i), i);
  }
  vtkNew<vtkFloatArray> textures;
  textures->SetName("TCoords");
  textures->SetNumberOfComponents(2);
  textures->SetNumberOfTuples(total);
  for (vtkIdType i = 0; i < total; ++i)
  {
    textures->SetTuple2(i, coordinates[i][0] * this->Scale[0], coordinates[i][1] * this->Scale[1]);
  }
  output->SetPoints(points);
  output->GetPointData()->SetTCoords(textures);
  // Vertices, lines and strips keep their point ids (the input's points come first, unchanged).
  output->SetVerts(input->GetVerts());
  output->SetLines(input->GetLines());
  output->SetStrips(input->GetStrips());
  output->SetPolys(polys);
  output->GetCellData()->PassData(input->GetCellData());
  return 1;
}

//------------------------------------------------------------------------------
void vtkShadeKitTextureCoordinates::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  const char* names[] = { "keep", "planar", "cylindrical", "spherical" };
  os << indent << "Projection: " << names[static_cast<int>(this->Mapping)] << "\n"
     << indent << "Scale: " << this->Scale[0] << ", " << this->Scale[1] << "\n";
}
