#include "vtkShadeKitEGLRenderWindow.h"

#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkOpenGLFramebufferObject.h"
#include "vtkOpenGLShaderCache.h"
#include "vtkOpenGLState.h"
#include "vtkRenderer.h"
#include "vtkRendererCollection.h"
#include "vtk_glew.h"

#include <EGL/egl.h>
#include <EGL/eglext.h>

#include <cstdlib>
#include <cstring>
#include <sstream>
#include <vector>

vtkStandardNewMacro(vtkShadeKitEGLRenderWindow);

namespace
{
// EGL displays are per-process singletons shared by every window on the same platform, and
// they stay initialised until the process exits: eglTerminate() would make Mesa unload its
// driver, orphaning the driver's own allocations (LeakSanitizer reports them), and the next
// window would pay for loading it again. Windows release their contexts and surfaces.

bool HasExtension(const char* extensions, const char* name)
{
  if (!extensions)
  {
    return false;
  }
  const size_t length = std::strlen(name);
  for (const char* p = std::strstr(extensions, name); p; p = std::strstr(p + length, name))
  {
    const bool startsWord = (p == extensions || p[-1] == ' ');
    const bool endsWord = (p[length] == ' ' || p[length] == '\0');
    if (startsWord && endsWord)
    {
      return true;
    }
  }
  return false;
}

// VTK 9.1 keeps a window's shader cache in its vtkOpenGLState, which has a setter for the VBO
// cache but none for the shader cache. A pointer to the protected member, formed in a class
// derived from the state (never instantiated), reaches it without copying VTK's classes.
struct StateAccess : vtkOpenGLState
{
  static auto ShaderCacheMember() { return &StateAccess::ShaderCache; }
};

void SetShaderCache(vtkOpenGLState* state, vtkOpenGLShaderCache* cache)
{
  vtkOpenGLShaderCache*& member = state->*StateAccess::ShaderCacheMember();
  if (member != cache)
  {
    cache->Register(nullptr); // the state's destructor Delete()s whichever cache it holds
    member->Delete();
    member = cache;
  }
}

// Whether another window's state holds this window's shader cache too.
bool ShaderCacheIsShared(vtkOpenGLRenderWindow* window)
{
  vtkOpenGLShaderCache* cache = window->GetShaderCache();
  return cache && cache->GetReferenceCount() > 1;
}

const char* EGLErrorName(EGLint error)
{
  switch (error)
  {
    case EGL_SUCCESS:
      return "EGL_SUCCESS";
    case EGL_NOT_INITIALIZED:
      return "EGL_NOT_INITIALIZED";
    case EGL_BAD_ACCESS:
      return "EGL_BAD_ACCESS";
    case EGL_BAD_ALLOC:
      return "EGL_BAD_ALLOC";
    case EGL_BAD_ATTRIBUTE:
      return "EGL_BAD_ATTRIBUTE";
    case EGL_BAD_CONFIG:
      return "EGL_BAD_CONFIG";
    case EGL_BAD_CONTEXT:
      return "EGL_BAD_CONTEXT";
    case EGL_BAD_CURRENT_SURFACE:
      return "EGL_BAD_CURRENT_SURFACE";
    case EGL_BAD_DISPLAY:
      return "EGL_BAD_DISPLAY";
    case EGL_BAD_MATCH:
      return "EGL_BAD_MATCH";
    case EGL_BAD_NATIVE_PIXMAP:
      return "EGL_BAD_NATIVE_PIXMAP";
    case EGL_BAD_NATIVE_WINDOW:
      return "EGL_BAD_NATIVE_WINDOW";
    case EGL_BAD_PARAMETER:
      return "EGL_BAD_PARAMETER";
    case EGL_BAD_SURFACE:
      return "EGL_BAD_SURFACE";
    case EGL_CONTEXT_LOST:
      return "EGL_CONTEXT_LOST";
    default:
      return "unknown EGL error";
  }
}
} // namespace

