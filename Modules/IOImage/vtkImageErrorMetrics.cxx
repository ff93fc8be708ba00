#include "vtkImageErrorMetrics.h"

#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace
{
bool Load(const std::string& fileName, OIIO::ImageBuf& image, std::string& error)
{
  // The stored colours as they are: OpenImageIO would otherwise multiply them by alpha.
  OIIO::ImageSpec config;
  config.attribute("oiio:UnassociatedAlpha", 1);
  image.reset(fileName, 0, 0, nullptr, &config);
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

bool vtkImageErrorMetrics::CompareFiles(const std::string& a, const std::string& b,
  double tolerance, Result& result, std::string& error)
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
    error = "images differ in size: " + a + " is " + std::to_string(sa.width) + "x" +
      std::to_string(sa.height) + ", " + b + " is " + std::to_string(sb.width) + "x" +
      std::to_string(sb.height);
    return false;
  }
  const int channels = std::min(sa.nchannels, sb.nchannels);
  OIIO::ROI roi = first.roi();
  roi.chend = channels;
  const OIIO::ImageBufAlgo::CompareResults c =
    OIIO::ImageBufAlgo::compare(first, second, static_cast<float>(tolerance), static_cast<float>(tolerance), roi);
  // (CompareResults::error only says that some sample exceeded the threshold: not a failure here.)
  result.RMSE = c.rms_error;
  result.PSNR = c.rms_error > 0 ? c.PSNR : std::numeric_limits<double>::infinity();
  result.MeanError = c.meanerror;
  result.MaxError = c.maxerror;
  result.MaxX = c.maxx;
  result.MaxY = c.maxy;
  result.MaxChannel = c.maxc;
  result.PixelsOverTolerance = static_cast<long long>(c.nfail);
  result.Pixels = static_cast<long long>(sa.width) * sa.height;
  result.Channels = channels;
  return true;
}
