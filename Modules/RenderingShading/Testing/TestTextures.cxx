// The actor's texture under Phong, flat and constant shading: each pixel of a textured square
// against the lighting core and vtkShadeKitTextureEnvironment, at the pixel's own surface point
// (Phong), at its triangle's centroid (flat) or unlit (constant). Gouraud is compared with the
// fixed-function pipeline itself in TestFixedFunctionEquivalence.
#include "vtkShadeKitPolyDataMapper.h"

#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkCellArray.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkLight.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkProperty.h"
#include "vtkRenderer.h"
#include "vtkShadeKitEGLRenderWindow.h"
#include "vtkShadeKitLightingEquation.h"
#include "vtkShadeKitLightingFormulas.h"
#include "vtkShadeKitTextureEnvironment.h"
#include "vtkSphereSource.h"
#include "vtkTexture.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

namespace
{
using vtkShadeKitGLSL::vec3;
using Mode = vtkShadeKitTextureEnvironment::Mode;
using Shading = vtkShadeKitPolyDataMapper::Shading;

const int Size = 64;    // pixels; the square fills the view
const int Texels = 8;   // per side: each texel covers 8 by 8 pixels, none straddles a boundary
const double Depth = 3; // the square's distance from the eye

// Texel (i, j) of the test texture, RGBA.
vtkShadeKitTextureEnvironment::Texel TexelAt(int i, int j, bool alpha)
{
  vtkShadeKitTextureEnvironment::Texel t;
  t.Colour = vec3((i + 1) / 9.0, (j + 1) / 9.0, ((i + j) % 3) / 2.0);
  t.Alpha = alpha ? 0.25 + 0.75 * ((i * 3 + j) % 4) / 3.0 : 1.0;
  t.HasAlpha = alpha;
  return t;
}

struct Result
{
  int Compared = 0;
  int Close = 0;
  double Worst = 0;
  std::string Variant;
};

Result DrawAndCompare(Shading shading, Mode mode, bool alpha)
{
  // The square z = 0, [-1, 1]^2, split along x = y, with texture coordinates (x + 1) / 2.
  vtkNew<vtkPoints> points;
  vtkNew<vtkFloatArray> coordinates;
  coordinates->SetNumberOfComponents(2);
  vtkNew<vtkFloatArray> normals;
  normals->SetNumberOfComponents(3);
  for (int k = 0; k < 4; ++k)
  {
    const double x = (k & 1) ? 1.0 : -1.0, y = (k & 2) ? 1.0 : -1.0;
    points->InsertNextPoint(x, y, 0.0);
    coordinates->InsertNextTuple2((x + 1) / 2, (y + 1) / 2);
    normals->InsertNextTuple3(0, 0, 1);
  }
  vtkNew<vtkCellArray> triangles;
  const vtkIdType lower[] = { 0, 1, 3 }, upper[] = { 0, 3, 2 };
  triangles->InsertNextCell(3, lower);
  triangles->InsertNextCell(3, upper);
  vtkNew<vtkPolyData> square;
  square->SetPoints(points);
  square->SetPolys(triangles);
  square->GetPointData()->SetTCoords(coordinates);
  square->GetPointData()->SetNormals(normals);

  vtkNew<vtkImageData> image;
  image->SetDimensions(Texels, Texels, 1);
  image->AllocateScalars(VTK_UNSIGNED_CHAR, alpha ? 4 : 3);
  for (int j = 0; j < Texels; ++j)
  {
    for (int i = 0; i < Texels; ++i)
    {
      const auto t = TexelAt(i, j, alpha);
      auto* texel = static_cast<unsigned char*>(image->GetScalarPointer(i, j, 0));
      for (int c = 0; c < 3; ++c)
      {
        texel[c] = static_cast<unsigned char>(std::lround(255 * t.Colour[c]));
      }
      if (alpha)
      {
        texel[3] = static_cast<unsigned char>(std::lround(255 * t.Alpha));
      }
    }
  }
  vtkNew<vtkTexture> texture;
  texture->SetInputData(image);
  texture->InterpolateOff();

  vtkNew<vtkShadeKitPolyDataMapper> mapper;
  mapper->SetInputData(square);
  mapper->SetShadingModel(shading);
  mapper->SetTextureMode(mode);
  vtkShadeKitLightingModel model;
  model.LocalViewer = true; // the highlight and the view direction change across the square
  model.GlobalAmbient = vec3(0.1);
  mapper->SetLightingModel(model);
  mapper->SetEmission(0.05, 0.0, 0.1);
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  actor->SetTexture(texture);
  actor->ForceOpaqueOn();
  vtkProperty* p = actor->GetProperty();
  p->SetAmbient(1);
  p->SetAmbientColor(0.4, 0.3, 0.2);
  p->SetDiffuse(1);
  p->SetDiffuseColor(0.8, 0.6, 0.4);
  p->SetSpecular(1);
  p->SetSpecularColor(0.6, 0.6, 0.6);
  p->SetSpecularPower(12);
  vtkNew<vtkRenderer> renderer;
  renderer->AddActor(actor);
  renderer->AutomaticLightCreationOff();
  vtkNew<vtkLight> lamp;
  lamp->SetLightTypeToSceneLight();
  lamp->PositionalOn();
  lamp->SetConeAngle(180);
  lamp->SetPosition(0.4, 0.3, 0.8);
  lamp->SetAttenuationValues(1, 0.2, 0.1);
  renderer->AddLight(lamp);
  vtkCamera* camera = renderer->GetActiveCamera();
  camera->SetPosition(0, 0, Depth);
  camera->SetFocalPoint(0, 0, 0);
  camera->SetViewUp(0, 1, 0);
  camera->ParallelProjectionOn();
  camera->SetParallelScale(1);
  camera->SetClippingRange(1, 10);
  vtkNew<vtkShadeKitEGLRenderWindow> window;
  window->SetSize(Size, Size);
  window->SetMultiSamples(0);
  window->AddRenderer(renderer);
  window->Render();
  vtkNew<vtkFloatArray> pixels;
  pixels->SetNumberOfComponents(4);
  Result r;
  r.Variant = mapper->GetLastFeatures().Describe();
  if (window->GetRGBAPixelData(0, 0, Size - 1, Size - 1, 1, pixels) != VTK_OK || !mapper->GetLastFeatures().Texture)
  {
    return r;
  }

  // The reference, in eye coordinates (the camera only translates).
  const auto lights = mapper->LightsOf(renderer);
  const auto material = mapper->MaterialOf(actor);
  vtkShadeKitLightingEquation::Viewer viewer;
  viewer.Position = vec3(0.0);
  const auto litAt = [&](double x, double y)
  { return vtkShadeKitLightingEquation::Evaluate(model, lights, material, vec3(x, y, -Depth), vec3(0, 0, 1), viewer); };
  const auto centroidTerms = [&](bool upperTriangle)
  { return upperTriangle ? litAt(-1.0 / 3, 1.0 / 3) : litAt(1.0 / 3, -1.0 / 3); };
  for (int j = 0; j < Size; ++j)
  {
    for (int i = 0; i < Size; ++i)
    {
      const double x = -1 + (i + 0.5) * 2.0 / Size, y = -1 + (j + 0.5) * 2.0 / Size;
      if (shading == Shading::Flat && std::fabs(x - y) < 3.0 / Size)
      {
        continue; // on the diagonal: either triangle's
      }
      vtkShadeKitTextureEnvironment::Colour primary;
      vec3 secondary(0.0);
      if (shading == Shading::Constant)
      {
        primary.RGB = material.Ambient + material.Diffuse; // unlit: VTK's colour with lighting off
      }
      else
      {
        const auto terms = shading == Shading::Flat ? centroidTerms(y > x) : litAt(x, y);
        primary.RGB = terms.Emission + terms.Ambient + terms.Diffuse;
        secondary = terms.Specular;
        if (shading == Shading::Flat)
        {
          // Lit once per face: both colours clamped, as per vertex.
          primary.RGB = vtkShadeKitLightingEquation::Clamp(primary.RGB);
          secondary = vtkShadeKitLightingEquation::Clamp(secondary);
        }
      }
      primary.Alpha = material.Opacity;
      const auto texel = TexelAt(i * Texels / Size, j * Texels / Size, alpha);
      // The 8-bit texel, and the window's blend over black by the result's alpha.
      auto quantised = texel;
      for (int c = 0; c < 3; ++c)
      {
        quantised.Colour[c] = std::round(255 * texel.Colour[c]) / 255;
      }
      quantised.Alpha = std::round(255 * texel.Alpha) / 255;
      const auto expected = vtkShadeKitTextureEnvironment::Apply(mode, primary, quantised, secondary);
      double error = 0;
      for (int c = 0; c < 3; ++c)
      {
        const double blended = std::min(std::max(expected.RGB[c], 0.0), 1.0) * expected.Alpha;
        error = std::max(error, std::fabs(pixels->GetComponent(j * Size + i, c) - blended));
      }
      ++r.Compared;
      r.Close += error <= 2.0 / 255 ? 1 : 0;
      r.Worst = std::max(r.Worst, error);
    }
  }
  return r;
}

class TexturedShading : public ::testing::TestWithParam<std::tuple<Shading, Mode, bool>>
{
};

std::string VariantName(const ::testing::TestParamInfo<TexturedShading::ParamType>& parameters)
{
  static const char* const shadings[] = { "Constant", "Flat", "Gouraud", "Phong" };
  static const char* const modes[] = { "Modulate", "Replace", "Decal" };
  return std::string(shadings[static_cast<int>(std::get<0>(parameters.param))]) +
    modes[static_cast<int>(std::get<1>(parameters.param))] + (std::get<2>(parameters.param) ? "RGBA" : "RGB");
}
} // namespace

