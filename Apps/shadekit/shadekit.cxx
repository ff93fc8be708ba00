// shadekit: render scene files, compare images, report the rendering setup.
#include "shadekitArguments.h"

#include "vtkShadeKitOutputWindow.h"

#include <iostream>
#include <string>
#include <vector>

int main(int argc, char* argv[])
{
  // VTK's warnings and errors are kept, not printed: an error is one line, ShadeKit's own.
  vtkShadeKitOutputWindow* vtkMessages = vtkShadeKitOutputWindow::Install();
  CLI::App shadekit;
  shadekit::SetUpShadeKit(shadekit);
  const shadekit::Command commands[] = { shadekitRender(shadekit), shadekitCompare(shadekit), shadekitInfo(shadekit),
                                         shadekitBench(shadekit) };
  const std::vector<std::string> args(argv + 1, argv + argc);
  try
  {
    shadekit.parse(argc, argv);
  }
  catch (const CLI::ParseError& error)
  {
    return shadekit::ParseFailed(shadekit, error, args);
  }
  vtkMessages->SetEcho(shadekit::Verbose(shadekit));
  // Arguments before the command, or no command at all.
  const std::vector<std::string> unknown = shadekit.remaining();
  if (!unknown.empty() && unknown.front() == "help")
  {
    std::cout << shadekit::Help(shadekit);
    return shadekit::Success;
  }
  if (!unknown.empty())
  {
    std::cerr << "shadekit: unknown command '" << unknown.front() << "'\n" << shadekit::Help(shadekit);
    return shadekit::BadInput;
  }
  for (const shadekit::Command& command : commands)
  {
    if (command.App->parsed())
    {
      return command.Run();
    }
  }
  std::cerr << shadekit::Help(shadekit);
  return shadekit::BadInput;
}
