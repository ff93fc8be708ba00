// The CPU renderers through the scene file: with no global effects the Whitted tracer draws the
// raster renderer's Phong image (one sample at each pixel's centre, the same lighting core), and
// the path tracer converges to the same direct light; shadows appear only where the file asks;
// area lights' raster stand-ins carry their power.
#include "vtkShadeKitRayTracedView.h"
#include "vtkShadeKitScene.h"
#include "vtkShadeKitSceneParser.h"
#include "vtkShadeKitSceneRenderer.h"

#include "vtkCallbackCommand.h"
#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkRenderer.h"
#include "vtkSmartPointer.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

namespace
{
const std::string Scenes = std::string(SHADEKIT_DATA_DIR) + "/Scenes";

// A red Blinn sphere on a grey floor under a directional, a point and a spot light, Phong shaded.
std::string LitScene(const std::string& renderer, const std::string& extra = "")
{
  return R"({"image": {"width": 160, "height": 120, "background": [0.1, 0.1, 0.15]},
    "camera": {"position": [0, 0.5, 4], "focal_point": [0, 0, 0], "view_up": [0, 1, 0], "view_angle": 30},
    "renderer": ")" +
    renderer + "\"" + extra + R"(,
    "lights": [
      {"type": "directional", "direction": [-1, -1, -1], "diffuse": [0.8, 0.8, 0.8], "specular": [1, 1, 1]},
      {"type": "point", "position": [2, 1, 3], "diffuse": [0.5, 0.5, 0.3], "specular": [0.3, 0.3, 0.3],
       "attenuation": [1, 0.1, 0.02]},
      {"type": "spot", "position": [-2, 2, 2], "direction": [1, -1, -1], "spot_cutoff": 30, "spot_exponent": 5,
       "diffuse": [0.3, 0.3, 0.6]}],
    "objects": [
      {"source": {"type": "sphere", "radius": 1, "theta_resolution": 96, "phi_resolution": 64},
       "material": {"ambient": [0.1, 0.05, 0.05], "diffuse": [0.8, 0.2, 0.2], "specular": [0.6, 0.6, 0.6],
                    "shininess": 40},
       "shading": "phong", "reflection": "blinn"},
      {"source": {"type": "plane", "width": 6, "height": 6},
       "transform": {"rotate": [-90, 1, 0, 0], "translate": [0, -1, 0]},
       "material": {"diffuse": [0.6, 0.6, 0.6]}, "shading": "phong"}]})";
}

vtkSmartPointer<vtkImageData> RenderText(const std::string& text, std::string& error)
{
  vtkShadeKitSceneDescription description;
  if (!vtkShadeKitSceneParser::ParseText(text, "traced.json", Scenes, description, error))
  {
    return nullptr;
  }
  vtkNew<vtkShadeKitScene> scene;
  scene->SetDescription(description);
  vtkNew<vtkShadeKitSceneRenderer> renderer;
  if (!renderer->Render(scene))
  {
    error = renderer->GetErrorMessage();
    return nullptr;
  }
  return renderer->GetImage();
}

struct Difference
{
  double RMSE = 0.0;
  int Over = 0;     // pixels differing by more than the tolerance in some channel
  int Interior = 0; // of them, pixels whose 3x3 neighbourhood is smooth in both images
};

// Per pixel over RGB; a pixel is "interior" when neither image changes by more than `edge`
// between it and any neighbour: silhouettes, where coverage differs, are left out there.
Difference Compare(vtkImageData* a, vtkImageData* b, double tolerance, double edge)
{
  Difference d;
  int dims[3];
  a->GetDimensions(dims);
  vtkDataArray* pa = a->GetPointData()->GetScalars();
  vtkDataArray* pb = b->GetPointData()->GetScalars();
  double sum = 0.0;
  auto at = [&](vtkDataArray* p, int x, int y, int c) { return p->GetComponent(y * dims[0] + x, c); };
  for (int y = 0; y < dims[1]; ++y)
  {
    for (int x = 0; x < dims[0]; ++x)
    {
      double worst = 0.0;
      for (int c = 0; c < 3; ++c)
      {
        const double e = at(pa, x, y, c) - at(pb, x, y, c);
        sum += e * e;
        worst = std::max(worst, std::fabs(e));
      }
      if (worst <= tolerance)
      {
        continue;
      }
      ++d.Over;
      bool smooth = x > 0 && y > 0 && x + 1 < dims[0] && y + 1 < dims[1];
      for (int dy = -1; smooth && dy <= 1; ++dy)
      {
        for (int dx = -1; smooth && dx <= 1; ++dx)
        {
          for (int c = 0; c < 3; ++c)
          {
            for (vtkDataArray* p : { pa, pb })
            {
              smooth = smooth && std::fabs(at(p, x + dx, y + dy, c) - at(p, x, y, c)) <= edge;
            }
          }
        }
      }
      d.Interior += smooth ? 1 : 0;
    }
  }
  d.RMSE = std::sqrt(sum / (3.0 * dims[0] * dims[1]));
  return d;
}
} // namespace

