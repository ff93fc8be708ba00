#include "vtkShadeKitCGALOFFReader.h"

#include "vtkShadeKitCGALMesh.h"

#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"
#include "vtkPolyData.h"

#include <CGAL/IO/OFF.h>

#include <cmath>
#include <fstream>

vtkStandardNewMacro(vtkShadeKitCGALOFFReader);

vtkShadeKitCGALOFFReader::vtkShadeKitCGALOFFReader()
{
  this->SetNumberOfInputPorts(0);
}

int vtkShadeKitCGALOFFReader::RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkPolyData* output = vtkPolyData::GetData(outputVector);
  this->ErrorMessage.clear();
  const auto fail = [&](const std::string& problem) {
    this->ErrorMessage = this->FileName + ": " + problem;
    vtkErrorMacro(<< this->ErrorMessage);
    output->Initialize();
    return 1; // an empty output, and the message, rather than a pipeline error
  };
  std::ifstream in(this->FileName);
  if (!in)
  {
    return fail("cannot open the file");
  }
  vtkShadeKitCGAL::Soup soup;
  if (!CGAL::IO::read_OFF(in, soup.Points, soup.Polygons) || soup.Points.empty())
  {
    return fail("CGAL cannot read it as OFF");
  }
  for (size_t i = 0; i < soup.Points.size(); ++i)
  {
    const auto& p = soup.Points[i];
    if (!std::isfinite(p.x()) || !std::isfinite(p.y()) || !std::isfinite(p.z()))
    {
      return fail("vertex " + std::to_string(i) + " has a NaN or infinite coordinate");
    }
  }
  for (size_t f = 0; f < soup.Polygons.size(); ++f)
  {
    for (std::size_t v : soup.Polygons[f])
    {
      if (v >= soup.Points.size())
      {
        return fail("face " + std::to_string(f) + " names vertex " + std::to_string(v) + " of " +
          std::to_string(soup.Points.size()));
      }
    }
  }
  output->ShallowCopy(vtkShadeKitCGAL::ToPolyData(soup));
  return 1;
}

void vtkShadeKitCGALOFFReader::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << this->FileName << "\n";
}
