// vtkShadeKitPolyDataMapper: a unit sphere seen from +z under parallel projection, so that each
// pixel's exact surface point and normal are known; its colour against vtkShadeKitLightingEquation.
#include "vtkShadeKitPolyDataMapper.h"
#include "vtkShadeKitShaderBuilder.h"
#include "vtkShadeKitShadingObjectFactory.h"

#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkCameraPass.h"
#include "vtkElevationFilter.h"
#include "vtkFloatArray.h"
#include "vtkHardwareSelector.h"
#include "vtkLight.h"
#include "vtkLightCollection.h"
#include "vtkLightingMapPass.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkOpenGLHelper.h"
#include "vtkOpenGLPolyDataMapper.h"
#include "vtkOpenGLShaderCache.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkPolyDataMapper.h"
#include "vtkPropPicker.h"
#include "vtkProperty.h"
#include "vtkRenderer.h"
#include "vtkSelection.h"
#include "vtkSelectionNode.h"
#include "vtkShadeKitEGLRenderWindow.h"
#include "vtkShadeKitLightingEquation.h"
#include "vtkShaderProgram.h"
#include "vtkSmartPointer.h"
#include "vtkSphereSource.h"
#include "vtkUnsignedCharArray.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <set>
#include <vector>

using vtkShadeKitGLSL::vec3;

namespace
{
const int Size = 101;
const double Scale = 1.1; // half the view's height, in world units

struct Rendered
{
  vtkNew<vtkShadeKitEGLRenderWindow> Window;
  vtkNew<vtkRenderer> Renderer;
  vtkNew<vtkActor> Actor;
  vtkNew<vtkShadeKitPolyDataMapper> Mapper;
  vtkNew<vtkFloatArray> Pixels;

  Rendered(vtkShadeKitPolyDataMapper::Shading shading, int resolution, bool specular, double shininess = 30,
           double diffuse = 1.0, bool fromProperty = false)
  {
    vtkNew<vtkSphereSource> sphere;
    sphere->SetRadius(1.0);
    sphere->SetThetaResolution(resolution);
    sphere->SetPhiResolution(resolution);
    this->Mapper->SetInputConnection(sphere->GetOutputPort());
    if (!fromProperty)
    {
      this->Mapper->SetShadingModel(shading);
    }
    this->Actor->SetMapper(this->Mapper);
    vtkProperty* p = this->Actor->GetProperty();
    p->SetAmbient(1.0);
    p->SetAmbientColor(0.1, 0.1, 0.2);
    p->SetDiffuse(diffuse);
    p->SetDiffuseColor(0.7, 0.4, 0.2);
    p->SetSpecular(specular ? 0.5 : 0.0);
    p->SetSpecularColor(1, 1, 1);
    p->SetSpecularPower(shininess); // vtkProperty clamps to 128
    this->Mapper->SetShininess(shininess);
    if (fromProperty)
    {
      shading == vtkShadeKitPolyDataMapper::Shading::Flat        ? p->SetInterpolationToFlat()
        : shading == vtkShadeKitPolyDataMapper::Shading::Gouraud ? p->SetInterpolationToGouraud()
                                                                 : p->SetInterpolationToPhong();
    }
    this->Renderer->AddActor(this->Actor);
    this->Renderer->AutomaticLightCreationOff();
    vtkNew<vtkLight> sun; // directional, from upper left front
    sun->SetLightTypeToSceneLight();
    sun->PositionalOff();
    sun->SetPosition(-1, 1, 1);
    sun->SetFocalPoint(0, 0, 0);
    sun->SetDiffuseColor(0.8, 0.8, 0.8);
    this->Renderer->AddLight(sun);
    vtkNew<vtkLight> lamp; // positional, attenuated, from the right
    lamp->SetLightTypeToSceneLight();
    lamp->PositionalOn();
    lamp->SetConeAngle(180);
    lamp->SetPosition(2, -0.5, 2);
    lamp->SetAttenuationValues(1, 0.1, 0.02);
    lamp->SetDiffuseColor(0.3, 0.5, 0.9);
    this->Renderer->AddLight(lamp);
    vtkCamera* camera = this->Renderer->GetActiveCamera();
    camera->SetPosition(0, 0, 5);
    camera->SetFocalPoint(0, 0, 0);
    camera->SetViewUp(0, 1, 0);
    camera->ParallelProjectionOn();
    camera->SetParallelScale(Scale);
    camera->SetClippingRange(1, 10);
    this->Window->SetSize(Size, Size);
    this->Window->SetMultiSamples(0);
    this->Window->AddRenderer(this->Renderer);
    this->Window->Render();
    this->Pixels->SetNumberOfComponents(4);
    this->Window->GetRGBAPixelData(0, 0, Size - 1, Size - 1, 1, this->Pixels);
  }