// Global effects off, one sample at the pixel's centre: the Whitted image is the raster Phong
// image up to rasterisation (float against double, the sphere's polygons at its silhouette).
TEST(RayTracedScenes, WhittedWithoutGlobalEffectsIsTheRasterPhongImage)
{
  std::string error;
  auto raster = RenderText(LitScene("raster"), error);
  ASSERT_TRUE(raster) << error;
  auto traced = RenderText(LitScene("raytrace"), error);
  ASSERT_TRUE(traced) << error;
  const Difference d = Compare(raster, traced, 2.0 / 255.0, 0.03);
  std::cout << "raster vs Whitted: RMSE " << d.RMSE << ", " << d.Over << " pixels over 2/255, " << d.Interior
            << " of them inside smooth regions\n";
  EXPECT_LT(d.RMSE, 1e-3);
  EXPECT_LT(d.Over, 160 * 120 / 200); // under half a percent, all at silhouettes
  EXPECT_EQ(d.Interior, 0);
}

// Textures reach the ray tracer through the same vtkTexture (the image read, decoded from sRGB):
// a textured plane and sphere, bilinear and magnified, by Whitted and by the raster renderer.
TEST(RayTracedScenes, WhittedTexturesAsTheRasterRendererDoes)
{
  auto scene = [](const std::string& renderer)
  {
    return R"({"image": {"width": 128, "height": 96, "background": [0, 0, 0]},
      "camera": {"position": [0, -3, 2.5], "focal_point": [0, 0, 0.3], "view_up": [0, 0, 1], "view_angle": 35},
      "renderer": ")" +
      renderer + R"(", "lights": [{"type": "directional", "direction": [-0.3, 0.5, -1]}],
      "objects": [
        {"source": {"type": "plane", "width": 3, "height": 3}, "shading": "phong",
         "material": {"diffuse": 0.9, "texture": {"file": "@textures/uv_grid.png", "filter": "linear"}}},
        {"source": {"type": "sphere", "radius": 0.6, "theta_resolution": 64, "phi_resolution": 32}, "shading": "phong",
         "transform": {"translate": [0, 0, 0.6]},
         "material": {"diffuse": 0.9, "specular": 0.3, "shininess": 20,
                      "texture": {"file": "@textures/checkerboard.png", "filter": "linear", "coordinates": "spherical"}}}]})";
  };
  std::string error;
  auto raster = RenderText(scene("raster"), error);
  ASSERT_TRUE(raster) << error;
  auto traced = RenderText(scene("raytrace"), error);
  ASSERT_TRUE(traced) << error;
  const Difference d = Compare(raster, traced, 2.0 / 255.0, 0.05);
  std::cout << "textured, raster vs Whitted: RMSE " << d.RMSE << ", " << d.Over << " pixels over 2/255, " << d.Interior
            << " of them inside smooth regions\n";
  EXPECT_LT(d.RMSE, 2e-3);
  EXPECT_LT(d.Over, 128 * 96 / 200);
  EXPECT_EQ(d.Interior, 0);
}

