// shadekit render: a scene file (or a mesh alone) to an image file.
#include "shadekitArguments.h"

#include "vtkActor.h"
#include "vtkActorCollection.h"
#include "vtkNew.h"
#include "vtkRenderer.h"
#include "vtkShadeKitMeshFileReader.h"
#include "vtkShadeKitOpenImageIOWriter.h"
#include "vtkShadeKitOutputFile.h"
#include "vtkShadeKitPolyDataMapper.h"
#include "vtkShadeKitScene.h"
#include "vtkShadeKitSceneParser.h"
#include "vtkShadeKitSceneRenderer.h"
#include "vtksys/SystemTools.hxx"

#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cctype>
#include <cerrno>
#include <climits>
#include <csignal>
#include <cstring>
#include <iostream>
#include <optional>

#include <unistd.h>

namespace
{
const char* const About =
  R"(Renders a scene file (Data/Scenes/README.md) or a mesh file alone (.vtp .vtk .stl .ply .obj .off
.gltf .glb; default camera framing it, one headlight) and writes OUT through OpenImageIO:
  .png  8-bit RGBA      .exr  32-bit float RGBA (NaN and Inf kept)
  .tif  16-bit RGBA     .jpg  8-bit RGB
Images are at most 16384 pixels a side and 8192x8192 pixels in all.)";

struct Options
{
  std::string Input, Output, DumpFolder;
  // --shading and --reflection, by the scene format's own names.
  std::optional<vtkShadeKitSceneDescription::Shading> Shading;
  std::optional<vtkShadeKitMaterial::Reflection> Reflection;
  // --renderer and the CPU renderers' settings; 0: the scene's.
  std::optional<vtkShadeKitSceneDescription::Renderer> Renderer;
  int Samples = 0, MaxDepth = 0;
  std::optional<unsigned long long> Seed;
  std::optional<bool> Progress; // default: on when standard error is a terminal
  int Width = 0, Height = 0;    // 0: the scene's
  bool AllowAnyPath = false;
};

// "a, b or c": the scene format's names of an enumeration, for a message.
template <typename Enum>
std::string Alternatives()
{
  const std::vector<std::string> names = vtkShadeKitSceneNameList<Enum>();
  std::string out;
  for (size_t i = 0; i < names.size(); ++i)
  {
    out += (i == 0 ? "" : i + 1 == names.size() ? " or " : ", ") + names[i];
  }
  return out;
}

// --shading, --reflection, --renderer: one of the scene format's names of `Enum`; the help lists
// them from the same table, followed by `description`.
template <typename Enum>
CLI::Option* AddChoice(CLI::App& command, const std::string& name, std::optional<Enum>& target,
                       const std::string& description)
{
  const auto parse = [name, &target](const std::string& text)
  {
    Enum value;
    if (!vtkShadeKitSceneValue(text, value))
    {
      return name + " '" + text + "': expected " + Alternatives<Enum>();
    }
    target = value;
    return std::string();
  };
  return shadekit::AddValue(command, name, "MODEL", parse, Alternatives<Enum>() + " " + description);
}

// The image's folder exists and is writable, and `output` is not a folder: checked before
// rendering, so that a typo costs nothing.
bool CheckOutputPath(const std::string& output, const char* what, std::string& problem)
{
  const size_t slashAt = output.find_last_of('/');
  const size_t nameLength = output.size() - (slashAt == std::string::npos ? 0 : slashAt + 1);
  if (nameLength > NAME_MAX || output.size() >= PATH_MAX)
  {
    problem = output + ": cannot write the " + what + ": the name is too long (" + std::to_string(nameLength) +
      " characters; at most " + std::to_string(NAME_MAX) + ")";
    return false;
  }
  struct stat info;
  if (stat(output.c_str(), &info) == 0 && S_ISDIR(info.st_mode))
  {
    problem = output + ": cannot write the " + what + ": it is a directory";
    return false;
  }
  const size_t slash = output.find_last_of('/');
  const std::string folder = slash == std::string::npos ? "." : (slash == 0 ? "/" : output.substr(0, slash));
  if (stat(folder.c_str(), &info) != 0)
  {
    problem = output + ": cannot write the " + what + ": " + folder + ": " + std::strerror(errno);
    return false;
  }
  if (!S_ISDIR(info.st_mode))
  {
    problem = output + ": cannot write the " + what + ": " + folder + " is not a folder";
    return false;
  }
  if (access(folder.c_str(), W_OK) != 0)
  {
    problem = output + ": cannot write the " + what + ": " + folder + ": " + std::strerror(errno);
    return false;
  }
  return true;
}

// --dump-shaders DIR: an existing folder, or one that can be made in an existing folder.
bool CheckOutputFolder(const std::string& folder, std::string& problem)
{
  struct stat info;
  if (stat(folder.c_str(), &info) == 0)
  {
    if (!S_ISDIR(info.st_mode))
    {
      problem = folder + ": --dump-shaders needs a folder, and this is a file";
      return false;
    }
    return true;
  }
  return CheckOutputPath(folder, "folder", problem);
}

