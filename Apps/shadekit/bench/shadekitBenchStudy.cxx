#include "shadekitBenchStudy.h"

#include "shadekitBenchPlot.h"
#include "shadekitBenchRun.h"

#include <fstream>
#include <iomanip>
#include <map>
#include <sstream>

namespace shadekit::bench
{
namespace
{
// A CSV field, quoted where it holds a comma, a quote or a line break (RFC 4180).
std::string Field(const std::string& value)
{
  if (value.find_first_of(",\"\n") == std::string::npos)
  {
    return value;
  }
  std::string quoted = "\"";
  for (char c : value)
  {
    quoted += c == '"' ? std::string("\"\"") : std::string(1, c);
  }
  return quoted + "\"";
}
} // namespace

bool WriteStudy(const std::vector<StudyRow>& rows, const StudyTable& table, const std::string& folder,
                std::string& error)
{
  std::ostringstream csv, markdown;
  csv << "scene,method";
  for (const std::string& column : table.ExtraColumns)
  {
    csv << "," << column;
  }
  csv << ",ms_median,ms_min,ms_max,first_ms,rmse,max_error,baseline\n";
  // The study's own columns after the method's name, in both files.
  std::string extraHeader, extraRule;
  for (const std::string& column : table.ExtraColumns)
  {
    extraHeader += " " + column + " |";
    extraRule += "---|";
  }
  markdown << "# " << table.Title << "\n\n"
           << "| scene | method |" << extraHeader << " ms (median) | of " << table.Baseline
           << " | first frame ms | RMSE | max error |\n"
           << "|---|---|" << extraRule << "---|---|---|---|---|\n";
  std::map<std::string, std::vector<Row>> points; // the plots': one point a row
  for (const StudyRow& r : rows)
  {
    csv << Field(r.Scene) << "," << Field(r.Method);
    for (const std::string& value : r.Extra)
    {
      csv << "," << Field(value);
    }
    csv << "," << r.Median << "," << r.Min << "," << r.Max << "," << r.First << "," << r.Rmse << "," << r.MaxError
        << "," << r.Baseline << "\n";
    markdown << "| " << r.Scene << " | " << r.Method << " |";
    for (const std::string& value : r.Extra)
    {
      markdown << " " << value << " |";
    }
    markdown << " " << std::fixed << std::setprecision(2) << r.Median << " | "
             << (r.Baseline > 0 ? r.Median / r.Baseline : 0.0) << " | " << r.First << " | " << std::setprecision(4)
             << r.Rmse << " | " << r.MaxError << " |\n"
             << std::defaultfloat;
    Row point;
    point.Scene = r.Scene;
    point.Method = r.Method;
    point.Median = r.Median;
    point.Rmse = r.Rmse;
    points[r.Scene].push_back(point);
  }
  for (const auto& [name, text] :
       { std::make_pair(table.Name + ".csv", csv.str()), std::make_pair(table.Name + ".md", markdown.str()) })
  {
    std::ofstream out(folder + "/" + name);
    out << text;
    if (!out)
    {
      error = folder + "/" + name + ": cannot write it";
      return false;
    }
  }
  for (const auto& [scene, sceneRows] : points)
  {
    const std::string plot = folder + "/plots/" + scene + ".png";
    if (!Plot(sceneRows, plot))
    {
      error = plot + ": cannot write the plot";
      return false;
    }
  }
  return true;
}
} // namespace shadekit::bench
