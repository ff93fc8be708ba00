// shadekit render: a scene file (or a mesh alone) to an image file.
#include "shadekitArguments.h"

#include "vtkMeshFileReader.h"
#include "vtkNew.h"
#include "vtkOpenImageIOWriter.h"
#include "vtkShadeKitScene.h"
#include "vtkShadeKitSceneRenderer.h"

#include <iostream>

namespace
{
const char* const Help = R"(usage: shadekit render SCENE.json|MESH -o OUT [--size WxH]

Renders a scene file (Data/Scenes/README.md) or a mesh file alone (.vtp .vtk .stl .ply .obj .off
.gltf .glb; default camera framing it, one headlight) and writes OUT through OpenImageIO:
  .png  8-bit RGBA      .exr  32-bit float RGBA (NaN and Inf kept)
  .tif  16-bit RGBA     .jpg  8-bit RGB

options:
  -o, --output OUT   the image to write (required)
  --size WxH         image size in pixels, overriding the scene's image.width/height
)";
} // namespace

int shadekitRender(const std::vector<std::string>& args)
{
  using namespace shadekit;
  if (IsHelp(args))
  {
    std::cout << Help;
    return Success;
  }
  std::string input, output;
  int width = 0, height = 0;
  for (size_t i = 0; i < args.size(); ++i)
  {
    const std::string& a = args[i];
    if (a == "-o" || a == "--output" || a == "--size")
    {
      if (i + 1 >= args.size())
      {
        return Fail("render", a + " needs a value");
      }
      const std::string& value = args[++i];
      if (a == "--size")
      {
        if (!ParseSize(value, width, height))
        {
          return Fail("render", "--size '" + value + "': expected WxH, each from 1 to 16384");
        }
      }
      else
      {
        output = value;
      }
    }
    else if (!a.empty() && a[0] == '-')
    {
      return Fail("render", "unknown option '" + a + "' (see shadekit render --help)");
    }
    else if (input.empty())
    {
      input = a;
    }
    else
    {
      return Fail("render", "more than one input ('" + input + "', '" + a + "')");
    }
  }
  if (input.empty())
  {
    return Fail("render", "no scene or mesh file given (see shadekit render --help)");
  }
  if (output.empty())
  {
    return Fail("render", "no output file given (-o OUT)");
  }
  if (!vtkOpenImageIOWriter::IsSupportedFileName(output))
  {
    return Fail("render", output + ": unknown image format (use .png .exr .tif or .jpg)");
  }

  vtkNew<vtkShadeKitScene> scene;
  const bool loaded = vtkMeshFileReader::IsMeshFileName(input) ? scene->LoadMesh(input)
                                                               : scene->LoadFile(input);
  if (!loaded)
  {
    return Fail("render", scene->GetErrorMessage());
  }
  vtkNew<vtkShadeKitSceneRenderer> renderer;
  renderer->SetSize(width, height);
  if (!renderer->Render(scene))
  {
    const bool contextFailed = renderer->GetErrorMessage().rfind("no OpenGL context", 0) == 0;
    Fail("render", renderer->GetErrorMessage());
    return contextFailed ? RenderFailed : BadInput;
  }
  vtkNew<vtkOpenImageIOWriter> writer;
  writer->SetInputData(renderer->GetImage());
  writer->SetFileName(output);
  if (!writer->Write())
  {
    return Fail("render", writer->GetErrorMessage());
  }
  return Success;
}