struct vtkShadeKitEGLRenderWindow::Context
{
  EGLDisplay Display = EGL_NO_DISPLAY;
  EGLContext GLContext = EGL_NO_CONTEXT;
  EGLSurface Surface = EGL_NO_SURFACE; // stays EGL_NO_SURFACE with EGL_KHR_surfaceless_context
  std::string Platform;
  std::string Vendor;
  std::string Version;
  std::string Attempts;
  bool Failed = false; // creation failed once: report once, never retry in a loop

  // Tries one display; on failure appends the reason to Attempts and leaves nothing behind.
  // `share`: a context of the same display whose objects (programs, buffers, textures) the new
  // one shares, or EGL_NO_CONTEXT.
  bool TryDisplay(EGLDisplay display, const std::string& label, EGLContext share = EGL_NO_CONTEXT)
  {
    std::ostringstream why;
    if (display == EGL_NO_DISPLAY)
    {
      why << label << ": no display (" << EGLErrorName(eglGetError()) << ")";
      this->Attempts += why.str() + "\n";
      return false;
    }
    EGLint major = 0, minor = 0;
    if (eglInitialize(display, &major, &minor) != EGL_TRUE)
    {
      why << label << ": eglInitialize failed (" << EGLErrorName(eglGetError()) << ")";
      this->Attempts += why.str() + "\n";
      return false;
    }
    auto fail = [&](const char* step)
    {
      why << label << ": " << step << " failed (" << EGLErrorName(eglGetError()) << ")";
      this->Attempts += why.str() + "\n";
      if (this->GLContext != EGL_NO_CONTEXT)
      {
        eglDestroyContext(display, this->GLContext);
        this->GLContext = EGL_NO_CONTEXT;
      }
      if (this->Surface != EGL_NO_SURFACE)
      {
        eglDestroySurface(display, this->Surface);
        this->Surface = EGL_NO_SURFACE;
      }
      return false;
    };
    if (eglBindAPI(EGL_OPENGL_API) != EGL_TRUE)
    {
      return fail("eglBindAPI(EGL_OPENGL_API)");
    }
    const bool surfaceless = HasExtension(eglQueryString(display, EGL_EXTENSIONS), "EGL_KHR_surfaceless_context");
    // VTK draws into its own framebuffer objects: the config only needs desktop GL, and a
    // pbuffer when the display cannot make a context current without a surface.
    const EGLint configAttributes[] = { EGL_RENDERABLE_TYPE,
                                        EGL_OPENGL_BIT,
                                        EGL_SURFACE_TYPE,
                                        surfaceless ? EGL_DONT_CARE : EGL_PBUFFER_BIT,
                                        EGL_RED_SIZE,
                                        8,
                                        EGL_GREEN_SIZE,
                                        8,
                                        EGL_BLUE_SIZE,
                                        8,
                                        EGL_ALPHA_SIZE,
                                        8,
                                        EGL_NONE };
    EGLConfig config = nullptr;
    EGLint configCount = 0;
    if (eglChooseConfig(display, configAttributes, &config, 1, &configCount) != EGL_TRUE || configCount < 1)
    {
      return fail("eglChooseConfig (OpenGL, RGBA8)");
    }
    // VTK 9.1's OpenGL2 backend needs a 3.2 core profile.
    const EGLint contextAttributes[] = {
      EGL_CONTEXT_MAJOR_VERSION,           3,       EGL_CONTEXT_MINOR_VERSION, 2, EGL_CONTEXT_OPENGL_PROFILE_MASK,
      EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT, EGL_NONE
    };
    this->GLContext = eglCreateContext(display, config, share, contextAttributes);
    if (this->GLContext == EGL_NO_CONTEXT)
    {
      return fail(share == EGL_NO_CONTEXT ? "eglCreateContext (OpenGL 3.2 core)"
                                          : "eglCreateContext (OpenGL 3.2 core, sharing a context)");
    }
    if (!surfaceless)
    {
      const EGLint pbufferAttributes[] = { EGL_WIDTH, 1, EGL_HEIGHT, 1, EGL_NONE };
      this->Surface = eglCreatePbufferSurface(display, config, pbufferAttributes);
      if (this->Surface == EGL_NO_SURFACE)
      {
        return fail("eglCreatePbufferSurface");
      }
    }
    if (eglMakeCurrent(display, this->Surface, this->Surface, this->GLContext) != EGL_TRUE)
    {
      return fail("eglMakeCurrent");
    }
    this->Display = display;
    this->Platform = label.substr(0, label.find(' '));
    const char* vendor = eglQueryString(display, EGL_VENDOR);
    this->Vendor = vendor ? vendor : "";
    std::ostringstream version;
    version << major << "." << minor;
    const char* versionString = eglQueryString(display, EGL_VERSION);
    if (versionString)
    {
      version << " (" << versionString << ")";
    }
    this->Version = version.str();
    return true;
  }

