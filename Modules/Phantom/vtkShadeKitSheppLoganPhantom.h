/**
 * @class vtkShadeKitSheppLoganPhantom
 * @brief The 3-D modified Shepp-Logan phantom in closed form, without VTK types: the exact
 * reference of ShadeKit's volume rendering (line integrals, maximum and minimum intensity
 * projections, means, isosurface depths, surface distances).
 *
 * The phantom is Toft's ten ellipsoids on [-1, 1]^3 (Table()), mapped to a physical box: the
 * unit point u is the physical point Centre + HalfSize * u (so a half-size of 100 makes a head
 * 200 mm across). Everything below takes and returns physical coordinates and lengths.
 *
 * Convention (one, used by the table, Density(), the rays and the distances alike): ellipsoid e
 * has centre c, semi-axes (a, b, c) and Euler angles (phi, theta, psi) in degrees; its rotation
 * is R = Rz(phi) Ry(theta) Rz(psi), with Rz(w) = [cos w, -sin w, 0; sin w, cos w, 0; 0, 0, 1] and
 * Ry(w) = [cos w, 0, sin w; 0, 1, 0; -sin w, 0, cos w]. R turns the ellipsoid's own axes about
 * its own centre (the centre does not rotate): the columns of R are the directions of the a, b
 * and c axes. A point p is inside when q = R^T (p - c) has (q_x/a)^2 + (q_y/b)^2 + (q_z/c)^2 <= 1.
 * Rows are numbered from 0 below. Theta is 0 throughout Toft's table, so the two ventricles
 * (rows 2 and 3) are turned about z by phi + psi = -8 and 28 degrees; the second reaches the y
 * axis (the ray along y through the centre crosses it near y = -0.3).
 *
 * The density at p is the sum of the amplitudes A of the ellipsoids holding p. Two sets of
 * amplitudes on the same ellipsoids:
 *   - Modified (Toft; Yu, Ye and Wang): 1, -0.8, -0.2, -0.2, 0.1 x 6. Levels: outside 0, skull
 *     1, brain 0.2, ventricles 0 (as outside: a minimum intensity projection sees both), small
 *     features 0.3.
 *   - KakSlaney (Shepp and Logan's grey levels as Kak and Slaney list them): 2, -0.98, -0.02,
 *     -0.02, 0.01 x 6. Levels: outside 0, skull 2, brain 1.02, ventricles 1, features 1.03.
 * Sums are taken exactly, as integers of hundredths, when every amplitude is a whole number of
 * hundredths (both built-in sets), so that the levels are the correctly rounded decimals (the
 * ventricles are exactly 0, not 1 - 0.8 - 0.2 = -5.6e-17 of double arithmetic); otherwise in
 * double precision in table order. A piece of a ray's profile and Density() at a point inside it
 * (farther from its ends than rounding) give the same value bit for bit.
 *
 * Gradient: the density is piecewise constant, so its gradient is zero everywhere except on the
 * ellipsoids' surfaces, where it is a surface delta along the normal. SurfaceNormal() gives that
 * normal (the true normal an isosurface or a gradient-shaded volume should approximate).
 *
 * Isosurfaces: the boundary of {density >= iso} is made of ellipsoid surfaces. When the
 * surfaces neither cross nor touch one another (NestedOrDisjoint(); the built-in table passes),
 * the density just inside and just outside each surface is the same all over it, and
 * LevelSetSurfaces(iso) lists exactly the surfaces whose union is that boundary;
 * IsoSurfaceDistance() is then the exact distance to it (for an extracted mesh's distance to the
 * true isosurface; SurfaceSamples() gives points on it for the other direction of a Hausdorff
 * distance). The rows (0-based) for each isovalue:
 *   Modified:  (0, 0.2]: 0, 2, 3 (head and ventricles); (0.2, 0.3]: 0, 1, 4-9 (head, inner
 *              skull, features); (0.3, 1]: 0, 1 (the skull shell); else none.
 *   KakSlaney: (0, 1]: 0 alone (the head's outer surface, e.g. at 0.5); (1, 1.02]: 0, 2, 3;
 *              (1.02, 1.03]: 0, 1, 4-9; (1.03, 2]: 0, 1; else none.
 * So the outer surface alone is an isosurface only with the KakSlaney amplitudes.
 */
