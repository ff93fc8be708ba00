// shadekit bench: the plots. Error against time for one scene's methods, with the Pareto front.
#ifndef shadekitBenchPlot_h
#define shadekitBenchPlot_h

#include "shadekitBenchRun.h"

#include <string>
#include <vector>

namespace shadekit::bench
{
// Draws `rows` (one scene's) with VTK's charts in the headless window and writes `file`; false if
// it cannot be written.
bool Plot(const std::vector<Row>& rows, const std::string& file);
} // namespace shadekit::bench

#endif
