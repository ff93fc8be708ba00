/**
 * @class vtkShadeKitAlgorithmErrors
 * @brief The first error a VTK algorithm (or its executive) reports, kept instead of printed.
 *
 * ShadeKit's readers run VTK's own readers inside them and turn their failures into one message
 * that names the file; VTK's message text is kept without its "ERROR: In file, line N\nvtkClass
 * (0x...): " prefix (also when a helper object's message is passed on with its own prefix), on
 * one line. Watch() every algorithm whose errors matter, then read First().
 */
#ifndef vtkShadeKitAlgorithmErrors_h
#define vtkShadeKitAlgorithmErrors_h

#include "ShadeKitIOCoreModule.h" // for the export macro
#include "vtkNew.h"               // for the callback

#include <string>

class vtkAlgorithm;
class vtkCallbackCommand;

class SHADEKITIOCORE_EXPORT vtkShadeKitAlgorithmErrors
{
public:
  vtkShadeKitAlgorithmErrors();
  ~vtkShadeKitAlgorithmErrors();
  vtkShadeKitAlgorithmErrors(const vtkShadeKitAlgorithmErrors&) = delete;
  vtkShadeKitAlgorithmErrors& operator=(const vtkShadeKitAlgorithmErrors&) = delete;

  /** Catches `algorithm`'s errors and warnings, and its executive's errors. */
  void Watch(vtkAlgorithm* algorithm);

  /** The first error's text; empty if none. */
  const std::string& First() const { return this->FirstError; }

  /** VTK's message without its location and class prefixes, on one line (exposed for tests). */
  static std::string Text(std::string message);

private:
  std::string FirstError;
  vtkNew<vtkCallbackCommand> Command;
};

#endif
