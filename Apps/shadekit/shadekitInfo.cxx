// shadekit info: which window VTK gives this process, and what OpenGL is behind it; or, given a
// volume file or DICOM folder, what the volume reader makes of it.
#include "shadekitArguments.h"

#include "vtkCallbackCommand.h"
#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkMatrix3x3.h"
#include "vtkNew.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLState.h"
#include "vtkPointData.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkShadeKitEGLRenderWindow.h"
#include "vtkShadeKitVolumeFileReader.h"
#include "vtkSmartPointer.h"
#include "vtkVersion.h"

#include <cstdlib>
#include <iomanip>
#include <iostream>
#include <memory>
#include <string>

#include <unistd.h>

namespace
{
const char* const About = R"(Prints the render window class that vtkRenderWindow::New() returns here (set by DISPLAY and
VTK_DEFAULT_OPENGL_WINDOW), the EGL platform, vendor and version when it is the headless EGL
window, and the OpenGL vendor, renderer and version, and VTK's version.

With VOLUME (a .nii/.nii.gz, .mha/.mhd, .inr/.inr.gz, .vti or DICOM file, or a folder holding one
DICOM series), prints instead what ShadeKit reads of it: the format, the dimensions, the spacing,
the origin and the direction matrix (row by row; patient coordinates in LPS), the scalar type of
the file and of the voxels read (DICOM is rescaled), the number of components and the range.)";

// `shadekit info VOLUME`: one "key values" line each.
int VolumeInfo(const std::string& path)
{
  using namespace shadekit;
  vtkNew<vtkShadeKitVolumeFileReader> reader;
  reader->SetFileName(path);
  reader->Update();
  if (!reader->GetErrorMessage().empty())
  {
    return Fail("info", reader->GetErrorMessage());
  }
  vtkImageData* image = reader->GetOutput();
  int dims[3];
  image->GetDimensions(dims);
  const double* spacing = image->GetSpacing();
  double origin[3], direction[9];
  for (int k = 0; k < 9; ++k)
  {
    direction[k] = image->GetDirectionMatrix()->GetData()[k] + 0.0; // no "-0"
  }
  for (int k = 0; k < 3; ++k)
  {
    origin[k] = image->GetOrigin()[k] + 0.0;
  }
  double range[2];
  image->GetPointData()->GetScalars()->GetRange(range, -1);
  std::cout << std::setprecision(8);
  std::cout << "format " << reader->GetFormat() << "\n";
  std::cout << "dimensions " << dims[0] << " " << dims[1] << " " << dims[2] << "\n";
  std::cout << "spacing " << spacing[0] << " " << spacing[1] << " " << spacing[2] << "\n";
  std::cout << "origin " << origin[0] << " " << origin[1] << " " << origin[2] << "\n";
  std::cout << "direction";
  for (int k = 0; k < 9; ++k)
  {
    std::cout << (k % 3 == 0 && k > 0 ? "  " : " ") << direction[k];
  }
  std::cout << "\n";
  std::cout << "file_scalar_type " << vtkImageScalarTypeNameMacro(reader->GetFileScalarType()) << "\n";
  std::cout << "scalar_type " << image->GetScalarTypeAsString() << "\n";
  std::cout << "components " << image->GetNumberOfScalarComponents() << "\n";
  std::cout << "range " << range[0] << " " << range[1] << "\n";
  return Success;
}

// The folder of ShadeKit's VTK_AUTOLOAD_PATH plugin: beside this program's lib/ in the build
// tree (lib/vtk-autoload) or in an install (lib/shadekit/vtk-autoload); empty if neither.
std::string AutoloadFolder()
{
  char exe[4096];
  const ssize_t n = readlink("/proc/self/exe", exe, sizeof(exe) - 1);
  if (n <= 0)
  {
    return "";
  }
  std::string dir(exe, static_cast<size_t>(n));
  dir = dir.substr(0, dir.find_last_of('/'));
  const std::string prefix = dir.substr(0, dir.find_last_of('/'));
  for (const char* candidate : { "/lib/vtk-autoload", "/lib/shadekit/vtk-autoload" })
  {
    const std::string folder = prefix + candidate;
    if (access((folder + "/libShadeKitAutoload.so").c_str(), R_OK) == 0)
    {
      return folder;
    }
  }
  return "";
}

