#include "vtkShadeKitIsotropicRemeshing.h"

#include "vtkShadeKitCGALMesh.h"

#include "vtkCellArray.h"
#include "vtkInformationVector.h"
#include "vtkMath.h"
#include "vtkObjectFactory.h"
#include "vtkPolyData.h"

#include <CGAL/Polygon_mesh_processing/detect_features.h>
#include <CGAL/Polygon_mesh_processing/remesh.h>

#include <cmath>

vtkStandardNewMacro(vtkShadeKitIsotropicRemeshing);

namespace
{
double MeanEdgeLength(vtkPolyData* triangles)
{
  double sum = 0;
  vtkIdType count = 0;
  const vtkIdType* ids = nullptr;
  vtkIdType size = 0;
  vtkCellArray* polys = triangles->GetPolys();
  for (polys->InitTraversal(); polys->GetNextCell(size, ids);)
  {
    for (vtkIdType k = 0; k < size; ++k)
    {
      double a[3], b[3];
      triangles->GetPoint(ids[k], a);
      triangles->GetPoint(ids[(k + 1) % size], b);
      sum += std::sqrt(vtkMath::Distance2BetweenPoints(a, b));
      ++count;
    }
  }
  return count > 0 ? sum / count : 0.0;
}
} // namespace

int vtkShadeKitIsotropicRemeshing::RequestData(vtkInformation*, vtkInformationVector** inputVector,
                                               vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0]);
  vtkPolyData* output = vtkPolyData::GetData(outputVector);
  this->FallbackReason.clear();
  if (!(this->TargetEdgeLength > 0.0) || !std::isfinite(this->TargetEdgeLength))
  {
    vtkErrorMacro(<< "TargetEdgeLength must be a positive number, not " << this->TargetEdgeLength);
    return 0;
  }
  vtkShadeKitCGAL::Soup soup;
  vtkShadeKitCGAL::Mesh mesh;
  std::string why;
  if (vtkShadeKitCGAL::ToSoup(input, soup, why) && vtkShadeKitCGAL::ToTriangleMesh(soup, mesh, why))
  {
    namespace PMP = CGAL::Polygon_mesh_processing;
    auto constrained = mesh.add_property_map<vtkShadeKitCGAL::Mesh::Edge_index, bool>("e:constrained", false).first;
    PMP::detect_sharp_edges(mesh, this->FeatureAngle, constrained);
    PMP::isotropic_remeshing(
      faces(mesh), this->TargetEdgeLength, mesh,
      CGAL::parameters::number_of_iterations(this->NumberOfIterations)
        .edge_is_constrained_map(constrained)
        .protect_constraints(false)); // constrained edges may be split, never moved off the crease
    mesh.collect_garbage();
    output->ShallowCopy(vtkShadeKitCGAL::ToPolyData(mesh));
    return 1;
  }
  this->FallbackReason =
    why + "; midpoint subdivision to the target length was used instead (it refines, never coarsens)";
  vtkWarningMacro(<< this->FallbackReason);
  if (soup.Points.empty() && !vtkShadeKitCGAL::ToSoup(input, soup, why))
  {
    vtkErrorMacro(<< why);
    return 0;
  }
  const double mean = MeanEdgeLength(vtkShadeKitCGAL::ToPolyData(soup));
  const int passes = mean > this->TargetEdgeLength
    ? std::min(4, static_cast<int>(std::ceil(std::log2(mean / this->TargetEdgeLength))))
    : 0;
  output->ShallowCopy(vtkShadeKitCGAL::MidpointSubdivision(soup, passes));
  return 1;
}

void vtkShadeKitIsotropicRemeshing::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "TargetEdgeLength: " << this->TargetEdgeLength << "\n"
     << indent << "NumberOfIterations: " << this->NumberOfIterations << "\n"
     << indent << "FeatureAngle: " << this->FeatureAngle << "\n";
}
