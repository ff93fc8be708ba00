// shadekit bench: the texture study. A receding checkerboard plane, magnified (the texture once)
// and minified (repeated 8 times), drawn unlit by VTK's stock mapper (trilinear mipmaps: the
// baseline) and by ShadeKit's with each filter and with screen-space coordinates; each image
// against the exact area average of the checks under its pixels (vtkShadeKitCheckerboard).
#ifndef shadekitBenchTexture_h
#define shadekitBenchTexture_h

#include "shadekitBenchStudy.h"

#include <string>
#include <vector>

namespace shadekit::bench
{
// Every scene's rows (extra columns: size, repeats); empty with `error` if the checkerboard
// cannot be read.
std::vector<StudyRow> MeasureTextures(bool quick, int frames, std::string& error);

// How the rows are written.
StudyTable TextureTable();
} // namespace shadekit::bench

#endif
