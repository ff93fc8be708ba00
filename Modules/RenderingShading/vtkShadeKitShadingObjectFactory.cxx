#include "vtkShadeKitShadingObjectFactory.h"

#include "vtkObjectFactoryCollection.h"
#include "vtkShadeKitPolyDataMapper.h"
#include "vtkSmartPointer.h"
#include "vtkVersion.h"

vtkStandardNewMacro(vtkShadeKitShadingObjectFactory);

// (VTK 9.1 registers vtkRenderingOpenGL2's factory through this; it must be in before ours.)
void vtkRenderingOpenGL2_AutoInit_Construct();

namespace
{
vtkSmartPointer<vtkShadeKitShadingObjectFactory> Registered;

vtkObject* CreateShadingMapper()
{
  return vtkShadeKitPolyDataMapper::New();
}
} // namespace

vtkShadeKitShadingObjectFactory::vtkShadeKitShadingObjectFactory()
{
  this->RegisterOverride("vtkPolyDataMapper", "vtkShadeKitPolyDataMapper",
                         "ShadeKit's mapper: true Gouraud, Phong, flat and constant shading", 1, CreateShadingMapper);
}

const char* vtkShadeKitShadingObjectFactory::GetVTKSourceVersion()
{
  return VTK_SOURCE_VERSION;
}

const char* vtkShadeKitShadingObjectFactory::GetDescription()
{
  return "ShadeKit shading mapper factory";
}

void vtkShadeKitShadingObjectFactory::Enable()
{
  if (Registered)
  {
    return;
  }
  vtkRenderingOpenGL2_AutoInit_Construct();
  Registered = vtkSmartPointer<vtkShadeKitShadingObjectFactory>::New();
  // Factories are asked in registration order: put this one first.
  vtkObjectFactory::RegisterFactory(Registered);
  vtkObjectFactory::GetRegisteredFactories()->RemoveItem(Registered);
  vtkObjectFactory::GetRegisteredFactories()->InsertItem(-1, Registered);
}

void vtkShadeKitShadingObjectFactory::Disable()
{
  if (Registered)
  {
    vtkObjectFactory::UnRegisterFactory(Registered);
    Registered = nullptr;
  }
}

bool vtkShadeKitShadingObjectFactory::IsEnabled()
{
  return Registered != nullptr;
}
