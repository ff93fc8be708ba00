/**
 * @class vtkImageErrorMetrics
 * @brief Differences between two image files, computed with OpenImageIO's ImageBufAlgo::compare.
 *
 * Samples are compared as floats in [0, 1] (8-bit files are divided by 255), over the channels
 * both images have (RGB of an RGBA file against an RGB one). Reported: RMSE, PSNR (dB; infinite
 * for identical images), mean and maximum absolute error, where the maximum is, and how many
 * pixels differ by more than the tolerance in some channel.
 */
#ifndef vtkImageErrorMetrics_h
#define vtkImageErrorMetrics_h

#include "ShadeKitIOImageModule.h" // for the export macro

#include <string>

class SHADEKITIOIMAGE_EXPORT vtkImageErrorMetrics
{
public:
  struct Result
  {
    double RMSE = 0;
    double PSNR = 0;
    double MeanError = 0;
    double MaxError = 0;
    int MaxX = 0, MaxY = 0, MaxChannel = 0;
    long long PixelsOverTolerance = 0;
    long long Pixels = 0;
    int Channels = 0;
  };

  /** Compare two files. False (with `error` naming the file and the problem) if unreadable or of different sizes. */
  static bool CompareFiles(const std::string& a, const std::string& b, double tolerance,
    Result& result, std::string& error);
};

#endif