// Writes the shaders of every object; false (with `error`) if a file cannot be written.
bool DumpShaders(vtkRenderer* renderer, const vtkShadeKitSceneDescription& scene, const std::string& folder,
                 std::string& error)
{
  if (!shadekit::MakeFolder(folder, error))
  {
    return false;
  }
  vtkActorCollection* actors = renderer->GetActors();
  actors->InitTraversal();
  for (size_t index = 0; index < scene.Objects.size(); ++index)
  {
    vtkActor* actor = actors->GetNextActor();
    auto* mapper = actor ? vtkShadeKitPolyDataMapper::SafeDownCast(actor->GetMapper()) : nullptr;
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
    const std::pair<const char*, std::string> files[] = { { ".vert", mapper->GetLastVertexShader() },
                                                          { ".geom", mapper->GetLastGeometryShader() },
                                                          { ".frag", mapper->GetLastFragmentShader() },
                                                          { ".key", mapper->GetLastFeatures().Describe() + "\n" } };
    for (const auto& [extension, text] : files)
    {
      if (text.empty())
      {
        continue; // no geometry shader
      }
      if (!vtkShadeKitOutputFile::WriteWhole(base + extension, text, error))
      {
        return false;
      }
    }
  }
  return true;
}

// Set by SIGINT and SIGTERM while a scene renders (lock-free atomics: safe in a handler).
std::atomic<bool> Interrupted{ false };
std::atomic<int> InterruptSignal{ 0 };
static_assert(std::atomic<bool>::is_always_lock_free && std::atomic<int>::is_always_lock_free,
              "a signal handler must not lock");
void Interrupt(int signal)
{
  InterruptSignal = signal;
  Interrupted = true;
}

int Run(const CLI::App& command, const Options& o)
{
  using namespace shadekit;
  const std::vector<std::string> unexpected = command.remaining();
  if (!unexpected.empty())
  {
    return Fail("render",
                unexpected.front()[0] == '-' ? UnknownOption("render", unexpected.front())
                                             : "more than one input ('" + o.Input + "', '" + unexpected.front() + "')");
  }
  if (o.Input.empty())
  {
    return Fail("render", "no scene or mesh file given (see shadekit render --help)");
  }
  if (o.Output.empty())
  {
    return Fail("render", "no output file given (-o OUT)");
  }
  if (!vtkShadeKitOpenImageIOWriter::IsSupportedFileName(o.Output))
  {
    return Fail("render", o.Output + ": unknown image format (use .png .exr .tif or .jpg)");
  }
  // Where the image goes must be writable before minutes are spent rendering it.
  std::string problem;
  if (!CheckOutputPath(o.Output, "image", problem) ||
      (!o.DumpFolder.empty() && !CheckOutputFolder(o.DumpFolder, problem)))
  {
    return Fail("render", problem);
  }
  const bool isMesh = vtkShadeKitMeshFileReader::IsMeshFileName(o.Input);
  const std::string extension = vtksys::SystemTools::LowerCase(vtksys::SystemTools::GetFilenameLastExtension(o.Input));
  if (!isMesh && extension != ".json")
  {
    return Fail("render",
                o.Input + ": not a scene (.json) nor a mesh file ShadeKit reads (" + "'" + extension +
                  "'; meshes: .vtp .vtk .stl .ply .obj .off .gltf .glb)");
  }

  vtkNew<vtkShadeKitScene> scene;
  scene->SetAllowAnyPath(o.AllowAnyPath);
  const bool loaded = isMesh ? scene->LoadMesh(o.Input) : scene->LoadFile(o.Input);
  if (!loaded)
  {
    return Fail("render", scene->GetErrorMessage());
  }
  if (o.Shading || o.Reflection || o.Renderer || o.Samples || o.MaxDepth || o.Seed)
  {
    vtkShadeKitSceneDescription description = scene->GetDescription();
    for (auto& object : description.Objects)
    {
      object.Shading = o.Shading.value_or(object.Shading);
      object.Reflection = o.Reflection.value_or(object.Reflection);
    }
    auto& global = description.Global;
    global.Method = o.Renderer.value_or(global.Method);
    global.SamplesPerPixel = o.Samples > 0 ? o.Samples : global.SamplesPerPixel;
    global.MaxDepth = o.MaxDepth > 0 ? o.MaxDepth : global.MaxDepth;
    global.Seed = o.Seed.value_or(global.Seed);
    scene->SetDescription(description);
  }
  vtkNew<vtkShadeKitSceneRenderer> renderer;
  renderer->SetSize(o.Width, o.Height);
  renderer->SetProgress(o.Progress.value_or(isatty(STDERR_FILENO) != 0));
  // Ctrl-C (or a TERM) during a long trace stops it; no image is written.
  Interrupted = false;
  renderer->SetAbortFlag(&Interrupted);
  auto previousInt = std::signal(SIGINT, Interrupt);
  auto previousTerm = std::signal(SIGTERM, Interrupt);
  const bool rendered = renderer->Render(scene);
  std::signal(SIGINT, previousInt);
  std::signal(SIGTERM, previousTerm);
  if (Interrupted)
  {
    // As a shell reports a command its signal stopped: 128 + the signal's number.
    const int signal = InterruptSignal.load();
    return Fail("render",
                o.Input + ": interrupted by " + (signal == SIGINT ? "SIGINT" : "SIGTERM") + ", no image written",
                128 + signal);
  }
  if (!rendered)
  {
    const bool contextFailed = renderer->GetErrorMessage().rfind("no OpenGL context", 0) == 0;
    return Fail("render", renderer->GetErrorMessage(), contextFailed ? RenderFailed : BadInput);
  }
  for (const std::string& warning : scene->GetWarnings())
  {
    std::cerr << "shadekit render: warning: " << warning << "\n";
  }
  if (!renderer->GetRadiositySummary().empty())
  {
    std::cout << "radiosity: " << renderer->GetRadiositySummary() << "\n";
  }
  const auto& choice = renderer->GetRendererChoice();
  if (!choice.Choice.empty())
  {
    // What "auto" measured on its pilot images, against the path-traced reference.
    std::cout << "renderer auto: " << choice.Choice << " (estimated RMSE against the path tracer: raster "
              << (choice.RasterError < 0 ? std::string("none") : std::to_string(choice.RasterError)) << ", raytrace "
              << choice.RayTraceError << "; pathtrace needs " << choice.PathSamples << " samples a pixel)\n";
  }
  std::string error;
  if (!o.DumpFolder.empty() && !DumpShaders(renderer->GetRenderer(), scene->GetDescription(), o.DumpFolder, error))
  {
    return Fail("render", error);
  }
  vtkNew<vtkShadeKitOpenImageIOWriter> writer;
  writer->SetInputData(renderer->GetImage());
  writer->SetFileName(o.Output);
  if (!writer->Write())
  {
    return Fail("render", writer->GetErrorMessage());
  }
  return Success;
}
} // namespace

