// The CPU renderers against closed forms: furnaces, Fresnel, Snell's law, Beer's law, shadows;
// and their contract: determinism, abort, limits, hostile scenes.
#include "RayTracingTestScenes.h"
#include "vtkShadeKitLightingFormulas.h"
#include "vtkShadeKitRayTracer.h"
#include "vtkShadeKitShadowReference.h"
#include "vtkShadeKitSurfaceResponse.h"

#include <gtest/gtest.h>

#include <atomic>
#include <cmath>

using namespace RayTracingTestScenes;
using Method = vtkShadeKitRayTracer::Method;

namespace
{
vtkShadeKitRayTracer::Settings With(Method method, int spp, int depth = 8, std::uint64_t seed = 1)
{
  vtkShadeKitRayTracer::Settings s;
  s.Integrator = method;
  s.SamplesPerPixel = spp;
  s.MaxDepth = depth;
  s.Seed = seed;
  return s;
}

std::vector<float> Render(const vtkShadeKitRayScene& scene, const vtkShadeKitRayTracer::Settings& settings)
{
  vtkShadeKitRayTracer tracer;
  std::vector<float> rgba;
  EXPECT_TRUE(tracer.Render(scene, settings, rgba)) << tracer.GetError();
  return rgba;
}

// The mean of channel c over the pixels whose centre ray meets the sphere of `radius` about the
// origin (all of them for radius 0), and the worst departure from `expected` among them.
double MeanOverCovered(const vtkShadeKitRayScene& scene, const std::vector<float>& rgba, int c, double radius,
                       double& worst, double expected)
{
  const vec3 eye = scene.View.Position;
  const vec3 forward = normalize(scene.View.FocalPoint - eye);
  const vec3 right = normalize(cross(forward, scene.View.ViewUp));
  const vec3 up = cross(right, forward);
  const double t = std::tan(0.5 * scene.View.ViewAngle * Pi / 180.0);
  double sum = 0.0;
  int n = 0;
  worst = 0.0;
  for (int y = 0; y < scene.Height; ++y)
  {
    for (int x = 0; x < scene.Width; ++x)
    {
      const vec3 d = normalize(forward + right * ((2.0 * (x + 0.5) / scene.Width - 1.0) * t) +
                               up * ((2.0 * (y + 0.5) / scene.Height - 1.0) * t));
      const double b = dot(eye, d);
      if (radius > 0.0 && b * b - (dot(eye, eye) - radius * radius) < 0.0)
      {
        continue;
      }
      const double v = rgba[4 * (y * scene.Width + x) + c];
      sum += v;
      worst = std::max(worst, std::fabs(v - expected));
      ++n;
    }
  }
  return n ? sum / n : -1.0;
}
} // namespace

// The white furnace: a Lambertian sphere of albedo rho under a uniform sky of radiance 1 reflects
// exactly rho (it sees only the sky: convex). The path tracer's cosine sampling makes every
// sample exact, so the image is rho to rounding at any sample count. (Flat facets: with
// interpolated normals some of a lobe falls below the true surface and is lost, as it should.)
TEST(PathTracer, FurnaceSphereReflectsItsAlbedo)
{
  for (double rho : { 1.0, 0.5 })
  {
    vtkShadeKitRayScene scene;
    vtkShadeKitMaterial m = Black();
    m.Diffuse = vec3(rho);
    scene.Meshes.push_back(Sphere(vec3(0.0), 1.0, 24, m));
    scene.Meshes.back().Surface = vtkShadeKitRayScene::Shading::Flat;
    scene.Background = vec3(1.0);
    scene.Width = scene.Height = 32;
    Look(scene, vec3(0, 0, 6), vec3(0.0));
    double worst = 0.0;
    // Within 0.85 of the radius: pixels the tessellated sphere covers whole (a pixel is 0.1 wide there).
    const double mean = MeanOverCovered(scene, Render(scene, With(Method::PathTracing, 4, 16)), 1, 0.85, worst, rho);
    EXPECT_NEAR(mean, rho, 1e-6) << "albedo " << rho;
    EXPECT_LT(worst, 1e-5);
  }
}

// Inside a closed box of albedo rho whose walls all emit Le, every wall's radiance is
// Le / (1 - rho) (the Neumann series of the rendering equation with F summing to 1).
TEST(PathTracer, FurnaceClosedBoxReturnsItsEmissionOverOneMinusAlbedo)
{
  vtkShadeKitRayScene scene;
  vtkShadeKitMaterial m = Black();
  m.Diffuse = vec3(0.5);
  m.Emission = vec3(0.25);
  for (auto& wall : Box(vec3(-1.0), vec3(1.0), m, true))
  {
    scene.Meshes.push_back(std::move(wall));
  }
  scene.Width = scene.Height = 16;
  Look(scene, vec3(0, 0, 0.9), vec3(0, 0, 0), 90.0);
  const auto rgba = Render(scene, With(Method::PathTracing, 64, 64));
  double sum = 0.0;
  for (size_t i = 0; i < rgba.size(); i += 4)
  {
    sum += rgba[i];
  }
  const double mean = sum / (rgba.size() / 4);
  EXPECT_NEAR(mean, 0.25 / (1.0 - 0.5), 0.01);
}

