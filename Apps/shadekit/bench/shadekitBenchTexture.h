// shadekit bench: the texture study. A receding checkerboard plane, magnified (the texture once)
// and minified (repeated 8 times), drawn unlit by VTK's stock mapper (trilinear mipmaps: the
// baseline) and by ShadeKit's with each filter and with screen-space coordinates; each image
// against the exact area average of the checks under its pixels (vtkShadeKitCheckerboard).
#ifndef shadekitBenchTexture_h
#define shadekitBenchTexture_h

#include <string>
#include <vector>

namespace shadekit::bench
{
struct TextureRow
{
  std::string Scene, Method;
  int Size = 0;
  double Repeats = 1;
  double First = 0, Median = 0, Min = 0, Max = 0; // ms
  double Rmse = 0, MaxError = 0;
  double Baseline = 0; // the stock mapper's median on the same scene
};

// Every scene's rows; empty with `error` if the checkerboard cannot be read.
std::vector<TextureRow> MeasureTextures(bool quick, int frames, std::string& error);

// folder/textures.csv and folder/textures.md; false with `error` if one cannot be written.
bool WriteTextureReport(const std::vector<TextureRow>& rows, const std::string& folder, std::string& error);
} // namespace shadekit::bench

#endif
