#include "shadekitBenchTexture.h"

#include "shadekitBenchRun.h"

#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkOpenGLPolyDataMapper.h"
#include "vtkPlaneSource.h"
#include "vtkProperty.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkShadeKitCheckerboard.h"
#include "vtkShadeKitEGLRenderWindow.h"
#include "vtkShadeKitOpenImageIOReader.h"
#include "vtkShadeKitPolyDataMapper.h"
#include "vtkShadeKitSceneParser.h"
#include "vtkShadeKitTextureCoordinates.h"
#include "vtkTexture.h"

#include <cmath>
#include <sstream>

namespace shadekit::bench
{
namespace
{
// The camera of the study: low over the plane z = 0, looking along +y.
vtkShadeKitCheckerboard::Camera View()
{
  vtkShadeKitCheckerboard::Camera camera;
  camera.Position = { { 0.0, -6.0, 1.2 } };
  camera.FocalPoint = { { 0.0, 3.0, 0.0 } };
  camera.ViewUp = { { 0.0, 0.0, 1.0 } };
  camera.ViewAngle = 40;
  return camera;
}

struct Method
{
  std::string Name;
  bool Stock = false;
  bool Interpolate = true, Mipmap = true;
  float Anisotropy = 1;
  bool ScreenSpace = false;
};

const std::vector<Method>& TextureMethods()
{
  static const std::vector<Method> methods = {
    { "vtk mipmap", true, true, true, 1, false },    { "nearest", false, false, false, 1, false },
    { "linear", false, true, false, 1, false },      { "mipmap", false, true, true, 1, false },
    { "anisotropic", false, true, true, 16, false }, { "nearest screen-space", false, false, false, 1, true },
  };
  return methods;
}
} // namespace

std::vector<StudyRow> MeasureTextures(bool quick, int frames, std::string& error)
{
  const std::string file = vtkShadeKitSceneParser::ExternalDataDirectory() + "/textures/checkerboard.png";
  vtkNew<vtkShadeKitOpenImageIOReader> reader;
  reader->SetFileName(file);
  reader->Update();
  if (!reader->GetErrorMessage().empty())
  {
    error = reader->GetErrorMessage();
    return {};
  }
  const int size = quick ? 128 : 384;
  std::vector<StudyRow> rows;
  for (double repeats : { 1.0, 8.0 })
  {
    const std::string scene = std::string("checkerboard_x") + (repeats == 1.0 ? "1" : "8") + "_" + std::to_string(size);
    // The plane as two triangles, its coordinates scaled for the repeats.
    vtkNew<vtkPlaneSource> plane;
    plane->SetOrigin(-4, -4, 0);
    plane->SetPoint1(4, -4, 0);
    plane->SetPoint2(-4, 4, 0);
    vtkNew<vtkShadeKitTextureCoordinates> coordinates;
    coordinates->SetInputConnection(plane->GetOutputPort());
    coordinates->SetProjection(vtkShadeKitTextureCoordinates::Projection::Keep);
    coordinates->SetScale(repeats, repeats);
    coordinates->Update();
    vtkShadeKitCheckerboard::Plane exact;
    exact.Origin = { { -4.0, -4.0, 0.0 } };
    exact.U = { { 8.0, 0.0, 0.0 } };
    exact.V = { { 0.0, 8.0, 0.0 } };
    exact.Repeats = repeats;
    const vtkShadeKitCheckerboard reference(View(), exact, size, size, quick ? 8 : 16);
    double baseline = 0;
    for (const Method& method : TextureMethods())
    {
      vtkNew<vtkTexture> texture;
      texture->SetInputConnection(reader->GetOutputPort());
      texture->SetInterpolate(method.Interpolate);
      texture->SetMipmap(method.Mipmap);
      texture->SetMaximumAnisotropicFiltering(method.Anisotropy);
      texture->SetWrap(vtkTexture::Repeat);
      vtkNew<vtkActor> actor;
      actor->SetTexture(texture);
      // Unlit and white, so that each pixel is the filtered texel: VTK modulates its unlit
      // colour, ShadeKit replaces it.
      actor->GetProperty()->LightingOff();
      actor->GetProperty()->SetAmbient(0);
      actor->GetProperty()->SetDiffuse(1);
      actor->GetProperty()->SetDiffuseColor(1, 1, 1);
      vtkSmartPointer<vtkOpenGLPolyDataMapper> mapper;
      if (method.Stock)
      {
        mapper = vtkSmartPointer<vtkOpenGLPolyDataMapper>::New();
      }
      else
      {
        auto shadekit = vtkSmartPointer<vtkShadeKitPolyDataMapper>::New();
        shadekit->SetShadingModelToConstant();
        shadekit->SetTextureMode(vtkShadeKitPolyDataMapper::TextureMode::Replace);
        shadekit->SetPerspectiveCorrectInterpolation(!method.ScreenSpace);
        mapper = shadekit;
      }
      mapper->SetInputConnection(coordinates->GetOutputPort());
      actor->SetMapper(mapper);
      vtkNew<vtkRenderer> renderer;
      renderer->SetBackground(0, 0, 0);
      renderer->AddActor(actor);
      const auto view = View();
      vtkCamera* camera = renderer->GetActiveCamera();
      camera->SetPosition(view.Position.data());
      camera->SetFocalPoint(view.FocalPoint.data());
      camera->SetViewUp(view.ViewUp.data());
      camera->SetViewAngle(view.ViewAngle);
      camera->SetClippingRange(0.5, 30);
      vtkNew<vtkShadeKitEGLRenderWindow> window;
      window->SetSize(size, size);
      window->SetMultiSamples(0);
      window->AddRenderer(renderer);
      vtkNew<vtkFloatArray> pixels;
      const FrameTimes times = TimeFrames(window, size, frames, pixels);
      StudyRow row;
      row.Scene = scene;
      row.Method = method.Name;
      std::ostringstream repeated;
      repeated << repeats;
      row.Extra = { std::to_string(size), repeated.str() };
      row.First = times.First;
      row.Median = times.Median;
      row.Min = times.Min;
      row.Max = times.Max;
      double sum = 0;
      int count = 0;
      for (int y = 0; y < size; ++y)
      {
        for (int x = 0; x < size; ++x)
        {
          if (reference.Covered(x, y))
          {
            const double d = pixels->GetComponent(y * size + x, 0) - reference.At(x, y);
            sum += d * d;
            row.MaxError = std::max(row.MaxError, std::fabs(d));
            ++count;
          }
        }
      }
      row.Rmse = std::sqrt(sum / std::max(count, 1));
      baseline = method.Stock ? row.Median : baseline;
      row.Baseline = baseline;
      rows.push_back(row);
    }
  }
  return rows;
}

StudyTable TextureTable()
{
  return { "textures",
           "Texture filtering: each filter against the exact, area-averaged checkerboard",
           { "size", "repeats" },
           "VTK's" };
}
} // namespace shadekit::bench
