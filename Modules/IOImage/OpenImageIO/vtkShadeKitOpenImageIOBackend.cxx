// The implementation of vtkShadeKitImageBackend over OpenImageIO: the only code of ShadeKit's that
// links it, built as libShadeKitOpenImageIO.so and loaded on first use (see the interface).
#include "vtkShadeKitImageBackend.h"

#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imageio.h>

namespace
{
OIIO::TypeDesc TypeOf(vtkShadeKitImageBackend::Sample sample)
{
  switch (sample)
  {
    case vtkShadeKitImageBackend::Sample::UInt8:
      return OIIO::TypeDesc::UINT8;
    case vtkShadeKitImageBackend::Sample::UInt16:
      return OIIO::TypeDesc::UINT16;
    case vtkShadeKitImageBackend::Sample::Float:
      break;
  }
  return OIIO::TypeDesc::FLOAT;
}

vtkShadeKitImageBackend::Sample SampleOf(const OIIO::TypeDesc& format)
{
  return format.basetype == OIIO::TypeDesc::UINT8 ? vtkShadeKitImageBackend::Sample::UInt8
    : format.basetype == OIIO::TypeDesc::UINT16   ? vtkShadeKitImageBackend::Sample::UInt16
                                                  : vtkShadeKitImageBackend::Sample::Float;
}

class OpenImageIOInput final : public vtkShadeKitImageBackend::Input
{
public:
  explicit OpenImageIOInput(std::unique_ptr<OIIO::ImageInput> input)
    : File(std::move(input))
    , Format(this->File->format_name())
  {
  }
  ~OpenImageIOInput() override { this->File->close(); }

  const std::string& FormatName() const override { return this->Format; }

  int CountLevels(int most) override
  {
    int levels = 1;
    while (levels < most && this->File->seek_subimage(0, levels))
    {
      ++levels;
    }
    return levels;
  }

  bool ReadHeader(int level, vtkShadeKitImageBackend::Header& header, std::string& problem) override
  {
    if (!this->File->seek_subimage(0, level))
    {
      problem = this->File->geterror();
      return false;
    }
    const OIIO::ImageSpec& spec = this->File->spec();
    header.Width = spec.width;
    header.Height = spec.height;
    header.Depth = spec.depth;
    header.Channels = spec.nchannels;
    header.Stored = SampleOf(spec.format);
    header.StoredName = spec.format.c_str();
    header.ColorSpace = spec.get_string_attribute("oiio:ColorSpace");
    return true;
  }

  bool ReadPixels(int level, int channels, vtkShadeKitImageBackend::Sample as, void* first, std::ptrdiff_t pixelStride,
                  std::ptrdiff_t rowStride, std::string& problem) override
  {
    if (!this->File->read_image(0, level, 0, channels, TypeOf(as), first, pixelStride, rowStride))
    {
      problem = this->File->geterror();
      return false;
    }
    return true;
  }

private:
  std::unique_ptr<OIIO::ImageInput> File;
  std::string Format;
};

class OpenImageIOBackend final : public vtkShadeKitImageBackend
{
public:
  std::unique_ptr<Input> Open(const std::string& path, std::string& problem) override
  {
    // The stored colours as they are: OpenImageIO would otherwise multiply them by alpha.
    OIIO::ImageSpec config;
    config.attribute("oiio:UnassociatedAlpha", 1);
    std::unique_ptr<OIIO::ImageInput> input = OIIO::ImageInput::open(path, &config);
    if (!input)
    {
      problem = OIIO::geterror();
      return nullptr;
    }
    return std::make_unique<OpenImageIOInput>(std::move(input));
  }

  bool Write(const Output& output, std::string& problem) override
  {
    OIIO::ImageSpec spec(output.Width, output.Height, output.Channels, TypeOf(output.Stored));
    spec.attribute("Software", "ShadeKit");
    // The colours are what the window shows, not premultiplied by alpha: without this OpenImageIO
    // would divide them by alpha on the way into a PNG wherever alpha is below 1.
    spec.attribute("oiio:UnassociatedAlpha", 1);
    auto out = OIIO::ImageOutput::create(output.FileName);
    if (!out)
    {
      problem = "OpenImageIO cannot write ." + output.Extension + ": " + OIIO::geterror();
      return false;
    }
    // Through the caller's stream where the format supports an IOProxy, so that OpenImageIO
    // never opens a path itself.
    OIIO::Filesystem::IOFile proxy(output.Stream, OIIO::Filesystem::IOProxy::Write);
    if (out->supports("ioproxy"))
    {
      out->set_ioproxy(&proxy);
    }
    bool ok = out->open(output.TemporaryPath, spec) &&
      out->write_image(TypeOf(output.Given), output.First, output.PixelStride, output.RowStride);
    const std::string why = ok ? "" : out->geterror();
    ok = out->close() && ok;
    problem = ok ? "" : "cannot write the image" + (why.empty() ? "" : ": " + why);
    return ok;
  }
};
} // namespace

extern "C" __attribute__((visibility("default"))) vtkShadeKitImageBackend* shadekit_image_backend()
{
  static OpenImageIOBackend backend;
  return &backend;
}