// vtkShadeKitRayTracedView is a VTK caller's tracer: StartEvent, ProgressEvent with the share of
// tiles done (rising to 1), EndEvent; an abort from a progress observer stops it with no image,
// and the next Render() draws again.
TEST(RayTracedScenes, TheViewReportsProgressAndStopsWhenAborted)
{
  std::string error;
  vtkShadeKitSceneDescription description;
  ASSERT_TRUE(vtkShadeKitSceneParser::ParseText(LitScene("raytrace"), "traced.json", Scenes, description, error))
    << error;
  vtkNew<vtkShadeKitScene> scene;
  scene->SetDescription(description);
  vtkNew<vtkRenderer> renderer;
  ASSERT_TRUE(scene->Populate(renderer)) << scene->GetErrorMessage();
  vtkNew<vtkShadeKitRayTracedView> view;
  view->SetRenderer(renderer);
  view->SetSize(96, 64); // 6 x 4 tiles
  view->SetThreads(1);
  struct Seen
  {
    std::vector<double> Progress;
    int Starts = 0, Ends = 0;
    bool AbortAtFirst = false;
  } seen;
  vtkNew<vtkCallbackCommand> observer;
  observer->SetClientData(&seen);
  observer->SetCallback(
    [](vtkObject* caller, unsigned long event, void* client, void* data)
    {
      auto* s = static_cast<Seen*>(client);
      if (event == vtkCommand::StartEvent)
      {
        ++s->Starts;
      }
      else if (event == vtkCommand::EndEvent)
      {
        ++s->Ends;
      }
      else
      {
        s->Progress.push_back(*static_cast<double*>(data));
        if (s->AbortAtFirst)
        {
          static_cast<vtkShadeKitRayTracedView*>(caller)->SetAbort(true);
        }
      }
    });
  for (unsigned long event : { vtkCommand::StartEvent, vtkCommand::ProgressEvent, vtkCommand::EndEvent })
  {
    view->AddObserver(event, observer);
  }
  ASSERT_TRUE(view->Render()) << view->GetErrorMessage();
  ASSERT_TRUE(view->GetImage());
  EXPECT_EQ(seen.Starts, 1);
  EXPECT_EQ(seen.Ends, 1);
  ASSERT_FALSE(seen.Progress.empty());
  EXPECT_EQ(seen.Progress.back(), 1.0);
  for (size_t i = 0; i < seen.Progress.size(); ++i)
  {
    EXPECT_GE(seen.Progress[i], i ? seen.Progress[i - 1] : 0.0) << i;
    EXPECT_LE(seen.Progress[i], 1.0) << i;
  }

  // Aborted by the observer at its first report (a tenth of a second in; the whole would take
  // minutes): no image, "aborted", and nothing left over for the next one.
  view->SetSamplesPerPixel(4096);
  seen = Seen();
  seen.AbortAtFirst = true;
  EXPECT_FALSE(view->Render());
  EXPECT_EQ(view->GetErrorMessage(), "aborted");
  EXPECT_FALSE(view->GetImage());
  EXPECT_LT(seen.Progress.back(), 1.0);
  view->SetSamplesPerPixel(1);
  seen = Seen();
  EXPECT_TRUE(view->Render()) << view->GetErrorMessage();
  EXPECT_TRUE(view->GetImage());
}

// Shadows only where the file asks: the same scene with the directional light's "shadows" on
// darkens the floor under the sphere in the Whitted image, by that light's diffuse term.
TEST(RayTracedScenes, WhittedCastsShadowRaysForLightsThatAskForThem)
{
  std::string error;
  auto plain = RenderText(LitScene("raytrace"), error);
  ASSERT_TRUE(plain) << error;
  std::string text = LitScene("raytrace");
  const std::string key = R"("specular": [1, 1, 1]})";
  text.replace(text.find(key), key.size(), R"("specular": [1, 1, 1], "shadows": true})");
  auto shadowed = RenderText(text, error);
  ASSERT_TRUE(shadowed) << error;
  // The floor behind and left of the sphere (the light comes from +x +y +z): the point where the
  // ray from the sphere's bottom back along the light meets the floor is in shadow.
  int dims[3];
  plain->GetDimensions(dims);
  int darker = 0;
  for (vtkIdType i = 0; i < static_cast<vtkIdType>(dims[0]) * dims[1]; ++i)
  {
    const double a = plain->GetPointData()->GetScalars()->GetComponent(i, 1);
    const double b = shadowed->GetPointData()->GetScalars()->GetComponent(i, 1);
    EXPECT_LE(b, a + 1e-6);
    darker += b < a - 0.1 ? 1 : 0;
  }
  EXPECT_GT(darker, 200);
}

