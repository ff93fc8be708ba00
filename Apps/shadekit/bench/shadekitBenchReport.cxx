#include "shadekitBenchReport.h"

#include "vtkShadeKitOutputFile.h"

#include <algorithm>
#include <iomanip>

namespace shadekit::bench
{
Report::Report(bool quick, int frames, double budget)
  : Budget(budget)
{
  this->Csv << "scene,method,chose,triangles,width,height,samples,ms_median,ms_min,ms_max,build_ms,gpu_bytes,rmse,"
               "max_error,highlight_error,baseline\n";
  this->Markdown << "# shadekit bench" << (quick ? " --quick" : "") << "\n\nFrame times in ms (median of " << frames
                 << " warm frames), errors against the lighting core on the exact surface (colours in [0, 1]); "
                    "baseline: VTK's stock mapper on the same scene. Automatic choice within an RMSE of "
                 << budget
                 << ".\n\n| scene | method | triangles | ms | x stock | build ms | RMSE | max | highlight "
                    "|\n|---|---|---|---|---|---|---|---|---|\n";
}

void Report::Add(std::vector<Row>& rows)
{
  for (Row& r : rows)
  {
    r.Baseline = rows.front().Median;
    this->Csv << r.Scene << "," << r.Method << "," << r.Chose << "," << r.Triangles << "," << r.Width << "," << r.Height
              << "," << r.Samples << "," << r.Median << "," << r.Min << "," << r.Max << "," << r.Build << ","
              << r.GpuBytes << "," << r.Rmse << "," << r.MaxError << "," << r.HighlightError << "," << r.Baseline
              << "\n";
    this->Markdown << "| " << r.Scene << " | " << r.Method << (r.Chose.empty() ? "" : " (" + r.Chose + ")") << " | "
                   << r.Triangles << " | " << std::fixed << std::setprecision(2) << r.Median << " | "
                   << r.Median / r.Baseline << " | " << r.Build << " | " << std::setprecision(4) << r.Rmse << " | "
                   << r.MaxError << " | " << r.HighlightError << " |\n"
                   << std::defaultfloat;
  }
  // How the automatic choice did: within the budget? at what cost against the cheapest method
  // that is (the chosen method's own row, so that both times come from one table)?
  const Row& automatic = rows.back();
  const Row* cheapest = nullptr;
  const Row* chosen = nullptr;
  for (const Row& r : rows)
  {
    if (r.Method != "stock" && r.Method != "auto" && r.Rmse <= this->Budget &&
        (!cheapest || r.Median < cheapest->Median))
    {
      cheapest = &r;
    }
    chosen = r.Method == automatic.Chose ? &r : chosen;
  }
  // A scene where no method is within the budget (too coarse a tessellation: its silhouette
  // alone is over it) is not one the choice can meet; it is counted apart.
  if (cheapest)
  {
    ++this->Judged;
    this->Met += automatic.Rmse <= this->Budget ? 1 : 0;
    if (chosen)
    {
      this->Ratios.push_back(chosen->Median / cheapest->Median);
    }
  }
}

bool Report::Write(const std::string& folder, std::string& error) const
{
  return vtkShadeKitOutputFile::WriteWhole(folder + "/results.csv", this->Csv.str(), error) &&
    vtkShadeKitOutputFile::WriteWhole(folder + "/results.md", this->Markdown.str(), error);
}

void Report::PrintSummary(std::ostream& out, const std::string& folder, size_t scenes) const
{
  std::vector<double> ratios = this->Ratios;
  std::sort(ratios.begin(), ratios.end());
  const double ratio = ratios.empty() ? 0.0 : ratios[ratios.size() / 2];
  out << "wrote " << folder << "/results.csv, " << folder << "/results.md and " << scenes << " plots in " << folder
      << "/plots\n";
  out << "auto: " << this->Judged << " of " << scenes << " scenes have a method within the budget of " << this->Budget
      << " (in the others the tessellation's silhouette alone exceeds it); the figures below are over those\n";
  out << std::fixed << "auto: budget met on " << std::setprecision(1)
      << (this->Judged ? 100.0 * this->Met / this->Judged : 0.0) << "% of scenes\n";
  out << "auto: cost ratio " << std::setprecision(2) << ratio
      << " (median, against the cheapest method within budget)\n";
}
} // namespace shadekit::bench
