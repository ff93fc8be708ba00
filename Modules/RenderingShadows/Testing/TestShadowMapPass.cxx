// vtkShadeKitShadowMapPass against exact shadows. A sphere over a plane, seen from above: each
// pixel of the plane is in the umbra or not by the ray from it to the light (computed here);
// the shadow's boundary may be off by about a texel of the map, in any window shape, for each
// kind of light, on an opaque or a translucent receiver. A disc light over a straight edge: the
// penumbra's width is the analytic one, by similar triangles.
#include "vtkShadeKitShadowMapPass.h"

#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkFloatArray.h"
#include "vtkLight.h"
#include "vtkNew.h"
#include "vtkPlaneSource.h"
#include "vtkProperty.h"
#include "vtkRenderStepsPass.h"
#include "vtkRenderer.h"
#include "vtkShadeKitEGLRenderWindow.h"
#include "vtkShadeKitPolyDataMapper.h"
#include "vtkShadeKitShadowReference.h"
#include "vtkSphereSource.h"

#include <gtest/gtest.h>

#include <array>
#include <cctype>
#include <cmath>
#include <string>
#include <vector>

namespace
{
using Vec = std::array<double, 3>;

enum class Kind
{
  Directional,
  Spot,
  Point
};

struct Scene
{
  Kind Light = Kind::Directional;
  Vec LightPosition{ { -1.5, 0.0, 1.5 } }; // a directional light shines from here to the origin
  int Width = 240, Height = 240;
  double HalfHeight = 2.5; // the orthographic camera's, in the world
  int MapSize = 1024;
  double Filter = 0.0;
  double LightSize = 0.0;
  double ReceiverOpacity = 1.0;
  bool Sphere = true; // else a half-plane occluder (x < 0) at EdgeHeight
  double EdgeHeight = 2.0;
  Vec SphereCentre{ { 0.0, 0.0, 1.0 } };
  double SphereRadius = 0.5;
  bool Constant = false;
  bool Shadows = true;
  Vec MoveAfterFirstFrame{ { 0.0, 0.0, 0.0 } }; // the sphere, after a first frame
};

struct Frame
{
  std::vector<float> Red; // the plane's brightness per pixel, bottom row first
  std::string Error;
  int MapSize = 0; // the one used
};

vtkSmartPointer<vtkActor> Actor(vtkAlgorithm* source, double opacity, bool constant)
{
  vtkNew<vtkShadeKitPolyDataMapper> mapper;
  mapper->SetInputConnection(source->GetOutputPort());
  if (constant)
  {
    mapper->SetShadingModelToConstant();
  }
  else
  {
    mapper->SetShadingModelToPhong();
  }
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  actor->GetProperty()->SetAmbient(0);
  actor->GetProperty()->SetDiffuse(1);
  actor->GetProperty()->SetSpecular(0);
  actor->GetProperty()->SetColor(1, 1, 1);
  actor->GetProperty()->SetOpacity(opacity);
  return actor;
}

Frame Draw(const Scene& setup)
{
  vtkNew<vtkRenderer> renderer;
  renderer->SetBackground(0, 0, 0);
  renderer->SetAmbient(0, 0, 0);
  renderer->AutomaticLightCreationOff();
  vtkNew<vtkPlaneSource> plane;
  plane->SetOrigin(-4, -4, 0);
  plane->SetPoint1(4, -4, 0);
  plane->SetPoint2(-4, 4, 0);
  renderer->AddActor(Actor(plane, setup.ReceiverOpacity, setup.Constant));
  vtkNew<vtkSphereSource> sphere;
  sphere->SetCenter(setup.SphereCentre.data());
  sphere->SetRadius(setup.SphereRadius);
  sphere->SetThetaResolution(96);
  sphere->SetPhiResolution(48);
  vtkNew<vtkPlaneSource> edge;
  edge->SetOrigin(-4, -4, setup.EdgeHeight);
  edge->SetPoint1(0, -4, setup.EdgeHeight);
  edge->SetPoint2(-4, 4, setup.EdgeHeight);
  vtkSmartPointer<vtkActor> ball = Actor(sphere, 1.0, setup.Constant);
  if (setup.Sphere)
  {
    renderer->AddActor(ball);
  }
  else
  {
    renderer->AddActor(Actor(edge, 1.0, setup.Constant));
  }
  vtkNew<vtkLight> light;
  light->SetLightTypeToSceneLight();
  light->SetPosition(setup.LightPosition.data());
  light->SetIntensity(1.0);
  if (setup.Light == Kind::Directional)
  {
    light->SetFocalPoint(0, 0, 0);
    light->PositionalOff();
  }
  else
  {
    light->PositionalOn();
    light->SetAttenuationValues(1, 0, 0);
    light->SetFocalPoint(setup.LightPosition[0], setup.LightPosition[1], 0); // straight down
    light->SetConeAngle(setup.Light == Kind::Spot ? 70.0 : 180.0);
    light->SetExponent(0);
  }
  renderer->AddLight(light);

  vtkNew<vtkRenderStepsPass> steps;
  vtkNew<vtkShadeKitShadowMapPass> shadows;
  shadows->SetDelegatePass(steps);
  vtkShadeKitShadowMapPass::Settings settings;
  settings.MapSize = setup.MapSize;
  settings.Filter = setup.Filter;
  settings.LightSize = setup.LightSize;
  if (setup.Shadows)
  {
    shadows->CastShadows(light, settings);
  }
  renderer->SetPass(shadows);

  vtkCamera* camera = renderer->GetActiveCamera();
  camera->SetPosition(0, 0, 10);
  camera->SetFocalPoint(0, 0, 0);
  camera->SetViewUp(0, 1, 0);
  camera->ParallelProjectionOn();
  camera->SetParallelScale(setup.HalfHeight);
  camera->SetClippingRange(1, 20);
  vtkNew<vtkShadeKitEGLRenderWindow> window;
  window->SetSize(setup.Width, setup.Height);
  window->SetMultiSamples(0);
  window->AddRenderer(renderer);
  window->Render();
  if (setup.MoveAfterFirstFrame != Vec{ { 0.0, 0.0, 0.0 } })
  {
    ball->SetPosition(setup.MoveAfterFirstFrame[0], setup.MoveAfterFirstFrame[1], setup.MoveAfterFirstFrame[2]);
    window->Render();
  }
  vtkNew<vtkFloatArray> pixels;
  pixels->SetNumberOfComponents(4);
  window->GetRGBAPixelData(0, 0, setup.Width - 1, setup.Height - 1, 1, pixels);
  Frame f;
  f.Red.resize(static_cast<size_t>(setup.Width) * setup.Height);
  for (size_t i = 0; i < f.Red.size(); ++i)
  {
    f.Red[i] = pixels->GetValue(4 * static_cast<vtkIdType>(i));
  }
  f.Error = shadows->GetLastError();
  f.MapSize = shadows->GetLastMapSize(0);
  return f;
}

double PixelSize(const Scene& s)
{
  return 2.0 * s.HalfHeight / s.Height;
}

// The plane's point under pixel (i, j).
Vec World(const Scene& s, int i, int j)
{
  const double p = PixelSize(s);
  return { { (i + 0.5 - 0.5 * s.Width) * p, (j + 0.5 - 0.5 * s.Height) * p, 0.0 } };
}

// Whether the ray from p towards the light meets the sphere: the exact umbra of a point source.
bool InUmbra(const Scene& s, const Vec& p)
{
  return vtkShadeKitShadowReference::InSphereUmbra(p.data(), s.LightPosition.data(), s.Light == Kind::Directional,
                                                   s.SphereCentre.data(), s.SphereRadius);
}

// Whether the camera sees the plane at p (within it, and not the sphere in front of it).
bool PlaneVisible(const Scene& s, const Vec& p)
{
  if (std::abs(p[0]) > 3.9 || std::abs(p[1]) > 3.9)
  {
    return false;
  }
  const double dx = p[0] - s.SphereCentre[0], dy = p[1] - s.SphereCentre[1];
  return std::sqrt(dx * dx + dy * dy) > s.SphereRadius + 2 * PixelSize(s);
}

struct Boundary
{
  long long Wrong = 0;     // pixels classified otherwise than the exact umbra
  long long Umbra = 0;     // pixels in the exact umbra
  double Displacement = 0; // the mean distance between the two boundaries, in the world
};

Boundary Compare(const Scene& s, const Frame& f, double lit)
{
  Boundary r;
  long long edge = 0;
  for (int j = 0; j < s.Height; ++j)
  {
    for (int i = 0; i < s.Width; ++i)
    {
      const Vec p = World(s, i, j);
      if (!PlaneVisible(s, p))
      {
        continue;
      }
      const bool exact = InUmbra(s, p);
      r.Umbra += exact ? 1 : 0;
      const bool measured = f.Red[static_cast<size_t>(j) * s.Width + i] < 0.5 * lit;
      r.Wrong += exact != measured ? 1 : 0;
      if (i + 1 < s.Width && exact != InUmbra(s, World(s, i + 1, j)))
      {
        ++edge;
      }
      if (j + 1 < s.Height && exact != InUmbra(s, World(s, i, j + 1)))
      {
        ++edge;
      }
    }
  }
  // The boundary's length: its crossings of pixel edges, times pi/4 for a curve's mean slope.
  const double length = std::max<double>(edge, 1) * PixelSize(s) * M_PI / 4.0;
  r.Displacement = r.Wrong * PixelSize(s) * PixelSize(s) / length;
  return r;
}

// The brightness of the lit plane at p: Lambert's cosine (the lights' intensity is 1).
double Lit(const Scene& s, const Vec& p)
{
  Vec l = s.LightPosition;
  if (s.Light != Kind::Directional)
  {
    l = { { s.LightPosition[0] - p[0], s.LightPosition[1] - p[1], s.LightPosition[2] - p[2] } };
  }
  return l[2] / std::sqrt(l[0] * l[0] + l[1] * l[1] + l[2] * l[2]);
}

// A texel of the map, in the world, at the plane, for the boundary's tolerance: the map covers
// the props' bounds (directional) or the cone or face at the plane's distance.
double TexelAtPlane(const Scene& s)
{
  if (s.Light == Kind::Directional)
  {
    return 2.0 * std::sqrt(4.0 * 4.0 * 2 + 1.5 * 1.5) / s.MapSize;
  }
  const double half = s.Light == Kind::Spot ? std::tan((70.0 * 1.02 + 0.5) * M_PI / 180.0) : 1.0;
  return 2.0 * s.LightPosition[2] * half / s.MapSize;
}
} // namespace

