#include "shadekitBenchScene.h"

#include "vtkShadeKitSceneDescription.h"

#include "vtkCamera.h"
#include "vtkLight.h"
#include "vtkNew.h"
#include "vtkProperty.h"
#include "vtkRenderer.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace shadekit::bench
{
namespace
{
// Half the view's height: the torus (outer radius 1.4) or the sphere and the real meshes
// (radius 1), with a margin.
constexpr double TorusHalfHeight = 1.5;
constexpr double SphereHalfHeight = 1.1;
constexpr double NearPlane = 1.0, FarPlane = 10.0;

constexpr double GoldenAngle = 2.399963; // radians: lights spread around
constexpr double SpotConeAngle = 35.0;   // degrees
constexpr double SpotExponent = 4.0;
constexpr double MaxVTKShininess = 128.0; // vtkProperty's clamp; ShadeKit's mapper is told the real one
} // namespace

std::string SceneSpec::Name() const
{
  std::ostringstream out;
  out << this->Shape << this->Resolution << "_n" << this->Shininess << "_l" << this->Lights << "_"
      << vtkShadeKitSceneName(this->Model) << "_" << this->Size
      << (this->Samples ? "_msaa" + std::to_string(this->Samples) : "");
  return out.str();
}

double SceneSpec::Scale() const
{
  return this->Shape == TorusShape ? TorusHalfHeight : SphereHalfHeight;
}

bool SceneSpec::IsMesh() const
{
  return this->Shape != SphereShape && this->Shape != TorusShape;
}

void PlaceCamera(vtkCamera* camera, const SceneSpec& spec)
{
  camera->SetPosition(0, 0, Eye);
  camera->SetFocalPoint(0, 0, 0);
  camera->SetViewUp(0, 1, 0);
  camera->ParallelProjectionOn();
  camera->SetParallelScale(spec.Scale());
  camera->SetClippingRange(NearPlane, FarPlane);
}

void AddLights(vtkRenderer* renderer, int count)
{
  renderer->AutomaticLightCreationOff();
  for (int i = 0; i < count; ++i)
  {
    vtkNew<vtkLight> light;
    light->SetLightTypeToSceneLight();
    const double angle = i * GoldenAngle;
    const double scale = 1.0 / std::sqrt(static_cast<double>(count));
    light->SetDiffuseColor(0.9 * scale, 0.85 * scale, 0.8 * scale);
    light->SetSpecularColor(scale, scale, scale);
    light->SetFocalPoint(0, 0, 0);
    if (i % 3 == 0)
    {
      light->PositionalOff();
      light->SetPosition(-1 + 0.3 * std::cos(angle), 1 + 0.3 * std::sin(angle), 1.5);
    }
    else
    {
      light->PositionalOn();
      light->SetPosition(2 * std::cos(angle), 2 * std::sin(angle), 2.5);
      light->SetAttenuationValues(1, 0.05, 0.02);
      const bool spot = i % 3 == 2;
      light->SetConeAngle(spot ? SpotConeAngle : 180);
      light->SetExponent(spot ? SpotExponent : 0);
    }
    renderer->AddLight(light);
  }
}

void SetMaterial(vtkProperty* property, double shininess)
{
  property->SetAmbient(1.0);
  property->SetAmbientColor(0.1, 0.1, 0.15);
  property->SetDiffuse(1.0);
  property->SetDiffuseColor(0.7, 0.45, 0.25);
  property->SetSpecular(0.5);
  property->SetSpecularColor(1, 1, 1);
  property->SetSpecularPower(std::min(shininess, MaxVTKShininess));
}

vtkShadeKitMaterial PhysicalMaterial(const SceneSpec& spec)
{
  vtkShadeKitMaterial m;
  m.Model = spec.Model;
  m.FresnelModel = vtkShadeKitMaterial::Fresnel::Schlick;
  m.IndexOfRefraction = 1.5;
  m.Roughness = 0.3;
  m.Metallic = 0.0;
  return m;
}
} // namespace shadekit::bench
