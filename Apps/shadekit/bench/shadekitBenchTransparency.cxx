#include "shadekitBenchTransparency.h"

#include "shadekitBenchRun.h"

#include "vtkFloatArray.h"
#include "vtkNew.h"
#include "vtkShadeKitScene.h"
#include "vtkShadeKitSceneParser.h"
#include "vtkShadeKitSceneRenderer.h"

#include <array>
#include <cmath>
#include <sstream>

namespace shadekit::bench
{
namespace
{
struct Square
{
  std::array<double, 3> Colour;
  double Opacity, Half, Z; // half its side (no edge on a pixel centre), its depth (towards the camera)
};

std::vector<Square> Squares(int count)
{
  std::vector<Square> squares;
  for (int i = 0; i < count; ++i)
  {
    squares.push_back(
      { { { 0.5 + 0.5 * std::sin(1.7 * i), 0.5 + 0.5 * std::cos(1.3 * i + 0.5), 0.5 + 0.5 * std::sin(0.7 * i + 2.0) } },
        0.25 + 0.5 * ((i * 7) % 5) / 4.0,
        1.0037 - 0.9 * i / count,
        0.1 * i });
  }
  return squares;
}

// The scene: the squares front first (the worst order for blending as drawn), parallel view of
// [-1.2, 1.2]^2 on `size` pixels.
std::string SceneText(const std::vector<Square>& squares, const std::string& method, int size)
{
  std::ostringstream text;
  text << R"({"image": {"width": )" << size << R"(, "height": )" << size
       << R"(, "background": [0, 0, 0]}, "camera": {"position": [0, 0, 5], "projection": "parallel",
    "parallel_scale": 1.2}, "transparency": {"method": ")"
       << method << R"("}, "objects": [)";
  for (size_t i = squares.size(); i-- > 0;)
  {
    const Square& s = squares[i];
    text << (i + 1 == squares.size() ? "" : ",") << R"({"source": {"type": "plane", "width": )" << 2 * s.Half
         << R"(, "height": )" << 2 * s.Half << R"(}, "shading": "constant", "material": {"ambient": 0, "diffuse": [)"
         << s.Colour[0] << ", " << s.Colour[1] << ", " << s.Colour[2] << "], \"opacity\": " << s.Opacity
         << R"(}, "transform": {"translate": [0, 0, )" << s.Z << "]}}";
  }
  text << "]}";
  return text.str();
}
} // namespace

std::vector<StudyRow> MeasureTransparency(bool quick, int frames, std::string& error)
{
  const int size = quick ? 96 : 384;
  std::vector<StudyRow> rows;
  for (int layers : quick ? std::vector<int>{ 2, 8 } : std::vector<int>{ 2, 4, 8, 16 })
  {
    const auto squares = Squares(layers);
    // Each pixel's blend, back to front over the black background, of the squares under its centre.
    std::vector<std::array<double, 3>> reference(static_cast<size_t>(size) * size);
    for (int y = 0; y < size; ++y)
    {
      for (int x = 0; x < size; ++x)
      {
        const double px = -1.2 + 2.4 * (x + 0.5) / size, py = -1.2 + 2.4 * (y + 0.5) / size;
        std::array<double, 3> c{ { 0, 0, 0 } };
        for (const Square& s : squares) // far first
        {
          if (std::fabs(px) < s.Half && std::fabs(py) < s.Half)
          {
            for (int k = 0; k < 3; ++k)
            {
              c[k] = (1 - s.Opacity) * c[k] + s.Opacity * s.Colour[k];
            }
          }
        }
        reference[static_cast<size_t>(y) * size + x] = c;
      }
    }
    const std::string scene = "squares_" + std::to_string(layers) + "_" + std::to_string(size);
    double baseline = 0;
    for (const char* method : { "exact", "peeling", "weighted", "average", "unsorted", "auto" })
    {
      vtkShadeKitSceneDescription description;
      if (!vtkShadeKitSceneParser::ParseText(SceneText(squares, method, size), scene + ".json",
                                             vtkShadeKitSceneParser::ExternalDataDirectory(), description, error))
      {
        return {};
      }
      vtkNew<vtkShadeKitScene> loaded;
      loaded->SetDescription(description);
      vtkNew<vtkShadeKitSceneRenderer> renderer;
      if (!renderer->Render(loaded))
      {
        error = std::string(method) + ": " + renderer->GetErrorMessage();
        return {};
      }
      vtkNew<vtkFloatArray> pixels;
      const FrameTimes times = TimeFrames(renderer->GetRenderWindow(), size, frames, pixels);
      StudyRow row;
      row.Scene = scene;
      // (The automatic choice's row names what it chose, within the default budget of 0.01.)
      row.Method = std::string(method) == "auto" ? "auto: " + renderer->GetTransparencyChoice() : method;
      row.Extra = { std::to_string(layers), std::to_string(size) };
      row.First = times.First;
      row.Median = times.Median;
      row.Min = times.Min;
      row.Max = times.Max;
      double sum = 0;
      for (size_t p = 0; p < reference.size(); ++p)
      {
        for (int k = 0; k < 3; ++k)
        {
          const double d = pixels->GetComponent(static_cast<vtkIdType>(p), k) - reference[p][k];
          sum += d * d;
          row.MaxError = std::max(row.MaxError, std::fabs(d));
        }
      }
      row.Rmse = std::sqrt(sum / (3.0 * reference.size()));
      baseline = row.Method == "exact" ? row.Median : baseline;
      row.Baseline = baseline;
      rows.push_back(row);
    }
  }
  return rows;
}

StudyTable TransparencyTable()
{
  return { "transparency",
           "Transparency: each method against the linear blend computed on the CPU",
           { "layers", "size" },
           "exact's" };
}
} // namespace shadekit::bench
