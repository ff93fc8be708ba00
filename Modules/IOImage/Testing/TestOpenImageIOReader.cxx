// vtkShadeKitOpenImageIOReader: every sample type and channel count, VTK's row order, the colour
// space, MIP levels, and bad files as errors naming the file with no image.
#include "ImageTestUtilities.h"
#include "vtkShadeKitOpenImageIOReader.h"

#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkStringArray.h"

#include <OpenImageIO/imageio.h>

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <vector>

namespace
{
// The value of channel c at file pixel (x, y), rows top-down as the file stores them.
float Sample(int x, int y, int c)
{
  return static_cast<float>((x * 7 + y * 13 + c * 29) % 64) / 63.0f;
}

// Writes a width x height image of `channels` channels of `type` with OpenImageIO itself.
void WriteFile(const std::string& path, int width, int height, int channels, OIIO::TypeDesc type,
               const std::string& colourSpace = "")
{
  std::vector<float> pixels(static_cast<size_t>(width) * height * channels);
  for (int y = 0; y < height; ++y)
  {
    for (int x = 0; x < width; ++x)
    {
      for (int c = 0; c < channels; ++c)
      {
        pixels[(static_cast<size_t>(y) * width + x) * channels + c] = Sample(x, y, c);
      }
    }
  }
  OIIO::ImageSpec spec(width, height, channels, type);
  spec.attribute("oiio:UnassociatedAlpha", 1); // the colours as given, not divided by alpha
  if (!colourSpace.empty())
  {
    spec.attribute("oiio:ColorSpace", colourSpace);
  }
  auto out = OIIO::ImageOutput::create(path);
  ASSERT_TRUE(out) << path;
  ASSERT_TRUE(out->open(path, spec)) << out->geterror();
  ASSERT_TRUE(out->write_image(OIIO::TypeDesc::FLOAT, pixels.data())) << out->geterror();
  out->close();
}

struct Read
{
  vtkNew<vtkShadeKitOpenImageIOReader> Reader;
  vtkImageData* Image = nullptr;
  explicit Read(const std::string& path, int level = 0)
  {
    this->Reader->SetFileName(path);
    this->Reader->SetMipLevel(level);
    this->Reader->Update();
    this->Image = this->Reader->GetOutput();
  }
};

// The bytes of a file, cut to `keep` of them.
void Truncate(const std::string& from, const std::string& to, std::size_t keep)
{
  std::ifstream in(from, std::ios::binary);
  std::vector<char> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::ofstream out(to, std::ios::binary);
  out.write(bytes.data(), static_cast<std::streamsize>(std::min(keep, bytes.size())));
}
} // namespace

//------------------------------------------------------------------------------
// Each stored type comes out at its own precision (8 and 16 bits as such, the rest as float),
// with 1 to 4 channels, and file row 0 as VTK's top row.
class ReaderFormats : public ::testing::TestWithParam<std::tuple<std::string, std::string, int, int, double>>
{
};

TEST_P(ReaderFormats, SamplesTypeChannelsAndRowOrder)
{
  const auto& [extension, typeName, channels, vtkType, tolerance] = GetParam();
  const OIIO::TypeDesc type(typeName);
  const std::string path = TempPath("reader_" + typeName + "_" + std::to_string(channels) + "." + extension);
  const int width = 9, height = 5;
  WriteFile(path, width, height, channels, type);
  Read r(path);
  ASSERT_EQ(r.Reader->GetErrorMessage(), "");
  int dims[3];
  r.Image->GetDimensions(dims);
  EXPECT_EQ(dims[0], width);
  EXPECT_EQ(dims[1], height);
  EXPECT_EQ(dims[2], 1);
  vtkDataArray* scalars = r.Image->GetPointData()->GetScalars();
  ASSERT_NE(scalars, nullptr);
  EXPECT_EQ(scalars->GetDataType(), vtkType);
  EXPECT_EQ(scalars->GetNumberOfComponents(), channels);
  const double scale = vtkType == VTK_UNSIGNED_CHAR ? 255.0 : (vtkType == VTK_UNSIGNED_SHORT ? 65535.0 : 1.0);
  double worst = 0.0;
  for (int y = 0; y < height; ++y)
  {
    for (int x = 0; x < width; ++x)
    {
      for (int c = 0; c < channels; ++c)
      {
        // VTK's row y is the file's row height - 1 - y.
        const double got = scalars->GetComponent(static_cast<vtkIdType>(y) * width + x, c) / scale;
        worst = std::max(worst, std::fabs(got - Sample(x, height - 1 - y, c)));
      }
    }
  }
  EXPECT_LE(worst, tolerance) << path;
  EXPECT_EQ(r.Reader->GetNumberOfMipLevels(), 1);
}