  // A context sharing `share`'s objects, on its display; false (with the reason in Attempts)
  // when the driver refuses, and the caller creates an unshared one.
  bool CreateShared(const Context& share)
  {
    return this->TryDisplay(share.Display, share.Platform + " (shared)", share.GLContext);
  }

  bool Create()
  {
    const char* only = std::getenv("SHADEKIT_EGL_PLATFORM");
    auto wanted = [only](const char* name) { return !only || !*only || std::strcmp(only, name) == 0; };
    const char* clientExtensions = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
    auto getPlatformDisplay =
      reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(eglGetProcAddress("eglGetPlatformDisplayEXT"));

    if (wanted("device"))
    {
      auto queryDevices = reinterpret_cast<PFNEGLQUERYDEVICESEXTPROC>(eglGetProcAddress("eglQueryDevicesEXT"));
      if (!HasExtension(clientExtensions, "EGL_EXT_platform_device") || !queryDevices || !getPlatformDisplay)
      {
        this->Attempts += "device: EGL_EXT_platform_device not available\n";
      }
      else
      {
        EGLint count = 0;
        std::vector<EGLDeviceEXT> devices(16);
        if (queryDevices(static_cast<EGLint>(devices.size()), devices.data(), &count) != EGL_TRUE || count < 1)
        {
          this->Attempts += "device: eglQueryDevicesEXT found no device\n";
        }
        const char* chosen = std::getenv("SHADEKIT_EGL_DEVICE");
        for (EGLint i = 0; i < count; ++i)
        {
          if (chosen && *chosen && std::atoi(chosen) != i)
          {
            continue;
          }
          EGLDisplay display = getPlatformDisplay(EGL_PLATFORM_DEVICE_EXT, devices[i], nullptr);
          if (this->TryDisplay(display, "device " + std::to_string(i)))
          {
            return true;
          }
        }
      }
    }
    if (wanted("surfaceless"))
    {
      if (!HasExtension(clientExtensions, "EGL_MESA_platform_surfaceless") || !getPlatformDisplay)
      {
        this->Attempts += "surfaceless: EGL_MESA_platform_surfaceless not available\n";
      }
      else if (this->TryDisplay(getPlatformDisplay(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr),
                                "surfaceless"))
      {
        return true;
      }
    }
    if (wanted("default") && this->TryDisplay(eglGetDisplay(EGL_DEFAULT_DISPLAY), "default"))
    {
      return true;
    }
    if (this->Attempts.empty())
    {
      this->Attempts =
        std::string("SHADEKIT_EGL_PLATFORM=") + only + " names no platform (use device, surfaceless or default)\n";
    }
    return false;
  }

