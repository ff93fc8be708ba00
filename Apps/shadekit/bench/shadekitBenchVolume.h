// shadekit bench: the volume part of the study. Each volume (the Shepp-Logan phantom, the skull
// and the liver of CGAL's data) is drawn in one mode by ShadeKit's ray caster at several sample
// distances and interpolations, by VTK's fixed-point and GPU ray casters at the same sample
// distances (auto-adjustment off), by the automatic choice, and, for an isosurface, as a mesh;
// each row's frame time, heap memory and error against the volume's reference: closed form for
// the phantom (its maximum, its mean and its first crossing along each ray are exact), ShadeKit's
// ray caster at an eighth of a voxel with tricubic interpolation for the real volumes.
#ifndef shadekitBenchVolume_h
#define shadekitBenchVolume_h

#include <ostream>
#include <sstream>
#include <string>
#include <vector>

namespace shadekit::bench
{
struct VolumeSpec
{
  std::string Name; // e.g. phantom128_mip_256
  std::string File; // a volume file; empty: the phantom
  int PhantomSide = 64;
  std::string Mode; // composite, maximum, average, isosurface
  bool Shade = false;
  int Size = 256;       // the image is Size x Size pixels
  bool Shadows = false; // ShadeKit's rows and the reference cast shadow rays (VTK 9.1's cannot)
};

// The volumes of the study; `quick`: the subset for make demo and the tests.
std::vector<VolumeSpec> VolumeMatrix(bool quick);

struct VolumeRow
{
  std::string Volume, Method, Interpolation, Chose;
  double SampleDistance = 0; // in voxels (of the smallest spacing)
  int Width = 0, Height = 0;
  double Median = 0, Min = 0, Max = 0, First = 0; // ms per frame; First: the first frame
  double HeapBytes = 0;                           // heap the method holds after its first frame
  double Rmse = 0, MaxError = 0;
  double Baseline = 0;     // VTK's fixed-point mapper at one voxel, on the same volume
  bool Shadows = false;    // ShadeKit's rows cast shadow rays (the baseline's do not)
  double FromRayCast = -1; // the mesh row: its image against ShadeKit's ray-cast isosurface (trilinear,
                           // one voxel), RMSE over either's footprint; -1 for the other rows
};

// Every row of one volume; `externalData`: where "@cgal" volumes are.
std::vector<VolumeRow> MeasureVolume(const VolumeSpec& spec, const std::string& externalData, double budget, int frames,
                                     std::string& error);

class VolumeReport
{
public:
  VolumeReport(int frames, double budget);
  void Add(std::vector<VolumeRow>& rows);
  bool Write(const std::string& folder, std::string& error) const;
  void PrintSummary(std::ostream& out, const std::string& folder) const;

private:
  double Budget;
  std::ostringstream Csv, Markdown;
  int Volumes = 0, Judged = 0, Met = 0;
  std::vector<double> Ratios;      // the choice's time over the cheapest ShadeKit row within the budget
  std::vector<double> FixedPoint;  // ShadeKit trilinear at one voxel over VTK's fixed point, same distance
  std::vector<std::string> Better; // volumes where ShadeKit at one voxel has the smaller error
  std::vector<std::pair<std::string, double>> Saved;             // unaccelerated over accelerated, one voxel
  std::vector<std::pair<std::string, double>> MeshAgainstVolume; // FromRayCast of each mesh row
};
} // namespace shadekit::bench

#endif
