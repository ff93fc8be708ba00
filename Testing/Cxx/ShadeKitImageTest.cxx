// shadekit-image-test: renders a scene through the same path as `shadekit render` and compares
// it with its baseline the way VTK's own image tests do (vtkTesting: vtkImageDifference with
// per-pixel tolerance and small shifts allowed, alternates NAME_1.png, NAME_2.png...).
//
//   shadekit-image-test SCENE.json -V Testing/Data/Baseline/NAME.png -T build/Testing/Temporary
//                       [--threshold 0.15]
//
// On failure the rendered image (NAME.png) and the difference (NAME.diff.png) are left in the -T
// folder; with no baseline the rendered image is written there, ready to be reviewed and copied.
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkShadeKitScene.h"
#include "vtkShadeKitSceneRenderer.h"
#include "vtkTesting.h"
#include "vtkTrivialProducer.h"
#include "vtkUnsignedCharArray.h"
#include "vtksys/SystemTools.hxx"

#include <cmath>
#include <cstdlib>
#include <iostream>
#include <string>
#include <vector>

namespace
{
// Float RGBA in [0, 1] to the 8-bit RGB that PNG baselines hold, rounded as OpenImageIO does.
vtkSmartPointer<vtkImageData> ToBytes(vtkImageData* image)
{
  vtkDataArray* rgba = image->GetPointData()->GetScalars();
  vtkNew<vtkUnsignedCharArray> rgb;
  rgb->SetNumberOfComponents(3);
  rgb->SetNumberOfTuples(rgba->GetNumberOfTuples());
  for (vtkIdType i = 0; i < rgba->GetNumberOfTuples(); ++i)
  {
    for (int c = 0; c < 3; ++c)
    {
      const double v = rgba->GetComponent(i, c);
      const double clamped = std::isfinite(v) ? std::min(1.0, std::max(0.0, v)) : 0.0;
      rgb->SetTypedComponent(i, c, static_cast<unsigned char>(std::lround(clamped * 255.0)));
    }
  }
  auto out = vtkSmartPointer<vtkImageData>::New();
  out->SetDimensions(image->GetDimensions());
  out->GetPointData()->SetScalars(rgb);
  return out;
}
} // namespace

int main(int argc, char* argv[])
{
  if (argc < 2)
  {
    std::cerr << "usage: shadekit-image-test SCENE.json -V BASELINE.png -T TEMPDIR [--threshold T]\n";
    return 2;
  }
  double threshold = 0.15; // VTK's default for regression images
  std::vector<std::string> testingArgs = { argv[0] };
  for (int i = 2; i < argc; ++i)
  {
    const std::string arg = argv[i];
    if (arg == "--threshold" && i + 1 < argc)
    {
      threshold = std::atof(argv[++i]);
    }
    else if ((arg == "-V" || arg == "-T") && i + 1 < argc)
    {
      // vtkTesting would put VTK's data root in front of a relative path: make it absolute.
      testingArgs.push_back(arg);
      testingArgs.push_back(vtksys::SystemTools::CollapseFullPath(argv[++i]));
    }
    else
    {
      testingArgs.push_back(arg);
    }
  }
  vtkNew<vtkShadeKitScene> scene;
  if (!scene->LoadFile(argv[1]))
  {
    std::cerr << scene->GetErrorMessage() << "\n";
    return 2;
  }
  vtkNew<vtkShadeKitSceneRenderer> renderer;
  if (!renderer->Render(scene))
  {
    std::cerr << renderer->GetErrorMessage() << "\n";
    return 3;
  }
  vtkNew<vtkTrivialProducer> producer;
  producer->SetOutput(ToBytes(renderer->GetImage()));
  vtkNew<vtkTesting> testing;
  for (const std::string& arg : testingArgs)
  {
    testing->AddArgument(arg.c_str());
  }
  const int result = testing->RegressionTest(producer, threshold);
  std::cout << "image difference " << testing->GetImageDifference() << " (threshold " << threshold << ")\n";
  return result == vtkTesting::PASSED ? 0 : 1;
}
