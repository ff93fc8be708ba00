/**
 * @class vtkShadeKitShadingObjectFactory
 * @brief Opt-in: makes vtkPolyDataMapper::New() return vtkShadeKitPolyDataMapper.
 *
 * One call, vtkShadeKitShadingObjectFactory::Enable(), and every mapper an existing pipeline creates
 * afterwards is ShadeKit's, so that its actors' SetInterpolationToGouraud() / ToFlat() /
 * ToPhong() mean per-vertex, per-face and per-fragment lighting. Disable() undoes it for mappers
 * created afterwards. The factory is asked before vtkRenderingOpenGL2's, which would answer with
 * vtkOpenGLPolyDataMapper.
 */
#ifndef vtkShadeKitShadingObjectFactory_h
#define vtkShadeKitShadingObjectFactory_h

#include "ShadeKitRenderingShadingModule.h" // for the export macro
#include "vtkObjectFactory.h"

class SHADEKITRENDERINGSHADING_EXPORT vtkShadeKitShadingObjectFactory : public vtkObjectFactory
{
public:
  static vtkShadeKitShadingObjectFactory* New();
  vtkTypeMacro(vtkShadeKitShadingObjectFactory, vtkObjectFactory);

  const char* GetVTKSourceVersion() override;
  const char* GetDescription() override;

  static void Enable();
  static void Disable();
  static bool IsEnabled();

protected:
  vtkShadeKitShadingObjectFactory();
  ~vtkShadeKitShadingObjectFactory() override = default;

private:
  vtkShadeKitShadingObjectFactory(const vtkShadeKitShadingObjectFactory&) = delete;
  void operator=(const vtkShadeKitShadingObjectFactory&) = delete;
};

#endif