  // The brightest (r + g + b) of the exact sphere, per the lighting core, over the same pixels.
  double ExactPeak()
  {
    const auto model = this->Mapper->LightingModelOf(this->Renderer);
    const auto lights = this->Mapper->LightsOf(this->Renderer);
    const auto material = this->Mapper->MaterialOf(this->Actor);
    vtkShadeKitLightingEquation::Viewer viewer;
    viewer.Position = vec3(0.0);
    double peak = 0;
    for (int j = 0; j < Size; ++j)
    {
      for (int i = 0; i < Size; ++i)
      {
        const double x = ((i + 0.5) / Size * 2 - 1) * Scale, y = ((j + 0.5) / Size * 2 - 1) * Scale;
        if (x * x + y * y < 1)
        {
          const vec3 N(x, y, std::sqrt(1 - x * x - y * y));
          const vec3 c = vtkShadeKitLightingEquation::Clamp(
            vtkShadeKitLightingEquation::Colour(model, lights, material, N - vec3(0, 0, 5), N, viewer));
          peak = std::max(peak, c.x + c.y + c.z);
        }
      }
    }
    return peak;
  }

  // Fraction of pixels well inside the silhouette whose colour is within `tolerance` of the
  // lighting core evaluated at the exact surface point.
  double FractionWithin(double tolerance, double* worst)
  {
    const auto model = this->Mapper->LightingModelOf(this->Renderer);
    const auto lights = this->Mapper->LightsOf(this->Renderer);
    const auto material = this->Mapper->MaterialOf(this->Actor);
    vtkShadeKitLightingEquation::Viewer viewer; // eye coordinates: eye at 0, looking down -z
    viewer.Position = vec3(0.0);
    viewer.Direction = vec3(0, 0, 1);
    int covered = 0, good = 0;
    *worst = 0;
    for (int j = 0; j < Size; ++j)
    {
      for (int i = 0; i < Size; ++i)
      {
        const double x = ((i + 0.5) / Size * 2 - 1) * Scale, y = ((j + 0.5) / Size * 2 - 1) * Scale;
        if (x * x + y * y > 0.9)
        {
          continue; // the silhouette is the polygon's, not the sphere's
        }
        const vec3 N(x, y, std::sqrt(1 - x * x - y * y));
        const vec3 P = N - vec3(0, 0, 5); // world to eye: the camera sits at z = 5
        const vec3 expected = vtkShadeKitLightingEquation::Clamp(
          vtkShadeKitLightingEquation::Colour(model, lights, material, P, N, viewer));
        double error = 0;
        for (int c = 0; c < 3; ++c)
        {
          error = std::max(error, std::fabs(this->Pixels->GetComponent(j * Size + i, c) - expected[c]));
        }
        *worst = std::max(*worst, error);
        ++covered;
        good += error <= tolerance ? 1 : 0;
      }
    }
    EXPECT_GT(covered, 5900); // pi 0.9 / (2.2 / 101)^2 = 5960 pixels
    return static_cast<double>(good) / covered;
  }
};
} // namespace

TEST(ShadingPolyDataMapper, PhongMatchesTheLightingCore)
{
  Rendered r(vtkShadeKitPolyDataMapper::Shading::Phong, 128, true);
  double worst = 0;
  const double fraction = r.FractionWithin(2.0 / 255, &worst);
  std::cout << "Phong: " << fraction * 100 << "% of pixels within 2/255, worst " << worst * 255 << "/255\n";
  EXPECT_GE(fraction, 0.999);
  EXPECT_NE(r.Mapper->GetLastFeatures().Describe().find("phong blinn directional=1 point=1"), std::string::npos)
    << r.Mapper->GetLastFeatures().Describe();
}

TEST(ShadingPolyDataMapper, GouraudMatchesWhereTheLightVariesSlowly)
{
  // Lambert only: colours vary smoothly, so per-vertex lighting interpolated is close.
  Rendered r(vtkShadeKitPolyDataMapper::Shading::Gouraud, 128, false);
  double worst = 0;
  const double fraction = r.FractionWithin(2.0 / 255, &worst);
  std::cout << "Gouraud (Lambert): " << fraction * 100 << "% of pixels within 2/255, worst " << worst * 255 << "/255\n";
  EXPECT_GE(fraction, 0.999);
}

TEST(ShadingPolyDataMapper, GouraudMissesTheHighlightOfACoarseMesh)
{
  // The lecture's complaint: on a coarse mesh the highlight falls between vertices, and
  // interpolating vertex colours cannot bring it back; interpolating normals (Phong) can.
  // A dim surface with a sharp highlight, so that no channel saturates.
  Rendered gouraud(vtkShadeKitPolyDataMapper::Shading::Gouraud, 8, true, 200, 0.3);
  Rendered phong(vtkShadeKitPolyDataMapper::Shading::Phong, 8, true, 200, 0.3);
  auto brightest = [](vtkFloatArray* pixels)
  {
    double peak = 0;
    for (vtkIdType k = 0; k < Size * Size; ++k)
    {
      peak = std::max(peak, pixels->GetComponent(k, 0) + pixels->GetComponent(k, 1) + pixels->GetComponent(k, 2));
    }
    return peak;
  };
  const double g = brightest(gouraud.Pixels), p = brightest(phong.Pixels), exact = phong.ExactPeak();
  std::cout << "brightest pixel (r + g + b): exact " << exact << ", Phong " << p << ", Gouraud " << g << "\n";
  EXPECT_LT(std::fabs(p - exact), 3 * 3.0 / 255) << "Phong finds the highlight";
  EXPECT_GT(exact - g, 3 * 6.0 / 255) << "Gouraud loses it";
}

