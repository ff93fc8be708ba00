// What real VTK applications do with a window, on the headless EGL window (DISPLAY unset): several
// renderers in viewports, text and a scalar bar, translucent and textured actors with depth
// peeling, the GPU volume ray caster, FXAA and multisampling, magnified and large screenshots,
// resizing, an interactor, several windows made and destroyed. Linked against VTK alone, it gets
// ShadeKit's window only from the VTK_AUTOLOAD_PATH plugin, as an unmodified program does.
#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkCellArray.h"
#include "vtkColorTransferFunction.h"
#include "vtkGPUVolumeRayCastMapper.h"
#include "vtkImageData.h"
#include "vtkLookupTable.h"
#include "vtkNew.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPlaneSource.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkPolyDataMapper.h"
#include "vtkProperty.h"
#include "vtkRenderWindow.h"
#include "vtkRenderWindowInteractor.h"
#include "vtkRenderer.h"
#include "vtkRendererCollection.h"
#include "vtkScalarBarActor.h"
#include "vtkSmartPointer.h"
#include "vtkSphereSource.h"
#include "vtkTextActor.h"
#include "vtkTextProperty.h"
#include "vtkTexture.h"
#include "vtkUnsignedCharArray.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"
#include "vtkWindowToImageFilter.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <string>
#include <vector>

namespace
{
// The colour at (x, y) of the window's back buffer.
std::array<int, 3> Pixel(vtkRenderWindow* window, int x, int y)
{
  vtkNew<vtkUnsignedCharArray> rgb;
  window->GetPixelData(x, y, x, y, 0, rgb, 0);
  return { rgb->GetValue(0), rgb->GetValue(1), rgb->GetValue(2) };
}

// A screenshot of the window's back buffer at `scale` times its size (tiled when above 1), as
// applications take it.
vtkSmartPointer<vtkImageData> Screenshot(vtkRenderWindow* window, int scale)
{
  vtkNew<vtkWindowToImageFilter> grab;
  grab->SetInput(window);
  grab->SetScale(scale);
  grab->ReadFrontBufferOff();
  grab->Update();
  return grab->GetOutput();
}

std::array<int, 2> Size(vtkImageData* image)
{
  return { image->GetDimensions()[0], image->GetDimensions()[1] };
}

std::array<int, 3> Pixel(vtkImageData* image, int x, int y)
{
  const auto* p = static_cast<unsigned char*>(image->GetScalarPointer(x, y, 0));
  return { p[0], p[1], p[2] };
}
} // namespace

TEST(RealApplications, SeveralRenderersInViewports)
{
  vtkNew<vtkRenderWindow> window;
  ASSERT_EQ(std::string(window->GetClassName()), "vtkShadeKitEGLRenderWindow");
  window->SetSize(200, 100);
  window->SetMultiSamples(0);
  const double backgrounds[2][3] = { { 1, 0, 0 }, { 0, 0, 1 } };
  for (int i = 0; i < 2; ++i)
  {
    vtkNew<vtkRenderer> renderer;
    renderer->SetViewport(0.5 * i, 0, 0.5 * (i + 1), 1);
    renderer->SetBackground(backgrounds[i][0], backgrounds[i][1], backgrounds[i][2]);
    window->AddRenderer(renderer);
  }
  window->Render();
  EXPECT_EQ(Pixel(window, 10, 10), (std::array<int, 3>{ 255, 0, 0 }));
  EXPECT_EQ(Pixel(window, 190, 10), (std::array<int, 3>{ 0, 0, 255 }));
}

TEST(RealApplications, TextAndAScalarBar)
{
  vtkNew<vtkRenderWindow> window;
  window->SetSize(200, 200);
  window->SetMultiSamples(0);
  vtkNew<vtkRenderer> renderer;
  window->AddRenderer(renderer);
  vtkNew<vtkTextActor> text;
  text->SetInput("ShadeKit");
  text->GetTextProperty()->SetFontSize(40);
  text->GetTextProperty()->SetColor(1, 1, 1);
  text->SetDisplayPosition(10, 150);
  renderer->AddActor2D(text);
  vtkNew<vtkLookupTable> table;
  table->Build();
  vtkNew<vtkScalarBarActor> bar;
  bar->SetLookupTable(table);
  bar->SetPosition(0.7, 0.05);
  bar->SetWidth(0.25);
  bar->SetHeight(0.6);
  renderer->AddActor2D(bar);
  window->Render();
  vtkNew<vtkUnsignedCharArray> rgb;
  window->GetPixelData(0, 0, 199, 199, 0, rgb, 0);
  int textPixels = 0, barPixels = 0;
  for (int y = 0; y < 200; ++y)
  {
    for (int x = 0; x < 200; ++x)
    {
      const unsigned char* p = rgb->GetPointer(3 * (y * 200 + x));
      const bool lit = p[0] + p[1] + p[2] > 0;
      textPixels += lit && y >= 150 && x < 140 ? 1 : 0;
      barPixels += lit && x >= 140 && y < 130 ? 1 : 0;
    }
  }
  EXPECT_GT(textPixels, 100) << "the text shows";
  EXPECT_GT(barPixels, 500) << "the scalar bar shows";
}

