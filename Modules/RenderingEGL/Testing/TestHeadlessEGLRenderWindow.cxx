// The headless EGL window: sizes, resizing, several windows, colour and depth read-back,
// multisampling, factory selection, and failure without any EGL driver.
#include "vtkShadeKitEGLObjectFactory.h"
#include "vtkShadeKitEGLRenderWindow.h"

#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkFloatArray.h"
#include "vtkNew.h"
#include "vtkPlaneSource.h"
#include "vtkPolyDataMapper.h"
#include "vtkProperty.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkSmartPointer.h"
#include "vtkSphereSource.h"
#include "vtkUnsignedCharArray.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <string>

namespace
{
bool ContextExpected()
{
  return std::getenv("SHADEKIT_EXPECT_NO_CONTEXT") == nullptr;
}

// A window with one renderer of a given background and, optionally, an unlit white square that
// covers the middle half of the view at distance `distance` from the camera.
struct Scene
{
  vtkNew<vtkShadeKitEGLRenderWindow> Window;
  vtkNew<vtkRenderer> Renderer;

  Scene(int width, int height, double r, double g, double b, bool withSquare = false, double distance = 5.0)
  {
    this->Window->SetSize(width, height);
    this->Window->SetMultiSamples(0);
    this->Renderer->SetBackground(r, g, b);
    this->Window->AddRenderer(this->Renderer);
    if (withSquare)
    {
      vtkNew<vtkPlaneSource> plane; // 1 x 1, in z = 0, centred on the origin
      vtkNew<vtkPolyDataMapper> mapper;
      mapper->SetInputConnection(plane->GetOutputPort());
      vtkNew<vtkActor> actor;
      actor->SetMapper(mapper);
      actor->GetProperty()->LightingOff();
      actor->GetProperty()->SetColor(1, 1, 1);
      this->Renderer->AddActor(actor);
      vtkCamera* camera = this->Renderer->GetActiveCamera();
      camera->SetPosition(0, 0, distance);
      camera->SetFocalPoint(0, 0, 0);
      camera->SetViewUp(0, 1, 0);
      camera->ParallelProjectionOn();
      camera->SetParallelScale(1.0); // the view is 2 units high: the square covers half of it
      camera->SetClippingRange(1.0, 10.0);
    }
  }

  std::array<int, 3> Pixel(int x, int y)
  {
    vtkNew<vtkUnsignedCharArray> rgb;
    EXPECT_EQ(this->Window->GetPixelData(x, y, x, y, 1, rgb.GetPointer(), 0), VTK_OK);
    return { { rgb->GetValue(0), rgb->GetValue(1), rgb->GetValue(2) } };
  }
};
} // namespace

TEST(HeadlessEGLRenderWindow, RendersBackgroundAtManySizes)
{
  for (auto size : { std::make_pair(1, 1), std::make_pair(3, 7), std::make_pair(640, 480), std::make_pair(2048, 2048),
                     std::make_pair(4000, 30) })
  {
    Scene scene(size.first, size.second, 0.25, 0.5, 1.0);
    scene.Window->Render();
    EXPECT_EQ(scene.Window->GetSize()[0], size.first);
    EXPECT_EQ(scene.Window->GetSize()[1], size.second);
    vtkNew<vtkUnsignedCharArray> rgb;
    ASSERT_EQ(scene.Window->GetPixelData(0, 0, size.first - 1, size.second - 1, 1, rgb.GetPointer(), 0), VTK_OK);
    ASSERT_EQ(rgb->GetNumberOfTuples(), static_cast<vtkIdType>(size.first) * size.second);
    const vtkIdType last = rgb->GetNumberOfTuples() - 1;
    for (vtkIdType i : { vtkIdType(0), last / 2, last })
    {
      EXPECT_EQ(rgb->GetTypedComponent(i, 0), 64) << size.first << "x" << size.second;
      EXPECT_EQ(rgb->GetTypedComponent(i, 1), 128);
      EXPECT_EQ(rgb->GetTypedComponent(i, 2), 255);
    }
  }
}

TEST(HeadlessEGLRenderWindow, ResizesAfterFirstRender)
{
  Scene scene(64, 64, 0, 0, 0, true);
  scene.Window->Render();
  EXPECT_EQ(scene.Pixel(32, 32)[0], 255);
  scene.Window->SetSize(300, 120);
  scene.Window->Render();
  vtkNew<vtkUnsignedCharArray> rgb;
  ASSERT_EQ(scene.Window->GetPixelData(0, 0, 299, 119, 1, rgb.GetPointer(), 0), VTK_OK);
  EXPECT_EQ(rgb->GetNumberOfTuples(), 300 * 120);
  EXPECT_EQ(scene.Pixel(150, 60)[0], 255); // the square is still in the middle
  EXPECT_EQ(scene.Pixel(150, 5)[0], 0);    // and background below it
  EXPECT_EQ(scene.Pixel(5, 60)[0], 0);     // and beside it
}

