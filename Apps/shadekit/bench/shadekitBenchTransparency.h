// shadekit bench: the transparency study. 2 to 16 nested translucent squares (a pixel lies on
// 0 to all of them), drawn front first, by each of the scene's transparency methods; times, and
// the error against the lecture's linear blend computed back to front on the CPU for each pixel.
#ifndef shadekitBenchTransparency_h
#define shadekitBenchTransparency_h

#include "shadekitBenchStudy.h"

#include <string>
#include <vector>

namespace shadekit::bench
{
// Every scene's rows (extra columns: layers, size); empty with `error` if a method fails.
std::vector<StudyRow> MeasureTransparency(bool quick, int frames, std::string& error);

// How the rows are written.
StudyTable TransparencyTable();
} // namespace shadekit::bench

#endif
