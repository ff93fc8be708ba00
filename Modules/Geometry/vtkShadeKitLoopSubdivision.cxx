#include "vtkShadeKitLoopSubdivision.h"

#include "vtkShadeKitCGALMesh.h"

#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"
#include "vtkPolyData.h"

#include <CGAL/subdivision_method_3.h>

vtkStandardNewMacro(vtkShadeKitLoopSubdivision);

int vtkShadeKitLoopSubdivision::RequestData(vtkInformation*, vtkInformationVector** inputVector,
                                            vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0]);
  vtkPolyData* output = vtkPolyData::GetData(outputVector);
  this->FallbackReason.clear();
  vtkShadeKitCGAL::Soup soup;
  vtkShadeKitCGAL::Mesh mesh;
  std::string why;
  if (vtkShadeKitCGAL::ToSoup(input, soup, why) && vtkShadeKitCGAL::ToTriangleMesh(soup, mesh, why))
  {
    if (this->NumberOfSubdivisions > 0)
    {
      CGAL::Subdivision_method_3::Loop_subdivision(mesh,
                                                   CGAL::parameters::number_of_iterations(this->NumberOfSubdivisions));
    }
    output->ShallowCopy(vtkShadeKitCGAL::ToPolyData(mesh));
    return 1;
  }
  this->FallbackReason = why + "; midpoint subdivision (no smoothing) was used instead";
  vtkWarningMacro(<< this->FallbackReason);
  if (soup.Points.empty() && !vtkShadeKitCGAL::ToSoup(input, soup, why))
  {
    vtkErrorMacro(<< why);
    return 0;
  }
  output->ShallowCopy(vtkShadeKitCGAL::MidpointSubdivision(soup, this->NumberOfSubdivisions));
  return 1;
}

void vtkShadeKitLoopSubdivision::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "NumberOfSubdivisions: " << this->NumberOfSubdivisions << "\n";
}