// A dielectric neither makes nor loses light: a glass slab in a uniform sky is exactly as bright
// as the sky, by Whitted (both branches followed) and by the path tracer (one chosen by Fresnel;
// Russian roulette makes it exact only on average: 1024 paths a pixel put it within 0.2%).
TEST(RayTracers, GlassInAUniformSkyConservesEnergy)
{
  vtkShadeKitRayScene scene;
  for (auto& face : Box(vec3(-1.0, -1.0, -0.2), vec3(1.0, 1.0, 0.2), Black(), false))
  {
    face.Transmission = vec3(1.0);
    face.Front.IndexOfRefraction = 1.5;
    scene.Meshes.push_back(std::move(face));
  }
  scene.Background = vec3(1.0);
  scene.Width = scene.Height = 16;
  Look(scene, vec3(0.5, 0.3, 4.0), vec3(0.0), 20.0);
  double worst = 0.0;
  EXPECT_NEAR(MeanOverCovered(scene, Render(scene, With(Method::Whitted, 1, 24)), 0, 0.0, worst, 1.0), 1.0, 1e-4);
  EXPECT_LT(worst, 1e-3);
  EXPECT_NEAR(MeanOverCovered(scene, Render(scene, With(Method::PathTracing, 64, 64)), 0, 0.0, worst, 1.0), 1.0, 2e-3);
}

// A glass half-space seen at angle theta: the mirror ray sees the sky (1), the refracted one a
// black floor, so each pixel is the exact unpolarised Fresnel reflectance at its angle.
TEST(WhittedTracer, ReflectanceOfGlassIsTheExactFresnel)
{
  for (double degrees : { 0.0, 30.0, 56.3, 75.0, 85.0 })
  {
    vtkShadeKitRayScene scene;
    auto glass = Floor(0.0, 1e3, Black());
    glass.Transmission = vec3(1.0);
    glass.Front.IndexOfRefraction = 1.5;
    scene.Meshes.push_back(glass);
    scene.Meshes.push_back(Floor(-1.0, 1e3, Black())); // what the refracted ray meets: nothing lit
    scene.Background = vec3(1.0);
    scene.Width = scene.Height = 1;
    const double t = degrees * Pi / 180.0;
    Look(scene, vec3(0.0, -10.0 * std::sin(t), 10.0 * std::cos(t)), vec3(0.0), 1.0);
    const auto rgba = Render(scene, With(Method::Whitted, 1, 2));
    EXPECT_NEAR(rgba[0], vtkShadeKitGLSL::sk_fresnel_exact(std::cos(t), 1.5), 2e-6) << degrees << " degrees";
  }
}

// Inside glass beyond the critical angle (41.8 degrees for n = 1.5) nothing leaves: total
// internal reflection. A ray entering a prism's face at normal incidence meets its hypotenuse at 45
// degrees and is turned by 90 degrees; the two ways out (back out through the hypotenuse, or on
// through a second 45-degree wall) differ: the test sees the emitter placed where TIR sends it.
TEST(WhittedTracer, TotalInternalReflectionSendsEverythingBack)
{
  vtkShadeKitRayScene scene;
  // A slab lying in z in [-1, 0], seen from below... simpler: a ray inside glass at 60 degrees.
  auto top = Floor(0.0, 1e3, Black());
  top.Transmission = vec3(1.0);
  top.Front.IndexOfRefraction = 1.5;
  scene.Meshes.push_back(top);
  scene.Background = vec3(1.0);
  scene.Width = scene.Height = 1;
  // The camera under the surface, inside the glass, looking up at 60 degrees from the normal: its
  // ray leaves the medium (eta = 1/1.5) past the critical angle, so F = 1 and only the mirror ray
  // goes on, down into the glass, where it meets nothing but the sky's radiance below. Make the
  // lower sky black with a floor and check the pixel is black, then at 30 degrees (below the
  // critical angle) that some sky comes through.
  scene.Meshes.push_back(Floor(-50.0, 1e4, Black()));
  for (double degrees : { 60.0, 30.0 })
  {
    const double t = degrees * Pi / 180.0;
    Look(scene, vec3(0.0, -std::sin(t), -std::cos(t)), vec3(0.0), 1.0);
    const auto rgba = Render(scene, With(Method::Whitted, 1, 3));
    const double expected = 1.0 - vtkShadeKitGLSL::sk_fresnel_exact(std::cos(t), 1.0 / 1.5);
    EXPECT_NEAR(rgba[0], expected, 2e-6) << degrees << " degrees";
  }
  EXPECT_EQ(vtkShadeKitGLSL::sk_fresnel_exact(std::cos(60.0 * Pi / 180.0), 1.0 / 1.5), 1.0);
}