// The path tracer has no ambient terms, and its lights always cast shadows; with ambient off and
// every light's shadows on, it draws the Whitted image of the same direct light plus the light
// the floor and the sphere exchange and the sky's: brighter, by less than a third.
TEST(RayTracedScenes, PathTracerAddsInterreflectionToTheDirectLight)
{
  std::string error;
  const std::string dark = R"(, "lighting": {"global_ambient": 0})";
  auto shadowed = [](std::string text)
  {
    for (size_t at = text.find("\"type\": \""); at != std::string::npos; at = text.find("\"type\": \"", at + 1))
    {
      if (text.compare(at + 9, 11, "directional") == 0 || text.compare(at + 9, 5, "point") == 0 ||
          text.compare(at + 9, 4, "spot") == 0)
      {
        text.insert(at, "\"shadows\": true, ");
        at += 18;
      }
    }
    return text;
  };
  auto raster = RenderText(shadowed(LitScene("raytrace", dark)), error);
  ASSERT_TRUE(raster) << error;
  auto path = RenderText(shadowed(LitScene("pathtrace", dark + R"(, "samples_per_pixel": 16, "max_depth": 4)")), error);
  ASSERT_TRUE(path) << error;
  double rasterSum = 0.0, pathSum = 0.0;
  vtkDataArray* a = raster->GetPointData()->GetScalars();
  vtkDataArray* b = path->GetPointData()->GetScalars();
  for (vtkIdType i = 0; i < a->GetNumberOfTuples(); ++i)
  {
    rasterSum += a->GetComponent(i, 1);
    pathSum += b->GetComponent(i, 1);
  }
  std::cout << "mean green: Whitted with shadows " << rasterSum / a->GetNumberOfTuples() << ", path traced "
            << pathSum / a->GetNumberOfTuples() << "\n";
  EXPECT_GT(pathSum, 1.01 * rasterSum);
  EXPECT_LT(pathSum, 1.3 * rasterSum);
}

namespace
{
vtkShadeKitSceneRenderer::RendererChoice Choose(const std::string& text, std::string& error)
{
  vtkShadeKitSceneDescription description;
  if (!vtkShadeKitSceneParser::ParseText(text, "auto.json", Scenes, description, error))
  {
    return {};
  }
  vtkNew<vtkShadeKitScene> scene;
  scene->SetDescription(description);
  vtkNew<vtkShadeKitSceneRenderer> renderer;
  if (!renderer->ChooseRendererFor(scene))
  {
    error = renderer->GetErrorMessage();
  }
  return renderer->GetRendererChoice();
}
} // namespace

// "auto" measures each renderer on a pilot image against the path tracer and takes the cheapest
// within the budget: a lone convex object under a point light, with no ambient term, has no light
// the raster renderer misses (raster); a mirror beside it needs Whitted; a closed box of grey
// walls is half interreflected light, which only the path tracer follows, and the pilots' noise
// says how many paths a pixel that takes.
TEST(RayTracedScenes, AutoPicksTheCheapestRendererWithinTheBudget)
{
  const std::string common = R"("image": {"width": 96, "height": 64, "background": [0, 0, 0]},
    "renderer": "auto", "lighting": {"global_ambient": 0},)";
  const std::string outside = R"("camera": {"position": [0, 0, 6], "focal_point": [0, 0, 0], "view_angle": 30},)";
  const std::string light = R"("lights": [{"type": "point", "position": [2, 2, 4], "shadows": true,
    "attenuation": [0, 0, 0.05]}],)";
  std::string error;
  auto lone = Choose("{" + common + R"("error_budget": 0.02, )" + outside + light +
                       R"("objects": [{"source": {"type": "sphere", "theta_resolution": 64,
    "phi_resolution": 32}, "reflection": "lambert", "shading": "phong", "material": {"ambient": 0}}]})",
                     error);
  ASSERT_EQ(error, "");
  std::cout << "lone sphere: " << lone.Choice << " (raster " << lone.RasterError << ", raytrace " << lone.RayTraceError
            << ", noise " << lone.ReferenceNoise << ")\n";
  EXPECT_EQ(lone.Choice, "raster");
  EXPECT_LT(lone.RasterError, 0.02);

  // The mirror fills a small part of the view: raster's RMSE is under 0.02, so the budget is 0.005.
  // Under that budget, the edges' aliasing counts: Whitted samples 4x4 a pixel (at one ray a pixel
  // its RMSE is 0.009 here, against the path tracer at 4096; at 16, 0.004).
  auto mirror = Choose("{" + common + R"("error_budget": 0.005, "samples_per_pixel": 16, )" + outside + light +
                         R"("objects": [
      {"source": {"type": "sphere", "theta_resolution": 64, "phi_resolution": 32}, "reflection": "lambert",
       "shading": "phong", "material": {"ambient": 0, "diffuse": 0.05, "reflectivity": 0.9},
       "transform": {"translate": [-1.2, 0, 0]}},
      {"source": {"type": "cube"}, "reflection": "lambert", "shading": "flat",
       "material": {"ambient": 0, "diffuse": [0.8, 0.3, 0.2]}, "transform": {"translate": [1.2, 0, 0]}}]})",
                       error);
  ASSERT_EQ(error, "");
  std::cout << "mirror: " << mirror.Choice << " (raster " << mirror.RasterError << ", raytrace " << mirror.RayTraceError
            << ")\n";
  EXPECT_EQ(mirror.Choice, "raytrace");
  EXPECT_GT(mirror.RasterError, 0.005);

  // Six white walls facing in (one-sided, as OpenGL's default light model draws them).
  std::string walls;
  const char* placements[] = { R"("translate": [0, 0, -1])",
                               R"("rotate": [180, 1, 0, 0], "translate": [0, 0, 1])",
                               R"("rotate": [90, 0, 1, 0], "translate": [-1, 0, 0])",
                               R"("rotate": [-90, 0, 1, 0], "translate": [1, 0, 0])",
                               R"("rotate": [-90, 1, 0, 0], "translate": [0, -1, 0])",
                               R"("rotate": [90, 1, 0, 0], "translate": [0, 1, 0])" };
  for (const char* placement : placements)
  {
    walls += std::string(walls.empty() ? "" : ",") +
      R"({"source": {"type": "plane", "width": 2, "height": 2}, "reflection": "lambert", "shading": "flat",
          "material": {"ambient": 0, "diffuse": 0.5}, "transform": {)" +
      placement + "}}";
  }
  auto box = Choose("{" + common + R"("error_budget": 0.02, "lights": [{"type": "point", "position": [0, 0, 0],
      "diffuse": 0.5}], "camera": {"position": [0, 0, 0.9], "focal_point": [0, 0, 0],
      "view_angle": 90}, "objects": [)" +
                      walls + "]}",
                    error);
  ASSERT_EQ(error, "");
  std::cout << "white box: " << box.Choice << " (raster " << box.RasterError << ", raytrace " << box.RayTraceError
            << ", " << box.PathSamples << " paths a pixel)\n";
  EXPECT_EQ(box.Choice, "pathtrace");
  EXPECT_GE(box.PathSamples, 16);
  EXPECT_LT(box.PathSamples, 65536);
}

