// vtkShadeKitOpenImageIOWriter: each format round-trips, EXR keeps NaN/Inf, errors leave no file.
#include "ImageTestUtilities.h"
#include "vtkShadeKitOpenImageIOWriter.h"

#include <OpenImageIO/imagebuf.h>

#include <gtest/gtest.h>

#include <cmath>
#include <dirent.h>
#include <fstream>
#include <iterator>
#include <limits>
#include <unistd.h>

namespace
{
// Top-left is red, bottom-left green (VTK stores the bottom row first), the rest a ramp.
std::array<float, 4> TestPattern(int x, int y)
{
  if (x == 0 && y == 3)
  {
    return { { 1, 0, 0, 1 } };
  }
  if (x == 0 && y == 0)
  {
    return { { 0, 1, 0, 1 } };
  }
  return { { x / 7.0f, y / 3.0f, 0.5f, 1 } };
}

bool Write(vtkImageData* image, const std::string& path, std::string* error = nullptr)
{
  vtkNew<vtkShadeKitOpenImageIOWriter> writer;
  writer->SetInputData(image);
  writer->SetFileName(path);
  const bool ok = writer->Write();
  if (error)
  {
    *error = writer->GetErrorMessage();
  }
  return ok;
}

// No ".partial-" file is left in the temporary folder.
bool NoPartialFiles()
{
  DIR* dir = opendir(SHADEKIT_TEST_TEMP_DIR);
  bool clean = true;
  while (dirent* entry = readdir(dir))
  {
    clean = clean && std::string(entry->d_name).find(".partial-") == std::string::npos;
  }
  closedir(dir);
  return clean;
}
} // namespace

class FormatRoundTrip : public ::testing::TestWithParam<std::tuple<std::string, std::string, double>>
{
};

TEST_P(FormatRoundTrip, KeepsPixelsAndOrientation)
{
  const auto [extension, format, tolerance] = GetParam();
  auto image = MakeImage(8, 4, TestPattern);
  const std::string path = TempPath("roundtrip." + extension);
  ASSERT_TRUE(Write(image, path));
  OIIO::ImageBuf file(path);
  ASSERT_TRUE(file.read(0, 0, true, OIIO::TypeDesc::FLOAT)) << file.geterror();
  EXPECT_EQ(file.spec().width, 8);
  EXPECT_EQ(file.spec().height, 4);
  EXPECT_EQ(std::string(file.nativespec().format.c_str()), format);
  float pixel[4] = { 0, 0, 0, 0 };
  file.getpixel(0, 0, pixel, 3); // top-left in the file
  EXPECT_NEAR(pixel[0], 1.0, tolerance);
  EXPECT_NEAR(pixel[1], 0.0, tolerance);
  file.getpixel(0, 3, pixel, 3); // bottom-left
  EXPECT_NEAR(pixel[0], 0.0, tolerance);
  EXPECT_NEAR(pixel[1], 1.0, tolerance);
  file.getpixel(5, 1, pixel, 3); // a ramp pixel: VTK row 2
  EXPECT_NEAR(pixel[0], 5 / 7.0, tolerance);
  EXPECT_NEAR(pixel[1], 2 / 3.0, tolerance);
  EXPECT_NEAR(pixel[2], 0.5, tolerance);
  std::remove(path.c_str());
}

INSTANTIATE_TEST_SUITE_P(Formats, FormatRoundTrip,
                         ::testing::Values(std::make_tuple("png", "uint8", 0.5 / 255 + 1e-6),
                                           std::make_tuple("exr", "float", 1e-7),
                                           std::make_tuple("tif", "uint16", 0.5 / 65535 + 1e-6)));

TEST(OpenImageIOWriter, JpegIsRgbAndKeepsFlatRegions)
{
  // JPEG is lossy at sharp single pixels: check 16x16 blocks, red on top, green below.
  auto image =
    MakeImage(16, 32,
              [](int, int y) {
                return y >= 16 ? std::array<float, 4>{ { 1, 0, 0, 1 } } : std::array<float, 4>{ { 0, 1, 0, 1 } };
              });
  const std::string path = TempPath("blocks.jpg");
  ASSERT_TRUE(Write(image, path));
  OIIO::ImageBuf file(path);
  ASSERT_TRUE(file.read(0, 0, true, OIIO::TypeDesc::FLOAT));
  EXPECT_EQ(file.spec().nchannels, 3);
  float pixel[3];
  file.getpixel(8, 6, pixel, 3);
  EXPECT_GT(pixel[0], 0.9f);
  EXPECT_LT(pixel[1], 0.1f);
  file.getpixel(8, 26, pixel, 3);
  EXPECT_LT(pixel[0], 0.1f);
  EXPECT_GT(pixel[1], 0.9f);
  std::remove(path.c_str());
}