// Snell's law and Beer's law through a slab of thickness d tilted by theta: a ray is displaced
// sideways by d sin(theta - theta_t) / cos(theta_t) and dimmed by exp(-sigma d / cos(theta_t)).
// The floor behind it is unlit with a colour equal to its x coordinate, so the pixel reads where
// the ray landed. (Rays leave a surface lifted by a millionth of the scene's size, which shortens
// the path inside by as much: the slab is kept 10 units wide so that this stays below 1e-5.)
TEST(WhittedTracer, SlabDisplacesAndAbsorbsAsSnellAndBeerSay)
{
  const double d = 0.5, n = 1.5, sigma = 0.8;
  vtkShadeKitRayScene scene;
  for (auto& face : Box(vec3(-5.0, -5.0, -d), vec3(5.0, 5.0, 0.0), Black(), false))
  {
    face.Transmission = vec3(1.0);
    face.Absorption = vec3(sigma);
    face.Front.IndexOfRefraction = n;
    scene.Meshes.push_back(std::move(face));
  }
  // A floor at z = -2 whose colour is x + 10 (unlit, interpolated linearly: exact).
  vtkShadeKitMaterial unlit = Black();
  auto floor = Floor(-2.0, 5.0, unlit);
  floor.Surface = vtkShadeKitRayScene::Shading::Unlit;
  for (int i = 0; i < 4; ++i)
  {
    const double x = floor.Points[3 * i] + 10.0;
    floor.Colours.insert(floor.Colours.end(), { x, 0.0, 0.0, 1.0 });
  }
  scene.Meshes.push_back(floor);
  scene.Width = scene.Height = 1;
  for (double degrees : { 0.0, 20.0, 40.0 })
  {
    const double t = degrees * Pi / 180.0;
    // Looking down along (sin t, 0, -cos t) at the point (0, 0, 0) of the slab's top.
    const vec3 dir(std::sin(t), 0.0, -std::cos(t));
    Look(scene, dir * -5.0, vec3(0.0), 1e-3);
    const auto rgba = Render(scene, With(Method::Whitted, 1, 3));
    const double tt = std::asin(std::sin(t) / n);
    // Through the slab the ray moves d tan(tt) along x, then from z = -d to -2 along the original direction.
    const double x = d * std::tan(tt) + (2.0 - d) * std::tan(t);
    const double T1 = 1.0 - vtkShadeKitGLSL::sk_fresnel_exact(std::cos(t), n);
    const double T2 = 1.0 - vtkShadeKitGLSL::sk_fresnel_exact(std::cos(tt), 1.0 / n);
    const double expected = (x + 10.0) * T1 * T2 * std::exp(-sigma * d / std::cos(tt));
    EXPECT_NEAR(rgba[0], expected, 1e-4 * expected) << degrees << " degrees";
  }
}

// A point light's shadow of a sphere on a plane: every pixel whose floor point the exact test
// puts in the umbra is dark, every other lit (the boundary's pixels aside).
TEST(WhittedTracer, PointLightShadowOfASphereMatchesGeometry)
{
  vtkShadeKitRayScene scene;
  vtkShadeKitMaterial white = Black();
  white.Diffuse = vec3(1.0);
  scene.Meshes.push_back(Floor(0.0, 4.0, white));
  scene.Meshes.push_back(Sphere(vec3(0.3, 0.0, 1.0), 0.5, 96, Black()));
  vtkShadeKitLight light;
  light.Kind = vtkShadeKitLight::Type::Point;
  light.Position = vec3(-0.5, 0.4, 3.0);
  scene.Lights.push_back(light);
  scene.LightCastsShadows.push_back(true);
  scene.Model.GlobalAmbient = vec3(0.0);
  scene.Width = scene.Height = 128;
  scene.View.Parallel = true;
  scene.View.ParallelScale = 2.0;
  scene.View.Position = vec3(0.0, 0.0, 10.0);
  scene.View.FocalPoint = vec3(0.0);
  const auto rgba = Render(scene, With(Method::Whitted, 1, 1));
  const double centre[3] = { 0.3, 0.0, 1.0 };
  const double lightAt[3] = { -0.5, 0.4, 3.0 };
  int checked = 0, wrong = 0;
  const double pixel = 4.0 / 128;
  for (int y = 0; y < 128; ++y)
  {
    for (int x = 0; x < 128; ++x)
    {
      const double px = -2.0 + (x + 0.5) * pixel, py = -2.0 + (y + 0.5) * pixel;
      if (std::hypot(px - 0.3, py) < 0.55)
      {
        continue; // the sphere itself, seen from above
      }
      // Away from the boundary by more than a pixel both ways.
      int in = 0;
      for (int k = 0; k < 4; ++k)
      {
        const double p[3] = { px +
                                (k == 0     ? pixel
                                   : k == 1 ? -pixel
                                            : 0.0),
                              py +
                                (k == 2     ? pixel
                                   : k == 3 ? -pixel
                                            : 0.0),
                              0.0 };
        in += vtkShadeKitShadowReference::InSphereUmbra(p, lightAt, false, centre, 0.5) ? 1 : 0;
      }
      if (in != 0 && in != 4)
      {
        continue;
      }
      ++checked;
      const bool dark = rgba[4 * (y * 128 + x)] == 0.0f;
      wrong += dark != (in == 4) ? 1 : 0;
    }
  }
  EXPECT_GT(checked, 10000);
  EXPECT_EQ(wrong, 0);
}

