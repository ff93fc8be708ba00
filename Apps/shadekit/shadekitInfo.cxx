// shadekit info: which window VTK gives this process, and what OpenGL is behind it.
#include "shadekitArguments.h"

#include "vtkCallbackCommand.h"
#include "vtkNew.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLState.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkShadeKitEGLRenderWindow.h"
#include "vtkSmartPointer.h"
#include "vtkVersion.h"

#include <cstdlib>
#include <iostream>
#include <memory>
#include <string>

#include <unistd.h>

namespace
{
const char* const About = R"(Prints the render window class that vtkRenderWindow::New() returns here (set by DISPLAY and
VTK_DEFAULT_OPENGL_WINDOW), the EGL platform, vendor and version when it is the headless EGL
window, and the OpenGL vendor, renderer and version, and VTK's version.)";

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

int Run(const CLI::App& command, bool env)
{
  using namespace shadekit;
  const std::vector<std::string> unexpected = command.remaining();
  if (!unexpected.empty())
  {
    return Fail("info", "unexpected argument '" + unexpected.front() + "' (see shadekit info --help)");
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
  CLI::App* command = shadekit::AddCommand(shadekit, "info", "", "window class, EGL, OpenGL and VTK versions", About);
  command->add_flag("--env", *env,
                    "print the lines to export so that unmodified VTK programs and\n"
                    "scripts (Debian's VTK 9.1, python3-vtk9) get ShadeKit: VTK_AUTOLOAD_PATH,\n"
                    "and the optional mapper switch");
  return { command, [command, env]() { return Run(*command, *env); } };
}