#ifndef vtkShadeKitSheppLoganPhantom_h
#define vtkShadeKitSheppLoganPhantom_h

#include "ShadeKitPhantomModule.h" // for the export macro

#include <array>
#include <cstdint>
#include <string>
#include <vector>

class SHADEKITPHANTOM_EXPORT vtkShadeKitSheppLoganPhantom
{
public:
  using Vec3 = std::array<double, 3>;

  enum class Amplitudes
  {
    Modified, // Toft; Yu, Ye and Wang: 1, -0.8, -0.2, -0.2, 0.1...
    KakSlaney // Shepp and Logan's, as Kak and Slaney: 2, -0.98, -0.02, -0.02, 0.01...
  };

  /** One row of the table, on [-1, 1]^3 (see the convention above). */
  struct Ellipsoid
  {
    double Density = 0.0; // A, added inside
    Vec3 SemiAxes{};      // a, b, c > 0
    Vec3 Centre{};        // x0, y0, z0
    Vec3 Angles{};        // phi, theta, psi in degrees
  };

  /** An axis-aligned box, physical coordinates. */
  struct Box
  {
    Vec3 Min{};
    Vec3 Max{};
  };

  /**
   * The points Origin + t * Direction for t in [T0, T1]. Direction need not be unit: t is the
   * parameter, lengths (LineIntegral(), Mean()) are taken along the line (|Direction| dt). An
   * empty ray (T1 < T0, as Clip() gives for a miss) has an empty profile.
   */
  struct Ray
  {
    Vec3 Origin{};
    Vec3 Direction{ { 0.0, 0.0, 1.0 } };
    double T0 = 0.0;
    double T1 = 0.0;
  };

  /** Where a ray enters or leaves one ellipsoid. */
  struct Crossing
  {
    double T = 0.0;
    int Ellipsoid = 0; // its row in the table
    bool Entering = false;
  };

  /** A piece of a ray's profile, on which the density is constant. */
  struct Segment
  {
    double T0 = 0.0;
    double T1 = 0.0;
    double Density = 0.0;
  };

  /** Which way FirstCrossing() looks. */
  enum class Sense
  {
    Rising, // the first t where the density is >= iso (a surface seen from a lower level)
    Falling // the first t where the density is <= iso
  };

  /** Toft's table with the given amplitudes, on [-1, 1]^3. */
  static std::vector<Ellipsoid> Table(Amplitudes amplitudes = Amplitudes::Modified);

  /** Empty when `table`, `halfSize` and `centre` make a phantom, else what is wrong. */
  static std::string Check(const std::vector<Ellipsoid>& table, double halfSize, const Vec3& centre);

  /** The built-in table, [-1, 1]^3 mapped to centre +- halfSize. Throws std::invalid_argument
   * where Check() would complain. */
  explicit vtkShadeKitSheppLoganPhantom(Amplitudes amplitudes = Amplitudes::Modified, double halfSize = 1.0,
                                        const Vec3& centre = { { 0.0, 0.0, 0.0 } });
  /** Any table of ellipsoids (a test's single sphere...), on [-1, 1]^3 units. */
  vtkShadeKitSheppLoganPhantom(std::vector<Ellipsoid> table, double halfSize, const Vec3& centre);

  double GetHalfSize() const { return this->HalfSize; }
  const Vec3& GetCentre() const { return this->Centre; }
  /** The physical box of [-1, 1]^3: Centre -+ HalfSize. */
  Box GetBounds() const;

  int GetNumberOfEllipsoids() const { return static_cast<int>(this->Physical.size()); }
  /** Row i as given, in unit coordinates. */
  const Ellipsoid& GetUnitEllipsoid(int i) const { return this->Unit[i]; }
  /** Row i in physical coordinates: centre Centre + HalfSize * c, semi-axes HalfSize * (a, b, c). */
  Vec3 GetPhysicalCentre(int i) const { return this->Physical[i].Centre; }
  Vec3 GetPhysicalSemiAxes(int i) const { return this->Physical[i].SemiAxes; }
  /** R of row i, row-major; its columns are the directions of the semi-axes. */
  const std::array<double, 9>& GetRotation(int i) const { return this->Physical[i].Rotation; }

