// Fuzz target: vtkShadeKitVolumeFileReader on one format (SHADEKIT_FUZZ_EXTENSION: "nii", "mha",
// "inr", "dcm"). The bytes are written to a file of that extension (VTK's readers and CGAL's
// ImageIO open files by name), then read. Any input must give either a volume that passes
// vtkShadeKitVolumeFileReader::Validate() or an error that names the file; never a crash, a hang,
// a leak or undefined behaviour.
#include "ShadeKitFuzzTarget.h"

#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkShadeKitVolumeFileReader.h"

#include <cstdint>
#include <fstream>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, size_t size)
{
  static const std::string fileName = shadekit_fuzz::ScratchFolder() + "/input." SHADEKIT_FUZZ_EXTENSION;
  {
    std::ofstream out(fileName, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  }
  vtkNew<vtkShadeKitVolumeFileReader> reader;
  reader->SetFileName(fileName);
  reader->SetMemoryLimit(256u << 20); // within libFuzzer's -rss_limit_mb
  reader->Update();
  if (reader->GetErrorMessage().empty())
  {
    std::string problem;
    vtkImageData* image = reader->GetOutput();
    if (!image || !vtkShadeKitVolumeFileReader::Validate(image, problem))
    {
      shadekit_fuzz::Fail("accepted a volume that does not validate: " + problem);
    }
    double range[2];
    image->GetScalarRange(range); // touches every voxel
  }
  else if (reader->GetErrorMessage().rfind(fileName + ": ", 0) != 0)
  {
    shadekit_fuzz::Fail("error without the file name: " + reader->GetErrorMessage());
  }
  shadekit_fuzz::ForgetMessages();
  return 0;
}
