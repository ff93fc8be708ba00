// shadekit bench: the transparency study. 2 to 16 nested translucent squares (a pixel lies on
// 0 to all of them), drawn front first, by each of the scene's transparency methods; times, and
// the error against the lecture's linear blend computed back to front on the CPU for each pixel.
#ifndef shadekitBenchTransparency_h
#define shadekitBenchTransparency_h

#include <string>
#include <vector>

namespace shadekit::bench
{
struct TransparencyRow
{
  std::string Scene, Method;
  int Layers = 0, Size = 0;
  double First = 0, Median = 0, Min = 0, Max = 0; // ms
  double Rmse = 0, MaxError = 0;
  double Baseline = 0; // the exact method's median on the same scene
};

// Every scene's rows; empty with `error` if a method fails.
std::vector<TransparencyRow> MeasureTransparency(bool quick, int frames, std::string& error);

// folder/transparency.csv and folder/transparency.md; false with `error` if one cannot be written.
bool WriteTransparencyReport(const std::vector<TransparencyRow>& rows, const std::string& folder, std::string& error);
} // namespace shadekit::bench

#endif
