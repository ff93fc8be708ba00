// shadekit bench: the shadow study. A sphere over a plane under a directional light (the exact
// umbra, a ray per pixel) and a disc light over a straight edge (the exact share of the light
// each point sees), each drawn by ShadeKit's shadow maps at several map and filter sizes, with
// and without percentage-closer soft shadows, and by VTK's vtkShadowMapPass at the same map
// sizes; times, the error of the plane's brightness, and the shadow's boundary displacement
// (umbra) or penumbra width (disc light).
#ifndef shadekitBenchShadows_h
#define shadekitBenchShadows_h

#include "shadekitBenchStudy.h"

#include <string>
#include <vector>

namespace shadekit::bench
{
// Every scene's rows (extra columns: map, filter, light_size, boundary, penumbra); empty with
// `error` if a method fails.
std::vector<StudyRow> MeasureShadows(bool quick, int frames, std::string& error);

// How the rows are written.
StudyTable ShadowTable();
} // namespace shadekit::bench

#endif
