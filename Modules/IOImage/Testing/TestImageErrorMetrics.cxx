// vtkShadeKitImageErrorMetrics: known differences give known numbers; bad files give named errors.
#include "ImageTestUtilities.h"
#include "vtkShadeKitImageErrorMetrics.h"
#include "vtkShadeKitOpenImageIOWriter.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

namespace
{
std::string WriteImage(const std::string& name, int width, int height,
                       const std::function<std::array<float, 4>(int, int)>& colour)
{
  const std::string path = TempPath(name);
  vtkNew<vtkShadeKitOpenImageIOWriter> writer;
  writer->SetInputData(MakeImage(width, height, colour));
  writer->SetFileName(path);
  EXPECT_TRUE(writer->Write()) << writer->GetErrorMessage();
  return path;
}
} // namespace

TEST(ImageErrorMetrics, IdenticalImagesHaveNoError)
{
  auto grey = [](int x, int y) { return std::array<float, 4>{ { x / 9.0f, y / 9.0f, 0.25f, 1 } }; };
  const std::string a = WriteImage("same-a.exr", 10, 10, grey);
  const std::string b = WriteImage("same-b.exr", 10, 10, grey);
  vtkShadeKitImageErrorMetrics::Result r;
  std::string error;
  ASSERT_TRUE(vtkShadeKitImageErrorMetrics::CompareFiles(a, b, 0.0, r, error)) << error;
  EXPECT_EQ(r.RMSE, 0.0);
  EXPECT_EQ(r.MaxError, 0.0);
  EXPECT_TRUE(std::isinf(r.PSNR));
  EXPECT_EQ(r.PixelsOverTolerance, 0);
  EXPECT_EQ(r.Pixels, 100);
}

TEST(ImageErrorMetrics, OneDifferentPixelGivesExactNumbers)
{
  // 4 x 4 RGB(A), one pixel differs by 0.5 in red only: over 16 pixels x 4 channels,
  // RMSE = sqrt(0.25 / 64) = 0.0625, PSNR = 20 log10(1 / 0.0625) = 24.08 dB.
  auto base = [](int, int) { return std::array<float, 4>{ { 0.25f, 0.25f, 0.25f, 1 } }; };
  auto changed = [](int x, int y)
  {
    return (x == 2 && y == 1) ? std::array<float, 4>{ { 0.75f, 0.25f, 0.25f, 1 } }
                              : std::array<float, 4>{ { 0.25f, 0.25f, 0.25f, 1 } };
  };
  const std::string a = WriteImage("one-a.exr", 4, 4, base);
  const std::string b = WriteImage("one-b.exr", 4, 4, changed);
  vtkShadeKitImageErrorMetrics::Result r;
  std::string error;
  ASSERT_TRUE(vtkShadeKitImageErrorMetrics::CompareFiles(a, b, 0.1, r, error)) << error;
  EXPECT_NEAR(r.RMSE, 0.0625, 1e-6);
  EXPECT_NEAR(r.PSNR, 20 * std::log10(1 / 0.0625), 1e-3);
  EXPECT_NEAR(r.MaxError, 0.5, 1e-6);
  EXPECT_EQ(r.MaxX, 2);
  EXPECT_EQ(r.MaxY, 2); // file rows run top-down: VTK row 1 of 4 is file row 2
  EXPECT_EQ(r.MaxChannel, 0);
  EXPECT_EQ(r.PixelsOverTolerance, 1);
  ASSERT_TRUE(vtkShadeKitImageErrorMetrics::CompareFiles(a, b, 0.6, r, error));
  EXPECT_EQ(r.PixelsOverTolerance, 0);
}

TEST(ImageErrorMetrics, DifferentSizesAreAnError)
{
  auto black = [](int, int) { return std::array<float, 4>{ { 0, 0, 0, 1 } }; };
  const std::string a = WriteImage("size-a.png", 4, 4, black);
  const std::string b = WriteImage("size-b.png", 5, 4, black);
  vtkShadeKitImageErrorMetrics::Result r;
  std::string error;
  EXPECT_FALSE(vtkShadeKitImageErrorMetrics::CompareFiles(a, b, 0, r, error));
  EXPECT_NE(error.find("differ in size"), std::string::npos) << error;
}

TEST(ImageErrorMetrics, MissingOrCorruptFilesAreNamed)
{
  auto black = [](int, int) { return std::array<float, 4>{ { 0, 0, 0, 1 } }; };
  const std::string good = WriteImage("good.png", 4, 4, black);
  const std::string corrupt = TempPath("corrupt.png");
  {
    std::ofstream out(corrupt);
    out << "\x89PNG\r\n\x1a\n this is not really a png";
  }
  vtkShadeKitImageErrorMetrics::Result r;
  std::string error;
  EXPECT_FALSE(vtkShadeKitImageErrorMetrics::CompareFiles(good, TempPath("missing.png"), 0, r, error));
  EXPECT_NE(error.find("missing.png"), std::string::npos) << error;
  EXPECT_FALSE(vtkShadeKitImageErrorMetrics::CompareFiles(corrupt, good, 0, r, error));
  EXPECT_NE(error.find("corrupt.png"), std::string::npos) << error;
}
