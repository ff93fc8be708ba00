// vtkShadeKitVolumeRayCastMapper in a VTK pipeline (headless EGL window): the pixels it draws
// are the ray caster's image composited over the window, rays end at opaque meshes, the
// isosurface mode writes its depth, and what it cannot draw is an error, not a crash.
#include "vtkShadeKitVolumeRayCastMapper.h"

#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkColorTransferFunction.h"
#include "vtkContourValues.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPointData.h"
#include "vtkPolyDataMapper.h"
#include "vtkProperty.h"
#include "vtkRenderer.h"
#include "vtkShadeKitEGLRenderWindow.h"
#include "vtkSphereSource.h"
#include "vtkUnsignedCharArray.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace
{
const int Size = 64;

// A ball of density 1 (radius 0.8) in a 33^3 grid over [-1, 1]^3, smoothly falling to 0.
vtkSmartPointer<vtkImageData> Ball(int n = 33)
{
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(n, n, n);
  const double h = 2.0 / (n - 1);
  image->SetSpacing(h, h, h);
  image->SetOrigin(-1, -1, -1);
  vtkNew<vtkFloatArray> values;
  values->SetName("density");
  values->SetNumberOfTuples(static_cast<vtkIdType>(n) * n * n);
  vtkIdType id = 0;
  for (int k = 0; k < n; ++k)
  {
    for (int j = 0; j < n; ++j)
    {
      for (int i = 0; i < n; ++i)
      {
        const double x = -1 + i * h, y = -1 + j * h, z = -1 + k * h;
        const double r = std::sqrt(x * x + y * y + z * z);
        values->SetValue(id++, static_cast<float>(std::clamp((0.9 - r) / 0.2, 0.0, 1.0)));
      }
    }
  }
  image->GetPointData()->SetScalars(values);
  return image;
}

struct Scene
{
  vtkNew<vtkShadeKitEGLRenderWindow> Window;
  vtkNew<vtkRenderer> Renderer;
  vtkNew<vtkVolume> Volume;
  vtkNew<vtkShadeKitVolumeRayCastMapper> Mapper;
  vtkNew<vtkVolumeProperty> Property;
  vtkNew<vtkColorTransferFunction> Colour;
  vtkNew<vtkPiecewiseFunction> Opacity;

  explicit Scene(vtkImageData* image)
  {
    this->Mapper->SetInputData(image);
    this->Colour->AddRGBPoint(0.0, 0.2, 0.4, 1.0);
    this->Colour->AddRGBPoint(1.0, 1.0, 0.6, 0.2);
    this->Opacity->AddPoint(0.0, 0.0);
    this->Opacity->AddPoint(1.0, 0.3);
    this->Property->SetColor(this->Colour);
    this->Property->SetScalarOpacity(this->Opacity);
    this->Property->SetInterpolationTypeToLinear();
    this->Property->SetScalarOpacityUnitDistance(0.5);
    this->Volume->SetMapper(this->Mapper);
    this->Volume->SetProperty(this->Property);
    this->Renderer->AddVolume(this->Volume);
    this->Renderer->SetBackground(0, 0, 0);
    this->Window->AddRenderer(this->Renderer);
    this->Window->SetSize(Size, Size);
    this->Window->SetMultiSamples(0);
    vtkCamera* camera = this->Renderer->GetActiveCamera();
    camera->SetPosition(0, 0, 5);
    camera->SetFocalPoint(0, 0, 0);
    camera->SetViewUp(0, 1, 0);
    camera->SetViewAngle(30);
    this->Renderer->ResetCameraClippingRange(-2, 2, -2, 2, -2, 2);
  }

  std::vector<float> Render()
  {
    this->Window->Render();
    vtkNew<vtkFloatArray> pixels;
    this->Window->GetRGBAPixelData(0, 0, Size - 1, Size - 1, 0, pixels);
    return std::vector<float>(pixels->GetPointer(0), pixels->GetPointer(0) + 4 * Size * Size);
  }

  std::vector<float> Depth()
  {
    std::vector<float> depth(Size * Size);
    this->Window->GetZbufferData(0, 0, Size - 1, Size - 1, depth.data());
    return depth;
  }
};

// An unlit green sphere (its colour exactly (0, 1, 0)) added to `scene`.
void AddGreenSphere(Scene& scene, double z, double radius)
{
  vtkNew<vtkSphereSource> sphere;
  sphere->SetCenter(0, 0, z);
  sphere->SetRadius(radius);
  sphere->SetThetaResolution(32);
  sphere->SetPhiResolution(32);
  vtkNew<vtkPolyDataMapper> meshMapper;
  meshMapper->SetInputConnection(sphere->GetOutputPort());
  vtkNew<vtkActor> actor;
  actor->SetMapper(meshMapper);
  actor->GetProperty()->SetColor(0, 1, 0);
  actor->GetProperty()->SetAmbient(1);
  actor->GetProperty()->SetDiffuse(0);
  scene.Renderer->AddActor(actor);
}

double MaxDifference(const std::vector<float>& a, const std::vector<float>& b, bool rgbOnly)
{
  double worst = 0;
  for (size_t i = 0; i < a.size(); ++i)
  {
    if (!rgbOnly || i % 4 != 3)
    {
      worst = std::max(worst, static_cast<double>(std::abs(a[i] - b[i])));
    }
  }
  return worst;
}
} // namespace

