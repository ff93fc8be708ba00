/**
 * @class vtkShadeKitImageErrorMetrics
 * @brief Differences between two image files, read by OpenImageIO and compared in double.
 *
 * Samples are compared as floats in [0, 1] (8-bit files are divided by 255), over the channels
 * both images have (RGB of an RGBA file against an RGB one). Reported: RMSE, PSNR (dB; infinite
 * for identical images), mean and maximum absolute error, where the maximum is, and how many
 * pixels differ by more than the tolerance in some channel. A NaN or infinite sample in either
 * image is a difference larger than any: it is counted (NonFiniteSamples), its pixel is over the
 * tolerance, and RMSE, mean and maximum error are infinite, so no threshold accepts it.
 *
 * Files are read by vtkShadeKitOpenImageIOReader: regular files only, and images of at most its
 * MaximumSamples samples (the header is read first), so a FIFO, a device or a small file
 * declaring a huge image fails at once.
 */
#ifndef vtkShadeKitImageErrorMetrics_h
#define vtkShadeKitImageErrorMetrics_h

#include "ShadeKitIOImageModule.h" // for the export macro

#include <string>

class SHADEKITIOIMAGE_EXPORT vtkShadeKitImageErrorMetrics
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
    long long NonFiniteSamples = 0;
  };

  /** Compare two files. False (with `error` naming the file and the problem) if unreadable or of different sizes. */
  static bool CompareFiles(const std::string& a, const std::string& b, double tolerance, Result& result,
                           std::string& error);
};

#endif
