// vtkShadeKitOutputWindow: VTK's errors and warnings are kept, one line each, not printed.
#include "vtkShadeKitOutputWindow.h"
#include "vtkShadeKitStderrCapture.h"

#include "vtkNew.h"
#include "vtkObject.h"
#include "vtkObjectFactory.h"

#include <gtest/gtest.h>

namespace
{
class Noisy : public vtkObject
{
public:
  static Noisy* New();
  vtkTypeMacro(Noisy, vtkObject);
  void Complain() { vtkErrorMacro(<< "the file is broken\nat line 2"); }
  void Warn() { vtkWarningMacro(<< "odd value"); }
};
vtkStandardNewMacro(Noisy);
} // namespace

TEST(OutputWindow, KeepsVTKMessagesAsSingleLines)
{
  vtkShadeKitOutputWindow* window = vtkShadeKitOutputWindow::Install();
  ASSERT_EQ(vtkOutputWindow::GetInstance(), window);
  EXPECT_EQ(vtkShadeKitOutputWindow::Install(), window); // once per process
  window->Clear();
  testing::internal::CaptureStderr();
  vtkNew<Noisy> noisy;
  noisy->Complain();
  noisy->Warn();
  const std::string printed = testing::internal::GetCapturedStderr();
  EXPECT_EQ(printed, "");
  ASSERT_EQ(window->GetLines().size(), 2u) << window->GetText();
  EXPECT_EQ(window->GetLines()[0], "vtk error: Noisy: the file is broken at line 2");
  EXPECT_EQ(window->GetLines()[1], "vtk warning: Noisy: odd value");
}

TEST(OutputWindow, EchoesWhenVerbose)
{
  vtkShadeKitOutputWindow* window = vtkShadeKitOutputWindow::Install();
  window->Clear();
  window->SetEcho(true);
  testing::internal::CaptureStderr();
  vtkNew<Noisy> noisy;
  noisy->Warn();
  const std::string printed = testing::internal::GetCapturedStderr();
  window->SetEcho(false);
  EXPECT_EQ(printed, "vtk warning: Noisy: odd value\n");
}

TEST(OutputWindow, KeepsTheFirstThousandOfAFlood)
{
  vtkShadeKitOutputWindow* window = vtkShadeKitOutputWindow::Install();
  window->Clear();
  vtkNew<Noisy> noisy;
  for (int i = 0; i < 5000; ++i)
  {
    noisy->Warn();
  }
  EXPECT_EQ(window->GetLines().size(), vtkShadeKitOutputWindow::MaximumLines);
  EXPECT_NE(window->GetText().find("(4000 more messages)"), std::string::npos);
}

TEST(StderrCapture, KeepsWhatALibraryPrintsItself)
{
  vtkShadeKitOutputWindow* window = vtkShadeKitOutputWindow::Install();
  window->Clear();
  testing::internal::CaptureStderr();
  {
    vtkShadeKitStderrCapture capture;
    std::fprintf(stderr, "libpng error: IHDR: CRC error\n");
    EXPECT_EQ(capture.Stop(), "libpng error: IHDR: CRC error\n");
  }
  std::fprintf(stderr, "after\n");
  EXPECT_EQ(testing::internal::GetCapturedStderr(), "after\n");
  ASSERT_EQ(window->GetLines().size(), 1u);
  EXPECT_EQ(window->GetLines()[0], "libpng error: IHDR: CRC error");
}