TEST(RealApplications, AMagnifiedScreenshotIsTiled)
{
  vtkNew<vtkRenderWindow> window;
  window->SetSize(120, 80);
  window->SetMultiSamples(0);
  vtkNew<vtkRenderer> renderer;
  renderer->SetBackground(0, 0.5, 0);
  vtkNew<vtkSphereSource> sphere;
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputConnection(sphere->GetOutputPort());
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  renderer->AddActor(actor);
  window->AddRenderer(renderer);
  window->Render();
  auto shot = Screenshot(window, 3);
  EXPECT_EQ(Size(shot), (std::array<int, 2>{ 360, 240 }));
  // The corner is background and the centre is the sphere, at the magnified size too.
  EXPECT_NEAR(Pixel(shot, 2, 2)[1], 128, 1);
  EXPECT_GT(Pixel(shot, 180, 120)[0], 100);
  int size[2] = { window->GetSize()[0], window->GetSize()[1] };
  EXPECT_EQ(size[0], 120) << "the window is back to its size";
}

TEST(RealApplications, AnInteractorOnTheHeadlessWindow)
{
  // VTK's X interactor would crash without a display; the factory gives a generic one whose
  // Start() returns at once.
  vtkNew<vtkRenderWindow> window;
  window->SetSize(64, 64);
  vtkNew<vtkRenderer> renderer;
  window->AddRenderer(renderer);
  vtkNew<vtkRenderWindowInteractor> interactor;
  EXPECT_EQ(std::string(interactor->GetClassName()), "vtkGenericRenderWindowInteractor");
  interactor->SetRenderWindow(window);
  interactor->Initialize();
  window->Render();
  interactor->Start();
  SUCCEED() << "Start() returned";
}

namespace
{
// A parallel view of the square [-1, 1]^2 of the plane z = 0, from z = 5.
void LookAtTheUnitSquare(vtkRenderer* renderer)
{
  vtkCamera* camera = renderer->GetActiveCamera();
  camera->SetPosition(0, 0, 5);
  camera->SetFocalPoint(0, 0, 0);
  camera->SetViewUp(0, 1, 0);
  camera->ParallelProjectionOn();
  camera->SetParallelScale(1.0);
  camera->SetClippingRange(1.0, 10.0);
}

// An unlit quad [x0, x1] x [y0, y1] at height z: its colour shows unchanged (ambient 1,
// diffuse 0), so that blending can be computed exactly.
vtkSmartPointer<vtkActor> UnlitQuad(double x0, double x1, double y0, double y1, double z, const double colour[3],
                                    double opacity)
{
  vtkNew<vtkPlaneSource> plane;
  plane->SetOrigin(x0, y0, z);
  plane->SetPoint1(x1, y0, z);
  plane->SetPoint2(x0, y1, z);
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputConnection(plane->GetOutputPort());
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  actor->GetProperty()->SetColor(colour[0], colour[1], colour[2]);
  actor->GetProperty()->SetAmbient(1.0);
  actor->GetProperty()->SetDiffuse(0.0);
  actor->GetProperty()->SetOpacity(opacity);
  return actor;
}

// How many pixels of the window are neither the background's nor the shape's colour, in red
// (the shapes below are white on black): the anti-aliased edge.
int IntermediatePixels(vtkRenderWindow* window)
{
  vtkNew<vtkUnsignedCharArray> rgb;
  const int* size = window->GetSize();
  window->GetPixelData(0, 0, size[0] - 1, size[1] - 1, 0, rgb, 0);
  int count = 0;
  for (vtkIdType i = 0; i < rgb->GetNumberOfTuples(); ++i)
  {
    const int v = rgb->GetTypedComponent(i, 0);
    count += v > 8 && v < 247 ? 1 : 0;
  }
  return count;
}

// A window of one renderer, of the given size, samples and background, showing a white triangle
// at a slant, unlit: every edge pixel is either fully in or out unless something anti-aliases it.
vtkSmartPointer<vtkRenderWindow> SlantedTriangleWindow(int width, int height, int samples = 0,
                                                       std::array<double, 3> background = { 0, 0, 0 })
{
  auto window = vtkSmartPointer<vtkRenderWindow>::New();
  window->SetSize(width, height);
  window->SetMultiSamples(samples);
  vtkNew<vtkRenderer> renderer;
  renderer->SetBackground(background.data());
  window->AddRenderer(renderer);
  vtkNew<vtkPoints> points;
  points->InsertNextPoint(-0.8, -0.7, 0);
  points->InsertNextPoint(0.9, -0.3, 0);
  points->InsertNextPoint(-0.2, 0.85, 0);
  vtkNew<vtkCellArray> triangles;
  const vtkIdType corners[3] = { 0, 1, 2 };
  triangles->InsertNextCell(3, corners);
  vtkNew<vtkPolyData> triangle;
  triangle->SetPoints(points);
  triangle->SetPolys(triangles);
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputData(triangle);
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  actor->GetProperty()->LightingOff();
  actor->GetProperty()->SetColor(1, 1, 1);
  renderer->AddActor(actor);
  LookAtTheUnitSquare(renderer);
  return window;
}
} // namespace

