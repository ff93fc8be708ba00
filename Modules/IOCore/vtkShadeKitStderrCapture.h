/**
 * @class vtkShadeKitStderrCapture
 * @brief Keeps what libraries print to stderr themselves (libpng's "libpng error: ..."), for a while.
 *
 * Some libraries under OpenImageIO report errors by writing to file descriptor 2 before the
 * caller learns of them, so a tool's one line of error would follow theirs. While an object of
 * this class lives, descriptor 2 goes to a temporary file; when it ends (or Stop()), descriptor 2
 * is restored and each line that was written is handed to ShadeKit's output window when it is
 * installed (printed with --verbose, kept otherwise), or written to stderr as it would have been.
 */
#ifndef vtkShadeKitStderrCapture_h
#define vtkShadeKitStderrCapture_h

#include "ShadeKitIOCoreModule.h" // for the export macro

#include <cstdio> // for FILE
#include <string> // for the captured text

class SHADEKITIOCORE_EXPORT vtkShadeKitStderrCapture
{
public:
  vtkShadeKitStderrCapture();
  ~vtkShadeKitStderrCapture();
  vtkShadeKitStderrCapture(const vtkShadeKitStderrCapture&) = delete;
  vtkShadeKitStderrCapture& operator=(const vtkShadeKitStderrCapture&) = delete;

  /** Restores stderr and forwards what was written (once); returns it. */
  std::string Stop();

private:
  int Saved = -1;
  FILE* Temporary = nullptr;
};

#endif
