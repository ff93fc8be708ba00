// What every ShadeKit fuzz target shares: a scratch folder holding nothing (so that files an input
// names resolve to nothing, and runs do not depend on the machine) and VTK's messages kept quiet.
#ifndef ShadeKitFuzzTarget_h
#define ShadeKitFuzzTarget_h

#include "vtkShadeKitOutputWindow.h"

#include <cstdlib>
#include <string>
#include <unistd.h>

namespace shadekit_fuzz
{
// An empty folder of this process's own, made once.
inline const std::string& ScratchFolder()
{
  static const std::string folder = []
  {
    const char* base = std::getenv("TMPDIR");
    std::string pattern = std::string(base && *base ? base : "/tmp") + "/shadekit-fuzz-XXXXXX";
    if (!mkdtemp(&pattern[0]))
    {
      std::abort();
    }
    // Data roots ("@cgal/...") resolve under it too: nothing there.
    setenv("SHADEKIT_EXTERNAL_DATA", pattern.c_str(), 1);
    vtkShadeKitOutputWindow::Install()->SetEcho(std::getenv("SHADEKIT_FUZZ_VERBOSE") != nullptr);
    return pattern;
  }();
  return folder;
}

// Keeps the output window from growing: the first thousand lines are kept, then counted.
inline void ForgetMessages()
{
  vtkShadeKitOutputWindow::Install()->Clear();
}
} // namespace shadekit_fuzz

#endif