// Path tracing is a Monte Carlo estimate: its error against a converged image falls as
// 1 / sqrt(N): each 4x the samples halves it.
TEST(PathTracer, NoiseFallsAsOneOverTheSquareRootOfTheSamples)
{
  vtkShadeKitRayScene scene;
  vtkShadeKitMaterial white = Black();
  white.Diffuse = vec3(0.8);
  scene.Meshes.push_back(Floor(0.0, 3.0, white));
  scene.Meshes.push_back(Sphere(vec3(0.0, 0.0, 0.6), 0.5, 32, white));
  vtkShadeKitRayScene::AreaLight light;
  light.Kind = vtkShadeKitRayScene::AreaLight::Shape::Disc;
  light.Centre = vec3(0.5, 0.0, 2.5);
  light.Normal = vec3(0.0, 0.0, -1.0);
  light.Radius = 0.5;
  light.Radiance = vec3(4.0);
  scene.AreaLights.push_back(light);
  scene.Width = scene.Height = 24;
  Look(scene, vec3(0.0, -4.0, 3.0), vec3(0.0, 0.0, 0.4), 40.0);
  const auto reference = Render(scene, With(Method::PathTracing, 4096, 4, 99));
  double previous = 0.0;
  for (int n : { 4, 16, 64 })
  {
    const auto image = Render(scene, With(Method::PathTracing, n, 4, 7));
    double sum = 0.0;
    for (size_t i = 0; i < image.size(); i += 4)
    {
      const double e = image[i] - reference[i];
      sum += e * e;
    }
    const double rmse = std::sqrt(sum / (image.size() / 4));
    if (previous > 0.0)
    {
      EXPECT_GT(previous / rmse, 1.6) << n << " samples";
      EXPECT_LT(previous / rmse, 2.5) << n << " samples";
    }
    previous = rmse;
  }
}

TEST(RayTracers, AreDeterministicForASeedWhateverTheThreads)
{
  vtkShadeKitRayScene scene;
  vtkShadeKitMaterial white = Black();
  white.Diffuse = vec3(0.8);
  scene.Meshes.push_back(Floor(0.0, 3.0, white));
  scene.Meshes.push_back(Sphere(vec3(0.0, 0.0, 0.6), 0.5, 16, white));
  vtkShadeKitRayScene::AreaLight light;
  light.Centre = vec3(0.0, 0.0, 2.0);
  light.Radiance = vec3(2.0);
  scene.AreaLights.push_back(light);
  scene.Width = scene.Height = 40;
  Look(scene, vec3(0.0, -4.0, 3.0), vec3(0.0, 0.0, 0.4), 40.0);
  for (Method method : { Method::Whitted, Method::PathTracing })
  {
    auto one = With(method, 4, 6, 5);
    one.Threads = 1;
    auto two = one;
    two.Threads = 2;
    auto other = one;
    other.Seed = 6;
    EXPECT_EQ(Render(scene, one), Render(scene, two));
    EXPECT_NE(Render(scene, one), Render(scene, other));
  }
}

TEST(RayTracers, AnAbortLeavesNoImage)
{
  vtkShadeKitRayScene scene;
  scene.Meshes.push_back(Sphere(vec3(0.0), 1.0, 16, Black()));
  scene.Width = scene.Height = 256;
  Look(scene, vec3(0, 0, 5), vec3(0.0));
  std::atomic<bool> abort{ false };
  auto settings = With(Method::PathTracing, 64, 8);
  settings.Abort = &abort;
  settings.Progress = [&](double) { abort = true; };
  vtkShadeKitRayTracer tracer;
  std::vector<float> rgba{ 1.0f };
  EXPECT_FALSE(tracer.Render(scene, settings, rgba));
  EXPECT_EQ(tracer.GetError(), "aborted");
  EXPECT_EQ(rgba.size(), 1u); // untouched
}

TEST(RayTracers, RefuseAbsurdSettings)
{
  vtkShadeKitRayScene scene;
  scene.Meshes.push_back(Sphere(vec3(0.0), 1.0, 8, Black()));
  vtkShadeKitRayTracer tracer;
  std::vector<float> rgba;
  EXPECT_FALSE(tracer.Render(scene, With(Method::Whitted, 0), rgba));
  EXPECT_NE(tracer.GetError().find("samples per pixel must be from 1 to 65536, not 0"), std::string::npos);
  EXPECT_FALSE(tracer.Render(scene, With(Method::Whitted, 1 << 20), rgba));
  EXPECT_FALSE(tracer.Render(scene, With(Method::Whitted, 1, 0), rgba));
  EXPECT_NE(tracer.GetError().find("maximum depth must be from 1 to 64, not 0"), std::string::npos);
  EXPECT_FALSE(tracer.Render(scene, With(Method::PathTracing, 1, 1000), rgba));
  scene.Width = 0;
  EXPECT_FALSE(tracer.Render(scene, With(Method::Whitted, 1), rgba));
  EXPECT_NE(tracer.GetError().find("each side must be from 1 to"), std::string::npos);
  scene.Width = 8;
  scene.View.FocalPoint = scene.View.Position;
  EXPECT_FALSE(tracer.Render(scene, With(Method::Whitted, 1), rgba));
  EXPECT_NE(tracer.GetError().find("camera"), std::string::npos);
  EXPECT_TRUE(rgba.empty());
  scene = vtkShadeKitRayScene();
  vtkShadeKitRayScene::AreaLight flat;
  flat.U = vec3(0.0);
  scene.AreaLights.push_back(flat);
  EXPECT_FALSE(tracer.Render(scene, With(Method::Whitted, 1), rgba));
  EXPECT_NE(tracer.GetError().find("area light 0 has no area"), std::string::npos);
}

