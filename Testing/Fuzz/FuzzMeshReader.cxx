// Fuzz target: vtkShadeKitMeshFileReader on one format (SHADEKIT_FUZZ_EXTENSION: "obj", "ply", ...).
// Any input must give either a mesh that passes vtkShadeKitMeshFileReader::Validate() or an error that
// names the file; never a crash, a hang, a leak or undefined behaviour.
#include "ShadeKitFuzzTarget.h"

#include "vtkNew.h"
#include "vtkPolyData.h"
#include "vtkShadeKitMeshFileReader.h"

#include <cstdint>
#include <cstdio>
#include <cstdlib>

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
      std::fprintf(stderr, "accepted a mesh that does not validate: %s\n", problem.c_str());
      std::abort();
    }
    double bounds[6];
    mesh->GetBounds(bounds); // touches every point
  }
  else if (reader->GetErrorMessage().rfind(fileName, 0) != 0)
  {
    std::fprintf(stderr, "error without the file name: %s\n", reader->GetErrorMessage().c_str());
    std::abort();
  }
  shadekit_fuzz::ForgetMessages();
  return 0;
}