TEST(ShadingPolyDataMapper, ShininessHasNoUpperLimit)
{
  Rendered r(vtkShadeKitPolyDataMapper::Shading::Phong, 128, true, 1000);
  EXPECT_EQ(r.Mapper->MaterialOf(r.Actor).Shininess, 1000);
  double worst = 0;
  EXPECT_GE(r.FractionWithin(2.0 / 255, &worst), 0.999) << "worst " << worst * 255 << "/255";
}

TEST(ShadingPolyDataMapper, FollowsThePropertysInterpolation)
{
  // An existing pipeline's SetInterpolationTo...() now means what it says.
  for (auto shading : { vtkShadeKitPolyDataMapper::Shading::Flat, vtkShadeKitPolyDataMapper::Shading::Gouraud,
                        vtkShadeKitPolyDataMapper::Shading::Phong })
  {
    Rendered r(shading, 32, true, 30, 1.0, true);
    EXPECT_EQ(r.Mapper->GetLastFeatures().ShadingModel, shading) << r.Mapper->GetLastFeatures().Describe();
  }
  Rendered gouraud(vtkShadeKitPolyDataMapper::Shading::Gouraud, 128, false, 30, 1.0, true);
  double worst = 0;
  EXPECT_GE(gouraud.FractionWithin(2.0 / 255, &worst), 0.999);
}

TEST(ShadingPolyDataMapper, OneSidedLightingLeavesBackFacesUnlit)
{
  // The inside of the sphere seen through a clipped front: with one-sided lighting it has only
  // the global ambient term; two-sided, it is lit as if it faced the light.
  for (bool twoSided : { false, true })
  {
    Rendered r(vtkShadeKitPolyDataMapper::Shading::Phong, 64, false);
    vtkShadeKitLightingModel model;
    model.TwoSided = twoSided;
    model.GlobalAmbient = vec3(0.2);
    r.Mapper->SetLightingModel(model);
    r.Actor->GetProperty()->BackfaceCullingOff();
    r.Actor->GetProperty()->FrontfaceCullingOn(); // only back faces are drawn
    r.Window->Render();
    r.Window->GetRGBAPixelData(0, 0, Size - 1, Size - 1, 1, r.Pixels);
    const double red = r.Pixels->GetComponent((Size / 2) * Size + Size / 2, 0);
    if (twoSided)
    {
      EXPECT_GT(red, 0.3);
    }
    else
    {
      EXPECT_NEAR(red, 0.1 * 0.2, 1.0 / 255); // Ka * global ambient
    }
  }
}

namespace
{
// The shading mapper, recording which OpenGL program each draw is given: a program that VTK's
// shader cache already holds for the window comes back as the same object, a new one is compiled.
class ProgramRecordingMapper : public vtkShadeKitPolyDataMapper
{
public:
  static ProgramRecordingMapper* New();
  vtkTypeMacro(ProgramRecordingMapper, vtkShadeKitPolyDataMapper);
  std::set<vtkShaderProgram*> Programs;

protected:
  void UpdateShaders(vtkOpenGLHelper& cellBO, vtkRenderer* ren, vtkActor* act) override
  {
    this->Superclass::UpdateShaders(cellBO, ren, act);
    this->Programs.insert(cellBO.Program);
  }
};
vtkStandardNewMacro(ProgramRecordingMapper);
} // namespace