namespace
{
// A 2 x 2 texture of nearest texels: (0, 0) and (1, 1) one colour, the other two another.
vtkSmartPointer<vtkTexture> Checker(const unsigned char even[3], const unsigned char odd[3])
{
  vtkNew<vtkImageData> image;
  image->SetDimensions(2, 2, 1);
  image->AllocateScalars(VTK_UNSIGNED_CHAR, 3);
  for (int i = 0; i < 4; ++i)
  {
    const unsigned char* colour = (i % 2 == i / 2) ? even : odd;
    std::copy(colour, colour + 3, static_cast<unsigned char*>(image->GetScalarPointer(i % 2, i / 2, 0)));
  }
  auto texture = vtkSmartPointer<vtkTexture>::New();
  texture->SetInputData(image);
  texture->InterpolateOff();
  return texture;
}

::testing::AssertionResult Near(std::array<int, 3> got, std::array<double, 3> want)
{
  for (int c = 0; c < 3; ++c)
  {
    if (std::abs(got[c] - want[c]) > 3.0)
    {
      return ::testing::AssertionFailure() << "(" << got[0] << ", " << got[1] << ", " << got[2] << ") instead of ("
                                           << want[0] << ", " << want[1] << ", " << want[2] << ")";
    }
  }
  return ::testing::AssertionSuccess();
}
} // namespace

TEST(RealApplications, TranslucentAndTexturedActorsWithDepthPeeling)
{
  // A red translucent quad in front of a textured translucent one (a blue and grey checker on
  // white), both at opacity 0.5, over the black background; the red one is added first, so
  // blending in actor order would composite them the wrong way round. Depth peeling sorts them:
  // where they overlap the colour is 0.5 red + 0.25 texel. Above them, an opaque textured floor.
  // (Not behind them: there VTK 9.1's dual depth peeling drops the farther translucent layer, in
  // VTK's own X window too, on this Mesa.)
  vtkNew<vtkRenderWindow> window;
  window->SetSize(200, 200);
  window->SetMultiSamples(0);
  window->SetAlphaBitPlanes(1);
  vtkNew<vtkRenderer> renderer;
  renderer->SetUseDepthPeeling(1);
  renderer->SetMaximumNumberOfPeels(8);
  renderer->SetOcclusionRatio(0.0);
  window->AddRenderer(renderer);
  const unsigned char green[3] = { 0, 200, 0 }, grey[3] = { 200, 200, 200 }, blue[3] = { 0, 0, 200 };
  const double white[3] = { 1, 1, 1 }, red[3] = { 1, 0, 0 };
  auto floor = UnlitQuad(-1, 1, 0.1, 1, -0.5, white, 1.0);
  floor->SetTexture(Checker(green, grey));
  renderer->AddActor(floor);
  renderer->AddActor(UnlitQuad(-0.8, 0.2, -0.9, -0.1, 0.1, red, 0.5));
  auto textured = UnlitQuad(-0.2, 0.8, -0.9, -0.1, 0.0, white, 0.5);
  textured->SetTexture(Checker(blue, grey));
  renderer->AddActor(textured);
  LookAtTheUnitSquare(renderer);
  window->Render();

  EXPECT_TRUE(renderer->GetLastRenderingUsedDepthPeeling());
  // Pixel (x, y) is at (x / 100 - 1, y / 100 - 1); the textured quad's texels meet at x = 0.3
  // and y = -0.5, the floor's at x = 0 and y = 0.55.
  EXPECT_TRUE(Near(Pixel(window, 90, 30), { 127.5, 0, 50 })) << "overlap, blue texel";
  EXPECT_TRUE(Near(Pixel(window, 90, 70), { 177.5, 50, 50 })) << "overlap, grey texel";
  EXPECT_TRUE(Near(Pixel(window, 50, 50), { 127.5, 0, 0 })) << "red alone";
  EXPECT_TRUE(Near(Pixel(window, 150, 30), { 100, 100, 100 })) << "textured alone, grey texel";
  EXPECT_TRUE(Near(Pixel(window, 150, 70), { 0, 0, 100 })) << "textured alone, blue texel";
  EXPECT_TRUE(Near(Pixel(window, 50, 130), { 0, 200, 0 })) << "floor, lower left texel";
  EXPECT_TRUE(Near(Pixel(window, 50, 180), { 200, 200, 200 })) << "floor, upper left texel";
}