  void Destroy()
  {
    if (this->Display == EGL_NO_DISPLAY)
    {
      return;
    }
    if (eglGetCurrentContext() == this->GLContext)
    {
      eglMakeCurrent(this->Display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    }
    if (this->GLContext != EGL_NO_CONTEXT)
    {
      eglDestroyContext(this->Display, this->GLContext);
    }
    if (this->Surface != EGL_NO_SURFACE)
    {
      eglDestroySurface(this->Display, this->Surface);
    }
    this->Display = EGL_NO_DISPLAY;
    this->GLContext = EGL_NO_CONTEXT;
    this->Surface = EGL_NO_SURFACE;
  }
};

//------------------------------------------------------------------------------
vtkShadeKitEGLRenderWindow::vtkShadeKitEGLRenderWindow()
  : EGL(new Context)
{
  // Always offscreen: there is no window to show, VTK's framebuffers hold the image.
  this->ShowWindow = false;
  this->UseOffScreenBuffers = true;
  this->OwnContext = 1;
  this->SetWindowName("ShadeKit headless EGL");
}

//------------------------------------------------------------------------------
vtkShadeKitEGLRenderWindow::~vtkShadeKitEGLRenderWindow()
{
  this->DestroyWindow();
  vtkRenderer* renderer;
  vtkCollectionSimpleIterator it;
  for (this->Renderers->InitTraversal(it); (renderer = this->Renderers->GetNextRenderer(it));)
  {
    renderer->SetRenderWindow(nullptr);
  }
}

//------------------------------------------------------------------------------
bool vtkShadeKitEGLRenderWindow::EnsureContext()
{
  if (this->EGL->Display != EGL_NO_DISPLAY)
  {
    return true;
  }
  if (this->EGL->Failed)
  {
    return false;
  }
  this->CreateAWindow();
  return this->EGL->Display != EGL_NO_DISPLAY;
}

//------------------------------------------------------------------------------
void vtkShadeKitEGLRenderWindow::CreateAWindow()
{
  if (this->EGL->Display != EGL_NO_DISPLAY || this->EGL->Failed)
  {
    return;
  }
  // SetSharedRenderWindow(): a context in the other window's share group, and its shader cache,
  // so that a program either window compiled serves both. A driver that refuses gets an
  // unshared context (as VTK's X window does).
  auto* shared = vtkShadeKitEGLRenderWindow::SafeDownCast(this->SharedRenderWindow);
  const bool sharing =
    shared && shared != this && shared->EnsureContext() && shared->Initialized && this->EGL->CreateShared(*shared->EGL);
  if (!sharing && !this->EGL->Create())
  {
    this->EGL->Failed = true;
    vtkErrorMacro("could not create an EGL OpenGL context; tried:\n" << this->EGL->Attempts);
    return;
  }
  if (sharing)
  {
    SetShaderCache(this->GetState(), shared->GetShaderCache());
    this->GetShaderCache()->ClearLastShaderBound(); // bound in the other context
  }
  this->Mapped = 1;
  // Renderers attached before the context existed must rebuild their GL state against it.
  vtkRenderer* renderer;
  vtkCollectionSimpleIterator it;
  for (this->Renderers->InitTraversal(it); (renderer = this->Renderers->GetNextRenderer(it));)
  {
    renderer->SetRenderWindow(nullptr);
    renderer->SetRenderWindow(this);
  }
  this->OpenGLInit();
}

//------------------------------------------------------------------------------
void vtkShadeKitEGLRenderWindow::DestroyWindow()
{
  if (this->EGL->Display == EGL_NO_DISPLAY)
  {
    return;
  }
  this->MakeCurrent();
  // Programs in a shader cache that other windows still use stay: they live on in the share
  // group. This window lets go of the cache instead of deleting them.
  if (ShaderCacheIsShared(this))
  {
    vtkNew<vtkOpenGLShaderCache> own;
    SetShaderCache(this->GetState(), own);
  }
  this->ReleaseGraphicsResources(this);
  this->EGL->Destroy();
  this->Mapped = 0;
  this->Initialized = false;
}

//------------------------------------------------------------------------------
void vtkShadeKitEGLRenderWindow::OpenGLInitContext()
{
  this->ContextCreationTime.Modified();
  if (this->Initialized)
  {
    return;
  }
  // Debian's GLEW is built for GLX: under EGL it loads every GL entry point, then fails its GLX
  // part with GLEW_ERROR_NO_GLX_DISPLAY. The GL pointers are valid, so that code is success here.
  const GLenum result = glewInit();
  if (result != GLEW_OK && result != GLEW_ERROR_NO_GLX_DISPLAY)
  {
    vtkErrorMacro(
      "GLEW could not load OpenGL entry points: " << reinterpret_cast<const char*>(glewGetErrorString(result)));
    return;
  }
  if (!GLEW_VERSION_3_2)
  {
    vtkErrorMacro("the EGL context (" << this->EGL->Platform << ") has no OpenGL 3.2: "
                                      << reinterpret_cast<const char*>(glGetString(GL_VERSION)));
    return;
  }
  this->GlewInitValid = true;
  this->Initialized = true;
  GLfloat range[2] = { 1.0f, 1.0f };
  glGetFloatv(this->LineSmoothing ? GL_SMOOTH_LINE_WIDTH_RANGE : GL_ALIASED_LINE_WIDTH_RANGE, range);
  this->MaximumHardwareLineWidth = (glGetError() == GL_NO_ERROR) ? range[1] : 1.0f;
}

//------------------------------------------------------------------------------
void vtkShadeKitEGLRenderWindow::Initialize()
{
  this->EnsureContext();
}

//------------------------------------------------------------------------------
void vtkShadeKitEGLRenderWindow::Finalize()
{
  this->DestroyWindow();
}

//------------------------------------------------------------------------------
void vtkShadeKitEGLRenderWindow::Start()
{
  if (!this->EnsureContext() || !this->Initialized)
  {
    return;
  }
  this->Superclass::Start();
}

//------------------------------------------------------------------------------
void vtkShadeKitEGLRenderWindow::Frame()
{
  if (!this->EnsureContext() || !this->Initialized)
  {
    return;
  }
  this->MakeCurrent();
  // Resolves multisampling into VTK's display framebuffer; there is nothing to swap.
  this->Superclass::Frame();
}

//------------------------------------------------------------------------------
void vtkShadeKitEGLRenderWindow::Render()
{
  // Without a context every GL call would be a null function pointer: render nothing instead.
  if (!this->EnsureContext() || !this->Initialized)
  {
    return;
  }
  this->Superclass::Render();
}

//------------------------------------------------------------------------------
void vtkShadeKitEGLRenderWindow::MakeCurrent()
{
  if (this->EGL->Display == EGL_NO_DISPLAY || eglGetCurrentContext() == this->EGL->GLContext)
  {
    return;
  }
  if (eglMakeCurrent(this->EGL->Display, this->EGL->Surface, this->EGL->Surface, this->EGL->GLContext) != EGL_TRUE)
  {
    vtkErrorMacro("eglMakeCurrent failed: " << EGLErrorName(eglGetError()));
    return;
  }
  // VTK's shader cache skips binding the program it bound last. A cache shared with other
  // windows (SetSharedRenderWindow) may have bound it in another context, now or before it was
  // let go of: forget it on every switch (one glUseProgram a switch).
  this->GetShaderCache()->ClearLastShaderBound();
}

//------------------------------------------------------------------------------
void vtkShadeKitEGLRenderWindow::ReleaseCurrent()
{
  if (this->EGL->Display != EGL_NO_DISPLAY && this->IsCurrent())
  {
    eglMakeCurrent(this->EGL->Display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
  }
}

//------------------------------------------------------------------------------
bool vtkShadeKitEGLRenderWindow::IsCurrent()
{
  return this->EGL->GLContext != EGL_NO_CONTEXT && eglGetCurrentContext() == this->EGL->GLContext;
}

//------------------------------------------------------------------------------
int vtkShadeKitEGLRenderWindow::SupportsOpenGL()
{
  return this->EnsureContext() && this->Initialized ? 1 : 0;
}

//------------------------------------------------------------------------------
void vtkShadeKitEGLRenderWindow::SetShowWindow(bool)
{
  // There is nothing to show: the window stays offscreen whatever is asked.
}

//------------------------------------------------------------------------------
void vtkShadeKitEGLRenderWindow::SetUseOffScreenBuffers(bool)
{
  // Rendering must stay in VTK's framebuffers: blitting to a surfaceless context's default
  // framebuffer (what SetOffScreenRendering(0) would ask) is an OpenGL error.
}

//------------------------------------------------------------------------------
void* vtkShadeKitEGLRenderWindow::GetGenericDisplayId()
{
  return this->EGL->Display;
}

//------------------------------------------------------------------------------
void* vtkShadeKitEGLRenderWindow::GetGenericContext()
{
  return this->EGL->GLContext;
}

//------------------------------------------------------------------------------
int* vtkShadeKitEGLRenderWindow::GetScreenSize()
{
  // No screen: report the largest framebuffer this context can make.
  this->ScreenSize[0] = this->ScreenSize[1] = 16384;
  if (this->EnsureContext() && this->Initialized)
  {
    GLint largest = 0;
    glGetIntegerv(GL_MAX_RENDERBUFFER_SIZE, &largest);
    if (largest > 0)
    {
      this->ScreenSize[0] = this->ScreenSize[1] = largest;
    }
  }
  return this->ScreenSize;
}

//------------------------------------------------------------------------------
int vtkShadeKitEGLRenderWindow::ReadPixels(const vtkRecti& rect, int front, int glFormat, int glType, void* data,
                                           int right)
{
  if (!this->EnsureContext() || !this->Initialized)
  {
    return VTK_ERROR;
  }
  return this->Superclass::ReadPixels(rect, front, glFormat, glType, data, right);
}

//------------------------------------------------------------------------------
int vtkShadeKitEGLRenderWindow::GetColorBufferSizes(int* rgba)
{
  if (!rgba)
  {
    return 0;
  }
  if (!this->EnsureContext() || !this->Initialized || !this->RenderFramebuffer->GetFBOIndex())
  {
    // Not drawn yet: what CreateFramebuffers() will make (RGBA, 8 bits each).
    rgba[0] = rgba[1] = rgba[2] = rgba[3] = 8;
    return 32;
  }
  this->MakeCurrent();
  this->GetState()->PushDrawFramebufferBinding();
  this->RenderFramebuffer->Bind(GL_DRAW_FRAMEBUFFER);
  this->RenderFramebuffer->ActivateDrawBuffer(0);
  const int bits = this->Superclass::GetColorBufferSizes(rgba);
  this->GetState()->PopDrawFramebufferBinding();
  return bits;
}

//------------------------------------------------------------------------------
int vtkShadeKitEGLRenderWindow::GetDepthBufferSize()
{
  if (!this->EnsureContext() || !this->Initialized || !this->RenderFramebuffer->GetFBOIndex())
  {
    return 32; // what CreateFramebuffers() will make
  }
  this->MakeCurrent();
  this->GetState()->PushDrawFramebufferBinding();
  this->RenderFramebuffer->Bind(GL_DRAW_FRAMEBUFFER);
  const int bits = this->Superclass::GetDepthBufferSize();
  this->GetState()->PopDrawFramebufferBinding();
  return bits;
}

//------------------------------------------------------------------------------
int vtkShadeKitEGLRenderWindow::GetZbufferData(int x1, int y1, int x2, int y2, float* z)
{
  if (!this->EnsureContext() || !this->Initialized)
  {
    return VTK_ERROR;
  }
  return this->Superclass::GetZbufferData(x1, y1, x2, y2, z);
}

//------------------------------------------------------------------------------
const std::string& vtkShadeKitEGLRenderWindow::GetEGLPlatform() const
{
  return this->EGL->Platform;
}

const std::string& vtkShadeKitEGLRenderWindow::GetEGLVendor() const
{
  return this->EGL->Vendor;
}

const std::string& vtkShadeKitEGLRenderWindow::GetEGLVersion() const
{
  return this->EGL->Version;
}

const std::string& vtkShadeKitEGLRenderWindow::GetContextAttempts() const
{
  return this->EGL->Attempts;
}

//------------------------------------------------------------------------------
void vtkShadeKitEGLRenderWindow::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "EGLPlatform: " << this->EGL->Platform << "\n";
  os << indent << "EGLVendor: " << this->EGL->Vendor << "\n";
  os << indent << "EGLVersion: " << this->EGL->Version << "\n";
}
