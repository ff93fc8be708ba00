// Fuzz target: vtkShadeKitMeshFileReader on one format (SHADEKIT_FUZZ_EXTENSION: "obj", "ply", ...).
// Any input must give either a mesh that passes vtkShadeKitMeshFileReader::Validate() or an error that
// names the file; never a crash, a hang, a leak or undefined behaviour.
#include "ShadeKitFuzzTarget.h"

#include "vtkNew.h"
#include "vtkPolyData.h"
#include "vtkShadeKitMeshFileReader.h"

#include <cstdint>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, size_t size)
{
  static const std::string fileName = shadekit_fuzz::ScratchFolder() + "/input." SHADEKIT_FUZZ_EXTENSION;
  vtkNew<vtkShadeKitMeshFileReader> reader;
  reader->SetFileName(fileName);
  if (reader->ReadBuffer(reinterpret_cast<const char*>(data), size))
  {
    std::string problem;
    vtkPolyData* mesh = reader->GetOutput();
    if (!mesh || !vtkShadeKitMeshFileReader::Validate(mesh, problem))
    {
      shadekit_fuzz::Fail("accepted a mesh that does not validate: " + problem);
    }
    double bounds[6];
    mesh->GetBounds(bounds); // touches every point
  }
  else if (reader->GetErrorMessage().rfind(fileName, 0) != 0)
  {
    shadekit_fuzz::Fail("error without the file name: " + reader->GetErrorMessage());
  }
  shadekit_fuzz::ForgetMessages();
  return 0;
}