// Issue 16's cache: a scene drawn again builds nothing. What changes only uniforms (the camera, a
// light's direction and colour, the material's colours and exponent) reuses the window's program
// and ShadeKit's variant; a new kind of light builds one variant and one program, and going back
// reuses both. A new window compiles its own program (OpenGL programs belong to a context) from
// the variant already built.
TEST(ShadingPolyDataMapper, DrawingAgainBuildsNothing)
{
  vtkNew<vtkSphereSource> sphere;
  sphere->SetThetaResolution(24);
  sphere->SetPhiResolution(24);
  auto draw = [&sphere](vtkShadeKitEGLRenderWindow* window, ProgramRecordingMapper* mapper, vtkLight* light)
  {
    mapper->SetInputConnection(sphere->GetOutputPort());
    mapper->SetShadingModel(vtkShadeKitPolyDataMapper::Shading::Phong);
    vtkNew<vtkActor> actor;
    actor->SetMapper(mapper);
    actor->GetProperty()->SetSpecular(0.5);
    vtkNew<vtkRenderer> renderer;
    renderer->AutomaticLightCreationOff();
    renderer->AddLight(light);
    renderer->AddActor(actor);
    window->SetSize(32, 32);
    window->AddRenderer(renderer);
    window->Render();
    return std::make_pair(renderer.Get(), actor.Get());
  };
  vtkNew<vtkShadeKitEGLRenderWindow> window;
  vtkNew<ProgramRecordingMapper> mapper;
  vtkNew<vtkLight> light;
  light->SetLightTypeToSceneLight();
  light->PositionalOff();
  light->SetPosition(-1, 1, 1);
  auto [renderer, actor] = draw(window, mapper, light);
  ASSERT_EQ(mapper->Programs.size(), 1u);
  vtkShaderProgram* first = *mapper->Programs.begin();
  const std::size_t variants = vtkShadeKitShaderBuilder::CachedVariants();

  renderer->GetActiveCamera()->Azimuth(30);
  light->SetPosition(1, 2, 1);
  light->SetDiffuseColor(0.2, 0.9, 0.4);
  actor->GetProperty()->SetDiffuseColor(0.1, 0.2, 0.8);
  actor->GetProperty()->SetSpecularPower(77);
  window->Render();
  window->Render();
  EXPECT_EQ(mapper->Programs, std::set<vtkShaderProgram*>{ first }) << "a uniform's change compiled a program";
  EXPECT_EQ(vtkShadeKitShaderBuilder::CachedVariants(), variants);

  light->PositionalOn(); // a point light: another variant
  light->SetConeAngle(180);
  window->Render();
  EXPECT_EQ(mapper->Programs.size(), 2u);
  EXPECT_LE(vtkShadeKitShaderBuilder::CachedVariants(), variants + 1);
  const std::size_t both = vtkShadeKitShaderBuilder::CachedVariants();
  light->PositionalOff();
  window->Render();
  light->PositionalOn();
  window->Render();
  EXPECT_EQ(mapper->Programs.size(), 2u) << "going back to a variant compiled it again";
  EXPECT_EQ(vtkShadeKitShaderBuilder::CachedVariants(), both);

  vtkNew<vtkShadeKitEGLRenderWindow> other;
  vtkNew<ProgramRecordingMapper> otherMapper;
  draw(other, otherMapper, light);
  EXPECT_EQ(otherMapper->Programs.size(), 1u);
  EXPECT_EQ(mapper->Programs.count(*otherMapper->Programs.begin()), 0u) << "a program shared between contexts";
  EXPECT_EQ(vtkShadeKitShaderBuilder::CachedVariants(), both) << "the new window built a variant again";
}

