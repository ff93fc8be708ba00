#include "vtkShadeKitStderrCapture.h"

#include "vtkOutputWindow.h"
#include "vtkShadeKitOutputWindow.h"

#include <unistd.h>

//------------------------------------------------------------------------------
vtkShadeKitStderrCapture::vtkShadeKitStderrCapture()
{
  std::fflush(stderr);
  this->Temporary = std::tmpfile();
  this->Saved = this->Temporary ? dup(2) : -1;
  if (this->Saved < 0 || dup2(fileno(this->Temporary), 2) < 0)
  {
    // Nothing captured: stderr stays where it was.
    if (this->Saved >= 0)
    {
      close(this->Saved);
    }
    if (this->Temporary)
    {
      std::fclose(this->Temporary);
    }
    this->Saved = -1;
    this->Temporary = nullptr;
  }
}

//------------------------------------------------------------------------------
vtkShadeKitStderrCapture::~vtkShadeKitStderrCapture()
{
  this->Stop();
}

//------------------------------------------------------------------------------
std::string vtkShadeKitStderrCapture::Stop()
{
  if (!this->Temporary)
  {
    return std::string();
  }
  std::fflush(stderr);
  dup2(this->Saved, 2);
  close(this->Saved);
  std::string text;
  std::rewind(this->Temporary);
  char buffer[4096];
  size_t got = 0;
  while ((got = std::fread(buffer, 1, sizeof(buffer), this->Temporary)) > 0 && text.size() < (1u << 20))
  {
    text.append(buffer, got);
  }
  std::fclose(this->Temporary);
  this->Temporary = nullptr;
  this->Saved = -1;
  auto* window = vtkShadeKitOutputWindow::SafeDownCast(vtkOutputWindow::GetInstance());
  if (!window)
  {
    std::fputs(text.c_str(), stderr);
    return text;
  }
  size_t start = 0;
  while (start < text.size())
  {
    const size_t end = text.find('\n', start);
    const std::string line = text.substr(start, end == std::string::npos ? std::string::npos : end - start);
    if (!line.empty())
    {
      window->Keep(line);
    }
    start = end == std::string::npos ? text.size() : end + 1;
  }
  return text;
}
