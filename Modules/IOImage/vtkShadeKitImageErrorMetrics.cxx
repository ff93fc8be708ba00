#include "vtkShadeKitImageErrorMetrics.h"

#include "vtkShadeKitAlgorithmErrors.h"
#include "vtkShadeKitOpenImageIOReader.h"

#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPointData.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace
{
// The image as floats in [0, 1] (8- and 16-bit samples divided by 255 and 65535), read by
// vtkShadeKitOpenImageIOReader: its checks, its messages naming the file.
struct Loaded
{
  int Width = 0, Height = 0, Channels = 0;
  std::vector<float> Samples; // rows top-down, as image files and their coordinates go
};

bool Load(const std::string& fileName, Loaded& image, std::string& error)
{
  vtkNew<vtkShadeKitOpenImageIOReader> reader;
  reader->SetFileName(fileName);
  {
    // The reader's failure is this function's error, not a message of VTK's on the terminal.
    vtkShadeKitAlgorithmErrors quiet;
    quiet.Watch(reader);
    reader->Update();
  }
  if (!reader->GetErrorMessage().empty())
  {
    error = reader->GetErrorMessage();
    return false;
  }
  vtkImageData* data = reader->GetOutput();
  int dims[3];
  data->GetDimensions(dims);
  vtkDataArray* scalars = data->GetPointData()->GetScalars();
  image.Width = dims[0];
  image.Height = dims[1];
  image.Channels = scalars->GetNumberOfComponents();
  const double scale = scalars->GetDataType() == VTK_UNSIGNED_CHAR ? 1.0 / 255.0
    : scalars->GetDataType() == VTK_UNSIGNED_SHORT                 ? 1.0 / 65535.0
                                                                   : 1.0;
  const std::size_t row = static_cast<std::size_t>(image.Width) * image.Channels;
  image.Samples.resize(row * image.Height);
  for (int y = 0; y < image.Height; ++y)
  {
    const vtkIdType from = static_cast<vtkIdType>(image.Height - 1 - y) * image.Width; // VTK's rows: bottom-up
    float* to = image.Samples.data() + row * y;
    for (int x = 0; x < image.Width; ++x)
    {
      for (int c = 0; c < image.Channels; ++c)
      {
        to[static_cast<std::size_t>(x) * image.Channels + c] =
          static_cast<float>(scalars->GetComponent(from + x, c) * scale);
      }
    }
  }
  return true;
}
} // namespace

bool vtkShadeKitImageErrorMetrics::CompareFiles(const std::string& a, const std::string& b, double tolerance,
                                                Result& result, std::string& error)
{
  Loaded first, second;
  if (!Load(a, first, error) || !Load(b, second, error))
  {
    return false;
  }
  if (first.Width != second.Width || first.Height != second.Height)
  {
    error = "images differ in size: " + a + " is " + std::to_string(first.Width) + "x" + std::to_string(first.Height) +
      ", " + b + " is " + std::to_string(second.Width) + "x" + std::to_string(second.Height);
    return false;
  }
  const int channels = std::min(first.Channels, second.Channels);
  const size_t width = static_cast<size_t>(first.Width);
  result = Result();
  double squares = 0, absolute = 0;
  bool firstNonFinite = true;
  for (int y = 0; y < first.Height; ++y)
  {
    const float* rowA = first.Samples.data() + static_cast<size_t>(y) * width * static_cast<size_t>(first.Channels);
    const float* rowB = second.Samples.data() + static_cast<size_t>(y) * width * static_cast<size_t>(second.Channels);
    for (size_t x = 0; x < width; ++x)
    {
      bool over = false;
      for (int c = 0; c < channels; ++c)
      {
        const double va = rowA[x * static_cast<size_t>(first.Channels) + static_cast<size_t>(c)];
        const double vb = rowB[x * static_cast<size_t>(second.Channels) + static_cast<size_t>(c)];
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
  result.Pixels = static_cast<long long>(first.Width) * first.Height;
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