// Issue 16: windows given one another with SetSharedRenderWindow() share their programs. The
// second window draws with the first's program, compiling nothing; each window's image is the
// one an unshared window draws, drawn in turn; VTK's cache, which skips binding the program it
// bound last, has forgotten it once another window's context is made current (the other context
// bound it); and when the first window goes, the second keeps the programs.
TEST(ShadingPolyDataMapper, WindowsSharingAContextShareTheirPrograms)
{
  vtkNew<vtkSphereSource> sphere;
  sphere->SetThetaResolution(24);
  sphere->SetPhiResolution(24);
  vtkNew<vtkLight> light;
  light->SetLightTypeToSceneLight();
  light->PositionalOff();
  light->SetPosition(-1, 1, 1);
  struct View
  {
    vtkNew<vtkShadeKitEGLRenderWindow> Window;
    vtkNew<vtkRenderer> Renderer;
    std::vector<vtkSmartPointer<ProgramRecordingMapper>> Mappers;

    void Add(vtkAlgorithmOutput* input, vtkShadeKitPolyDataMapper::Shading shading, double x)
    {
      auto mapper = vtkSmartPointer<ProgramRecordingMapper>::New();
      mapper->SetInputConnection(input);
      mapper->SetShadingModel(shading);
      vtkNew<vtkActor> actor;
      actor->SetMapper(mapper);
      actor->SetPosition(x, 0, 0);
      actor->GetProperty()->SetSpecular(0.5);
      this->Renderer->AddActor(actor);
      this->Mappers.push_back(mapper);
    }
    void SetUp(vtkLight* light)
    {
      this->Renderer->AutomaticLightCreationOff();
      this->Renderer->AddLight(light);
      this->Window->SetSize(48, 24);
      this->Window->AddRenderer(this->Renderer);
      this->Renderer->ResetCamera();
    }
    std::vector<unsigned char> Pixels()
    {
      this->Window->Render();
      vtkNew<vtkUnsignedCharArray> rgb;
      this->Window->GetPixelData(0, 0, 47, 23, 1, rgb.Get(), 0);
      return std::vector<unsigned char>(rgb->GetPointer(0), rgb->GetPointer(0) + rgb->GetNumberOfValues());
    }
  };
  using Shading = vtkShadeKitPolyDataMapper::Shading;
  auto twoSpheres = [&](View& v)
  {
    v.Add(sphere->GetOutputPort(), Shading::Phong, -1.2);
    v.Add(sphere->GetOutputPort(), Shading::Gouraud, 1.2);
    v.SetUp(light);
  };
  auto oneSphere = [&](View& v)
  {
    v.Add(sphere->GetOutputPort(), Shading::Phong, 0);
    v.SetUp(light);
  };
  View first, second, aloneTwo, aloneOne;
  twoSpheres(first);
  const std::vector<unsigned char> firstImage = first.Pixels();
  vtkShaderProgram* phong = *first.Mappers[0]->Programs.begin();
  second.Window->SetSharedRenderWindow(first.Window);
  oneSphere(second);
  const std::vector<unsigned char> secondImage = second.Pixels();
  EXPECT_EQ(second.Mappers[0]->Programs, std::set<vtkShaderProgram*>{ phong })
    << "the second window compiled a program of its own";
  EXPECT_EQ(second.Window->GetShaderCache(), first.Window->GetShaderCache());

  twoSpheres(aloneTwo);
  oneSphere(aloneOne);
  EXPECT_EQ(aloneTwo.Pixels(), firstImage);
  EXPECT_EQ(aloneOne.Pixels(), secondImage);
  EXPECT_NE(aloneOne.Window->GetShaderCache(), first.Window->GetShaderCache());
  EXPECT_EQ(aloneOne.Mappers[0]->Programs.count(phong), 0u) << "an unshared window used another's program";
  for (int round = 0; round < 2; ++round)
  {
    EXPECT_EQ(first.Pixels(), firstImage) << "round " << round;
    EXPECT_EQ(second.Pixels(), secondImage) << "round " << round;
  }
  ASSERT_NE(second.Window->GetShaderCache()->GetLastShaderBound(), nullptr);
  first.Window->MakeCurrent();
  EXPECT_EQ(first.Window->GetShaderCache()->GetLastShaderBound(), nullptr)
    << "the program the second context bound would not be bound in the first";

  first.Window->Finalize();
  EXPECT_TRUE(phong->GetCompiled()) << "the first window deleted the program the second uses";
  EXPECT_NE(second.Window->GetShaderCache(), first.Window->GetShaderCache());
  EXPECT_EQ(second.Pixels(), secondImage) << "the first window took the programs with it";
  EXPECT_EQ(second.Mappers[0]->Programs, std::set<vtkShaderProgram*>{ phong });
}

TEST(ShadingPolyDataMapper, EveryShadingWithOneDirectionalLight)
{
  // The smallest variants: no point light, no specular, so almost no formula in the shader.
  for (auto shading : { vtkShadeKitPolyDataMapper::Shading::Flat, vtkShadeKitPolyDataMapper::Shading::Gouraud,
                        vtkShadeKitPolyDataMapper::Shading::Phong })
  {
    Rendered r(shading, 64, false);
    r.Renderer->RemoveLight(vtkLight::SafeDownCast(r.Renderer->GetLights()->GetItemAsObject(1)));
    r.Window->Render();
    r.Window->GetRGBAPixelData(0, 0, Size - 1, Size - 1, 1, r.Pixels);
    EXPECT_EQ(r.Mapper->GetLastFeatures().PointLights, 0);
    EXPECT_GT(r.Pixels->GetComponent((Size / 2) * Size + Size / 2, 0), 0.2) << r.Mapper->GetLastFeatures().Describe();
  }
}

TEST(ShadingObjectFactory, ExistingPipelinesGetTheShadingMapper)
{
  {
    vtkSmartPointer<vtkPolyDataMapper> stock = vtkSmartPointer<vtkPolyDataMapper>::New();
    EXPECT_STREQ(stock->GetClassName(), "vtkOpenGLPolyDataMapper");
  }
  vtkShadeKitShadingObjectFactory::Enable();
  EXPECT_TRUE(vtkShadeKitShadingObjectFactory::IsEnabled());
  // An ordinary pipeline, written for stock VTK, asking for Gouraud shading.
  vtkNew<vtkSphereSource> sphere;
  vtkSmartPointer<vtkPolyDataMapper> mapper = vtkSmartPointer<vtkPolyDataMapper>::New();
  mapper->SetInputConnection(sphere->GetOutputPort());
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  actor->GetProperty()->SetInterpolationToGouraud();
  vtkNew<vtkRenderer> renderer;
  renderer->AddActor(actor);
  vtkNew<vtkShadeKitEGLRenderWindow> window;
  window->SetSize(32, 32);
  window->AddRenderer(renderer);
  window->Render();
  auto* shading = vtkShadeKitPolyDataMapper::SafeDownCast(mapper);
  ASSERT_NE(shading, nullptr) << mapper->GetClassName();
  EXPECT_EQ(shading->GetLastFeatures().ShadingModel, vtkShadeKitPolyDataMapper::Shading::Gouraud);
  EXPECT_NE(shading->GetLastVertexShader().find("sk_shade("), std::string::npos)
    << "Gouraud lights in the vertex shader";
  vtkShadeKitShadingObjectFactory::Disable();
  vtkSmartPointer<vtkPolyDataMapper> after = vtkSmartPointer<vtkPolyDataMapper>::New();
  EXPECT_STREQ(after->GetClassName(), "vtkOpenGLPolyDataMapper");
}

