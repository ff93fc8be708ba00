/**
 * @class vtkShadeKitTextureCoordinates
 * @brief Texture coordinates projected from a surface's shape (planar, cylindrical, spherical),
 * right across the seam and at the poles, and scaled for repeating textures.
 *
 * The projections, in the input's own coordinates, about its bounding box:
 * - planar: (u, v) the position along the box's two longest sides, each from 0 to 1 (the
 *   shortest side is the plane's normal; ties prefer the z axis as normal, then y);
 * - cylindrical: u the angle about the box's longest axis through its centre, from 0 to 1 (ties
 *   prefer z, then y), v the position along that axis, from 0 to 1;
 * - spherical: u the same angle, v the polar angle from the axis's lower end, from 0 to 1.
 *
 * Why not VTK's vtkTextureMapToCylinder and vtkTextureMapToSphere: with PreventSeam on (their
 * default) u runs 0 to 1 and back to 0, so the texture appears twice, mirrored; with it off,
 * the faces that cross the seam interpolate u from near 1 back to near 0 and show the whole
 * texture squeezed into one strip. Here every polygon's corners get coordinates within half a
 * turn of each other: where a polygon crosses the seam, its corners below one half are given
 * u + 1 (the point is duplicated, with all its point data, so that its other polygons keep u),
 * and a corner on the axis (a pole, where the angle is undefined) takes the mean angle of its
 * polygon's other corners. Lines and vertices keep the plain projection.
 *
 * Scale multiplies (u, v), so that a texture repeats Scale times across the surface (with the
 * texture's wrap mode set to repeat). With Mode Keep, the input's own coordinates are scaled
 * and the filter fails, naming the problem, when the input has none.
 */
#ifndef vtkShadeKitTextureCoordinates_h
#define vtkShadeKitTextureCoordinates_h

#include "ShadeKitGeometryModule.h" // for the export macro
#include "vtkPolyDataAlgorithm.h"

#include <string>

class SHADEKITGEOMETRY_EXPORT vtkShadeKitTextureCoordinates : public vtkPolyDataAlgorithm
{
public:
  static vtkShadeKitTextureCoordinates* New();
  vtkTypeMacro(vtkShadeKitTextureCoordinates, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum class Projection
  {
    Keep, // the input's own coordinates (a mesh's), only scaled
    Planar,
    Cylindrical,
    Spherical
  };
  void SetProjection(Projection projection);
  Projection GetProjection() const { return this->Mapping; }

  /** How many times the texture repeats along u and v (default 1, 1). */
  vtkSetVector2Macro(Scale, double);
  vtkGetVector2Macro(Scale, double);

  /** Points duplicated along the seam and at the poles by the last run. */
  vtkGetMacro(DuplicatedPoints, vtkIdType);

  /** Why the last run failed (empty if it did not). */
  const std::string& GetProblem() const { return this->Problem; }

protected:
  vtkShadeKitTextureCoordinates() = default;
  ~vtkShadeKitTextureCoordinates() override = default;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

private:
  vtkShadeKitTextureCoordinates(const vtkShadeKitTextureCoordinates&) = delete;
  void operator=(const vtkShadeKitTextureCoordinates&) = delete;

  Projection Mapping = Projection::Spherical;
  double Scale[2] = { 1.0, 1.0 };
  vtkIdType DuplicatedPoints = 0;
  std::string Problem;
};

#endif
