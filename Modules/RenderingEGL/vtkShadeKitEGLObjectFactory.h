/**
 * @class vtkShadeKitEGLObjectFactory
 * @brief Makes vtkRenderWindow::New() return vtkShadeKitEGLRenderWindow when there is no display.
 *
 * The choice is made each time a window is created, from the environment:
 *   - VTK_DEFAULT_OPENGL_WINDOW=vtkEGLRenderWindow or vtkShadeKitEGLRenderWindow: the EGL window;
 *   - VTK_DEFAULT_OPENGL_WINDOW=vtkXOpenGLRenderWindow: the stock X window (this factory steps aside);
 *   - otherwise the EGL window when DISPLAY is unset or empty, the stock X window when it is set.
 * (VTK 9.4 and later read the same variable, so users of newer VTK already know its name.)
 *
 * The factory registers itself when the module is loaded, and through VTK's autoinit
 * (`vtk_module_autoinit`), and puts itself ahead of vtkRenderingOpenGL2's factory, whose
 * vtkXOpenGLRenderWindow would otherwise answer first and abort without an X server.
 */
#ifndef vtkShadeKitEGLObjectFactory_h
#define vtkShadeKitEGLObjectFactory_h

#include "ShadeKitRenderingEGLModule.h" // for the export macro
#include "vtkObjectFactory.h"

class SHADEKITRENDERINGEGL_EXPORT vtkShadeKitEGLObjectFactory : public vtkObjectFactory
{
public:
  static vtkShadeKitEGLObjectFactory* New();
  vtkTypeMacro(vtkShadeKitEGLObjectFactory, vtkObjectFactory);

  const char* GetVTKSourceVersion() override;
  const char* GetDescription() override;

  /** True when, in the current environment, vtkRenderWindow::New() should give the EGL window. */
  static bool HeadlessWindowWanted();

  /**
   * Register the factory (once; counted) ahead of every other registered factory.
   * Called at library load and by the module's autoinit; applications need not call it.
   */
  static void RegisterFirst();
  static void Unregister();

protected:
  vtkShadeKitEGLObjectFactory();
  ~vtkShadeKitEGLObjectFactory() override = default;

private:
  vtkShadeKitEGLObjectFactory(const vtkShadeKitEGLObjectFactory&) = delete;
  void operator=(const vtkShadeKitEGLObjectFactory&) = delete;
};

#endif
