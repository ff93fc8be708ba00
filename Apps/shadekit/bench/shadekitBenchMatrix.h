// shadekit bench: the matrix, which scenes the study runs, and how many frames each method is
// timed over.
#ifndef shadekitBenchMatrix_h
#define shadekitBenchMatrix_h

#include "shadekitBenchScene.h"

#include <vector>

namespace shadekit::bench
{
// Every scene of the study; `quick`: the subset that runs in about a minute here.
std::vector<SceneSpec> Matrix(bool quick);

// The warm frames each method is timed over, after the first (which builds shaders and buffers).
int WarmFrames(bool quick);
} // namespace shadekit::bench

#endif
