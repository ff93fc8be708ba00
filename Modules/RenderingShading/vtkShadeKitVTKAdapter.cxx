#include "vtkShadeKitVTKAdapter.h"

#include "vtkCamera.h"
#include "vtkLight.h"
#include "vtkLightCollection.h"
#include "vtkMatrix4x4.h"
#include "vtkProperty.h"
#include "vtkRenderer.h"

using vtkShadeKitGLSL::vec3;

namespace
{
vec3 Times(const double* colour, double coefficient)
{
  return vec3(colour[0], colour[1], colour[2]) * coefficient;
}

vec3 TransformPoint(vtkMatrix4x4* m, const double* p)
{
  double in[4] = { p[0], p[1], p[2], 1.0 }, out[4];
  m->MultiplyPoint(in, out);
  return vec3(out[0] / out[3], out[1] / out[3], out[2] / out[3]);
}
} // namespace

//------------------------------------------------------------------------------
vtkShadeKitLight::Type vtkShadeKitVTKAdapter::KindOf(vtkLight* light)
{
  if (!light->GetPositional())
  {
    return vtkShadeKitLight::Type::Directional;
  }
  return light->GetConeAngle() < 180.0 ? vtkShadeKitLight::Type::Spot : vtkShadeKitLight::Type::Point;
}

//------------------------------------------------------------------------------
vtkShadeKitLight vtkShadeKitVTKAdapter::LightOf(vtkLight* light, vtkMatrix4x4* view)
{
  vtkShadeKitLight l;
  const double intensity = light->GetIntensity();
  l.Ambient = Times(light->GetAmbientColor(), intensity);
  l.Diffuse = Times(light->GetDiffuseColor(), intensity);
  l.Specular = Times(light->GetSpecularColor(), intensity);
  const vec3 position = TransformPoint(view, light->GetTransformedPosition());
  const vec3 focal = TransformPoint(view, light->GetTransformedFocalPoint());
  l.Direction = focal - position;
  l.Kind = KindOf(light);
  if (l.IsPositional())
  {
    l.Position = position;
    const double* k = light->GetAttenuationValues();
    l.Attenuation = vec3(k[0], k[1], k[2]);
    l.SpotCutoff = light->GetConeAngle();
    l.SpotExponent = light->GetExponent();
  }
  return l;
}

//------------------------------------------------------------------------------
std::vector<vtkShadeKitLight> vtkShadeKitVTKAdapter::LightsOf(vtkRenderer* renderer)
{
  std::vector<vtkShadeKitLight> lights;
  vtkMatrix4x4* view = renderer->GetActiveCamera()->GetModelViewTransformMatrix();
  vtkLightCollection* collection = renderer->GetLights();
  vtkCollectionSimpleIterator it;
  collection->InitTraversal(it);
  while (vtkLight* light = collection->GetNextLight(it))
  {
    if (light->GetSwitch())
    {
      lights.push_back(LightOf(light, view));
    }
  }
  return lights;
}

//------------------------------------------------------------------------------
vtkShadeKitMaterial vtkShadeKitVTKAdapter::MaterialOf(vtkProperty* property, const vtkShadeKitMaterial& base,
                                                      double shininess)
{
  vtkShadeKitMaterial m = base;
  m.Ambient = Times(property->GetAmbientColor(), property->GetAmbient());
  m.Diffuse = Times(property->GetDiffuseColor(), property->GetDiffuse());
  m.Specular = Times(property->GetSpecularColor(), property->GetSpecular());
  m.Shininess = shininess >= 0.0 ? shininess : property->GetSpecularPower();
  m.Opacity = property->GetOpacity();
  return m;
}

//------------------------------------------------------------------------------
vtkShadeKitLightingModel vtkShadeKitVTKAdapter::LightingModelOf(vtkRenderer* renderer)
{
  vtkShadeKitLightingModel model;
  const double* ambient = renderer->GetAmbient();
  model.GlobalAmbient = vec3(ambient[0], ambient[1], ambient[2]);
  model.TwoSided = renderer->GetTwoSidedLighting() != 0;
  return model;
}