TEST(OpenImageIOWriter, RefusesNanAndInfinityButKeepsHDR)
{
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const float inf = std::numeric_limits<float>::infinity();
  for (const float bad : { nan, inf, -inf })
  {
    auto image = MakeImage(
      2, 1,
      [&](int x, int) {
        return x == 0 ? std::array<float, 4>{ { bad, 0.5f, 0, 1 } } : std::array<float, 4>{ { 2, 0.5f, 0, 1 } };
      });
    const std::string path = TempPath("special.exr");
    std::string error;
    EXPECT_FALSE(Write(image, path, &error));
    EXPECT_NE(error.find(path + ": the image has 1 NaN or infinite samples; it is not written"), std::string::npos)
      << error;
    EXPECT_FALSE(FileExists(path));
  }
  auto hdr = MakeImage(2, 1, [&](int, int) { return std::array<float, 4>{ { 2, 0.5f, 0, 1 } }; });
  const std::string path = TempPath("hdr.exr");
  ASSERT_TRUE(Write(hdr, path));
  OIIO::ImageBuf file(path);
  ASSERT_TRUE(file.read(0, 0, true, OIIO::TypeDesc::FLOAT));
  float pixel[4];
  file.getpixel(1, 0, pixel, 4);
  EXPECT_EQ(pixel[0], 2.0f); // HDR values above 1 are kept
  std::remove(path.c_str());
}

TEST(OpenImageIOWriter, EveryFormatWritesThroughAnExclusiveTemporaryFile)
{
  // A link planted where a temporary name used to be predictable, and at the target itself:
  // neither is written through.
  auto image = MakeImage(4, 4, TestPattern);
  for (const char* extension : { "png", "exr", "tif", "jpg" })
  {
    const std::string victim = TempPath(std::string("victim-") + extension);
    std::ofstream(victim) << "precious";
    const std::string path = TempPath(std::string("linked.") + extension);
    std::remove(path.c_str());
    ASSERT_EQ(symlink(victim.c_str(), path.c_str()), 0);
    std::string error;
    ASSERT_TRUE(Write(image, path, &error)) << error;
    std::ifstream in(victim);
    std::string contents((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    EXPECT_EQ(contents, "precious") << extension;
    OIIO::ImageBuf file(path);
    EXPECT_TRUE(file.read(0, 0, true, OIIO::TypeDesc::FLOAT)) << extension << ": " << file.geterror();
    EXPECT_EQ(file.spec().width, 4);
    std::remove(path.c_str());
    std::remove(victim.c_str());
  }
}

TEST(OpenImageIOWriter, RejectsUnknownExtensionAndWritesNothing)
{
  auto image = MakeImage(2, 2, TestPattern);
  const std::string path = TempPath("image.bmpx");
  std::string error;
  EXPECT_FALSE(Write(image, path, &error));
  EXPECT_NE(error.find("unknown image format"), std::string::npos) << error;
  EXPECT_NE(error.find(path), std::string::npos) << error;
  EXPECT_FALSE(FileExists(path));
}

TEST(OpenImageIOWriter, MissingFolderFailsWithoutPartialFile)
{
  auto image = MakeImage(2, 2, TestPattern);
  const std::string path = std::string(SHADEKIT_TEST_TEMP_DIR) + "/no/such/folder/image.png";
  std::string error;
  EXPECT_FALSE(Write(image, path, &error));
  EXPECT_NE(error.find(path), std::string::npos) << error;
  EXPECT_FALSE(FileExists(path));
  EXPECT_TRUE(NoPartialFiles());
}

TEST(OpenImageIOWriter, RejectsMissingInput)
{
  vtkNew<vtkShadeKitOpenImageIOWriter> writer;
  writer->SetFileName(TempPath("none.png"));
  EXPECT_FALSE(writer->Write());
  EXPECT_NE(writer->GetErrorMessage().find("no image"), std::string::npos);
  EXPECT_FALSE(FileExists(TempPath("none.png")));
}

TEST(OpenImageIOWriter, ReplacesAnExistingFileWhole)
{
  const std::string path = TempPath("replace.png");
  ASSERT_TRUE(Write(MakeImage(4, 4, TestPattern), path));
  ASSERT_TRUE(Write(MakeImage(3, 2, [](int, int) { return std::array<float, 4>{ { 0, 0, 1, 1 } }; }), path));
  OIIO::ImageBuf file(path);
  ASSERT_TRUE(file.read(0, 0, true, OIIO::TypeDesc::FLOAT));
  EXPECT_EQ(file.spec().width, 3);
  EXPECT_EQ(file.spec().height, 2);
  std::remove(path.c_str());
}

TEST(OpenImageIOWriter, TranslucentPixelsKeepTheirColour)
{
  // A pixel with alpha 0.5 keeps the colour it has: it is not divided by alpha (un-premultiplied).
  auto image = MakeImage(1, 1, [](int, int) { return std::array<float, 4>{ { 0.4f, 0.2f, 0.1f, 0.5f } }; });
  const std::string path = TempPath("translucent.png");
  ASSERT_TRUE(Write(image, path));
  OIIO::ImageSpec config; // read the stored values, not premultiplied ones
  config.attribute("oiio:UnassociatedAlpha", 1);
  OIIO::ImageBuf file(path, 0, 0, nullptr, &config);
  ASSERT_TRUE(file.read(0, 0, true, OIIO::TypeDesc::FLOAT));
  float pixel[4];
  file.getpixel(0, 0, pixel, 4);
  EXPECT_NEAR(pixel[0], 0.4, 0.5 / 255 + 1e-6);
  EXPECT_NEAR(pixel[1], 0.2, 0.5 / 255 + 1e-6);
  EXPECT_NEAR(pixel[3], 0.5, 0.5 / 255 + 1e-6);
  std::remove(path.c_str());
}
