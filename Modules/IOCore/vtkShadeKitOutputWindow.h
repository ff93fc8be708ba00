/**
 * @class vtkShadeKitOutputWindow
 * @brief Keeps VTK's errors and warnings instead of printing them, so that a tool prints one line.
 *
 * VTK prints its messages to stderr twice over (its output window, and vtkLogger's coloured
 * "ERR|" lines) and before the caller has had a chance to say what went wrong in its own words.
 * Install() makes this the output window and silences vtkLogger's stderr: messages are kept, in
 * order, one line each ("warning: vtkPLYReader: ..."), for GetText(); with SetEcho(true) (the
 * CLI's --verbose) each is also printed to stderr as it arrives, without colour codes.
 */
#ifndef vtkShadeKitOutputWindow_h
#define vtkShadeKitOutputWindow_h

#include "ShadeKitIOCoreModule.h" // for the export macro
#include "vtkOutputWindow.h"

#include <string> // for the kept text
#include <vector> // for the kept lines

class SHADEKITIOCORE_EXPORT vtkShadeKitOutputWindow : public vtkOutputWindow
{
public:
  static vtkShadeKitOutputWindow* New();
  vtkTypeMacro(vtkShadeKitOutputWindow, vtkOutputWindow);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /** Makes one instance VTK's output window (once per process) and returns it. */
  static vtkShadeKitOutputWindow* Install();

  void DisplayText(const char* text) override;

  /** Keeps one line that did not come through VTK (a library's own stderr), as DisplayText does. */
  void Keep(const std::string& line);

  /** Print each message to stderr as well as keeping it. */
  void SetEcho(bool echo) { this->Echo = echo; }
  bool GetEcho() const { return this->Echo; }

  /** The messages kept so far, one line each, oldest first (at most MaximumLines). */
  const std::vector<std::string>& GetLines() const { return this->Lines; }
  std::string GetText() const;
  void Clear()
  {
    this->Lines.clear();
    this->Dropped = 0;
  }

  /** A hostile file can make a reader warn millions of times: keep the first ones only. */
  static constexpr size_t MaximumLines = 1000;

protected:
  vtkShadeKitOutputWindow();
  ~vtkShadeKitOutputWindow() override = default;

private:
  vtkShadeKitOutputWindow(const vtkShadeKitOutputWindow&) = delete;
  void operator=(const vtkShadeKitOutputWindow&) = delete;

  std::vector<std::string> Lines;
  size_t Dropped = 0;
  bool Echo = false;
};

#endif