TEST(ShadingPolyDataMapper, ColoursByScalarsWhenLitPerFragment)
{
  // A sphere coloured by height through VTK's lookup table (red at the bottom, blue at the top):
  // ShadeKit's lighting takes VTK's per-fragment colour as its ambient and diffuse colour.
  vtkNew<vtkSphereSource> sphere;
  sphere->SetThetaResolution(64);
  sphere->SetPhiResolution(64);
  vtkNew<vtkElevationFilter> height;
  height->SetInputConnection(sphere->GetOutputPort());
  height->SetLowPoint(0, -0.5, 0);
  height->SetHighPoint(0, 0.5, 0);
  vtkNew<vtkShadeKitPolyDataMapper> mapper;
  mapper->SetInputConnection(height->GetOutputPort());
  mapper->ScalarVisibilityOn();
  mapper->SetShadingModelToPhong();
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  vtkNew<vtkRenderer> renderer;
  renderer->AddActor(actor);
  vtkNew<vtkShadeKitEGLRenderWindow> window;
  window->SetSize(64, 64);
  window->SetMultiSamples(0);
  window->AddRenderer(renderer);
  window->Render();
  vtkNew<vtkFloatArray> pixels;
  window->GetRGBAPixelData(0, 0, 63, 63, 1, pixels);
  const double* bottom = pixels->GetTuple4(24 * 64 + 32); // inside the disc, below and above its centre
  const double bottomRed = bottom[0], bottomBlue = bottom[2];
  const double* top = pixels->GetTuple4(40 * 64 + 32);
  EXPECT_GT(bottomRed, bottomBlue + 0.2) << "red at the bottom";
  EXPECT_GT(top[2], top[0] + 0.2) << "blue at the top";
  EXPECT_NE(mapper->GetLastFeatures().Describe().find("vtk-colours"), std::string::npos);
}

TEST(ShadingPolyDataMapper, WorksWithDepthPeelingOITAndPicking)
{
  // VTK's machinery around the lighting: translucency by depth peeling or (VTK's default) order-
  // independent translucency, and hardware picking (vtkPropPicker renders ids with the mapper's
  // own shaders).
  for (auto shading : { vtkShadeKitPolyDataMapper::Shading::Flat, vtkShadeKitPolyDataMapper::Shading::Gouraud,
                        vtkShadeKitPolyDataMapper::Shading::Phong })
    for (int peeling : { 1, 0 })
    {
      Rendered r(shading, 32, true);
      r.Renderer->SetBackground(0, 1, 0);
      r.Renderer->SetUseDepthPeeling(peeling);
      r.Renderer->SetMaximumNumberOfPeels(4);
      r.Actor->GetProperty()->SetOpacity(0.5);
      r.Window->Render();
      r.Window->GetRGBAPixelData(0, 0, Size - 1, Size - 1, 1, r.Pixels);
      const double green = r.Pixels->GetComponent((Size / 2) * Size + Size / 2, 1);
      EXPECT_GT(green, 0.3) << "the green background shows through the half-transparent sphere; peeling " << peeling;
      EXPECT_LT(green, 0.95) << "peeling " << peeling;
      vtkNew<vtkPropPicker> picker;
      ASSERT_TRUE(picker->Pick(Size / 2, Size / 2, 0, r.Renderer));
      EXPECT_EQ(picker->GetActor(), r.Actor.GetPointer());
      EXPECT_FALSE(picker->Pick(2, 2, 0, r.Renderer)) << "a corner shows only background";
    }
}