// No escape: a closed box of perfect mirrors with a light inside. The depth limit must end every
// path, and the image must be finite.
TEST(RayTracers, AClosedMirrorBoxEndsAtTheDepthLimit)
{
  vtkShadeKitRayScene scene;
  for (auto& wall : Box(vec3(-1.0), vec3(1.0), Black(), true))
  {
    wall.Reflectivity = vec3(1.0);
    scene.Meshes.push_back(std::move(wall));
  }
  vtkShadeKitRayScene::AreaLight bulb;
  bulb.Kind = vtkShadeKitRayScene::AreaLight::Shape::Sphere;
  bulb.Radius = 0.1;
  bulb.Centre = vec3(0.3, 0.2, 0.1);
  scene.AreaLights.push_back(bulb);
  scene.Width = scene.Height = 32;
  Look(scene, vec3(0, 0, 0.9), vec3(0, 0, 0), 90.0);
  for (Method method : { Method::Whitted, Method::PathTracing })
  {
    const auto rgba = Render(scene, With(method, 4, 64));
    for (float v : rgba)
    {
      ASSERT_TRUE(std::isfinite(v));
    }
  }
}

// A light inside a closed object lights nothing outside it, and nothing is NaN; degenerate
// triangles are left out without harm.
TEST(RayTracers, ALightInsideAnObjectAndDegenerateTrianglesAreHarmless)
{
  vtkShadeKitRayScene scene;
  vtkShadeKitMaterial white = Black();
  white.Diffuse = vec3(1.0);
  scene.Meshes.push_back(Floor(-2.0, 5.0, white));
  scene.Meshes.push_back(Sphere(vec3(0.0), 1.0, 16, white));
  auto sliver = Quad(vec3(0, 0, 3), vec3(1, 0, 3), vec3(2, 0, 3), vec3(3, 0, 3), white);
  scene.Meshes.push_back(sliver);
  vtkShadeKitLight point;
  point.Kind = vtkShadeKitLight::Type::Point;
  point.Position = vec3(0.0);
  scene.Lights.push_back(point);
  scene.LightCastsShadows.push_back(true);
  vtkShadeKitRayScene::AreaLight bulb;
  bulb.Kind = vtkShadeKitRayScene::AreaLight::Shape::Sphere;
  bulb.Radius = 0.2;
  scene.AreaLights.push_back(bulb);
  scene.Model.GlobalAmbient = vec3(0.0);
  scene.Width = scene.Height = 32;
  Look(scene, vec3(0, -6, 1), vec3(0, 0, -1.5), 60.0);
  for (Method method : { Method::Whitted, Method::PathTracing })
  {
    const auto rgba = Render(scene, With(method, 4, 8));
    // The floor below the sphere gets no light: both lights are shut in.
    double floorLight = 0.0;
    for (size_t i = 0; i < rgba.size(); i += 4)
    {
      ASSERT_TRUE(std::isfinite(rgba[i]));
      floorLight = std::max(floorLight, static_cast<double>(rgba[i]));
    }
    EXPECT_LT(floorLight, 1e-9) << (method == Method::Whitted ? "Whitted" : "path tracing");
  }
}

// A small square light of radiance L and area A at height h above a white Lambertian floor: the
// point below it receives E = L A / h^2 (to 1% for A = h^2 / 100) and reflects E / pi, by both
// renderers.
TEST(RayTracers, AnAreaLightGivesTheInverseSquareIrradiance)
{
  for (auto shape : { vtkShadeKitRayScene::AreaLight::Shape::Rectangle, vtkShadeKitRayScene::AreaLight::Shape::Disc,
                      vtkShadeKitRayScene::AreaLight::Shape::Sphere })
  {
    vtkShadeKitRayScene scene;
    vtkShadeKitMaterial white = Black();
    white.Diffuse = vec3(1.0);
    scene.Meshes.push_back(Floor(0.0, 10.0, white));
    vtkShadeKitRayScene::AreaLight light;
    light.Kind = shape;
    light.Centre = vec3(0.0, 0.0, 2.0);
    light.U = vec3(0.1, 0.0, 0.0);
    light.V = vec3(0.0, 0.1, 0.0);
    light.Radius = 0.1;
    light.Radiance = vec3(3.0);
    scene.AreaLights.push_back(light);
    scene.Width = scene.Height = 1;
    Look(scene, vec3(0.0, -1e-3, 1.0), vec3(0.0), 1e-3);
    // A sphere shows the receiver the disc pi r^2 (its projected area).
    const double A = shape == vtkShadeKitRayScene::AreaLight::Shape::Rectangle ? 0.04 : Pi * 0.01;
    const double h = 2.0; // the light's height (a sphere's centre's)
    const double expected = 3.0 * A / (h * h) / Pi;
    for (Method method : { Method::Whitted, Method::PathTracing })
    {
      const auto rgba = Render(scene, With(method, 256, 2));
      EXPECT_NEAR(rgba[0], expected, 0.01 * expected)
        << static_cast<int>(shape) << (method == Method::Whitted ? " Whitted" : " path");
    }
  }
}