INSTANTIATE_TEST_SUITE_P(Types, ReaderFormats,
                         ::testing::Values(std::make_tuple("png", "uint8", 1, VTK_UNSIGNED_CHAR, 0.5 / 255.0),
                                           std::make_tuple("png", "uint8", 2, VTK_UNSIGNED_CHAR, 0.5 / 255.0),
                                           std::make_tuple("png", "uint8", 3, VTK_UNSIGNED_CHAR, 0.5 / 255.0),
                                           std::make_tuple("png", "uint8", 4, VTK_UNSIGNED_CHAR, 0.5 / 255.0),
                                           std::make_tuple("png", "uint16", 4, VTK_UNSIGNED_SHORT, 0.5 / 65535.0),
                                           std::make_tuple("tif", "uint16", 3, VTK_UNSIGNED_SHORT, 0.5 / 65535.0),
                                           std::make_tuple("tga", "uint8", 4, VTK_UNSIGNED_CHAR, 0.5 / 255.0),
                                           std::make_tuple("exr", "half", 4, VTK_FLOAT, 1e-3),
                                           std::make_tuple("exr", "float", 1, VTK_FLOAT, 0.0),
                                           std::make_tuple("exr", "float", 3, VTK_FLOAT, 0.0),
                                           std::make_tuple("tif", "float", 4, VTK_FLOAT, 0.0)));

//------------------------------------------------------------------------------
// An EXR's float samples above 1 are kept (an HDR image is not clamped), and Radiance HDR
// (shared exponents: 1 part in 256) reads as linear floats.
TEST(OpenImageIOReader, HighDynamicRangeIsKeptAndLinear)
{
  const std::string exr = TempPath("reader_bright.exr");
  {
    OIIO::ImageSpec spec(2, 1, 3, OIIO::TypeDesc::FLOAT);
    const float pixels[6] = { 12.5f, 0.25f, 1000.0f, 0.0f, 3.0f, 1.0f };
    auto out = OIIO::ImageOutput::create(exr);
    ASSERT_TRUE(out && out->open(exr, spec) && out->write_image(OIIO::TypeDesc::FLOAT, pixels));
    out->close();
  }
  Read r(exr);
  ASSERT_EQ(r.Reader->GetErrorMessage(), "");
  vtkDataArray* s = r.Image->GetPointData()->GetScalars();
  EXPECT_EQ(s->GetComponent(0, 0), 12.5);
  EXPECT_EQ(s->GetComponent(0, 2), 1000.0);
  EXPECT_EQ(r.Reader->GetColorSpace(), "linear");

  const std::string hdr = TempPath("reader_sky.hdr");
  WriteFile(hdr, 6, 4, 3, OIIO::TypeDesc::FLOAT);
  Read h(hdr);
  ASSERT_EQ(h.Reader->GetErrorMessage(), "");
  EXPECT_EQ(h.Image->GetPointData()->GetScalars()->GetDataType(), VTK_FLOAT);
  EXPECT_EQ(h.Reader->GetColorSpace(), "linear");
  EXPECT_NEAR(h.Image->GetPointData()->GetScalars()->GetComponent(3, 1), Sample(3, 3, 1), 1.0 / 128.0);
}

//------------------------------------------------------------------------------
// The colour space: declared by the file, else sRGB for integers and linear for floats; it is
// also in the output's field data, where a texture looks for it.
TEST(OpenImageIOReader, ColourSpaceFromTheFileOrItsSampleType)
{
  struct Case
  {
    std::string Name, Type, Declared, Expected;
  };
  for (const Case& c :
       { Case{ "plain.png", "uint8", "", "sRGB" }, Case{ "declared_linear.png", "uint16", "Linear", "linear" },
         Case{ "plain.jpg", "uint8", "", "sRGB" }, Case{ "plain.exr", "half", "", "linear" },
         Case{ "declared.tif", "float", "sRGB", "sRGB" } })
  {
    const std::string path = TempPath("reader_space_" + c.Name);
    WriteFile(path, 4, 4, 3, OIIO::TypeDesc(c.Type.c_str()), c.Declared);
    Read r(path);
    ASSERT_EQ(r.Reader->GetErrorMessage(), "") << c.Name;
    EXPECT_EQ(r.Reader->GetColorSpace(), c.Expected)
      << c.Name << " (file says \"" << r.Reader->GetFileColorSpace() << "\")";
    auto* field = vtkStringArray::SafeDownCast(r.Image->GetFieldData()->GetAbstractArray("ShadeKitColorSpace"));
    ASSERT_NE(field, nullptr) << c.Name;
    EXPECT_EQ(field->GetValue(0), c.Expected) << c.Name;
  }
}