struct UmbraCase
{
  const char* Name;
  Kind Light;
  int Width, Height;
  double Opacity;
};

class Umbra : public ::testing::TestWithParam<UmbraCase>
{
};

TEST_P(Umbra, TheBoundaryIsWithinATexelOfTheExactShadow)
{
  const UmbraCase& c = GetParam();
  Scene s;
  s.Light = c.Light;
  s.Width = c.Width;
  s.Height = c.Height;
  s.ReceiverOpacity = c.Opacity;
  if (c.Light != Kind::Directional)
  {
    s.LightPosition = { { -1.0, 0.0, 3.0 } };
  }
  const Frame f = Draw(s);
  ASSERT_EQ(f.Error, "");
  // The threshold: half the plane's lit brightness at the shadow (the receiver's opacity scales it).
  const double lit = c.Opacity * Lit(s, { { 1.0, 0.0, 0.0 } });
  const Boundary b = Compare(s, f, lit);
  ASSERT_GT(b.Umbra, 500) << "the shadow must be in view";
  const double tolerance = TexelAtPlane(s) * 2.0 + PixelSize(s);
  EXPECT_LT(b.Displacement, tolerance) << c.Name << ": " << b.Wrong << " of " << b.Umbra << " umbra pixels wrong";
  std::printf("%s: boundary displaced by %.4f (texel %.4f, pixel %.4f), %lld pixels wrong\n", c.Name, b.Displacement,
              TexelAtPlane(s), PixelSize(s), b.Wrong);
}

