/**
 * @class vtkShadeKitCheckerboard
 * @brief The exact image of a checkerboard plane seen by a perspective camera, each pixel the
 * area average of the checks it covers: the reference the texture filters are measured against.
 *
 * The plane is origin + s U + t V for s, t in [0, 1]; its texture coordinates are (s, t) times
 * Repeats, and the checks are those of Data/Textures/checkerboard.png as VTK reads it (rows
 * bottom-up): ChecksPerTexture by ChecksPerTexture checks per texture, the check (i, j) white (1)
 * where i + j is odd, else black (0). The camera is VTK's: a vertical view angle, square pixels,
 * image rows bottom-up, pixel (x, y) covering [x, x + 1] by [y, y + 1]. Each pixel is integrated
 * with Samples by Samples stratified points; a pixel that the plane does not cover whole has no
 * reference (Covered() false), so that silhouettes are not compared.
 */
#ifndef vtkShadeKitCheckerboard_h
#define vtkShadeKitCheckerboard_h

#include "ShadeKitPhantomModule.h" // for the export macro

#include <array>
#include <cstddef>
#include <vector>

class SHADEKITPHANTOM_EXPORT vtkShadeKitCheckerboard
{
public:
  using Vec3 = std::array<double, 3>;

  struct Camera
  {
    Vec3 Position{ { 0.0, 0.0, 1.0 } };
    Vec3 FocalPoint{ { 0.0, 0.0, 0.0 } };
    Vec3 ViewUp{ { 0.0, 1.0, 0.0 } };
    double ViewAngle = 30.0; // degrees, vertical
  };

  struct Plane
  {
    Vec3 Origin{ { 0.0, 0.0, 0.0 } };
    Vec3 U{ { 1.0, 0.0, 0.0 } }; // s from 0 to 1
    Vec3 V{ { 0.0, 1.0, 0.0 } }; // t from 0 to 1
    double Repeats = 1.0;        // texture repeats across the plane, along s and t
    int ChecksPerTexture = 8;
  };

  /** 1 on a white check, 0 on a black one, at the plane's (s, t). */
  static double Value(const Plane& plane, double s, double t);

  /** The reference image, width * height values, rows bottom-up. */
  vtkShadeKitCheckerboard(const Camera& camera, const Plane& plane, int width, int height, int samples = 16);

  double At(int x, int y) const { return this->Image[static_cast<size_t>(y) * this->Width + x]; }
  bool Covered(int x, int y) const { return this->Whole[static_cast<size_t>(y) * this->Width + x] != 0; }
  int CoveredPixels() const;

private:
  int Width, Height;
  std::vector<double> Image;
  std::vector<char> Whole;
};

#endif