TEST(RealApplications, GPUVolumeRayCaster)
{
  // A ball of opaque orange in a 32^3 grid of distances from its centre, ray cast on the GPU.
  vtkNew<vtkRenderWindow> window;
  window->SetSize(120, 120);
  window->SetMultiSamples(0);
  vtkNew<vtkRenderer> renderer;
  window->AddRenderer(renderer);
  vtkNew<vtkImageData> grid;
  grid->SetDimensions(32, 32, 32);
  grid->SetSpacing(1.0 / 31, 1.0 / 31, 1.0 / 31);
  grid->SetOrigin(-0.5, -0.5, -0.5);
  grid->AllocateScalars(VTK_FLOAT, 1);
  auto* distance = static_cast<float*>(grid->GetScalarPointer());
  for (int k = 0; k < 32; ++k)
  {
    for (int j = 0; j < 32; ++j)
    {
      for (int i = 0; i < 32; ++i)
      {
        const double x = i / 31.0 - 0.5, y = j / 31.0 - 0.5, z = k / 31.0 - 0.5;
        *distance++ = static_cast<float>(std::sqrt(x * x + y * y + z * z));
      }
    }
  }
  vtkNew<vtkGPUVolumeRayCastMapper> mapper;
  mapper->SetInputData(grid);
  vtkNew<vtkColorTransferFunction> colour;
  colour->AddRGBPoint(0.0, 1.0, 0.5, 0.0);
  colour->AddRGBPoint(1.0, 1.0, 0.5, 0.0);
  vtkNew<vtkPiecewiseFunction> opacity;
  opacity->AddPoint(0.0, 1.0);
  opacity->AddPoint(0.3, 1.0);
  opacity->AddPoint(0.31, 0.0);
  opacity->AddPoint(1.0, 0.0);
  vtkNew<vtkVolumeProperty> property;
  property->SetColor(colour);
  property->SetScalarOpacity(opacity);
  property->ShadeOff();
  vtkNew<vtkVolume> volume;
  volume->SetMapper(mapper);
  volume->SetProperty(property);
  renderer->AddVolume(volume);
  renderer->ResetCamera();
  window->Render();

  EXPECT_STREQ(mapper->GetClassName(), "vtkOpenGLGPUVolumeRayCastMapper");
  const auto centre = Pixel(window, 60, 60);
  EXPECT_NEAR(centre[0], 255, 3) << "the ball shows in its colour";
  EXPECT_NEAR(centre[1], 128, 3);
  EXPECT_NEAR(centre[2], 0, 3);
  EXPECT_EQ(Pixel(window, 2, 2), (std::array<int, 3>{ 0, 0, 0 })) << "the corner is background";
}

TEST(RealApplications, FXAA)
{
  auto window = SlantedTriangleWindow(160, 160);
  window->Render();
  const int aliased = IntermediatePixels(window);
  window->GetRenderers()->GetFirstRenderer()->UseFXAAOn();
  window->Render();
  const int smoothed = IntermediatePixels(window);
  EXPECT_LT(aliased, 5);
  EXPECT_GT(smoothed, 100) << "FXAA blends the triangle's edges (aliased: " << aliased << ")";
}

