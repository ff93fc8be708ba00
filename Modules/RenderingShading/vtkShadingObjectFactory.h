/**
 * @class vtkShadingObjectFactory
 * @brief Opt-in: makes vtkPolyDataMapper::New() return vtkShadingPolyDataMapper.
 *
 * One call, vtkShadingObjectFactory::Enable(), and every mapper an existing pipeline creates
 * afterwards is ShadeKit's, so that its actors' SetInterpolationToGouraud() / ToFlat() /
 * ToPhong() mean per-vertex, per-face and per-fragment lighting. Disable() undoes it for mappers
 * created afterwards. The factory is asked before vtkRenderingOpenGL2's, which would answer with
 * vtkOpenGLPolyDataMapper.
 */
#ifndef vtkShadingObjectFactory_h
#define vtkShadingObjectFactory_h

#include "ShadeKitRenderingShadingModule.h" // for the export macro
#include "vtkObjectFactory.h"

class SHADEKITRENDERINGSHADING_EXPORT vtkShadingObjectFactory : public vtkObjectFactory
{
public:
  static vtkShadingObjectFactory* New();
  vtkTypeMacro(vtkShadingObjectFactory, vtkObjectFactory);

  const char* GetVTKSourceVersion() override;
  const char* GetDescription() override;

  static void Enable();
  static void Disable();
  static bool IsEnabled();

protected:
  vtkShadingObjectFactory();
  ~vtkShadingObjectFactory() override = default;

private:
  vtkShadingObjectFactory(const vtkShadingObjectFactory&) = delete;
  void operator=(const vtkShadingObjectFactory&) = delete;
};

#endif
