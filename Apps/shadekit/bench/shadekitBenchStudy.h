// shadekit bench: what the smaller studies (textures, transparency) share. Rows of one method on
// one scene, written as DIR/<name>.csv and DIR/<name>.md, and one Pareto plot per scene.
#ifndef shadekitBenchStudy_h
#define shadekitBenchStudy_h

#include <string>
#include <vector>

namespace shadekit::bench
{
struct StudyRow
{
  std::string Scene, Method;
  std::vector<std::string> Extra;                 // the study's own columns (size, layers...)
  double First = 0, Median = 0, Min = 0, Max = 0; // ms
  double Rmse = 0, MaxError = 0;
  double Baseline = 0; // the baseline method's median on the same scene
};

struct StudyTable
{
  std::string Name;                      // the files' stem: textures, transparency
  std::string Title;                     // the Markdown heading
  std::vector<std::string> ExtraColumns; // the CSV names of StudyRow::Extra
  std::string Baseline;                  // what the ratio column divides by ("VTK's", "exact's")
};

// DIR/<name>.csv, DIR/<name>.md and DIR/plots/<scene>.png; false with `error` if one cannot be
// written.
bool WriteStudy(const std::vector<StudyRow>& rows, const StudyTable& table, const std::string& folder,
                std::string& error);
} // namespace shadekit::bench

#endif
