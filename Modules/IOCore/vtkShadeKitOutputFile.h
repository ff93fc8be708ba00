/**
 * @class vtkShadeKitOutputFile
 * @brief Writes a file completely or not at all: an exclusive temporary file, renamed into place.
 *
 * Open() creates `.sk-XXXXXX<ext>` in the target's folder with mkostemps(): the name is random,
 * created with O_EXCL (so a planted file or symbolic link is never written through), short enough
 * for any legal target name, and keeps the target's extension for libraries that choose a format
 * by it. Commit() renames it over the target (rename() replaces a link at the target rather than
 * following it); the destructor removes it if Commit() was never reached, so an error leaves no
 * file behind.
 */
#ifndef vtkShadeKitOutputFile_h
#define vtkShadeKitOutputFile_h

#include "ShadeKitIOCoreModule.h" // for the export macro

#include <cstdio> // for FILE
#include <string> // for paths

class SHADEKITIOCORE_EXPORT vtkShadeKitOutputFile
{
public:
  vtkShadeKitOutputFile() = default;
  ~vtkShadeKitOutputFile();
  vtkShadeKitOutputFile(const vtkShadeKitOutputFile&) = delete;
  vtkShadeKitOutputFile& operator=(const vtkShadeKitOutputFile&) = delete;

  /** Creates the temporary file for `target`. False, with `problem` naming the target, on failure. */
  bool Open(const std::string& target, std::string& problem);

  /** The open temporary file, as a stdio stream (owned by this object). */
  FILE* GetStream() const { return this->Stream; }
  const std::string& GetTemporaryPath() const { return this->Temporary; }
  const std::string& GetTarget() const { return this->Target; }

  /** Writes `text` to the stream; false (with `problem`) if the write fails. */
  bool Write(const std::string& text, std::string& problem);

  /** Flushes, closes and renames into place. False (with `problem`) on any failure. */
  bool Commit(std::string& problem);

  /** Closes and removes the temporary file (also done by the destructor). */
  void Discard();

  /** Writes `text` to `target` in one piece: Open, Write, Commit. */
  static bool WriteWhole(const std::string& target, const std::string& text, std::string& problem);

private:
  std::string Target;
  std::string Temporary;
  FILE* Stream = nullptr;
};

#endif
