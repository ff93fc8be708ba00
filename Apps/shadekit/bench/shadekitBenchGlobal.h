// shadekit bench: the global effects' study. Four scenes of the scene format, built as JSON
// text: spheres on a floor under a point light and a disc area light (shadows), a mirror sphere
// beside a diffuse box (reflections), a glass and a translucent sphere over a checked floor
// (transparency), and the Cornell box (its data root's meshes and colours). Each is drawn by the
// raster renderer (shadow maps, PCSS for the area lights' stand-ins, the exact transparency
// method), by Whitted ray tracing at 1 and 4 samples a pixel, by the path tracer at 4, 16 and 64,
// and by the automatic choice within an RMSE of 0.05; the Cornell box by radiosity too, at
// several patch sizes. Times, and the error against the path tracer at 1024 samples a pixel (256
// in a quick run), rendered once with a seed of its own (the Cornell box's on its surfaces, its
// light's pixels left out).
#ifndef shadekitBenchGlobal_h
#define shadekitBenchGlobal_h

#include "shadekitBenchStudy.h"

#include <iosfwd>
#include <string>
#include <vector>

namespace shadekit::bench
{
// Every scene's rows (extra columns: settings, spp, depth) of the scenes whose name holds `only`
// (all four when none does); empty with `error` if a render fails.
std::vector<StudyRow> MeasureGlobal(bool quick, int frames, const std::string& only, std::string& error);

// How the rows are written.
StudyTable GlobalTable();

// The study: measures, writes DIR/global.csv, DIR/global.md (the table, then for each scene the
// cheapest method within an RMSE of 0.01 and of 0.05, and the path tracer's error at 16 samples
// over its error at 64, 2 where it falls as 1/sqrt(spp)) and DIR/plots/global_*.png, and prints the
// choices and the number of rows to `out`. False with `error` if a render or a file fails.
bool GlobalStudy(bool quick, int frames, const std::string& only, const std::string& folder, std::ostream& out,
                 std::string& error);
} // namespace shadekit::bench

#endif