INSTANTIATE_TEST_SUITE_P(Lights, Umbra,
                         ::testing::Values(UmbraCase{ "directional", Kind::Directional, 240, 240, 1.0 },
                                           UmbraCase{ "directional, 3:1 window", Kind::Directional, 720, 240, 1.0 },
                                           UmbraCase{ "directional, 1:3 window", Kind::Directional, 240, 720, 1.0 },
                                           UmbraCase{ "spot", Kind::Spot, 240, 240, 1.0 },
                                           UmbraCase{ "point (cube faces)", Kind::Point, 240, 240, 1.0 },
                                           UmbraCase{ "point, 3:1 window", Kind::Point, 720, 240, 1.0 },
                                           UmbraCase{ "directional, translucent receiver", Kind::Directional, 240, 240,
                                                      0.5 }),
                         [](const ::testing::TestParamInfo<UmbraCase>& param)
                         {
                           std::string name;
                           for (const char* c = param.param.Name; *c; ++c)
                           {
                             name += std::isalnum(static_cast<unsigned char>(*c)) ? *c : '_';
                           }
                           return name;
                         });

TEST(Shadows, NoneWithoutACasterNorUnderConstantShading)
{
  Scene s;
  s.Shadows = false;
  const Frame off = Draw(s);
  const Boundary none = Compare(s, off, Lit(s, { { 1.0, 0.0, 0.0 } }));
  EXPECT_EQ(none.Wrong, none.Umbra); // every umbra pixel lit
  s.Shadows = true;
  s.Constant = true;
  const Frame constant = Draw(s);
  // Constant shading is the material's colour everywhere: no lighting, so no shadow.
  for (int j = 0; j < s.Height; ++j)
  {
    for (int i = 0; i < s.Width; ++i)
    {
      if (PlaneVisible(s, World(s, i, j)))
      {
        ASSERT_NEAR(constant.Red[static_cast<size_t>(j) * s.Width + i], 1.0, 1e-3) << i << ", " << j;
      }
    }
  }
}

