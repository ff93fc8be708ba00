// shadekit: render scene files, compare images, report the rendering setup.
#include "shadekitArguments.h"

#include "vtkShadeKitOutputWindow.h"
#include "vtkVersion.h"

#include <algorithm>
#include <iostream>
#include <string>
#include <vector>

namespace
{
const char* const Usage = R"(usage: shadekit <command> [options]

commands:
  render SCENE.json|MESH -o OUT [--size WxH]   render a scene file (or one mesh) to an image
  compare A B [--threshold T] [--tolerance E]   image differences; exit 1 when RMSE > T
  info                                          window class, EGL, OpenGL and VTK versions
  bench [--quick] [--out DIR]                   the speed/accuracy study: CSV, Markdown, plots

  shadekit <command> --help   options of one command
  shadekit --version          ShadeKit and VTK versions
  --verbose                   with any command: also print VTK's own messages

exit status: 0 success, 1 compare over threshold, 2 bad usage or input, 3 no OpenGL context
)";
} // namespace

int main(int argc, char* argv[])
{
  // VTK's warnings and errors are kept, not printed: an error is one line, ShadeKit's own.
  vtkShadeKitOutputWindow* vtkMessages = vtkShadeKitOutputWindow::Install();
  std::vector<std::string> args(argv + 1, argv + argc);
  const auto verbose = std::find(args.begin(), args.end(), "--verbose");
  if (verbose != args.end())
  {
    vtkMessages->SetEcho(true);
    args.erase(verbose);
  }
  if (args.empty())
  {
    std::cerr << Usage;
    return shadekit::BadInput;
  }
  const std::string command = args.front();
  args.erase(args.begin());
  if (command == "--help" || command == "-h" || command == "help")
  {
    std::cout << Usage;
    return shadekit::Success;
  }
  if (command == "--version")
  {
    std::cout << "shadekit " << SHADEKIT_VERSION << " (VTK " << vtkVersion::GetVTKVersion() << ")\n";
    return shadekit::Success;
  }
  if (command == "render")
  {
    return shadekitRender(args);
  }
  if (command == "compare")
  {
    return shadekitCompare(args);
  }
  if (command == "info")
  {
    return shadekitInfo(args);
  }
  if (command == "bench")
  {
    return shadekitBench(args);
  }
  std::cerr << "shadekit: unknown command '" << command << "'\n" << Usage;
  return shadekit::BadInput;
}
