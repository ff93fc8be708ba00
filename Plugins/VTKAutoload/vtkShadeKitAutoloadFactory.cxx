// The VTK_AUTOLOAD_PATH plugin: VTK 9.1 loads every shared library in the folders that variable
// lists, at its first object-factory use, and registers the factory each one's vtkLoad()
// returns. Loading this one brings in ShadeKit's headless window factory (libShadeKitRenderingEGL
// registers it ahead of VTK's as it loads: EGL wherever there is no display, and as
// VTK_DEFAULT_OPENGL_WINDOW says); with SHADEKIT_SHADING_MAPPER=1, ShadeKit's polydata mapper
// replaces VTK's, so that SetInterpolationToGouraud() means per-vertex lighting.
#include "vtkObjectFactory.h"
#include "vtkShadeKitEGLObjectFactory.h"
#include "vtkShadeKitShadingObjectFactory.h"
#include "vtkVersion.h"

#include <cstdlib>
#include <cstring>

namespace
{
// The factory VTK registers for this library: it overrides nothing itself (the window and
// mapper factories do), and names the plugin in vtkObjectFactory's list, so that a program
// can see it took effect.
class vtkShadeKitAutoloadFactory : public vtkObjectFactory
{
public:
  static vtkShadeKitAutoloadFactory* New();
  vtkTypeMacro(vtkShadeKitAutoloadFactory, vtkObjectFactory);
  const char* GetVTKSourceVersion() override { return VTK_SOURCE_VERSION; }
  const char* GetDescription() override
  {
    return ShadingMapperWanted() ? "ShadeKit (VTK_AUTOLOAD_PATH): headless EGL window, ShadeKit's shading mapper"
                                 : "ShadeKit (VTK_AUTOLOAD_PATH): headless EGL window";
  }
  static bool ShadingMapperWanted()
  {
    const char* value = std::getenv("SHADEKIT_SHADING_MAPPER");
    return value && std::strcmp(value, "1") == 0;
  }

protected:
  vtkShadeKitAutoloadFactory()
  {
    vtkShadeKitEGLObjectFactory::RegisterFirst();
    if (ShadingMapperWanted())
    {
      vtkShadeKitShadingObjectFactory::Enable();
    }
  }
  ~vtkShadeKitAutoloadFactory() override = default;

private:
  vtkShadeKitAutoloadFactory(const vtkShadeKitAutoloadFactory&) = delete;
  void operator=(const vtkShadeKitAutoloadFactory&) = delete;
};

vtkStandardNewMacro(vtkShadeKitAutoloadFactory);
} // namespace

VTK_FACTORY_INTERFACE_IMPLEMENT(vtkShadeKitAutoloadFactory)