TEST_P(TexturedShading, EachPixelIsTheTextureEnvironmentOfItsLitColour)
{
  const auto [shading, mode, alpha] = GetParam();
  const Result r = DrawAndCompare(shading, mode, alpha);
  std::cout << r.Variant << ": " << r.Close << " of " << r.Compared << " pixels within 2/255, worst " << r.Worst * 255
            << "/255\n";
  ASSERT_GT(r.Compared, Size * Size / 2) << "no texture applied by ShadeKit: " << r.Variant;
  EXPECT_GE(r.Close, r.Compared * 999 / 1000);
}

INSTANTIATE_TEST_SUITE_P(Textures, TexturedShading,
                         ::testing::Combine(::testing::Values(Shading::Constant, Shading::Flat, Shading::Phong),
                                            ::testing::Values(Mode::Modulate, Mode::Replace, Mode::Decal),
                                            ::testing::Bool()),
                         VariantName);

//------------------------------------------------------------------------------
// Thin shells (Kay and Greenberg): a unit-bright sphere over black, its back faces culled, drawn
// opaque so that each pixel is its front fragment's alpha; that alpha against the formula at
// the pixel's exact normal (N.V = sqrt(1 - r^2) in parallel projection).
TEST(ThinShells, EachFragmentsOpacityFollowsTheAngleToTheEye)
{
  for (Shading shading : { Shading::Phong, Shading::Gouraud, Shading::Flat })
  {
    vtkNew<vtkSphereSource> sphere;
    sphere->SetThetaResolution(96);
    sphere->SetPhiResolution(48);
    sphere->SetRadius(1);
    vtkNew<vtkShadeKitPolyDataMapper> mapper;
    mapper->SetInputConnection(sphere->GetOutputPort());
    mapper->SetShadingModel(shading);
    mapper->SetThinShell(1.0, 2.0);
    vtkShadeKitLightingModel model;
    model.GlobalAmbient = vec3(1.0);
    mapper->SetLightingModel(model);
    vtkNew<vtkActor> actor;
    actor->SetMapper(mapper);
    actor->ForceOpaqueOn();
    vtkProperty* p = actor->GetProperty();
    p->SetAmbient(1);
    p->SetAmbientColor(1, 1, 1);
    p->SetDiffuse(0);
    p->SetOpacity(0.2);
    p->BackfaceCullingOn();
    vtkNew<vtkRenderer> renderer;
    renderer->AddActor(actor);
    renderer->AutomaticLightCreationOff();
    // A light that adds nothing (VTK draws a scene without lights unlit).
    vtkNew<vtkLight> dark;
    dark->SetLightTypeToSceneLight();
    dark->SetDiffuseColor(0, 0, 0);
    dark->SetSpecularColor(0, 0, 0);
    renderer->AddLight(dark);
    vtkCamera* camera = renderer->GetActiveCamera();
    camera->SetPosition(0, 0, 5);
    camera->SetFocalPoint(0, 0, 0);
    camera->ParallelProjectionOn();
    camera->SetParallelScale(1.1);
    camera->SetClippingRange(1, 10);
    vtkNew<vtkShadeKitEGLRenderWindow> window;
    window->SetSize(Size, Size);
    window->SetMultiSamples(0);
    window->AddRenderer(renderer);
    window->Render();
    ASSERT_TRUE(mapper->GetLastFeatures().ThinShell) << mapper->GetLastFeatures().Describe();
    vtkNew<vtkFloatArray> pixels;
    pixels->SetNumberOfComponents(4);
    ASSERT_EQ(window->GetRGBAPixelData(0, 0, Size - 1, Size - 1, 1, pixels), VTK_OK);
    int compared = 0, close = 0;
    double worst = 0;
    for (int j = 0; j < Size; ++j)
    {
      for (int i = 0; i < Size; ++i)
      {
        const double x = (i + 0.5 - Size / 2.0) * 2.2 / Size, y = (j + 0.5 - Size / 2.0) * 2.2 / Size;
        const double r2 = x * x + y * y;
        if (r2 > 0.9 * 0.9)
        {
          continue; // near the silhouette the tessellation's normals are not the sphere's
        }
        const double expected = vtkShadeKitGLSL::sk_thin_shell_opacity(0.2, 1.0, std::sqrt(1 - r2), 2.0);
        // Flat shading: each face's one normal.
        const double tolerance = shading == Shading::Flat ? 0.03 : 0.01;
        const double difference = std::fabs(pixels->GetComponent(j * Size + i, 0) - expected);
        ++compared;
        close += difference <= tolerance ? 1 : 0;
        worst = std::max(worst, difference);
      }
    }
    std::cout << mapper->GetLastFeatures().Describe() << ": " << close << " of " << compared << " pixels, worst "
              << worst << "\n";
    EXPECT_GT(compared, Size * Size / 2);
    EXPECT_GE(close, compared * 99 / 100);
  }
}
