#include "vtkShadingObjectFactory.h"

#include "vtkObjectFactoryCollection.h"
#include "vtkShadingPolyDataMapper.h"
#include "vtkSmartPointer.h"
#include "vtkVersion.h"

vtkStandardNewMacro(vtkShadingObjectFactory);

// (VTK 9.1 registers vtkRenderingOpenGL2's factory through this; it must be in before ours.)
void vtkRenderingOpenGL2_AutoInit_Construct();

namespace
{
vtkSmartPointer<vtkShadingObjectFactory> Registered;

vtkObject* CreateShadingMapper()
{
  return vtkShadingPolyDataMapper::New();
}
} // namespace

vtkShadingObjectFactory::vtkShadingObjectFactory()
{
  this->RegisterOverride("vtkPolyDataMapper", "vtkShadingPolyDataMapper",
                         "ShadeKit's mapper: true Gouraud, Phong, flat and constant shading", 1, CreateShadingMapper);
}

const char* vtkShadingObjectFactory::GetVTKSourceVersion()
{
  return VTK_SOURCE_VERSION;
}

const char* vtkShadingObjectFactory::GetDescription()
{
  return "ShadeKit shading mapper factory";
}

void vtkShadingObjectFactory::Enable()
{
  if (Registered)
  {
    return;
  }
  vtkRenderingOpenGL2_AutoInit_Construct();
  Registered = vtkSmartPointer<vtkShadingObjectFactory>::New();
  // Factories are asked in registration order: put this one first.
  vtkObjectFactory::RegisterFactory(Registered);
  vtkObjectFactory::GetRegisteredFactories()->RemoveItem(Registered);
  vtkObjectFactory::GetRegisteredFactories()->InsertItem(-1, Registered);
}

void vtkShadingObjectFactory::Disable()
{
  if (Registered)
  {
    vtkObjectFactory::UnRegisterFactory(Registered);
    Registered = nullptr;
  }
}

bool vtkShadingObjectFactory::IsEnabled()
{
  return Registered != nullptr;
}