TEST(HeadlessEGLRenderWindow, TwoWindowsKeepTheirOwnContexts)
{
  Scene red(32, 32, 1, 0, 0);
  Scene green(48, 16, 0, 1, 0, true);
  for (int round = 0; round < 3; ++round)
  {
    red.Window->Render();
    green.Window->Render();
    EXPECT_EQ(red.Pixel(5, 5), (std::array<int, 3>{ { 255, 0, 0 } }));
    EXPECT_EQ(green.Pixel(1, 1), (std::array<int, 3>{ { 0, 255, 0 } }));
    EXPECT_EQ(green.Pixel(24, 8), (std::array<int, 3>{ { 255, 255, 255 } }));
  }
  EXPECT_NE(red.Window->GetGenericContext(), green.Window->GetGenericContext());
}

TEST(HeadlessEGLRenderWindow, CreatesAndDestroysManyWindows)
{
  for (int i = 0; i < 25; ++i)
  {
    Scene scene(16 + i, 16, 0, 0, 1, i % 2 == 0);
    scene.Window->Render();
    EXPECT_EQ(scene.Pixel(0, 0)[2], 255) << "window " << i;
  }
  // A window that outlives a destroyed one still renders (they share the EGL display).
  Scene survivor(16, 16, 1, 1, 0);
  survivor.Window->Render();
  {
    Scene temporary(16, 16, 0, 1, 1);
    temporary.Window->Render();
  }
  survivor.Window->Render();
  EXPECT_EQ(survivor.Pixel(8, 8), (std::array<int, 3>{ { 255, 255, 0 } }));
}

TEST(HeadlessEGLRenderWindow, ReadsColourAsFloatAndBytes)
{
  Scene scene(20, 10, 0.5, 0.25, 0.75);
  scene.Renderer->SetBackgroundAlpha(1.0);
  scene.Window->Render();
  vtkNew<vtkFloatArray> rgba;
  ASSERT_EQ(scene.Window->GetRGBAPixelData(0, 0, 19, 9, 1, rgba.GetPointer(), 0), VTK_OK);
  ASSERT_EQ(rgba->GetNumberOfTuples(), 200);
  EXPECT_NEAR(rgba->GetTypedComponent(0, 0), 0.5, 1.0 / 255);
  EXPECT_NEAR(rgba->GetTypedComponent(0, 1), 0.25, 1.0 / 255);
  EXPECT_NEAR(rgba->GetTypedComponent(0, 2), 0.75, 1.0 / 255);
  EXPECT_FLOAT_EQ(rgba->GetTypedComponent(199, 3), 1.0f);
  vtkNew<vtkUnsignedCharArray> bytes;
  ASSERT_EQ(scene.Window->GetRGBACharPixelData(0, 0, 19, 9, 1, bytes.GetPointer(), 0), VTK_OK);
  EXPECT_EQ(bytes->GetNumberOfComponents(), 4);
  EXPECT_EQ(bytes->GetTypedComponent(5, 0), 128);
}

TEST(HeadlessEGLRenderWindow, ReadsDepthOfAKnownPlane)
{
  // Square at distance 5 with near 1 and far 10, orthographic: depth is linear in distance.
  Scene scene(64, 64, 0, 0, 0, true, 5.0);
  scene.Window->Render();
  float centre = -1, corner = -1;
  ASSERT_EQ(scene.Window->GetZbufferData(32, 32, 32, 32, &centre), VTK_OK);
  ASSERT_EQ(scene.Window->GetZbufferData(0, 0, 0, 0, &corner), VTK_OK);
  EXPECT_NEAR(centre, (5.0 - 1.0) / (10.0 - 1.0), 1e-4);
  EXPECT_FLOAT_EQ(corner, 1.0f); // cleared, nothing drawn
}

TEST(HeadlessEGLRenderWindow, MultisamplesWhenAsked)
{
  // A sphere's silhouette: without multisampling every pixel is pure white or black, with it
  // edge pixels take intermediate values.
  auto countEdgePixels = [](int samples)
  {
    vtkNew<vtkShadeKitEGLRenderWindow> window;
    window->SetSize(64, 64);
    window->SetMultiSamples(samples);
    vtkNew<vtkRenderer> renderer;
    window->AddRenderer(renderer);
    vtkNew<vtkSphereSource> sphere;
    sphere->SetThetaResolution(32);
    sphere->SetPhiResolution(32);
    vtkNew<vtkPolyDataMapper> mapper;
    mapper->SetInputConnection(sphere->GetOutputPort());
    vtkNew<vtkActor> actor;
    actor->SetMapper(mapper);
    actor->GetProperty()->LightingOff();
    actor->GetProperty()->SetColor(1, 1, 1);
    renderer->AddActor(actor);
    window->Render();
    vtkNew<vtkUnsignedCharArray> rgb;
    EXPECT_EQ(window->GetPixelData(0, 0, 63, 63, 1, rgb.GetPointer(), 0), VTK_OK);
    int intermediate = 0;
    for (vtkIdType i = 0; i < rgb->GetNumberOfTuples(); ++i)
    {
      const int v = rgb->GetTypedComponent(i, 0);
      intermediate += (v > 0 && v < 255) ? 1 : 0;
    }
    return intermediate;
  };
  EXPECT_EQ(countEdgePixels(0), 0);
  EXPECT_GT(countEdgePixels(4), 20);
}