TEST(VolumeRayCastMapper, DrawsTheRayCastersImageOverTheBackground)
{
  auto image = Ball();
  Scene scene(image);
  const std::vector<float> pixels = scene.Render();
  ASSERT_TRUE(scene.Mapper->GetErrorMessage().empty()) << scene.Mapper->GetErrorMessage();
  const auto& cast = scene.Mapper->GetLastImage();
  ASSERT_EQ(cast.Width, Size);
  ASSERT_EQ(cast.Height, Size);
  // Over black, the window holds the premultiplied colour itself (8 bits).
  std::vector<float> expected(cast.RGBA.begin(), cast.RGBA.end());
  EXPECT_LE(MaxDifference(pixels, expected, true), 1.0 / 255 + 1e-6);
  // The ball is there: the centre is coloured, a corner is not.
  const size_t centre = 4 * (Size / 2 * Size + Size / 2);
  EXPECT_GT(pixels[centre] + pixels[centre + 1] + pixels[centre + 2], 0.1);
  EXPECT_EQ(pixels[0] + pixels[1] + pixels[2], 0.0f);
  EXPECT_GT(scene.Mapper->GetLastCounts().Rays, 0);
}

TEST(VolumeRayCastMapper, RaysEndAtAnOpaqueMeshInFront)
{
  auto image = Ball();
  Scene scene(image);
  AddGreenSphere(scene, 2.0, 0.3); // opaque, in front of the volume, over the image's centre
  scene.Renderer->ResetCameraClippingRange(-2, 2, -2, 2, -2, 2.5);
  const std::vector<float> pixels = scene.Render();
  ASSERT_TRUE(scene.Mapper->GetErrorMessage().empty()) << scene.Mapper->GetErrorMessage();
  // At the centre the mesh is in front: the volume adds nothing to its pure green.
  const size_t centre = 4 * (Size / 2 * Size + Size / 2);
  EXPECT_NEAR(pixels[centre + 0], 0.0, 1.0 / 255);
  EXPECT_NEAR(pixels[centre + 1], 1.0, 1.0 / 255);
  EXPECT_NEAR(pixels[centre + 2], 0.0, 1.0 / 255);
  EXPECT_EQ(scene.Mapper->GetLastImage().RGBA[centre + 3], 0.0f);
}

TEST(VolumeRayCastMapper, AMeshBehindTheVolumeIsSeenThroughIt)
{
  auto image = Ball();
  Scene scene(image);
  AddGreenSphere(scene, -3.0, 1.5); // a big one behind the ball
  scene.Renderer->ResetCameraClippingRange(-2, 2, -2, 2, -4.5, 2);
  const std::vector<float> pixels = scene.Render();
  ASSERT_TRUE(scene.Mapper->GetErrorMessage().empty()) << scene.Mapper->GetErrorMessage();
  const auto& cast = scene.Mapper->GetLastImage();
  const size_t centre = 4 * (Size / 2 * Size + Size / 2);
  const float alpha = cast.RGBA[centre + 3];
  ASSERT_GT(alpha, 0.05f);
  ASSERT_LT(alpha, 0.95f);
  // Premultiplied "over": volume colour + (1 - alpha) * green.
  EXPECT_NEAR(pixels[centre + 1], cast.RGBA[centre + 1] + (1 - alpha) * 1.0, 1.5 / 255);
  EXPECT_NEAR(pixels[centre + 0], cast.RGBA[centre + 0], 1.5 / 255);
}

TEST(VolumeRayCastMapper, IsosurfaceModeWritesItsDepth)
{
  auto image = Ball();
  Scene scene(image);
  scene.Mapper->SetBlendModeToIsoSurface();
  scene.Property->GetIsoSurfaceValues()->SetValue(0, 0.5);
  scene.Property->ShadeOn();
  scene.Render();
  ASSERT_TRUE(scene.Mapper->GetErrorMessage().empty()) << scene.Mapper->GetErrorMessage();
  const std::vector<float> depth = scene.Depth();
  const auto& cast = scene.Mapper->GetLastImage();
  const size_t centre = Size / 2 * Size + Size / 2;
  EXPECT_LT(depth[centre], 1.0f);
  EXPECT_NEAR(depth[centre], cast.Depth[centre], 1e-5);
  EXPECT_EQ(depth[0], 1.0f); // the corner misses the ball: the window's depth is untouched
}

TEST(VolumeRayCastMapper, ReadsEveryBlendModeVTKNames)
{
  auto image = Ball();
  Scene scene(image);
  scene.Mapper->SetBlendModeToMaximumIntensity();
  scene.Render();
  ASSERT_TRUE(scene.Mapper->GetErrorMessage().empty()) << scene.Mapper->GetErrorMessage();
  const size_t centre = Size / 2 * Size + Size / 2;
  EXPECT_NEAR(scene.Mapper->GetLastImage().Value[centre], 1.0, 1e-6); // the ball's density
  EXPECT_TRUE(std::isnan(scene.Mapper->GetLastImage().Value[0]));     // the ray misses the grid

  scene.Mapper->SetBlendModeToAdditive();
  scene.Render();
  EXPECT_NE(scene.Mapper->GetErrorMessage().find("not drawn by the ray caster"), std::string::npos)
    << scene.Mapper->GetErrorMessage();
}

TEST(VolumeRayCastMapper, BadInputIsAnErrorNotACrash)
{
  auto image = Ball(9);
  static_cast<vtkFloatArray*>(image->GetPointData()->GetScalars())
    ->SetValue(40, std::numeric_limits<float>::quiet_NaN());
  Scene scene(image);
  scene.Render();
  EXPECT_NE(scene.Mapper->GetErrorMessage().find("1 NaN or infinite voxels"), std::string::npos)
    << scene.Mapper->GetErrorMessage();

  auto clean = Ball(9);
  Scene empty(clean);
  empty.Opacity->RemoveAllPoints();
  empty.Render();
  EXPECT_NE(empty.Mapper->GetErrorMessage().find("no points"), std::string::npos) << empty.Mapper->GetErrorMessage();
}
