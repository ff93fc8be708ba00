// What real VTK applications do with a window, on the headless EGL window (DISPLAY unset):
// several renderers in viewports, text and a scalar bar, a magnified screenshot, an interactor.
#include "vtkActor.h"
#include "vtkNew.h"
#include "vtkPolyDataMapper.h"
#include "vtkProperty.h"
#include "vtkRenderWindow.h"
#include "vtkRenderWindowInteractor.h"
#include "vtkRenderer.h"
#include "vtkScalarBarActor.h"
#include "vtkLookupTable.h"
#include "vtkSphereSource.h"
#include "vtkTextActor.h"
#include "vtkTextProperty.h"
#include "vtkImageData.h"
#include "vtkUnsignedCharArray.h"
#include "vtkWindowToImageFilter.h"

#include <gtest/gtest.h>

#include <array>
#include <string>

namespace
{
// The colour at (x, y) of the window's back buffer.
std::array<int, 3> Pixel(vtkRenderWindow* window, int x, int y)
{
  vtkNew<vtkUnsignedCharArray> rgb;
  window->GetPixelData(x, y, x, y, 0, rgb, 0);
  return { rgb->GetValue(0), rgb->GetValue(1), rgb->GetValue(2) };
}
} // namespace

TEST(RealApplications, SeveralRenderersInViewports)
{
  vtkNew<vtkRenderWindow> window;
  ASSERT_EQ(std::string(window->GetClassName()), "vtkHeadlessEGLRenderWindow");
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
  vtkNew<vtkWindowToImageFilter> grab;
  grab->SetInput(window);
  grab->SetScale(3);
  grab->ReadFrontBufferOff();
  grab->Update();
  int dims[3];
  grab->GetOutput()->GetDimensions(dims);
  EXPECT_EQ(dims[0], 360);
  EXPECT_EQ(dims[1], 240);
  // The corner is background and the centre is the sphere, at the magnified size too.
  auto* pixels = static_cast<unsigned char*>(grab->GetOutput()->GetScalarPointer(2, 2, 0));
  EXPECT_NEAR(pixels[1], 128, 1);
  pixels = static_cast<unsigned char*>(grab->GetOutput()->GetScalarPointer(180, 120, 0));
  EXPECT_GT(pixels[0], 100);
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
