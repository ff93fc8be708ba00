// shadekit compare: how far apart two images are.
#include "shadekitArguments.h"

#include "vtkImageErrorMetrics.h"

#include <iomanip>
#include <iostream>

namespace
{
const char* const Help = R"(usage: shadekit compare A B [--threshold T] [--tolerance E]

Compares two images (any format OpenImageIO reads) over their common channels, as floats in
[0, 1], and prints RMSE, PSNR, the mean and maximum absolute error and the number of pixels that
differ by more than E in some channel. A NaN or infinite sample in either image is a difference:
it is counted, the errors are infinite, and the exit status is 1 whatever the threshold.

options:
  --threshold T   exit with status 1 when the RMSE exceeds T (default: never)
  --tolerance E   per-sample tolerance for the pixel count (default 1/255)
)";
} // namespace

int shadekitCompare(const std::vector<std::string>& args)
{
  using namespace shadekit;
  if (IsHelp(args))
  {
    std::cout << Help;
    return Success;
  }
  std::vector<std::string> files;
  double threshold = -1, tolerance = 1.0 / 255.0;
  for (size_t i = 0; i < args.size(); ++i)
  {
    const std::string& a = args[i];
    if (a == "--threshold" || a == "--tolerance")
    {
      double value = 0;
      if (i + 1 >= args.size() || !ParseNumber(args[i + 1], value) || value < 0)
      {
        return Fail("compare", a + " needs a number >= 0");
      }
      (a == "--threshold" ? threshold : tolerance) = value;
      ++i;
    }
    else if (!a.empty() && a[0] == '-')
    {
      return Fail("compare", "unknown option '" + a + "' (see shadekit compare --help)");
    }
    else
    {
      files.push_back(a);
    }
  }
  if (files.size() != 2)
  {
    return Fail("compare", "expected two image files (see shadekit compare --help)");
  }
  vtkImageErrorMetrics::Result r;
  std::string error;
  if (!vtkImageErrorMetrics::CompareFiles(files[0], files[1], tolerance, r, error))
  {
    return Fail("compare", error);
  }
  std::cout << std::setprecision(6);
  std::cout << "rmse " << r.RMSE << "\n";
  std::cout << "psnr " << r.PSNR << " dB\n";
  std::cout << "mean_abs_error " << r.MeanError << "\n";
  std::cout << "max_abs_error " << r.MaxError << " at (" << r.MaxX << ", " << r.MaxY << ") channel " << r.MaxChannel
            << "\n";
  std::cout << "pixels_over_tolerance " << r.PixelsOverTolerance << " of " << r.Pixels << " (tolerance " << tolerance
            << ")\n";
  if (r.NonFiniteSamples > 0)
  {
    std::cout << "nonfinite_samples " << r.NonFiniteSamples << " (NaN or infinite: the images differ)\n";
    return OverThreshold;
  }
  if (threshold >= 0 && r.RMSE > threshold)
  {
    std::cout << "over threshold: rmse " << r.RMSE << " > " << threshold << "\n";
    return OverThreshold;
  }
  return Success;
}