// A penumbra against its closed form: a 1 x 1 square light at height 2, half hidden by an opaque
// half-plane (x < 0) at height 1. A floor point at x0 sees the part of the light with x > -x0, a
// rectangle, whose irradiance is Lambert's polygon formula E = (L / 2) |sum of the edges' angles
// times the floor normal's cosine with each edge's plane|: nothing at x0 <= -0.5 (the umbra),
// half of the whole below the edge, the whole light at x0 >= 0.5. Whitted's stratified samples
// and the path tracer must both follow it across the penumbra.
TEST(RayTracers, AnAreaLightsPenumbraIsLambertsFormulaOverItsVisiblePart)
{
  const double L = 2.0;
  auto irradiance = [L](double x0, bool hidden)
  {
    const double lo = hidden ? std::max(-x0, -0.5) : -0.5;
    if (lo >= 0.5)
    {
      return 0.0;
    }
    const vec3 p(x0, 0.0, 0.0);
    const vec3 corners[4] = { vec3(lo, -0.5, 2.0), vec3(0.5, -0.5, 2.0), vec3(0.5, 0.5, 2.0), vec3(lo, 0.5, 2.0) };
    double sum = 0.0;
    for (int k = 0; k < 4; ++k)
    {
      const vec3 a = normalize(corners[k] - p), b = normalize(corners[(k + 1) % 4] - p);
      const vec3 c = cross(a, b);
      sum += std::acos(std::clamp(dot(a, b), -1.0, 1.0)) * c.z / length(c);
    }
    return 0.5 * L * std::fabs(sum);
  };
  EXPECT_NEAR(irradiance(0.0, true), 0.5 * irradiance(0.0, false), 1e-12); // below the edge: half, by symmetry
  vtkShadeKitMaterial white = Black();
  white.Diffuse = vec3(1.0);
  for (double x0 : { -0.7, -0.3, -0.1, 0.0, 0.2, 0.4, 0.7 })
  {
    vtkShadeKitRayScene scene;
    scene.Meshes.push_back(Floor(0.0, 10.0, white));
    scene.Meshes.push_back(
      Quad(vec3(-10.0, -10.0, 1.0), vec3(0.0, -10.0, 1.0), vec3(0.0, 10.0, 1.0), vec3(-10.0, 10.0, 1.0), Black()));
    vtkShadeKitRayScene::AreaLight light;
    light.Kind = vtkShadeKitRayScene::AreaLight::Shape::Rectangle;
    light.Centre = vec3(0.0, 0.0, 2.0);
    light.U = vec3(0.5, 0.0, 0.0);
    light.V = vec3(0.0, 0.5, 0.0);
    light.Normal = vec3(0.0, 0.0, -1.0);
    light.Radiance = vec3(L);
    scene.AreaLights.push_back(light);
    scene.Model.GlobalAmbient = vec3(0.0);
    scene.Width = scene.Height = 1;
    Look(scene, vec3(x0, -1e-3, 0.5), vec3(x0, 0.0, 0.0), 1e-3); // under the half-plane
    const double expected = irradiance(x0, true) / Pi;
    const double unoccluded = irradiance(x0, false) / Pi;
    for (Method method : { Method::Whitted, Method::PathTracing })
    {
      auto settings = With(method, method == Method::Whitted ? 1 : 4096, 2);
      settings.AreaLightSamples = 1024; // Whitted: a 32 x 32 stratified grid
      const auto rgba = Render(scene, settings);
      EXPECT_NEAR(rgba[0], expected, 0.01 * unoccluded) << x0 << (method == Method::Whitted ? " Whitted" : " path");
    }
  }
}