TEST(RealApplications, Multisampling)
{
  // VTK's default asks for 8 samples; a driver that has fewer gives its most (llvmpipe: 4).
  int edge[2] = { 0, 0 };
  for (int samples : { 0, 8 })
  {
    auto window = SlantedTriangleWindow(160, 160, samples);
    window->Render();
    edge[samples ? 1 : 0] = IntermediatePixels(window);
    if (samples)
    {
      EXPECT_GE(window->GetMultiSamples(), 2);
      EXPECT_LE(window->GetMultiSamples(), samples);
    }
  }
  EXPECT_LT(edge[0], 5);
  EXPECT_GT(edge[1], 100) << "8 samples per pixel smooth the triangle's edges";
}

TEST(RealApplications, LargeWindowAndLargeScreenshot)
{
  // Bigger than any usual screen, and a 2x screenshot of it: 6000 x 4000 pixels.
  auto window = SlantedTriangleWindow(3000, 2000, 0, { 0, 0.5, 0 });
  window->Render();
  EXPECT_EQ(Pixel(window, 2999, 1999), (std::array<int, 3>{ 0, 128, 0 }));
  EXPECT_EQ(Pixel(window, 1500, 1000), (std::array<int, 3>{ 255, 255, 255 }));
  auto shot = Screenshot(window, 2);
  ASSERT_EQ(Size(shot), (std::array<int, 2>{ 6000, 4000 }));
  EXPECT_EQ(Pixel(shot, 5999, 3999), (std::array<int, 3>{ 0, 128, 0 }));
  EXPECT_EQ(Pixel(shot, 3000, 2000), (std::array<int, 3>{ 255, 255, 255 }));
  // Either side of the triangle's left corner (-0.8, -0.7), in a view 3 wide and 2 high: every
  // tile is joined in its place.
  EXPECT_EQ(Pixel(shot, 1000, 1000), (std::array<int, 3>{ 0, 128, 0 })) << "(-1, 0), left of it";
  EXPECT_EQ(Pixel(shot, 1700, 800), (std::array<int, 3>{ 255, 255, 255 })) << "(-0.65, -0.6), inside";
}

TEST(RealApplications, ResizeAfterTheFirstRender)
{
  auto window = SlantedTriangleWindow(100, 100, 0, { 0, 0.5, 0 });
  window->Render();
  for (auto size : { std::make_pair(400, 300), std::make_pair(80, 60), std::make_pair(333, 77) })
  {
    window->SetSize(size.first, size.second);
    window->Render();
    EXPECT_EQ(Size(Screenshot(window, 1)), (std::array<int, 2>{ size.first, size.second }));
    // The far corner is cleared to the background, and the view's centre is the triangle's.
    EXPECT_EQ(Pixel(window, size.first - 1, size.second - 1), (std::array<int, 3>{ 0, 128, 0 }))
      << size.first << " x " << size.second;
    EXPECT_EQ(Pixel(window, size.first / 2, size.second / 2), (std::array<int, 3>{ 255, 255, 255 }));
  }
}

TEST(RealApplications, SeveralWindowsCreatedAndDestroyedRepeatedly)
{
  // Three windows at a time, each with its own actor and background, rendered in turn and then
  // destroyed, ten times over: each keeps its own context, and none leaves anything behind
  // that spoils the next.
  for (int round = 0; round < 10; ++round)
  {
    std::vector<vtkSmartPointer<vtkRenderWindow>> windows;
    for (int w = 0; w < 3; ++w)
    {
      windows.push_back(SlantedTriangleWindow(64 + 8 * w, 48, 0, { double(w == 0), double(w == 1), double(w == 2) }));
    }
    for (int pass = 0; pass < 2; ++pass)
    {
      for (auto& window : windows)
      {
        window->Render();
      }
    }
    for (int w = 0; w < 3; ++w)
    {
      const int* size = windows[w]->GetSize();
      EXPECT_EQ(Pixel(windows[w], size[0] - 1, size[1] - 1),
                (std::array<int, 3>{ 255 * (w == 0), 255 * (w == 1), 255 * (w == 2) }))
        << "round " << round << ", window " << w;
      EXPECT_EQ(Pixel(windows[w], size[0] / 2, size[1] / 2), (std::array<int, 3>{ 255, 255, 255 }));
    }
  }
}
