// shadekit render: a scene file (or a mesh alone) to an image file.
#include "shadekitArguments.h"

#include "vtkActor.h"
#include "vtkActorCollection.h"
#include "vtkMeshFileReader.h"
#include "vtkNew.h"
#include "vtkOpenImageIOWriter.h"
#include "vtkShadeKitScene.h"
#include "vtkRenderer.h"
#include "vtkShadeKitSceneRenderer.h"
#include "vtkShadingPolyDataMapper.h"

#include <sys/stat.h>

#include <cctype>
#include <cerrno>
#include <cstring>
#include <fstream>

#include <iostream>

namespace
{
const char* const Help = R"(usage: shadekit render SCENE.json|MESH -o OUT [--size WxH] [--shading MODEL]
                       [--reflection MODEL] [--dump-shaders DIR]

Renders a scene file (Data/Scenes/README.md) or a mesh file alone (.vtp .vtk .stl .ply .obj .off
.gltf .glb; default camera framing it, one headlight) and writes OUT through OpenImageIO:
  .png  8-bit RGBA      .exr  32-bit float RGBA (NaN and Inf kept)
  .tif  16-bit RGBA     .jpg  8-bit RGB

options:
  -o, --output OUT   the image to write (required)
  --size WxH         image size in pixels, overriding the scene's image.width/height
  --shading MODEL    constant, flat, gouraud, phong or auto for every object
  --reflection MODEL phong, blinn, lambert or cook-torrance for every object
  --dump-shaders DIR write each object's generated shaders to DIR/<n>_<name>.vert, .frag
                     (and .geom for flat shading, which lights each face in a geometry
                     shader), and its feature key to .key
)";

bool OneOf(const std::string& value, std::initializer_list<const char*> allowed)
{
  for (const char* a : allowed)
  {
    if (value == a)
    {
      return true;
    }
  }
  return false;
}

// Writes the shaders of every object; false (with `error`) if a file cannot be written.
bool DumpShaders(vtkRenderer* renderer, const vtkShadeKitSceneDescription& scene,
  const std::string& folder, std::string& error)
{
  if (mkdir(folder.c_str(), 0755) != 0 && errno != EEXIST)
  {
    error = folder + ": cannot create the folder: " + std::strerror(errno);
    return false;
  }
  vtkActorCollection* actors = renderer->GetActors();
  actors->InitTraversal();
  for (size_t index = 0; index < scene.Objects.size(); ++index)
  {
    vtkActor* actor = actors->GetNextActor();
    auto* mapper = actor ? vtkShadingPolyDataMapper::SafeDownCast(actor->GetMapper()) : nullptr;
    if (!mapper)
    {
      continue;
    }
    std::string name = scene.Objects[index].Name;
    for (char& c : name)
    {
      c = std::isalnum(static_cast<unsigned char>(c)) || c == '-' ? c : '_';
    }
    const std::string base = folder + "/" + std::to_string(index) + "_" + name;
    const std::pair<const char*, std::string> files[] = {
      { ".vert", mapper->GetLastVertexShader() }, { ".geom", mapper->GetLastGeometryShader() },
      { ".frag", mapper->GetLastFragmentShader() },
      { ".key", mapper->GetLastFeatures().Describe() + "\n" } };
    for (const auto& [extension, text] : files)
    {
      if (text.empty())
      {
        continue; // no geometry shader
      }
      std::ofstream out(base + extension);
      out << text;
      if (!out)
      {
        error = base + extension + ": cannot write the file";
        return false;
      }
    }
  }
  return true;
}
} // namespace

int shadekitRender(const std::vector<std::string>& args)
{
  using namespace shadekit;
  if (IsHelp(args))
  {
    std::cout << Help;
    return Success;
  }
  std::string input, output, shading, reflection, dumpFolder;
  int width = 0, height = 0;
  for (size_t i = 0; i < args.size(); ++i)
  {
    const std::string& a = args[i];
    if (a == "-o" || a == "--output" || a == "--size" || a == "--shading" || a == "--reflection" ||
      a == "--dump-shaders")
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
      else if (a == "--shading")
      {
        if (!OneOf(value, { "constant", "flat", "gouraud", "phong", "auto" }))
        {
          return Fail("render", "--shading '" + value + "': expected constant, flat, gouraud, phong or auto");
        }
        shading = value;
      }
      else if (a == "--reflection")
      {
        if (!OneOf(value, { "phong", "blinn", "lambert", "cook-torrance" }))
        {
          return Fail("render", "--reflection '" + value + "': expected phong, blinn, lambert or cook-torrance");
        }
        reflection = value;
      }
      else if (a == "--dump-shaders")
      {
        dumpFolder = value;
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
  if (!shading.empty() || !reflection.empty())
  {
    vtkShadeKitSceneDescription description = scene->GetDescription();
    for (auto& object : description.Objects)
    {
      object.Shading = shading.empty() ? object.Shading : shading;
      object.Reflection = reflection.empty() ? object.Reflection : reflection;
    }
    scene->SetDescription(description);
  }
  vtkNew<vtkShadeKitSceneRenderer> renderer;
  renderer->SetSize(width, height);
  if (!renderer->Render(scene))
  {
    const bool contextFailed = renderer->GetErrorMessage().rfind("no OpenGL context", 0) == 0;
    Fail("render", renderer->GetErrorMessage());
    return contextFailed ? RenderFailed : BadInput;
  }
  for (const std::string& warning : scene->GetWarnings())
  {
    std::cerr << "shadekit render: warning: " << warning << "\n";
  }
  std::string error;
  if (!dumpFolder.empty() && !DumpShaders(renderer->GetRenderer(), scene->GetDescription(), dumpFolder, error))
  {
    return Fail("render", error);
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
