// shadekit bench: the report. results.csv, results.md, and how the automatic choice did.
#ifndef shadekitBenchReport_h
#define shadekitBenchReport_h

#include "shadekitBenchRun.h"

#include <ostream>
#include <sstream>
#include <string>
#include <vector>

namespace shadekit::bench
{
class Report
{
public:
  Report(bool quick, int frames, double budget);

  // One scene's rows, in the order of Methods (the stock mapper's first, the automatic choice's
  // last); sets their Baseline.
  void Add(std::vector<Row>& rows);

  // Writes folder/results.csv and folder/results.md; false (with `error`) if one cannot be written.
  bool Write(const std::string& folder, std::string& error) const;

  // The lines after the runs: what was written, and how the automatic choice did over `scenes`.
  void PrintSummary(std::ostream& out, const std::string& folder, size_t scenes) const;

private:
  double Budget;
  std::ostringstream Csv, Markdown;
  int Met = 0, Judged = 0;    // scenes where the choice met the budget, of those where a method can
  std::vector<double> Ratios; // the chosen method's time over the cheapest one's within the budget
};
} // namespace shadekit::bench

#endif