TEST(ShadingPolyDataMapper, CellSelectionOfFlatLitPerVertexIsTheInputsCells)
{
  // Flat lit per vertex draws a copy of the mesh (vtkShadeKitProvokingMesh); a hardware
  // selection draws the input itself, so the cells it selects are those it selects under
  // per-face lighting, and per-vertex lighting resumes after it.
  using Where = vtkShadeKitPolyDataMapper::FlatLighting;
  std::set<vtkIdType> byPlace[2];
  for (int perVertex : { 1, 0 })
  {
    Rendered r(vtkShadeKitPolyDataMapper::Shading::Flat, 16, true);
    r.Renderer->RemoveAllLights(); // directional alone: the face's colour is its normal's
    vtkNew<vtkLight> sun;
    sun->SetLightTypeToSceneLight();
    sun->PositionalOff();
    sun->SetPosition(-1, 1, 1);
    r.Renderer->AddLight(sun);
    r.Mapper->SetFlatLighting(perVertex ? Where::PerVertex : Where::PerFace);
    r.Window->Render();
    EXPECT_EQ(r.Mapper->GetLastFeatures().LitPerVertex, perVertex == 1);
    vtkNew<vtkHardwareSelector> selector;
    selector->SetRenderer(r.Renderer);
    selector->SetArea(0, 0, Size - 1, Size - 1);
    selector->SetFieldAssociation(vtkDataObject::FIELD_ASSOCIATION_CELLS);
    vtkSmartPointer<vtkSelection> selection = vtk::TakeSmartPointer(selector->Select());
    ASSERT_NE(selection, nullptr);
    ASSERT_EQ(selection->GetNumberOfNodes(), 1u);
    vtkAbstractArray* ids = selection->GetNode(0)->GetSelectionList();
    ASSERT_NE(ids, nullptr);
    for (vtkIdType i = 0; i < ids->GetNumberOfTuples(); ++i)
    {
      byPlace[perVertex].insert(ids->GetVariantValue(i).ToLongLong());
    }
    r.Window->Render();
    EXPECT_EQ(r.Mapper->GetLastFeatures().LitPerVertex, perVertex == 1) << "after the selection";
  }
  EXPECT_GT(byPlace[1].size(), 100u) << "a sphere of 448 triangles, the half facing the camera";
  EXPECT_LT(*byPlace[1].rbegin(), 448);
  EXPECT_EQ(byPlace[1], byPlace[0]);
}

TEST(ShadingPolyDataMapper, DiscardsTransparentFragmentsOnlyWhereTheyCanOccur)
{
  // VTK discards fragments of alpha 0; an opaque draw has none, and leaves the test out. Forced
  // opaque at opacity 0, or coloured by scalars of alpha 0, a draw keeps it, and shows nothing.
  for (int c = 0; c < 4; ++c)
  {
    SCOPED_TRACE(c);
    Rendered r(vtkShadeKitPolyDataMapper::Shading::Phong, 32, true);
    r.Renderer->SetBackground(0, 1, 0);
    if (c == 1)
    {
      r.Actor->GetProperty()->SetOpacity(0.5);
    }
    if (c == 2)
    {
      r.Actor->GetProperty()->SetOpacity(0.0);
      r.Actor->ForceOpaqueOn();
    }
    if (c == 3)
    {
      r.Mapper->Update();
      vtkNew<vtkPolyData> sphere;
      sphere->ShallowCopy(r.Mapper->GetInput());
      vtkNew<vtkUnsignedCharArray> colours;
      colours->SetName("colours");
      colours->SetNumberOfComponents(4);
      for (vtkIdType i = 0; i < sphere->GetNumberOfPoints(); ++i)
      {
        colours->InsertNextTuple4(255, 0, 0, 0);
      }
      sphere->GetPointData()->SetScalars(colours);
      r.Mapper->SetInputData(sphere);
      r.Mapper->SetColorModeToDirectScalars();
    }
    r.Window->Render();
    r.Window->GetRGBAPixelData(0, 0, Size - 1, Size - 1, 1, r.Pixels);
    const bool discards = r.Mapper->GetLastFragmentShader().find("discard;") != std::string::npos;
    EXPECT_EQ(discards, c != 0);
    EXPECT_EQ(r.Mapper->GetLastFeatures().Opaque, c == 0);
    const double green = r.Pixels->GetComponent((Size / 2) * Size + Size / 2, 1);
    if (c >= 2)
    {
      EXPECT_NEAR(green, 1.0, 1.0 / 255) << "every fragment discarded";
    }
    else
    {
      EXPECT_LT(green, 0.95);
    }
  }
}

// ShadeKit's mapper or VTK's stock one, drawing `sphere`: the two sides of a drop-in comparison.
static vtkSmartPointer<vtkPolyDataMapper> SphereMapper(bool shadeKit, vtkSphereSource* sphere)
{
  vtkSmartPointer<vtkPolyDataMapper> mapper;
  if (shadeKit)
  {
    mapper = vtkSmartPointer<vtkShadeKitPolyDataMapper>::New();
  }
  else
  {
    mapper = vtkSmartPointer<vtkOpenGLPolyDataMapper>::New();
  }
  mapper->SetInputConnection(sphere->GetOutputPort());
  return mapper;
}

