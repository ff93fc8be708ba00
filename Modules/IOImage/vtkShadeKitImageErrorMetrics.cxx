#include "vtkShadeKitImageErrorMetrics.h"

#include "vtkShadeKitInputFile.h"
#include "vtkShadeKitStderrCapture.h"

#include <OpenImageIO/imagebuf.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace
{
bool Load(const std::string& fileName, OIIO::ImageBuf& image, std::string& error)
{
  // A FIFO or a device would make OpenImageIO wait or read forever: regular files only.
  if (!vtkShadeKitInputFile::Check(fileName, "image", vtkShadeKitInputFile::ImageLimit, error))
  {
    return false;
  }
  // libpng and others print their own errors before OpenImageIO returns them: kept, not printed.
  vtkShadeKitStderrCapture quiet;
  // The stored colours as they are: OpenImageIO would otherwise multiply them by alpha.
  OIIO::ImageSpec config;
  config.attribute("oiio:UnassociatedAlpha", 1);
  image.reset(fileName, 0, 0, nullptr, &config);
  // The header first: a small file may declare an enormous image.
  if (!image.init_spec(fileName, 0, 0))
  {
    std::string why = image.geterror();
    error = fileName + ": " + (why.empty() ? std::string("not a readable image") : why);
    return false;
  }
  const OIIO::ImageSpec& spec = image.spec();
  const double samples = static_cast<double>(spec.width) * spec.height * std::max(spec.depth, 1) * spec.nchannels;
  if (spec.width < 1 || spec.height < 1 || spec.nchannels < 1 || samples > vtkShadeKitImageErrorMetrics::MaximumSamples)
  {
    error = fileName + ": the image is " + std::to_string(spec.width) + "x" + std::to_string(spec.height) + " with " +
      std::to_string(spec.nchannels) + " channels, more than compare reads (" +
      std::to_string(static_cast<long long>(vtkShadeKitImageErrorMetrics::MaximumSamples)) + " samples)";
    return false;
  }
  // Read everything now, as float, so that a corrupt file fails here and not halfway through.
  if (!image.read(0, 0, true, OIIO::TypeDesc::FLOAT))
  {
    std::string why = image.geterror();
    if (why.empty())
    {
      why = "not a readable image";
    }
    error = fileName + ": " + why;
    return false;
  }
  return true;
}
} // namespace

bool vtkShadeKitImageErrorMetrics::CompareFiles(const std::string& a, const std::string& b, double tolerance,
                                                Result& result, std::string& error)
{
  OIIO::ImageBuf first, second;
  if (!Load(a, first, error) || !Load(b, second, error))
  {
    return false;
  }
  const OIIO::ImageSpec& sa = first.spec();
  const OIIO::ImageSpec& sb = second.spec();
  if (sa.width != sb.width || sa.height != sb.height)
  {
    error = "images differ in size: " + a + " is " + std::to_string(sa.width) + "x" + std::to_string(sa.height) + ", " +
      b + " is " + std::to_string(sb.width) + "x" + std::to_string(sb.height);
    return false;
  }
  const int channels = std::min(sa.nchannels, sb.nchannels);
  const size_t width = static_cast<size_t>(sa.width);
  std::vector<float> rowA(width * static_cast<size_t>(sa.nchannels)), rowB(width * static_cast<size_t>(sb.nchannels));
  result = Result();
  double squares = 0, absolute = 0;
  bool firstNonFinite = true;
  for (int y = 0; y < sa.height; ++y)
  {
    OIIO::ROI row(sa.x, sa.x + sa.width, sa.y + y, sa.y + y + 1, 0, 1, 0, sa.nchannels);
    OIIO::ROI rowOfB(sb.x, sb.x + sb.width, sb.y + y, sb.y + y + 1, 0, 1, 0, sb.nchannels);
    first.get_pixels(row, OIIO::TypeDesc::FLOAT, rowA.data());
    second.get_pixels(rowOfB, OIIO::TypeDesc::FLOAT, rowB.data());
    for (size_t x = 0; x < width; ++x)
    {
      bool over = false;
      for (int c = 0; c < channels; ++c)
      {
        const double va = rowA[x * static_cast<size_t>(sa.nchannels) + static_cast<size_t>(c)];
        const double vb = rowB[x * static_cast<size_t>(sb.nchannels) + static_cast<size_t>(c)];
        if (!std::isfinite(va) || !std::isfinite(vb))
        {
          // NaN (or an infinity) is a difference, and as large as any: the images are not alike.
          ++result.NonFiniteSamples;
          over = true;
          if (firstNonFinite)
          {
            firstNonFinite = false;
            result.MaxX = static_cast<int>(x);
            result.MaxY = y;
            result.MaxChannel = c;
          }
          continue;
        }
        const double d = std::fabs(va - vb);
        squares += d * d;
        absolute += d;
        if (d > result.MaxError && firstNonFinite)
        {
          result.MaxError = d;
          result.MaxX = static_cast<int>(x);
          result.MaxY = y;
          result.MaxChannel = c;
        }
        over = over || d > tolerance;
      }
      result.PixelsOverTolerance += over ? 1 : 0;
    }
  }
  result.Pixels = static_cast<long long>(sa.width) * sa.height;
  result.Channels = channels;
  const double count = static_cast<double>(result.Pixels) * channels;
  const double infinity = std::numeric_limits<double>::infinity();
  if (result.NonFiniteSamples > 0)
  {
    result.RMSE = result.MeanError = result.MaxError = infinity;
    result.PSNR = -infinity;
    return true;
  }
  result.RMSE = std::sqrt(squares / count);
  result.MeanError = absolute / count;
  result.PSNR = result.RMSE > 0 ? 20.0 * std::log10(1.0 / result.RMSE) : infinity;
  return true;
}
