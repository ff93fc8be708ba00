// An ordinary VTK pipeline, rendered without an X server: linking ShadeKit::RenderingEGL is all
// it takes for vtkRenderWindow::New() to return the headless EGL window when DISPLAY is unset.
// Writes the image with ShadeKit's OpenImageIO writer and checks that something was drawn.
#include <vtkActor.h>
#include <vtkFloatArray.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkShadeKitOpenImageIOWriter.h>
#include <vtkSmartPointer.h>
#include <vtkSphereSource.h>

#include <iostream>

int main(int argc, char* argv[])
{
  const char* output = argc > 1 ? argv[1] : "sphere.png";
  vtkNew<vtkSphereSource> sphere;
  sphere->SetThetaResolution(64);
  sphere->SetPhiResolution(32);
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputConnection(sphere->GetOutputPort());
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  actor->GetProperty()->SetColor(0.9, 0.5, 0.2);
  actor->GetProperty()->SetSpecular(0.5);
  actor->GetProperty()->SetSpecularPower(40);

  vtkNew<vtkRenderer> renderer;
  renderer->AddActor(actor);
  renderer->SetBackground(0.1, 0.1, 0.2);
  auto window = vtkSmartPointer<vtkRenderWindow>::New();
  window->SetOffScreenRendering(1);
  window->SetMultiSamples(0);
  window->SetSize(256, 256);
  window->AddRenderer(renderer);
  window->Render();
  std::cout << "window: " << window->GetClassName() << "\n";

  vtkNew<vtkFloatArray> rgba;
  if (window->GetRGBAPixelData(0, 0, 255, 255, 1, rgba) == VTK_ERROR)
  {
    std::cerr << "no pixels: the render window has no OpenGL context\n";
    return 1;
  }
  vtkNew<vtkImageData> image;
  image->SetDimensions(256, 256, 1);
  image->GetPointData()->SetScalars(rgba);
  const double* centre = rgba->GetTuple4(128 * 256 + 128);
  if (centre[0] <= centre[2])
  {
    std::cerr << "the sphere is missing from the centre of the image\n";
    return 1;
  }
  vtkNew<vtkShadeKitOpenImageIOWriter> writer;
  writer->SetInputData(image);
  writer->SetFileName(output);
  if (!writer->Write())
  {
    std::cerr << writer->GetErrorMessage() << "\n";
    return 1;
  }
  std::cout << "wrote " << output << "\n";
  return 0;
}