TEST(ShadingPolyDataMapper, CoincidentTopologyOffsetsWorkAsWithVTKsMapper)
{
  // A surface with its own edges drawn over it: VTK's polygon offset pushes the surface back so
  // that the coincident lines show. With ShadeKit's mapper drawing the surface, as many edge
  // pixels show as with VTK's stock mapper, and more than without the offset.
  const auto edgePixels = [](bool shadeKit)
  {
    vtkNew<vtkSphereSource> sphere;
    sphere->SetThetaResolution(24);
    sphere->SetPhiResolution(24);
    vtkSmartPointer<vtkPolyDataMapper> surfaceMapper = SphereMapper(shadeKit, sphere);
    vtkNew<vtkActor> surface;
    surface->SetMapper(surfaceMapper);
    surface->GetProperty()->SetColor(0.2, 0.0, 0.0);
    vtkNew<vtkOpenGLPolyDataMapper> edgeMapper;
    edgeMapper->SetInputConnection(sphere->GetOutputPort());
    vtkNew<vtkActor> edges;
    edges->SetMapper(edgeMapper);
    edges->GetProperty()->SetRepresentationToWireframe();
    edges->GetProperty()->LightingOff();
    edges->GetProperty()->SetColor(0, 1, 0);
    vtkNew<vtkRenderer> renderer;
    renderer->AddActor(surface);
    renderer->AddActor(edges);
    renderer->ResetCamera();
    vtkNew<vtkShadeKitEGLRenderWindow> window;
    window->SetSize(128, 128);
    window->SetMultiSamples(0);
    window->AddRenderer(renderer);
    window->Render();
    vtkNew<vtkFloatArray> pixels;
    window->GetRGBAPixelData(0, 0, 127, 127, 1, pixels);
    int shown = 0;
    for (vtkIdType k = 0; k < 128 * 128; ++k)
    {
      shown += pixels->GetComponent(k, 1) > 0.9 ? 1 : 0;
    }
    return shown;
  };
  const int previous = vtkMapper::GetResolveCoincidentTopology();
  vtkMapper::SetResolveCoincidentTopologyToOff();
  const int without = edgePixels(true);
  vtkMapper::SetResolveCoincidentTopologyToPolygonOffset();
  const int stock = edgePixels(false), shadeKit = edgePixels(true);
  vtkMapper::SetResolveCoincidentTopology(previous);
  std::cout << "edge pixels shown: stock VTK " << stock << ", ShadeKit " << shadeKit << ", ShadeKit without offsets "
            << without << "\n";
  EXPECT_GT(stock, 1000);
  EXPECT_NEAR(shadeKit, stock, 0.01 * stock);
  EXPECT_GT(shadeKit, without + 50) << "the offset shows lines the depth test hid";
}

TEST(ShadingPolyDataMapper, LightingMapPassDrawsWhatVTKsMapperDraws)
{
  // vtkLightingMapPass's normal and luminance images are VTK's own lighting information, not a
  // shading model: ShadeKit's mapper hands those draws to VTK's, and the images are the stock
  // mapper's. Its own shading comes back once the pass is gone.
  const auto render = [](bool shadeKit, int type, int interpolation, vtkFloatArray* pixels)
  {
    vtkNew<vtkSphereSource> sphere;
    sphere->SetThetaResolution(32);
    sphere->SetPhiResolution(32);
    vtkSmartPointer<vtkPolyDataMapper> mapper = SphereMapper(shadeKit, sphere);
    vtkNew<vtkActor> actor;
    actor->SetMapper(mapper);
    actor->GetProperty()->SetSpecular(0.5);
    actor->GetProperty()->SetInterpolation(interpolation);
    vtkNew<vtkRenderer> renderer;
    renderer->AddActor(actor);
    renderer->ResetCamera();
    vtkNew<vtkLightingMapPass> map;
    map->SetRenderType(static_cast<vtkLightingMapPass::RenderMode>(type));
    vtkNew<vtkCameraPass> camera;
    camera->SetDelegatePass(map);
    vtkNew<vtkShadeKitEGLRenderWindow> window;
    window->SetSize(64, 64);
    window->SetMultiSamples(0);
    window->AddRenderer(renderer);
    if (type >= 0)
    {
      renderer->SetPass(camera);
    }
    window->Render();
    if (type >= 0 && shadeKit)
    {
      renderer->SetPass(nullptr); // and back to ShadeKit's shading in the same window
      window->Render();
      renderer->SetPass(camera);
      window->Render();
    }
    pixels->SetNumberOfComponents(4);
    window->GetRGBAPixelData(0, 0, 63, 63, 1, pixels);
  };
  const auto largestDifference = [](vtkFloatArray* a, vtkFloatArray* b)
  {
    double worst = 0;
    for (vtkIdType k = 0; k < a->GetNumberOfValues(); ++k)
    {
      worst = std::max(worst, std::fabs(static_cast<double>(a->GetValue(k)) - b->GetValue(k)));
    }
    return worst;
  };
  for (int interpolation : { VTK_FLAT, VTK_GOURAUD, VTK_PHONG })
  {
    for (int type : { vtkLightingMapPass::NORMALS, vtkLightingMapPass::LUMINANCE })
    {
      vtkNew<vtkFloatArray> stock, shadeKit, shaded;
      render(false, type, interpolation, stock);
      render(true, type, interpolation, shadeKit);
      render(true, -1, interpolation, shaded);
      ASSERT_EQ(stock->GetNumberOfValues(), 64 * 64 * 4);
      EXPECT_LE(largestDifference(stock, shadeKit), 1.0 / 255) << "render type " << type << ", " << interpolation;
      EXPECT_GT(largestDifference(stock, shaded), 0.1) << "the pass's image is not the shaded one";
    }
  }
}