TEST(HeadlessEGLRenderWindow, StaysOffscreenWhenAskedToShow)
{
  // Programs written for an X window call SetOffScreenRendering(0) or ShowWindowOn().
  Scene scene(16, 16, 1, 0, 1);
  scene.Window->SetOffScreenRendering(0);
  scene.Window->ShowWindowOn();
  EXPECT_TRUE(scene.Window->GetUseOffScreenBuffers());
  EXPECT_FALSE(scene.Window->GetShowWindow());
  scene.Window->Render();
  EXPECT_EQ(scene.Pixel(8, 8), (std::array<int, 3>{ { 255, 0, 255 } }));
}

TEST(HeadlessEGLRenderWindow, ReportsTheBitDepthsItDrawsWith)
{
  // vtkHardwareSelector (picking) refuses a window that reports no colour bits.
  Scene scene(16, 16, 0, 0, 0);
  for (int frame = 0; frame < 2; ++frame) // before and after the first render
  {
    int rgba[4] = { 0, 0, 0, 0 };
    scene.Window->GetColorBufferSizes(rgba);
    EXPECT_EQ(rgba[0], 8) << "frame " << frame;
    EXPECT_EQ(rgba[1], 8);
    EXPECT_EQ(rgba[2], 8);
    EXPECT_EQ(rgba[3], 8);
    EXPECT_GE(scene.Window->GetDepthBufferSize(), 24);
    scene.Window->Render();
  }
}

TEST(HeadlessEGLRenderWindow, ReportsItsContext)
{
  vtkNew<vtkShadeKitEGLRenderWindow> window;
  ASSERT_TRUE(window->EnsureContext());
  EXPECT_FALSE(window->GetEGLPlatform().empty());
  EXPECT_FALSE(window->GetEGLVersion().empty());
  EXPECT_EQ(window->SupportsOpenGL(), 1);
  EXPECT_TRUE(window->IsCurrent());
  window->ReleaseCurrent();
  EXPECT_FALSE(window->IsCurrent());
  window->Finalize(); // releases the context; a later render makes a new one
  EXPECT_EQ(window->GetGenericContext(), nullptr);
  window->SetSize(8, 8);
  window->Render();
  EXPECT_NE(window->GetGenericContext(), nullptr);
}

// Run by ctest once per environment (see CMakeLists.txt); skipped when run by hand.
TEST(FactorySelection, ReturnsExpectedClass)
{
  const char* expected = std::getenv("SHADEKIT_EXPECT_WINDOW");
  if (!expected)
  {
    GTEST_SKIP() << "needs SHADEKIT_EXPECT_WINDOW (set by ctest for each environment)";
  }
  auto window = vtkSmartPointer<vtkRenderWindow>::New();
  ASSERT_NE(window, nullptr);
  EXPECT_STREQ(window->GetClassName(), expected);
  EXPECT_EQ(vtkShadeKitEGLObjectFactory::HeadlessWindowWanted(), std::string(expected) == "vtkShadeKitEGLRenderWindow");
}

// Run by ctest with no EGL vendor library; skipped otherwise.
TEST(ContextFailure, ReportsEveryPlatformAndRendersNothing)
{
  if (ContextExpected())
  {
    GTEST_SKIP() << "needs SHADEKIT_EXPECT_NO_CONTEXT (set by ctest with no EGL driver)";
  }
  vtkNew<vtkShadeKitEGLRenderWindow> window;
  window->GlobalWarningDisplayOff();
  window->SetSize(16, 16);
  vtkNew<vtkRenderer> renderer;
  window->AddRenderer(renderer);
  EXPECT_FALSE(window->EnsureContext());
  const std::string attempts = window->GetContextAttempts();
  EXPECT_NE(attempts.find("device"), std::string::npos) << attempts;
  EXPECT_NE(attempts.find("surfaceless"), std::string::npos) << attempts;
  EXPECT_NE(attempts.find("default"), std::string::npos) << attempts;
  window->Render(); // must not crash
  EXPECT_EQ(window->SupportsOpenGL(), 0);
  vtkNew<vtkUnsignedCharArray> rgb;
  EXPECT_EQ(window->GetPixelData(0, 0, 15, 15, 1, rgb.GetPointer(), 0), VTK_ERROR);
  float depth = 0;
  EXPECT_EQ(window->GetZbufferData(0, 0, 0, 0, &depth), VTK_ERROR);
}

// Run by ctest with SHADEKIT_EGL_PLATFORM set: the window uses that platform and renders.
TEST(PlatformChoice, UsesTheRequestedPlatform)
{
  const char* platform = std::getenv("SHADEKIT_EGL_PLATFORM");
  if (!platform)
  {
    GTEST_SKIP() << "needs SHADEKIT_EGL_PLATFORM (set by ctest)";
  }
  Scene scene(8, 8, 0, 1, 0);
  scene.Window->Render();
  EXPECT_EQ(scene.Window->GetEGLPlatform(), platform) << scene.Window->GetContextAttempts();
  EXPECT_EQ(scene.Pixel(4, 4)[1], 255);
}
