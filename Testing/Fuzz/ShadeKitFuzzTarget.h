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
// The fuzz runs pass -close_fd_mask=2: libFuzzer and the sanitizers then report to a copy of
// stderr, and fd 2 goes to /dev/null. That silences the libraries' complaints, and it keeps a
// crash report from vanishing into a reader's capture of stderr (vtkShadeKitStderrCapture moves
// fd 2 to a temporary file while VTK, GDCM or CGAL read; a crash there was once reported by
// nothing but an exit status). A target's own verdict goes to this copy, taken before main.
inline const int VerdictFd = dup(2);

// Says what the target found wrong, then aborts (the sanitizer prints the stack, libFuzzer keeps
// the input).
[[noreturn]] inline void Fail(const std::string& what)
{
  const std::string line = "fuzz target: " + what + "\n";
  if (write(VerdictFd >= 0 ? VerdictFd : 2, line.data(), line.size()) < 0)
  {
    // Nowhere to say it: the abort still says that something failed.
  }
  std::abort();
}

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