// The lecture's transparency as a linear blend, in both tracers: a surface of opacity a over what
// lies behind shows a times its own colour plus (1 - a) times the rest. Three emitting layers
// facing the camera (red 0.3, green 0.5, blue opaque): (0.3, 0.7 x 0.5, 0.7 x 0.5 x 1). Whitted
// blends exactly; the path tracer lets each ray through with probability 1 - a, so it agrees to
// its noise.
TEST(RayTracers, OpacityBlendsLinearlyWithWhatIsBehind)
{
  vtkShadeKitRayScene scene;
  const vec3 colours[3] = { vec3(1.0, 0.0, 0.0), vec3(0.0, 1.0, 0.0), vec3(0.0, 0.0, 1.0) };
  const double opacities[3] = { 0.3, 0.5, 1.0 };
  for (int k = 0; k < 3; ++k)
  {
    vtkShadeKitMaterial m = Black();
    m.Emission = colours[k];
    m.Opacity = opacities[k];
    const double z = -1.0 * k;
    scene.Meshes.push_back(Quad(vec3(-1.0, -1.0, z), vec3(1.0, -1.0, z), vec3(1.0, 1.0, z), vec3(-1.0, 1.0, z), m));
  }
  scene.Model.GlobalAmbient = vec3(0.0);
  scene.Width = scene.Height = 1;
  Look(scene, vec3(0.0, 0.0, 3.0), vec3(0.0), 1e-3);
  const vec3 expected(0.3, 0.35, 0.35);
  const auto whitted = Render(scene, With(Method::Whitted, 1, 2));
  const auto path = Render(scene, With(Method::PathTracing, 4096, 2));
  for (int c = 0; c < 3; ++c)
  {
    EXPECT_NEAR(whitted[c], expected[c], 1e-6) << c;
    EXPECT_NEAR(path[c], expected[c], 0.03) << c; // 4 standard deviations of 4096 coin tosses
  }
}

namespace
{
// The directional albedo of `material` seen from direction V: the share of light from the whole
// hemisphere it sends towards V, (1 / pi) integral of the core's kernel, by the midpoint rule.
double Albedo(const vtkShadeKitMaterial& material, const vec3& V)
{
  const int nTheta = 512, nPhi = 512;
  const vec3 N(0.0, 0.0, 1.0);
  double sum = 0.0;
  for (int i = 0; i < nTheta; ++i)
  {
    const double theta = (i + 0.5) * (0.5 * Pi / nTheta);
    for (int j = 0; j < nPhi; ++j)
    {
      const double phi = (j + 0.5) * (2.0 * Pi / nPhi);
      const vec3 L(std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi), std::cos(theta));
      const vec3 k = vtkShadeKitSurfaceResponse::Kernel(material, false, N, L, V);
      sum += k.y * std::sin(theta);
    }
  }
  return sum * (0.5 * Pi / nTheta) * (2.0 * Pi / nPhi) / Pi;
}

vtkShadeKitMaterial Glossy(vtkShadeKitMaterial::Reflection model, double kd, double ks, double n)
{
  vtkShadeKitMaterial m = Black();
  m.Model = model;
  m.Diffuse = vec3(kd);
  m.Specular = vec3(ks);
  m.Shininess = n;
  return m;
}
} // namespace

// Energy: a surface reflects no more than it receives. Lambert reflects exactly its colour; a
// Cook-Torrance metal (Smith masking) at most 1 whatever its roughness; the lecture's Phong
// lobe, unnormalised, reflects at most 2 ks / (n + 1), so kd + ks <= 1 conserves from n = 1;
// Blinn's half-vector lobe is four times as wide and needs n >= 8. Where the models break it,
// they do so by design, and the path tracer reproduces it: Blinn at a low exponent, and the
// Cook-Torrance dielectric, whose diffuse term is weighted by 1 - F at each light's half vector
// rather than by the energy the lobe took (up to 14% too much at grazing views, measured here).
// The midpoint rule is good to 0.5% for the sharpest lobe (roughness 0.1).
TEST(ReflectionModels, ConserveEnergyWhereTheirParametersAllow)
{
  using R = vtkShadeKitMaterial::Reflection;
  const vec3 views[] = { vec3(0.0, 0.0, 1.0), normalize(vec3(1.0, 0.0, 1.0)), normalize(vec3(1.0, 0.0, 0.2)) };
  for (const vec3& V : views)
  {
    EXPECT_NEAR(Albedo(Glossy(R::Lambert, 0.7, 0.0, 0.0), V), 0.7, 1e-4);
    for (double n : { 1.0, 10.0, 100.0 })
    {
      EXPECT_LE(Albedo(Glossy(R::Phong, 0.0, 1.0, n), V), 2.0 / (n + 1.0) + 1e-3) << "Phong n = " << n;
      EXPECT_LE(Albedo(Glossy(R::Phong, 0.5, 0.5, n), V), 1.0 + 1e-3) << "Phong n = " << n;
    }
    for (double n : { 8.0, 40.0, 400.0 })
    {
      EXPECT_LE(Albedo(Glossy(R::Blinn, 0.5, 0.5, n), V), 1.0) << "Blinn n = " << n;
    }
    for (double roughness : { 0.1, 0.3, 0.6, 1.0 })
    {
      vtkShadeKitMaterial metal = Glossy(R::CookTorrance, 1.0, 1.0, 0.0);
      metal.Metallic = 1.0;
      metal.Roughness = roughness;
      const double a = Albedo(metal, V);
      EXPECT_LE(a, 1.005) << "metal, roughness " << roughness;
      EXPECT_GT(a, 0.3) << "metal, roughness " << roughness;
      vtkShadeKitMaterial plastic = Glossy(R::CookTorrance, 1.0, 1.0, 0.0);
      plastic.Roughness = roughness;
      EXPECT_LE(Albedo(plastic, V), V.z > 0.99 ? 1.005 : 1.15) << "dielectric, roughness " << roughness;
    }
  }
  // Blinn's lobe at a low exponent does break it, as the comment says.
  EXPECT_GT(Albedo(Glossy(R::Blinn, 0.5, 0.5, 1.0), normalize(vec3(1.0, 0.0, 0.2))), 1.0);
}

