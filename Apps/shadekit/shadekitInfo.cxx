// shadekit info: which window VTK gives this process, and what OpenGL is behind it.
#include "shadekitArguments.h"

#include "vtkCallbackCommand.h"
#include "vtkHeadlessEGLRenderWindow.h"
#include "vtkNew.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLState.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkSmartPointer.h"
#include "vtkVersion.h"

#include <cstdlib>
#include <iostream>

namespace
{
const char* const Help = R"(usage: shadekit info

Prints the render window class that vtkRenderWindow::New() returns here (set by DISPLAY and
VTK_DEFAULT_OPENGL_WINDOW), the EGL platform, vendor and version when it is the headless EGL
window, and the OpenGL vendor, renderer and version, and VTK's version.
)";

const char* Env(const char* name)
{
  const char* value = std::getenv(name);
  return value ? value : "(unset)";
}
} // namespace

int shadekitInfo(const std::vector<std::string>& args)
{
  using namespace shadekit;
  if (IsHelp(args))
  {
    std::cout << Help;
    return Success;
  }
  if (!args.empty())
  {
    return Fail("info", "unexpected argument '" + args.front() + "'");
  }
  std::cout << "shadekit " << SHADEKIT_VERSION << "\n";
  std::cout << "vtk_version " << vtkVersion::GetVTKVersion() << "\n";
  std::cout << "DISPLAY " << Env("DISPLAY") << "\n";
  std::cout << "VTK_DEFAULT_OPENGL_WINDOW " << Env("VTK_DEFAULT_OPENGL_WINDOW") << "\n";
  auto window = vtkSmartPointer<vtkRenderWindow>::New();
  if (!window)
  {
    std::cerr << "shadekit info: VTK returned no render window (no OpenGL factory registered)\n";
    return RenderFailed;
  }
  std::cout << "window_class " << window->GetClassName() << "\n";
  if (auto* egl = vtkHeadlessEGLRenderWindow::SafeDownCast(window))
  {
    vtkNew<vtkCallbackCommand> quiet; // reported below, once
    const unsigned long tag = egl->AddObserver(vtkCommand::ErrorEvent, quiet);
    const bool ok = egl->EnsureContext();
    egl->RemoveObserver(tag);
    if (!ok)
    {
      std::cerr << "shadekit info: no EGL context; tried:\n" << egl->GetContextAttempts();
      return RenderFailed;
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
