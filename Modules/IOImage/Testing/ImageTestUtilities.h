// Helpers for the IOImage tests: small images made in code, files read back with OpenImageIO.
#ifndef ImageTestUtilities_h
#define ImageTestUtilities_h

#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkSmartPointer.h"

#include <OpenImageIO/imagebuf.h>

#include <functional>
#include <string>
#include <unistd.h>

// A width x height float RGBA image whose pixel (x, y) (VTK order: y = 0 is the bottom row) is
// given by `colour`.
inline vtkSmartPointer<vtkImageData> MakeImage(int width, int height,
                                               const std::function<std::array<float, 4>(int, int)>& colour)
{
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(width, height, 1);
  vtkNew<vtkFloatArray> rgba;
  rgba->SetNumberOfComponents(4);
  rgba->SetNumberOfTuples(static_cast<vtkIdType>(width) * height);
  for (int y = 0; y < height; ++y)
  {
    for (int x = 0; x < width; ++x)
    {
      const auto c = colour(x, y);
      rgba->SetTypedTuple(static_cast<vtkIdType>(y) * width + x, c.data());
    }
  }
  image->GetPointData()->SetScalars(rgba);
  return image;
}

inline std::string TempPath(const std::string& name)
{
  return std::string(SHADEKIT_TEST_TEMP_DIR) + "/" + std::to_string(getpid()) + "-" + name;
}

inline bool FileExists(const std::string& path)
{
  return access(path.c_str(), F_OK) == 0;
}

#endif
