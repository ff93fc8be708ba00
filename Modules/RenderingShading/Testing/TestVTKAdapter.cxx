// vtkShadeKitVTKAdapter: how a VTK scene reads as the lighting core's lights, material and model,
// and the predictor's screen radius of an actor.
#include "vtkShadeKitLightingEquation.h"
#include "vtkShadeKitShadingPredictor.h"
#include "vtkShadeKitVTKAdapter.h"

#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkCubeSource.h"
#include "vtkLight.h"
#include "vtkMath.h"
#include "vtkNew.h"
#include "vtkPolyDataMapper.h"
#include "vtkProperty.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"

#include <gtest/gtest.h>

#include <cmath>

using vtkShadeKitGLSL::vec3;

namespace
{
void ExpectNear(const vec3& got, const vec3& want)
{
  EXPECT_NEAR(got.x, want.x, 1e-12);
  EXPECT_NEAR(got.y, want.y, 1e-12);
  EXPECT_NEAR(got.z, want.z, 1e-12);
}

// A camera at (0, 0, 5) looking at the origin: world z = 10 is 5 behind it in eye coordinates.
void LookDownZ(vtkRenderer* renderer)
{
  vtkCamera* camera = renderer->GetActiveCamera();
  camera->SetPosition(0, 0, 5);
  camera->SetFocalPoint(0, 0, 0);
  camera->SetViewUp(0, 1, 0);
}
} // namespace

TEST(VTKAdapter, LightsInEyeCoordinatesWithTheirIntensityAndKind)
{
  vtkNew<vtkRenderer> renderer;
  LookDownZ(renderer);
  vtkNew<vtkLight> spot, off, point, directional;
  spot->SetLightTypeToSceneLight();
  spot->SetPositional(true);
  spot->SetPosition(0, 0, 10);
  spot->SetFocalPoint(0, 0, 0);
  spot->SetConeAngle(30);
  spot->SetExponent(2);
  spot->SetIntensity(0.5);
  spot->SetDiffuseColor(1, 0.5, 0.25);
  spot->SetAttenuationValues(1, 0.1, 0.01);
  off->SetSwitch(false);
  point->SetPositional(true);
  point->SetConeAngle(180);
  directional->SetPositional(false);
  for (vtkLight* light : { spot.Get(), off.Get(), point.Get(), directional.Get() })
  {
    renderer->AddLight(light);
  }

  const std::vector<vtkShadeKitLight> lights = vtkShadeKitVTKAdapter::LightsOf(renderer);
  ASSERT_EQ(lights.size(), 3u); // the switched-off light is not drawn
  const vtkShadeKitLight& s = lights[0];
  EXPECT_EQ(s.Kind, vtkShadeKitLight::Type::Spot);
  ExpectNear(s.Position, vec3(0, 0, 5));
  ExpectNear(s.Direction, vec3(0, 0, -10)); // towards the focal point, not normalised
  ExpectNear(s.Diffuse, vec3(0.5, 0.25, 0.125));
  ExpectNear(s.Attenuation, vec3(1, 0.1, 0.01));
  EXPECT_EQ(s.SpotCutoff, 30);
  EXPECT_EQ(s.SpotExponent, 2);
  EXPECT_EQ(lights[1].Kind, vtkShadeKitLight::Type::Point);
  EXPECT_EQ(lights[2].Kind, vtkShadeKitLight::Type::Directional);
  EXPECT_NEAR(std::acos(vtkShadeKitLightingEquation::CosCutoff(s)) * 180 / vtkMath::Pi(), 30, 1e-9);
  EXPECT_EQ(vtkShadeKitLightingEquation::CosCutoff(lights[1]), -1.0); // no cone
}

TEST(VTKAdapter, MaterialFromThePropertyAndWhatItCannotHold)
{
  vtkNew<vtkProperty> property;
  property->SetAmbient(0.5);
  property->SetAmbientColor(0.2, 0.4, 0.6);
  property->SetDiffuse(0.8);
  property->SetDiffuseColor(1, 0.5, 0);
  property->SetSpecular(0.25);
  property->SetSpecularColor(1, 1, 1);
  property->SetSpecularPower(500); // vtkProperty keeps at most 128
  property->SetOpacity(0.75);
  vtkShadeKitMaterial base;
  base.Model = vtkShadeKitMaterial::Reflection::CookTorrance;
  base.Roughness = 0.2;

  const vtkShadeKitMaterial m = vtkShadeKitVTKAdapter::MaterialOf(property, base);
  ExpectNear(m.Ambient, vec3(0.1, 0.2, 0.3));
  ExpectNear(m.Diffuse, vec3(0.8, 0.4, 0.0));
  ExpectNear(m.Specular, vec3(0.25));
  EXPECT_EQ(m.Shininess, property->GetSpecularPower());
  EXPECT_EQ(m.Opacity, 0.75);
  EXPECT_EQ(m.Model, vtkShadeKitMaterial::Reflection::CookTorrance);
  EXPECT_EQ(m.Roughness, 0.2);
  EXPECT_EQ(vtkShadeKitVTKAdapter::MaterialOf(property, base, 500).Shininess, 500);
}

TEST(VTKAdapter, LightingModelFromTheRenderer)
{
  vtkNew<vtkRenderer> renderer;
  renderer->SetAmbient(0.1, 0.2, 0.3);
  renderer->TwoSidedLightingOff();
  const vtkShadeKitLightingModel model = vtkShadeKitVTKAdapter::LightingModelOf(renderer);
  ExpectNear(model.GlobalAmbient, vec3(0.1, 0.2, 0.3));
  EXPECT_FALSE(model.TwoSided);
}

TEST(ShadingPredictor, ScreenRadiusOfAnActor)
{
  // A cube of side 2 (the sphere inscribed in its box has radius 1) in a 200 x 100 window.
  vtkNew<vtkCubeSource> cube;
  cube->SetXLength(2);
  cube->SetYLength(2);
  cube->SetZLength(2);
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputConnection(cube->GetOutputPort());
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  vtkNew<vtkRenderer> renderer;
  vtkNew<vtkRenderWindow> window;
  window->SetSize(200, 100);
  window->AddRenderer(renderer);
  vtkCamera* camera = renderer->GetActiveCamera();
  camera->SetPosition(0, 0, 2);
  camera->SetFocalPoint(0, 0, 0);

  camera->ParallelProjectionOn();
  camera->SetParallelScale(1); // 2 world units over 100 pixels
  EXPECT_NEAR(vtkShadeKitShadingPredictor::ScreenRadius(actor, renderer), 50, 1e-9);
  camera->ParallelProjectionOff();
  camera->SetViewAngle(90); // 4 world units over 100 pixels at distance 2
  EXPECT_NEAR(vtkShadeKitShadingPredictor::ScreenRadius(actor, renderer), 25, 1e-9);
}

TEST(ShadingPredictor, ScreenRadiusOfAnActorWithoutGeometryIsZero)
{
  vtkNew<vtkActor> actor; // no mapper: no bounds
  vtkNew<vtkRenderer> renderer;
  vtkNew<vtkRenderWindow> window;
  window->SetSize(200, 100);
  window->AddRenderer(renderer);
  EXPECT_EQ(vtkShadeKitShadingPredictor::ScreenRadius(actor, renderer), 0.0);
}
