// Fuzz target: an OBJ's material library (.mtl), read through the OBJ reader as a scene would.
#include "ShadeKitFuzzTarget.h"

#include "vtkNew.h"
#include "vtkShadeKitMeshFileReader.h"

#include <cstdint>
#include <cstdio>
#include <cstdlib>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, size_t size)
{
  static const std::string folder = shadekit_fuzz::ScratchFolder();
  const std::string library = folder + "/m.mtl";
  if (FILE* out = std::fopen(library.c_str(), "wb"))
  {
    std::fwrite(data, 1, size, out);
    std::fclose(out);
  }
  static const std::string obj = "mtllib m.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n";
  vtkNew<vtkShadeKitMeshFileReader> reader;
  reader->SetFileName(folder + "/input.obj");
  if (!reader->ReadBuffer(obj.data(), obj.size()) && reader->GetErrorMessage().empty())
  {
    shadekit_fuzz::Fail("the reader failed without an error message");
  }
  if (reader->GetOutput())
  {
    const auto& m = reader->GetMaterial();
    for (double v : { m.Ambient[0], m.Diffuse[1], m.Specular[2], m.Emission[0], m.Shininess, m.Opacity })
    {
      if (!(v == v)) // NaN must never get through
      {
        shadekit_fuzz::Fail("a NaN in the material got through");
      }
    }
  }
  shadekit_fuzz::ForgetMessages();
  return 0;
}