//------------------------------------------------------------------------------
// A tiled OpenEXR file with MIP levels: each level is read as stored, and a level beyond them is
// an error.
TEST(OpenImageIOReader, MipLevelsAsStored)
{
  const std::string path = TempPath("reader_mipmapped.exr");
  {
    auto out = OIIO::ImageOutput::create(path);
    ASSERT_TRUE(out);
    ASSERT_TRUE(out->supports("mipmap"));
    OIIO::ImageSpec spec(16, 8, 1, OIIO::TypeDesc::FLOAT);
    spec.tile_width = spec.tile_height = 16;
    spec.attribute("textureformat", "Plain Texture"); // what makes the writer keep MIP levels
    spec.attribute("openexr:levelmode", 1);           // MIPMAP_LEVELS
    ASSERT_TRUE(out->open(path, spec, OIIO::ImageOutput::Create)) << out->geterror();
    for (int level = 0; level < 5; ++level)
    {
      if (level > 0)
      {
        spec.width = std::max(1, spec.width / 2);
        spec.height = std::max(1, spec.height / 2);
        spec.full_width = spec.width;
        spec.full_height = spec.height;
        ASSERT_TRUE(out->open(path, spec, OIIO::ImageOutput::AppendMIPLevel)) << out->geterror();
      }
      const std::vector<float> pixels(static_cast<size_t>(spec.width) * spec.height, 0.5f + level);
      ASSERT_TRUE(out->write_image(OIIO::TypeDesc::FLOAT, pixels.data())) << out->geterror();
    }
    out->close();
  }
  Read first(path);
  ASSERT_EQ(first.Reader->GetErrorMessage(), "");
  const int levels = first.Reader->GetNumberOfMipLevels();
  EXPECT_EQ(levels, 5); // 16x8, 8x4, 4x2, 2x1, 1x1
  for (int level = 0; level < levels; ++level)
  {
    Read r(path, level);
    ASSERT_EQ(r.Reader->GetErrorMessage(), "") << level;
    int dims[3];
    r.Image->GetDimensions(dims);
    EXPECT_EQ(dims[0], std::max(1, 16 >> level));
    EXPECT_EQ(dims[1], std::max(1, 8 >> level));
    EXPECT_EQ(r.Image->GetPointData()->GetScalars()->GetComponent(0, 0), 0.5 + level);
  }
  Read beyond(path, levels);
  EXPECT_NE(beyond.Reader->GetErrorMessage().find(path), std::string::npos);
  EXPECT_NE(beyond.Reader->GetErrorMessage().find("MIP level " + std::to_string(levels)), std::string::npos)
    << beyond.Reader->GetErrorMessage();
  EXPECT_EQ(beyond.Image->GetNumberOfPoints(), 0);
}

//------------------------------------------------------------------------------
// Bad files: a message naming the file and the problem, and no image.
TEST(OpenImageIOReader, BadFilesAreErrorsNamingTheFile)
{
  // (A truncated PNG is in the hostile-input corpus, read through shadekit compare: OpenImageIO's
  // PNG reader leaks a message there, which the sanitizer build suppresses for those tests.)
  const std::string good = TempPath("reader_good.exr");
  WriteFile(good, 64, 64, 4, OIIO::TypeDesc::HALF);
  const std::string truncated = TempPath("reader_truncated.exr");
  Truncate(good, truncated, 600);
  const std::string garbage = TempPath("reader_garbage.png");
  {
    std::ofstream out(garbage, std::ios::binary);
    out << "this is not an image at all, whatever its name says";
  }
  const std::string huge = TempPath("reader_huge.ppm"); // a header declaring 10^10 pixels
  {
    std::ofstream out(huge, std::ios::binary);
    out << "P6\n100000 100000\n255\n" << std::string(64, '\x7f');
  }
  const std::string channels = TempPath("reader_five_channels.exr");
  WriteFile(channels, 4, 4, 5, OIIO::TypeDesc::HALF);
  const std::string missing = TempPath("reader_no_such_file.png");
  struct Case
  {
    std::string Path, Expected;
  };
  for (const Case& c :
       { Case{ truncated, "" }, Case{ garbage, "" }, Case{ huge, "more than is read" }, Case{ channels, "5 channels" },
         Case{ missing, "" }, Case{ std::string(SHADEKIT_TEST_TEMP_DIR), "" } })
  {
    Read r(c.Path);
    const std::string& message = r.Reader->GetErrorMessage();
    EXPECT_NE(message, "") << c.Path;
    EXPECT_NE(message.find(c.Path), std::string::npos) << message;
    EXPECT_NE(message.find(c.Expected), std::string::npos) << message;
    EXPECT_EQ(r.Image->GetNumberOfPoints(), 0) << c.Path;
  }
  // After an error, the same reader reads a good file again.
  Read r(truncated);
  r.Reader->SetFileName(good);
  r.Reader->Update();
  EXPECT_EQ(r.Reader->GetErrorMessage(), "");
  EXPECT_EQ(r.Reader->GetOutput()->GetNumberOfPoints(), 64 * 64);
}