// The path tracer samples each model's lobe and divides by its density: on a convex object
// under a uniform sky its pixel is the directional albedo, whatever the sampling. Seen head-on,
// each model's sphere centre must match the quadrature above.
TEST(PathTracer, SamplesEveryReflectionModelWithoutBias)
{
  using R = vtkShadeKitMaterial::Reflection;
  vtkShadeKitMaterial ct = Glossy(R::CookTorrance, 0.3, 0.7, 0.0);
  ct.Roughness = 0.3;
  for (const vtkShadeKitMaterial& m : { Glossy(R::Phong, 0.4, 0.5, 30.0), Glossy(R::Blinn, 0.3, 0.6, 120.0), ct })
  {
    vtkShadeKitRayScene scene;
    scene.Meshes.push_back(Floor(0.0, 1.0, m)); // a facet: the hemisphere above it is all sky
    scene.Background = vec3(1.0);
    scene.Width = scene.Height = 4;
    Look(scene, vec3(0.0, 0.0, 3.0), vec3(0.0), 1.0);
    const auto rgba = Render(scene, With(Method::PathTracing, 4096, 2));
    double sum = 0.0;
    for (size_t i = 0; i < rgba.size(); i += 4)
    {
      sum += rgba[i + 1];
    }
    const double expected = Albedo(m, vec3(0.0, 0.0, 1.0));
    EXPECT_NEAR(sum / 16.0, expected, 0.01 * expected) << "model " << static_cast<int>(m.Model);
  }
}

// A glass sphere's image of the floor behind it: a parallel ray at height h is refracted in and
// out by Snell's law, and the floor (unlit, its colour x + 10) shows where it landed; the
// landing point is traced here in closed form, in the plane of the ray and the centre.
TEST(WhittedTracer, GlassSphereDeflectsAsSnellsLawSays)
{
  const double n = 1.5, floorZ = -3.0;
  vtkShadeKitRayScene scene;
  auto glass = Sphere(vec3(0.0), 1.0, 384, Black());
  glass.Transmission = vec3(1.0);
  glass.Front.IndexOfRefraction = n;
  scene.Meshes.push_back(glass);
  auto floor = Floor(floorZ, 8.0, Black());
  floor.Surface = vtkShadeKitRayScene::Shading::Unlit;
  for (int i = 0; i < 4; ++i)
  {
    floor.Colours.insert(floor.Colours.end(), { floor.Points[3 * i] + 10.0, 0.0, 0.0, 1.0 });
  }
  scene.Meshes.push_back(floor);
  // One row of 9 pixels whose centres are at h = 0.05, 0.15, ..., 0.85.
  scene.Width = 9;
  scene.Height = 1;
  scene.View.Parallel = true;
  scene.View.ParallelScale = 0.05;
  scene.View.Position = vec3(0.45, 0.0, 5.0);
  scene.View.FocalPoint = vec3(0.45, 0.0, 0.0);
  const auto rgba = Render(scene, With(Method::Whitted, 1, 3));
  for (int i = 0; i < 9; ++i)
  {
    const double h = 0.05 + 0.1 * i;
    // In the x-z plane: in at P1 = (h, sqrt(1 - h^2)), refracted, out at P2, refracted again.
    auto refract = [](const vec3& d, const vec3& N, double eta)
    {
      const double c = -dot(d, N);
      const double k = 1.0 - (1.0 - c * c) / (eta * eta);
      return normalize(d * (1.0 / eta) + N * (c / eta - std::sqrt(k)));
    };
    const vec3 p1(h, 0.0, std::sqrt(1.0 - h * h));
    const vec3 d1 = refract(vec3(0.0, 0.0, -1.0), p1, n);
    const vec3 p2 = p1 + d1 * (-2.0 * dot(p1, d1)); // the chord of the unit circle
    const vec3 d2 = refract(d1, -p2, 1.0 / n);
    const double x = p2.x + d2.x * (floorZ - p2.z) / d2.z;
    const double T1 = 1.0 - vtkShadeKitGLSL::sk_fresnel_exact(p1.z, n);
    const double T2 = 1.0 - vtkShadeKitGLSL::sk_fresnel_exact(-dot(d1, -p2), 1.0 / n);
    // The mirror ray off the first surface meets the floor too, beyond h = 0.8 (else the sky, 0).
    const vec3 r = reflect(vec3(0.0, 0.0, -1.0), p1);
    const double xr = p1.x + r.x * (floorZ - p1.z) / r.z;
    const double mirrored = r.z < 0.0 && std::fabs(xr) < 8.0 ? (1.0 - T1) * (xr + 10.0) : 0.0;
    const double landed = (rgba[4 * i] - mirrored) / (T1 * T2) - 10.0;
    EXPECT_NEAR(landed, x, 2e-3) << "h = " << h;
  }
}
