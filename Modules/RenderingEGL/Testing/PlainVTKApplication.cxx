// A plain VTK program (no ShadeKit header, no ShadeKit call): built against ShadeKit::RenderingEGL
// it must render without an X server. Prints "<window class> rendered" when a sphere shows.
#include <vtkActor.h>
#include <vtkNew.h>
#include <vtkOpenGLPolyDataMapper.h>
#include <vtkPNGWriter.h>
#include <vtkPolyDataMapper.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkSmartPointer.h>
#include <vtkSphereSource.h>
#include <vtkUnsignedCharArray.h>
#include <vtkWindowToImageFilter.h>

#include <iostream>

int main(int argc, char* argv[])
{
  vtkNew<vtkSphereSource> sphere;
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputConnection(sphere->GetOutputPort());
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  vtkNew<vtkRenderer> renderer;
  renderer->AddActor(actor);
  auto window = vtkSmartPointer<vtkRenderWindow>::New();
  window->SetSize(64, 64);
  window->SetMultiSamples(0);
  window->AddRenderer(renderer);
  window->Render();
  vtkNew<vtkUnsignedCharArray> rgb;
  if (window->GetPixelData(32, 32, 32, 32, 1, rgb, 0) == VTK_ERROR || rgb->GetValue(0) == 0)
  {
    std::cerr << window->GetClassName() << ": nothing rendered\n";
    return 1;
  }
  std::cout << window->GetClassName() << " rendered (mapper " << mapper->GetClassName() << ")\n";
  if (argc > 1)
  {
    vtkNew<vtkWindowToImageFilter> grab;
    grab->SetInput(window);
    grab->ReadFrontBufferOff();
    vtkNew<vtkPNGWriter> writer;
    writer->SetInputConnection(grab->GetOutputPort());
    writer->SetFileName(argv[1]);
    writer->Write();
  }
  return 0;
}