// Where along x the plane's brightness (normalised by the lit level) first exceeds each level,
// along the middle row: the penumbra runs from the 1% to the 99% point.
double Crossing(const Scene& s, const Frame& f, double level)
{
  const int j = s.Height / 2;
  for (int i = 0; i < s.Width; ++i)
  {
    const Vec p = World(s, i, j);
    if (p[0] > 0.05 && f.Red[static_cast<size_t>(j) * s.Width + i] >= level * Lit(s, p))
    {
      return p[0];
    }
  }
  return 1e9;
}

TEST(Shadows, ThePenumbraOfADiscLightIsItsSimilarTriangles)
{
  // A spot light of diameter D straight down from height H at x = -2, the edge of an occluder at
  // height h at x = 0: the penumbra on the plane spans 2 +- ... by similar triangles,
  // width D h / (H - h), centred on the edge's hard shadow at x = 2 h / (H - h).
  const double H = 4.0, D = 0.4;
  for (double h : { 2.0, 1.0 })
  {
    Scene s;
    s.Light = Kind::Spot;
    s.LightPosition = { { -2.0, 0.0, H } };
    s.Sphere = false;
    s.EdgeHeight = h;
    s.Width = 480;
    s.Height = 160;
    s.HalfHeight = 0.9;
    s.MapSize = 2048;
    s.LightSize = D;
    s.Filter = 0.0;
    const double centre = 2.0 * h / (H - h);
    const double width = vtkShadeKitShadowReference::PenumbraWidth(0.5 * D, H, h);
    const Frame soft = Draw(s);
    ASSERT_EQ(soft.Error, "");
    const double from = Crossing(s, soft, 0.01), to = Crossing(s, soft, 0.99), half = Crossing(s, soft, 0.5);
    std::printf("h %.1f: penumbra %.4f to %.4f (exact %.4f to %.4f), half-lit at %.4f (exact %.4f)\n", h, from, to,
                centre - 0.5 * width, centre + 0.5 * width, half, centre);
    const double slack = 2 * TexelAtPlane(s) + 2 * PixelSize(s);
    EXPECT_NEAR(half, centre, slack);
    EXPECT_NEAR(to - from, width, 0.2 * width + slack);
    // The same light as a point: a hard edge.
    s.LightSize = 0.0;
    const Frame hard = Draw(s);
    EXPECT_LT(Crossing(s, hard, 0.99) - Crossing(s, hard, 0.01), 0.25 * width);
  }
}

TEST(Shadows, AMapSizeTheDriverCannotHoldIsRefused)
{
  Scene s;
  s.MapSize = -1; // (0 is the automatic size)
  Frame f = Draw(s);
  EXPECT_NE(f.Error.find("a shadow map of -1 texels"), std::string::npos) << f.Error;
  s.MapSize = 1 << 20;
  f = Draw(s);
  EXPECT_NE(f.Error.find("larger than the OpenGL driver allows"), std::string::npos) << f.Error;
}

TEST(Shadows, MapsFollowAPropThatMoves)
{
  // The maps are kept between frames while nothing changes: a moved caster must bake them again.
  Scene s;
  s.MoveAfterFirstFrame = { { 0.4, -0.3, 0.2 } };
  const Frame f = Draw(s);
  s.SphereCentre = { { 0.4, -0.3, 1.2 } };
  const Boundary b = Compare(s, f, Lit(s, { { 1.0, 0.0, 0.0 } }));
  ASSERT_GT(b.Umbra, 500);
  EXPECT_LT(b.Displacement, TexelAtPlane(s) * 2.0 + PixelSize(s)) << b.Wrong << " pixels wrong";
}

TEST(Shadows, AnAutomaticMapHasTexelsNoWiderThanAPixel)
{
  // 240 pixels over 5 units: 0.0208 each; the directional box spans the bounds' 11.4-unit
  // diagonal at most, so 1024 texels (0.011) and not 512 (0.022).
  Scene s;
  s.MapSize = 0;
  const Frame f = Draw(s);
  ASSERT_EQ(f.Error, "");
  EXPECT_EQ(f.MapSize, 1024);
  const Boundary b = Compare(s, f, Lit(s, { { 1.0, 0.0, 0.0 } }));
  EXPECT_LT(b.Displacement, PixelSize(s));
  // A window four times as wide and high: four times the texels.
  s.Width = s.Height = 960;
  EXPECT_EQ(Draw(s).MapSize, 4096);
}