// The lecture's pairing, radiosity drawn with Gouraud shading, against the path tracer on the
// Cornell box (Lambertian only, so both solve the same transport): the mean radiance agrees to
// 5%, and the images within the RMSE measured here (the radiosity mesh blurs the blocks'
// shadows, whose direct light it takes at vertices; the path tracer has its noise).
TEST(RayTracedScenes, RadiosityOfTheCornellBoxMatchesThePathTracer)
{
  std::string error;
  vtkShadeKitSceneDescription description;
  ASSERT_TRUE(vtkShadeKitSceneParser::ParseFile(Scenes + "/cornell_box_radiosity.json", description, error)) << error;
  auto render = [&](vtkShadeKitSceneDescription::Renderer method, int samples)
  {
    vtkShadeKitSceneDescription d = description;
    d.Global.Method = method;
    d.Global.SamplesPerPixel = samples;
    d.Output.Width = d.Output.Height = 48;
    vtkNew<vtkShadeKitScene> scene;
    scene->SetDescription(d);
    vtkNew<vtkShadeKitSceneRenderer> renderer;
    EXPECT_TRUE(renderer->Render(scene)) << renderer->GetErrorMessage();
    auto image = vtkSmartPointer<vtkImageData>::New();
    if (renderer->GetImage())
    {
      image->DeepCopy(renderer->GetImage());
    }
    return image;
  };
  auto radiosity = render(vtkShadeKitSceneDescription::Renderer::Radiosity, 0);
  auto path = render(vtkShadeKitSceneDescription::Renderer::PathTrace, 256);
  ASSERT_GT(radiosity->GetNumberOfPoints(), 0);
  ASSERT_GT(path->GetNumberOfPoints(), 0);
  double sumR = 0.0, sumP = 0.0, squares = 0.0;
  int counted = 0;
  vtkDataArray* a = radiosity->GetPointData()->GetScalars();
  vtkDataArray* b = path->GetPointData()->GetScalars();
  for (vtkIdType i = 0; i < a->GetNumberOfTuples(); ++i)
  {
    // The light itself is clamped in the radiosity image: compare the room.
    if (b->GetComponent(i, 0) > 1.0)
    {
      continue;
    }
    for (int c = 0; c < 3; ++c)
    {
      const double e = a->GetComponent(i, c) - b->GetComponent(i, c);
      squares += e * e;
      sumR += a->GetComponent(i, c);
      sumP += b->GetComponent(i, c);
    }
    ++counted;
  }
  const double rmse = std::sqrt(squares / (3.0 * counted));
  std::cout << "Cornell box: radiosity mean " << sumR / (3.0 * counted) << ", path traced " << sumP / (3.0 * counted)
            << ", RMSE " << rmse << "\n";
  EXPECT_NEAR(sumR / sumP, 1.0, 0.05);
  EXPECT_LT(rmse, 0.03);
}