const char* Env(const char* name)
{
  const char* value = std::getenv(name);
  return value ? value : "(unset)";
}

int Run(const CLI::App& command, bool env, const std::string& volume)
{
  using namespace shadekit;
  const std::vector<std::string> unexpected = command.remaining();
  if (!unexpected.empty())
  {
    return Fail("info", "unexpected argument '" + unexpected.front() + "' (see shadekit info --help)");
  }
  if (!volume.empty())
  {
    return env ? Fail("info", "--env takes no VOLUME (see shadekit info --help)") : VolumeInfo(volume);
  }
  if (env)
  {
    const std::string folder = AutoloadFolder();
    if (folder.empty())
    {
      return Fail("info", "the VTK_AUTOLOAD_PATH plugin (libShadeKitAutoload.so) is not beside this shadekit");
    }
    std::cout << "export VTK_AUTOLOAD_PATH=" << folder << "\n"
              << "# optional: ShadeKit's shading mapper for every vtkPolyDataMapper (true Gouraud, flat, Phong)\n"
              << "# export SHADEKIT_SHADING_MAPPER=1\n";
    return Success;
  }
  std::cout << "shadekit " << SHADEKIT_VERSION << "\n";
  std::cout << "vtk_version " << vtkVersion::GetVTKVersion() << "\n";
  std::cout << "DISPLAY " << Env("DISPLAY") << "\n";
  std::cout << "VTK_DEFAULT_OPENGL_WINDOW " << Env("VTK_DEFAULT_OPENGL_WINDOW") << "\n";
  auto window = vtkSmartPointer<vtkRenderWindow>::New();
  if (!window)
  {
    return Fail("info", "VTK returned no render window (no OpenGL factory registered)", RenderFailed);
  }
  std::cout << "window_class " << window->GetClassName() << "\n";
  if (auto* egl = vtkShadeKitEGLRenderWindow::SafeDownCast(window))
  {
    vtkNew<vtkCallbackCommand> quiet; // reported below, once
    const unsigned long tag = egl->AddObserver(vtkCommand::ErrorEvent, quiet);
    const bool ok = egl->EnsureContext();
    egl->RemoveObserver(tag);
    if (!ok)
    {
      return Fail("info", "no EGL context; tried:\n" + egl->GetContextAttempts(), RenderFailed);
    }
    std::cout << "egl_platform " << egl->GetEGLPlatform() << "\n";
    std::cout << "egl_vendor " << egl->GetEGLVendor() << "\n";
    std::cout << "egl_version " << egl->GetEGLVersion() << "\n";
  }
  // One tiny offscreen frame makes the context current and initialises VTK's GL state.
  window->SetOffScreenRendering(1);
  window->SetSize(8, 8);
  auto renderer = vtkSmartPointer<vtkRenderer>::New();
  window->AddRenderer(renderer);
  window->Render();
  if (auto* gl = vtkOpenGLRenderWindow::SafeDownCast(window))
  {
    std::cout << "gl_vendor " << gl->GetState()->GetVendor() << "\n";
    std::cout << "gl_renderer " << gl->GetState()->GetRenderer() << "\n";
    std::cout << "gl_version " << gl->GetState()->GetVersion() << "\n";
  }
  return Success;
}
} // namespace

shadekit::Command shadekitInfo(CLI::App& shadekit)
{
  auto env = std::make_shared<bool>(false);
  auto volume = std::make_shared<std::string>();
  CLI::App* command = shadekit::AddCommand(shadekit, "info", "[VOLUME]",
                                           "window class, EGL, OpenGL and VTK versions; or a volume's geometry", About);
  command->add_option("VOLUME", *volume, "a volume file or DICOM folder to describe")->type_name("");
  command->add_flag("--env", *env,
                    "print the lines to export so that unmodified VTK programs and\n"
                    "scripts (Debian's VTK 9.1, python3-vtk9) get ShadeKit: VTK_AUTOLOAD_PATH,\n"
                    "and the optional mapper switch");
  return { command, [command, env, volume]() { return Run(*command, *env, *volume); } };
}
