/**
 * @class vtkShadeKitEGLRenderWindow
 * @brief Offscreen OpenGL render window that owns an EGL context and needs no X server.
 *
 * Debian's VTK 9.1 is built for GLX only. This window creates its own EGL context, trying in order
 *   1. the EGL device platform (EGL_EXT_platform_device: GPU machines, one display per device),
 *   2. Mesa's surfaceless platform (EGL_MESA_platform_surfaceless: llvmpipe, no display at all),
 *   3. the default display (eglGetDisplay(EGL_DEFAULT_DISPLAY)),
 * and renders into VTK's own framebuffer objects, so any size works and resizing is a SetSize().
 * When no platform yields a context it reports one error that names every attempt and renders
 * nothing (no crash). Set SHADEKIT_EGL_PLATFORM to `device`, `surfaceless` or `default` to try
 * only that one, and SHADEKIT_EGL_DEVICE to an index to pick a GPU.
 *
 * Given another ShadeKit EGL window with SetSharedRenderWindow() before its first render, the
 * window's context joins the other's share group and takes its shader cache: a program either
 * window compiled serves both, and a new window compiles nothing the first one has (VTK's X
 * window shares only its vertex buffer cache). Mappers and actors stay per window (vertex array
 * objects belong to a context). When one of them goes, the other keeps the programs. A driver
 * that refuses to share gets an unshared context.
 *
 * The window is selected by vtkRenderWindow::New() through vtkShadeKitEGLObjectFactory.
 */
#ifndef vtkShadeKitEGLRenderWindow_h
#define vtkShadeKitEGLRenderWindow_h

#include "ShadeKitRenderingEGLModule.h" // for the export macro
#include "vtkOpenGLRenderWindow.h"

#include <memory> // for std::unique_ptr
#include <string> // for std::string

class SHADEKITRENDERINGEGL_EXPORT vtkShadeKitEGLRenderWindow : public vtkOpenGLRenderWindow
{
public:
  static vtkShadeKitEGLRenderWindow* New();
  vtkTypeMacro(vtkShadeKitEGLRenderWindow, vtkOpenGLRenderWindow);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /**
   * Create the context now if it does not exist yet. Returns false (and has reported the error
   * once) when no EGL platform gave a context.
   */
  bool EnsureContext();

  ///@{
  /** What the context came from: "device", "surfaceless" or "default"; empty before creation. */
  const std::string& GetEGLPlatform() const;
  const std::string& GetEGLVendor() const;
  const std::string& GetEGLVersion() const;
  /** Each platform tried and why it failed, one per line (empty when the first one worked). */
  const std::string& GetContextAttempts() const;
  ///@}

  // vtkRenderWindow / vtkOpenGLRenderWindow interface
  void Initialize() override;
  void Finalize() override;
  void Start() override;
  void Frame() override;
  void Render() override;
  void MakeCurrent() override;
  void ReleaseCurrent() override;
  bool IsCurrent() override;
  int SupportsOpenGL() override;
  /** There is no window to show: ShowWindow stays false and UseOffScreenBuffers true. */
  void SetShowWindow(bool) override;
  void SetUseOffScreenBuffers(bool) override;
  void* GetGenericDisplayId() override;
  void* GetGenericContext() override;
  void HideCursor() override {}
  void ShowCursor() override {}
  int* GetScreenSize() VTK_SIZEHINT(2) override;
  vtkTypeBool IsDirect() override { return 1; }

  int ReadPixels(const vtkRecti& rect, int front, int glFormat, int glType, void* data, int right = 0) override;
  /**
   * The bit depths of VTK's render framebuffer, where everything is drawn (the base class asks
   * whichever framebuffer is bound, here often the surfaceless default one, with no buffers:
   * vtkHardwareSelector, hence picking, would then refuse to run).
   */
  int GetColorBufferSizes(int* rgba) override;
  int GetDepthBufferSize() override;
  int GetZbufferData(int x1, int y1, int x2, int y2, float* z) override;
  using vtkOpenGLRenderWindow::GetZbufferData;

protected:
  vtkShadeKitEGLRenderWindow();
  ~vtkShadeKitEGLRenderWindow() override;

  void CreateAWindow() override;
  void DestroyWindow() override;
  void OpenGLInitContext() override;

private:
  vtkShadeKitEGLRenderWindow(const vtkShadeKitEGLRenderWindow&) = delete;
  void operator=(const vtkShadeKitEGLRenderWindow&) = delete;

  struct Context;
  std::unique_ptr<Context> EGL;
};

#endif