shadekit::Command shadekitRender(CLI::App& shadekit)
{
  auto o = std::make_shared<Options>();
  CLI::App* command = shadekit::AddCommand(shadekit, "render", "SCENE.json|MESH -o OUT",
                                           "render a scene file (or one mesh) to an image", About);
  command->add_option("SCENE.json|MESH", o->Input, "the scene file, or a mesh file to render alone")->type_name("");
  shadekit::AddOutput(*command, o->Output, "OUT", "the image to write (required)");
  shadekit::AddValue(
    *command, "--size", "WxH",
    [o](const std::string& text)
    {
      if (!shadekit::ParseSize(text, o->Width, o->Height))
      {
        return "--size '" + text + "': expected WxH, each from 1 to 16384";
      }
      const std::string tooLarge = vtkShadeKitSceneParser::CheckImageSize(o->Width, o->Height);
      return tooLarge.empty() ? tooLarge : "--size " + tooLarge;
    },
    "image size in pixels, overriding the scene's image.width/height");
  AddChoice(*command, "--shading", o->Shading, "for every object");
  AddChoice(*command, "--reflection", o->Reflection, "for every object");
  AddChoice(*command, "--renderer", o->Renderer, "(overriding the scene's)");
  command->add_option("--samples", o->Samples, "samples per pixel of the CPU renderers, overriding the scene's")
    ->type_name("N")
    ->check(CLI::Range(1, 65536));
  command->add_option("--max-depth", o->MaxDepth, "rays per path of the CPU renderers (1 to 64)")
    ->type_name("N")
    ->check(CLI::Range(1, 64));
  command->add_option("--seed", o->Seed, "the CPU renderers' random seed (the same seed, the same image)")
    ->type_name("N");
  // Two callbacks, not one flag on the optional: CLI11 gives a flag bound to a variable its
  // default (false) when absent, which turned the terminal's default off.
  command->add_flag_callback(
    "--progress", [o]() { o->Progress = true; },
    "show how far a CPU render is, on standard error (default: when it is a terminal)");
  command->add_flag_callback(
    "--no-progress", [o]() { o->Progress = false; }, "do not show it, even on a terminal");
  command
    ->add_option("--dump-shaders", o->DumpFolder,
                 "write each object's generated shaders to DIR/<n>_<name>.vert, .frag\n"
                 "(and .geom for flat shading, which lights each face in a geometry\n"
                 "shader), and its feature key to .key")
    ->type_name("DIR");
  command->add_flag("--allow-any-path", o->AllowAnyPath,
                    "let the scene read files outside its folder and the data roots it\n"
                    "names (@cgal/...): absolute paths, '..', links that point out");
  return { command, [command, o]() { return Run(*command, *o); } };
}
