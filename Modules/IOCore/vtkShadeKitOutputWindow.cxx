#include "vtkShadeKitOutputWindow.h"

#include "vtkLogger.h"
#include "vtkObjectFactory.h"
#include "vtkSmartPointer.h"

#include <cctype>
#include <cstdio>

vtkStandardNewMacro(vtkShadeKitOutputWindow);

namespace
{
// "ERROR: In /path/vtkX.cxx, line 12\nvtkX (0x55): the message\n\n" -> "vtkX: the message"
std::string OneLine(const std::string& text)
{
  std::string body = text;
  if (body.rfind("ERROR: In ", 0) == 0 || body.rfind("Warning: In ", 0) == 0 ||
      body.rfind("Generic Warning: In ", 0) == 0 || body.rfind("Debug: In ", 0) == 0)
  {
    const size_t newline = body.find('\n');
    body = newline == std::string::npos ? std::string() : body.substr(newline + 1);
  }
  const size_t address = body.find(" (0x");
  const size_t close = address == std::string::npos ? address : body.find("): ", address);
  if (close != std::string::npos && body.find('\n') > address)
  {
    body = body.substr(0, address) + ": " + body.substr(close + 3);
  }
  std::string line;
  for (char c : body)
  {
    if (c == '\n' || c == '\r' || c == '\t')
    {
      c = ' ';
    }
    if (std::isprint(static_cast<unsigned char>(c)) || static_cast<unsigned char>(c) >= 0x80)
    {
      line += c;
    }
  }
  while (!line.empty() && line.back() == ' ')
  {
    line.pop_back();
  }
  const size_t first = line.find_first_not_of(' ');
  return first == std::string::npos ? std::string() : line.substr(first);
}
} // namespace

//------------------------------------------------------------------------------
vtkShadeKitOutputWindow::vtkShadeKitOutputWindow()
{
  this->PromptUserOff();
}

//------------------------------------------------------------------------------
vtkShadeKitOutputWindow* vtkShadeKitOutputWindow::Install()
{
  static vtkSmartPointer<vtkShadeKitOutputWindow> instance;
  if (!instance)
  {
    instance = vtkSmartPointer<vtkShadeKitOutputWindow>::New();
    vtkOutputWindow::SetInstance(instance);
    // vtkLogger prints VTK's errors to stderr itself, in colour, besides the output window.
    vtkLogger::SetStderrVerbosity(vtkLogger::VERBOSITY_OFF);
  }
  return instance;
}

//------------------------------------------------------------------------------
void vtkShadeKitOutputWindow::DisplayText(const char* text)
{
  if (!text)
  {
    return;
  }
  const char* kind = "";
  switch (this->GetCurrentMessageType())
  {
    case MESSAGE_TYPE_ERROR:
      kind = "error: ";
      break;
    case MESSAGE_TYPE_WARNING:
    case MESSAGE_TYPE_GENERIC_WARNING:
      kind = "warning: ";
      break;
    case MESSAGE_TYPE_DEBUG:
      kind = "debug: ";
      break;
    default:
      break;
  }
  const std::string line = OneLine(text);
  if (line.empty())
  {
    return;
  }
  this->Keep(std::string("vtk ") + kind + line);
}

//------------------------------------------------------------------------------
void vtkShadeKitOutputWindow::Keep(const std::string& message)
{
  if (this->Echo)
  {
    std::fprintf(stderr, "%s\n", message.c_str());
  }
  if (this->Lines.size() < MaximumLines)
  {
    this->Lines.push_back(message);
  }
  else
  {
    ++this->Dropped;
  }
}

//------------------------------------------------------------------------------
std::string vtkShadeKitOutputWindow::GetText() const
{
  std::string text;
  for (const std::string& line : this->Lines)
  {
    text += line + "\n";
  }
  if (this->Dropped > 0)
  {
    text += "(" + std::to_string(this->Dropped) + " more messages)\n";
  }
  return text;
}

//------------------------------------------------------------------------------
void vtkShadeKitOutputWindow::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Lines: " << this->Lines.size() << " (+" << this->Dropped << " dropped)\n";
  os << indent << "Echo: " << this->Echo << "\n";
}