  /** Whether p is inside (or on) ellipsoid i. */
  bool Inside(int i, const Vec3& p) const;
  /** The density at p: the sum of the amplitudes of the ellipsoids holding p. */
  double Density(const Vec3& p) const;

  // --- Rays ----------------------------------------------------------------------------------
  /**
   * Where the line Origin + t Direction enters (tIn) and leaves (tOut) ellipsoid i, not clipped
   * to [T0, T1]; false when it misses or only touches it (a tangent line meets it on a set of
   * zero length, which changes no integral, maximum or mean). A zero direction: the whole line
   * when the origin is inside (tIn = -inf, tOut = +inf), else false.
   */
  bool Interval(int i, const Ray& ray, double& tIn, double& tOut) const;
  /** The ray clipped to `box` (slab method); T1 < T0 when it misses the box. */
  static Ray Clip(const Ray& ray, const Box& box);
  /**
   * The ray clipped to an oriented box: `box` in the frame that the affine map `toFrame` (row-major
   * 3 x 4, frame point = toFrame * (x, y, z, 1)) takes physical points to. For a grid with a
   * direction matrix: the first three rows of vtkImageData's PhysicalToIndexMatrix and the box
   * of its extent in index space. An affine map keeps the ray's parameter, so the clipped T0 and
   * T1 are those of the physical ray.
   */
  static Ray Clip(const Ray& ray, const Box& box, const std::array<double, 12>& toFrame);
  /** Every entry and exit inside [T0, T1], sorted by t (ties by row, exits first). */
  std::vector<Crossing> Crossings(const Ray& ray) const;
  /**
   * The density along the ray as constant pieces covering [T0, T1] in order, zero-length pieces
   * left out (a ray with T0 == T1 has one piece of zero length, the density at that point).
   */
  std::vector<Segment> Profile(const Ray& ray) const;
  /** The integral of the density along the ray over [T0, T1] (arc length): sum over the
   * ellipsoids of A times the chord inside [T0, T1]; 0 for an empty ray. */
  double LineIntegral(const Ray& ray) const;
  /** The largest and smallest density on the ray (over pieces of positive length; the point's
   * density for T0 == T1); NaN for an empty ray. Outside the head (row 0) the density is 0, so
   * the minimum over a range that leaves the head is at most 0: exactly 0 for both built-in
   * amplitude sets, whose densities are never negative (the Modified ventricles are 0 too). */
  double Maximum(const Ray& ray) const;
  double Minimum(const Ray& ray) const;
  /** The same over the part of the ray inside `box` (a grid's bounds); NaN when it misses. */
  double Maximum(const Ray& ray, const Box& box) const { return this->Maximum(Clip(ray, box)); }
  double Minimum(const Ray& ray, const Box& box) const { return this->Minimum(Clip(ray, box)); }
  /** LineIntegral() over the length; the point's density for T0 == T1; NaN for an empty ray. */
  double Mean(const Ray& ray) const;
  /** LineIntegral() and Mean() over the part of the ray inside `box` (0 and NaN when it misses). */
  double LineIntegral(const Ray& ray, const Box& box) const { return this->LineIntegral(Clip(ray, box)); }
  double Mean(const Ray& ray, const Box& box) const { return this->Mean(Clip(ray, box)); }
  /**
   * The smallest t in [T0, T1] from which the density is >= iso (Rising) or <= iso (Falling):
   * the start of the first piece of the profile at that level, T0 when the ray starts at it;
   * NaN when no piece reaches it.
   */
  double FirstCrossing(const Ray& ray, double iso, Sense sense = Sense::Rising) const;

