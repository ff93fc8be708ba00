#include "vtkShadeKitEGLObjectFactory.h"

#include "vtkGenericRenderWindowInteractor.h"
#include "vtkObjectFactoryCollection.h"
#include "vtkShadeKitEGLRenderWindow.h"
#include "vtkSmartPointer.h"
#include "vtkVersion.h"

#include <cstdlib>
#include <cstring>

vtkStandardNewMacro(vtkShadeKitEGLObjectFactory);

// vtkRenderingOpenGL2 must be registered before we reorder, or it would land in front later.
// (VTK 9.1 exports no matching _Destruct: its factories live until exit.)
void vtkRenderingOpenGL2_AutoInit_Construct();

namespace
{
unsigned int RegistrationCount = 0;
// Owned here as well as by VTK's registry: when the VTK_AUTOLOAD_PATH plugin loaded this library,
// VTK deletes its registry and unloads the plugin at exit without our Unregister() having run, and
// this pointer's destructor is then what frees the factory.
vtkSmartPointer<vtkShadeKitEGLObjectFactory> RegisteredFactory;

vtkObject* CreateWindowIfHeadless()
{
  // Returning null lets the next factory (vtkRenderingOpenGL2's X window) answer.
  return vtkShadeKitEGLObjectFactory::HeadlessWindowWanted() ? vtkShadeKitEGLRenderWindow::New() : nullptr;
}

vtkObject* CreateInteractorIfHeadless()
{
  return vtkShadeKitEGLObjectFactory::HeadlessWindowWanted() ? vtkGenericRenderWindowInteractor::New() : nullptr;
}

// Registers at library load, so that linking the module is enough even without autoinit.
struct LoadTimeRegistration
{
  LoadTimeRegistration() { vtkShadeKitEGLObjectFactory::RegisterFirst(); }
  ~LoadTimeRegistration() { vtkShadeKitEGLObjectFactory::Unregister(); }
} TheLoadTimeRegistration;
} // namespace

//------------------------------------------------------------------------------
vtkShadeKitEGLObjectFactory::vtkShadeKitEGLObjectFactory()
{
  this->RegisterOverride("vtkRenderWindow", "vtkShadeKitEGLRenderWindow",
                         "Headless EGL render window (no X server needed)", 1, CreateWindowIfHeadless);
  // Without a display VTK's X interactor crashes in XSync; a generic one (no event loop: Start()
  // returns) lets programs that create an interactor run headless.
  this->RegisterOverride("vtkRenderWindowInteractor", "vtkGenericRenderWindowInteractor",
                         "Interactor without an event loop, for the headless window", 1, CreateInteractorIfHeadless);
}

const char* vtkShadeKitEGLObjectFactory::GetVTKSourceVersion()
{
  return VTK_SOURCE_VERSION;
}

const char* vtkShadeKitEGLObjectFactory::GetDescription()
{
  return "ShadeKit headless EGL render window factory";
}

//------------------------------------------------------------------------------
bool vtkShadeKitEGLObjectFactory::HeadlessWindowWanted()
{
  const char* requested = std::getenv("VTK_DEFAULT_OPENGL_WINDOW");
  if (requested && *requested)
  {
    if (!std::strcmp(requested, "vtkEGLRenderWindow") || !std::strcmp(requested, "vtkShadeKitEGLRenderWindow"))
    {
      return true;
    }
    if (!std::strcmp(requested, "vtkXOpenGLRenderWindow"))
    {
      return false;
    }
    // Any other name is not ours to judge: fall back to the DISPLAY rule below.
  }
  const char* display = std::getenv("DISPLAY");
  return !display || !*display;
}

//------------------------------------------------------------------------------
void vtkShadeKitEGLObjectFactory::RegisterFirst()
{
  if (++RegistrationCount != 1)
  {
    return;
  }
  vtkRenderingOpenGL2_AutoInit_Construct();
  RegisteredFactory = vtkSmartPointer<vtkShadeKitEGLObjectFactory>::New();

  // vtkObjectFactory asks factories in registration order and has no "register first". Moving
  // ours to the front of the collection keeps the others (and the libraries of dynamically loaded
  // ones, which unregistering would close) untouched.
  vtkObjectFactory::RegisterFactory(RegisteredFactory);
  vtkObjectFactoryCollection* registered = vtkObjectFactory::GetRegisteredFactories();
  registered->RemoveItem(RegisteredFactory);
  registered->InsertItem(-1, RegisteredFactory);
}

//------------------------------------------------------------------------------
void vtkShadeKitEGLObjectFactory::Unregister()
{
  if (RegistrationCount == 0 || --RegistrationCount != 0)
  {
    return;
  }
  vtkObjectFactory::UnRegisterFactory(RegisteredFactory);
  RegisteredFactory = nullptr;
}

//------------------------------------------------------------------------------
// The module's autoinit entry points (vtk.module: IMPLEMENTS VTK::RenderingCore).
SHADEKITRENDERINGEGL_EXPORT void ShadeKitRenderingEGL_AutoInit_Construct()
{
  vtkShadeKitEGLObjectFactory::RegisterFirst();
}

SHADEKITRENDERINGEGL_EXPORT void ShadeKitRenderingEGL_AutoInit_Destruct()
{
  vtkShadeKitEGLObjectFactory::Unregister();
}
