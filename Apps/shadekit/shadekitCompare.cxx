// shadekit compare: how far apart two images are.
#include "shadekitArguments.h"

#include "vtkShadeKitImageErrorMetrics.h"

#include <iomanip>
#include <iostream>
#include <memory>
#include <optional>

namespace
{
const char* const About = R"(Compares two images (any format OpenImageIO reads) over their common channels, as floats in
[0, 1], and prints RMSE, PSNR, the mean and maximum absolute error and the number of pixels that
differ by more than E in some channel. A NaN or infinite sample in either image is a difference:
it is counted, the errors are infinite, and the exit status is 1 whatever the threshold.)";

struct Options
{
  std::string A, B;
  std::optional<double> Threshold; // none: never over it
  double Tolerance = 1.0 / 255.0;
};

// --threshold and --tolerance: a number >= 0, handed to `set`.
std::function<std::string(const std::string&)> NonNegative(const std::string& name, std::function<void(double)> set)
{
  return [name, set](const std::string& text)
  {
    double value = 0;
    if (!shadekit::ParseNumber(text, value) || value < 0)
    {
      return name + " needs a number >= 0";
    }
    set(value);
    return std::string();
  };
}

int Run(const CLI::App& command, Options& o)
{
  using namespace shadekit;
  const std::vector<std::string> unexpected = command.remaining();
  if (!unexpected.empty() && unexpected.front()[0] == '-')
  {
    return Fail("compare", UnknownOption("compare", unexpected.front()));
  }
  if (o.B.empty() || !unexpected.empty())
  {
    return Fail("compare", "expected two image files (see shadekit compare --help)");
  }
  vtkShadeKitImageErrorMetrics::Result r;
  std::string error;
  if (!vtkShadeKitImageErrorMetrics::CompareFiles(o.A, o.B, o.Tolerance, r, error))
  {
    return Fail("compare", error);
  }
  std::cout << std::setprecision(6);
  std::cout << "rmse " << r.RMSE << "\n";
  std::cout << "psnr " << r.PSNR << " dB\n";
  std::cout << "mean_abs_error " << r.MeanError << "\n";
  std::cout << "max_abs_error " << r.MaxError << " at (" << r.MaxX << ", " << r.MaxY << ") channel " << r.MaxChannel
            << "\n";
  std::cout << "pixels_over_tolerance " << r.PixelsOverTolerance << " of " << r.Pixels << " (tolerance " << o.Tolerance
            << ")\n";
  if (r.NonFiniteSamples > 0)
  {
    std::cout << "nonfinite_samples " << r.NonFiniteSamples << " (NaN or infinite: the images differ)\n";
    return OverThreshold;
  }
  if (o.Threshold && r.RMSE > *o.Threshold)
  {
    std::cout << "over threshold: rmse " << r.RMSE << " > " << *o.Threshold << "\n";
    return OverThreshold;
  }
  return Success;
}
} // namespace

shadekit::Command shadekitCompare(CLI::App& shadekit)
{
  auto o = std::make_shared<Options>();
  CLI::App* command =
    shadekit::AddCommand(shadekit, "compare", "A B", "image differences; exit 1 when RMSE > T", About);
  command->add_option("A", o->A, "the first image")->type_name("");
  command->add_option("B", o->B, "the second image")->type_name("");
  shadekit::AddValue(*command, "--threshold", "T", NonNegative("--threshold", [o](double t) { o->Threshold = t; }),
                     "exit with status 1 when the RMSE exceeds T (default: never)");
  shadekit::AddValue(*command, "--tolerance", "E", NonNegative("--tolerance", [o](double e) { o->Tolerance = e; }),
                     "per-sample tolerance for the pixel count (default 1/255)");
  return { command, [command, o]() { return Run(*command, *o); } };
}