  // --- Surfaces ------------------------------------------------------------------------------
  /** Exact volume of ellipsoid i, physical: 4/3 pi a b c. */
  double Volume(int i) const;
  /** Surface area of ellipsoid i, physical (EllipsoidArea()). */
  double SurfaceArea(int i) const;
  /**
   * Signed distance from p to the surface of ellipsoid i (negative inside), with the closest
   * surface point in `closest` when given.
   */
  double SignedDistance(int i, const Vec3& p, Vec3* closest = nullptr) const;
  /** Points on the surface of ellipsoid i, physical: the images of (sin u cos v, sin u sin v,
   * cos u) for u = pi m / samples (m = 0..samples) and v = pi l / samples (l < 2 samples). */
  std::vector<Vec3> SurfaceSamples(int i, int samples) const;
  /** The outward unit normal of the level surface of ellipsoid i's quadric through p (on the
   * surface: the surface's normal); (0, 0, 0) at the centre. */
  Vec3 SurfaceNormal(int i, const Vec3& p) const;

  /**
   * Whether no two surfaces cross or touch: checked on `samples` x 2 `samples` points of each
   * surface (a numerical check, exact for the conclusion "they cross" when it finds points on
   * both sides). The built-in table passes (its test says so).
   */
  bool NestedOrDisjoint(int samples = 200) const;
  /** The density just outside ellipsoid i's surface (the other ellipsoids holding it), read at
   * the end of its first semi-axis: the same all over the surface when NestedOrDisjoint(). */
  double DensityOutside(int i) const;
  /**
   * The rows whose surface separates density >= iso from density < iso: those where iso lies in
   * (min, max] of DensityOutside(i) and DensityOutside(i) + A_i. When NestedOrDisjoint() their
   * union is the boundary of {density >= iso}. Modified: iso in (0, 0.2]: rows 0, 2, 3 (head and
   * ventricles); (0.2, 0.3]: 0, 1, 4-9; (0.3, 1]: 0, 1 (the table at the top of this file).
   */
  std::vector<int> LevelSetSurfaces(double iso) const;
  /** The distance from p to the union of LevelSetSurfaces(iso); +inf when it is empty. */
  double IsoSurfaceDistance(const Vec3& p, double iso) const;

  // --- Formulas ------------------------------------------------------------------------------
  /** 4/3 pi a b c. */
  static double EllipsoidVolume(double a, double b, double c);
  /** 4 pi a b c R_G(1/a^2, 1/b^2, 1/c^2), Carlson's symmetric integrals. */
  static double EllipsoidArea(double a, double b, double c);
  /** Carlson's symmetric elliptic integrals, by the duplication theorem to double precision:
   * R_F (x, y, z >= 0, at most one 0), R_D (x, y >= 0, z > 0), R_G. */
  static double CarlsonRF(double x, double y, double z);
  static double CarlsonRD(double x, double y, double z);
  static double CarlsonRG(double x, double y, double z);
  /**
   * Distance from q to the surface of the axis-aligned ellipsoid with semi-axes `axes` centred
   * at the origin (unsigned), with the closest point in `closest` when given. Eberly's method:
   * bisection on the monotone root function of the Lagrange multiplier, with the cases where q
   * lies on a coordinate plane (the centre, the axes) handled apart; exact to rounding.
   */
  static double DistanceToAxisEllipsoid(const Vec3& axes, const Vec3& q, Vec3* closest = nullptr);

private:
  struct Placed
  {
    double Density = 0.0;
    std::int64_t Hundredths = 0;
    Vec3 Centre{};
    Vec3 SemiAxes{};
    std::array<double, 9> Rotation{};
    double Reach = 0.0; // the longest semi-axis squared, a hair over: a quick outside test
  };
  Vec3 Local(int i, const Vec3& p) const; // R^T (p - c)
  // The sum of the amplitudes of the rows flagged in `inside`, exactly as Density() sums.
  double Sum(const std::vector<char>& inside) const;
  // The other rows holding the end of row i's first semi-axis (a point of its surface).
  std::vector<char> OthersAtSurface(int i) const;

  std::vector<Ellipsoid> Unit;
  std::vector<Placed> Physical;
  double HalfSize = 1.0;
  Vec3 Centre{};
  bool ExactSums = false;
};

#endif
