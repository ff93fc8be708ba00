#include "vtkShadeKitVolumeRayCaster.h"

#include "vtkShadeKitLightingFormulas.h"

#include <vtkSMPTools.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <mutex>
#include <sstream>
#include <type_traits>

// Choices the header leaves to this file:
// - Tricubic is Catmull-Rom: it interpolates the voxels (a B-spline would blur them unless the
//   grid were prefiltered, which costs a copy of the grid per render). Its negative lobes can
//   overshoot the voxels by up to half their range, which the empty-space blocks allow for.
// - Gradients are central differences of the interpolated field one index step either side of
//   the sample (one-sided where the step leaves the grid), taken in index space and carried to
//   the frame by the inverse transpose of IndexToFrame's 3x3, only for the samples that are
//   shaded. Trilinear, away from the faces, they are the interpolated voxels' differences, which
//   shaded renders keep per voxel (12 bytes each, per grid version, grids up to 256^3) rather
//   than form afresh at each sample: the same floats, the same gradients.
// - Samples lie on the lattice t = (k + jitter) SampleDistance from the near plane along each
//   ray: fixed per ray, so skipping a block lands on the very samples a full march takes.
// - Average integrates by the trapezoid rule over the ray's entry point, its samples and its
//   exit point (second order in SampleDistance), and colours by the transfer function of the mean.
//   Maximum, Minimum and Average colour by the transfer function with its uncorrected opacity.
// - Isosurface: the first sign change of f - IsoValue between two samples is bisected on the
//   interpolated field to 1e-6 of a step; the hit is opaque (alpha 1), coloured by the transfer
//   function's colour at IsoValue (lit when Shade); a ray that starts inside the surface (the
//   box's face cuts it) shows nothing there.
// - Pre-integration (Engel, Kraus, Ertl 2001): a table over (front, back) scalars, at most 256
//   per side, each entry the exact front-to-back composite of the linear ramp between them in
//   sub-steps no coarser than the transfer function's entries, so that a constant segment gives
//   the plain sample's corrected opacity. Lit segments use the segment's mean colour (colour over
//   alpha) as the transfer-function colour. Cached for the last transfer function and step.
// - Empty-space skipping: blocks of 4^3 cells whose voxel range (over what the reconstruction
//   reads, widened by its roundings) gives zero opacity (Composite), cannot reach IsoValue
//   (Isosurface) or cannot beat the extreme so far (Maximum, Minimum) are crossed without
//   sampling; composite rays cross runs of empty blocks by a walk from face to face; shadow rays
//   skip the blocks of zero opacity; composite trilinear samples in a cell whose eight voxels
//   give zero opacity are not interpolated (the cells' flags are kept per grid version and
//   opacity table). The zero tests use a summed table of the opacity entries: exact.
// - Shadows: each light's diffuse, specular and scattering terms (never its ambient term) are
//   scaled by the transmittance towards it; directional lights cast along -Direction through the
//   whole grid, positional ones up to their position.

// The per-sample reconstruction must be inlined into the march (it is called from many places).
#if defined(__GNUC__)
#define SK_HOT inline __attribute__((always_inline))
#else
#define SK_HOT inline
#endif

namespace vtkShadeKitVolumeRayCaster
{
namespace
{
using vtkShadeKitGLSL::vec3;
using Mat4 = std::array<double, 16>;

constexpr int BlockCells = 4;                   // cells per empty-space block along each axis
constexpr double SigmaCap = 27.631021115928547; // -ln(1e-12): an opacity of 1 made finite
constexpr double ShadowTauStop = 30.0;          // transmittance below 1e-13: no light

bool Invert4(const Mat4& m, Mat4& out)
{
  // Cofactor expansion; enough for the few matrices of a render.
  const double* a = m.data();
  Mat4 inv;
  inv[0] = a[5] * a[10] * a[15] - a[5] * a[11] * a[14] - a[9] * a[6] * a[15] + a[9] * a[7] * a[14] +
    a[13] * a[6] * a[11] - a[13] * a[7] * a[10];
  inv[4] = -a[4] * a[10] * a[15] + a[4] * a[11] * a[14] + a[8] * a[6] * a[15] - a[8] * a[7] * a[14] -
    a[12] * a[6] * a[11] + a[12] * a[7] * a[10];
  inv[8] = a[4] * a[9] * a[15] - a[4] * a[11] * a[13] - a[8] * a[5] * a[15] + a[8] * a[7] * a[13] +
    a[12] * a[5] * a[11] - a[12] * a[7] * a[9];
  inv[12] = -a[4] * a[9] * a[14] + a[4] * a[10] * a[13] + a[8] * a[5] * a[14] - a[8] * a[6] * a[13] -
    a[12] * a[5] * a[10] + a[12] * a[6] * a[9];
  inv[1] = -a[1] * a[10] * a[15] + a[1] * a[11] * a[14] + a[9] * a[2] * a[15] - a[9] * a[3] * a[14] -
    a[13] * a[2] * a[11] + a[13] * a[3] * a[10];
  inv[5] = a[0] * a[10] * a[15] - a[0] * a[11] * a[14] - a[8] * a[2] * a[15] + a[8] * a[3] * a[14] +
    a[12] * a[2] * a[11] - a[12] * a[3] * a[10];
  inv[9] = -a[0] * a[9] * a[15] + a[0] * a[11] * a[13] + a[8] * a[1] * a[15] - a[8] * a[3] * a[13] -
    a[12] * a[1] * a[11] + a[12] * a[3] * a[9];
  inv[13] = a[0] * a[9] * a[14] - a[0] * a[10] * a[13] - a[8] * a[1] * a[14] + a[8] * a[2] * a[13] +
    a[12] * a[1] * a[10] - a[12] * a[2] * a[9];
  inv[2] = a[1] * a[6] * a[15] - a[1] * a[7] * a[14] - a[5] * a[2] * a[15] + a[5] * a[3] * a[14] + a[13] * a[2] * a[7] -
    a[13] * a[3] * a[6];
  inv[6] = -a[0] * a[6] * a[15] + a[0] * a[7] * a[14] + a[4] * a[2] * a[15] - a[4] * a[3] * a[14] -
    a[12] * a[2] * a[7] + a[12] * a[3] * a[6];
  inv[10] = a[0] * a[5] * a[15] - a[0] * a[7] * a[13] - a[4] * a[1] * a[15] + a[4] * a[3] * a[13] +
    a[12] * a[1] * a[7] - a[12] * a[3] * a[5];
  inv[14] = -a[0] * a[5] * a[14] + a[0] * a[6] * a[13] + a[4] * a[1] * a[14] - a[4] * a[2] * a[13] -
    a[12] * a[1] * a[6] + a[12] * a[2] * a[5];
  inv[3] = -a[1] * a[6] * a[11] + a[1] * a[7] * a[10] + a[5] * a[2] * a[11] - a[5] * a[3] * a[10] - a[9] * a[2] * a[7] +
    a[9] * a[3] * a[6];
  inv[7] = a[0] * a[6] * a[11] - a[0] * a[7] * a[10] - a[4] * a[2] * a[11] + a[4] * a[3] * a[10] + a[8] * a[2] * a[7] -
    a[8] * a[3] * a[6];
  inv[11] = -a[0] * a[5] * a[11] + a[0] * a[7] * a[9] + a[4] * a[1] * a[11] - a[4] * a[3] * a[9] - a[8] * a[1] * a[7] +
    a[8] * a[3] * a[5];
  inv[15] = a[0] * a[5] * a[10] - a[0] * a[6] * a[9] - a[4] * a[1] * a[10] + a[4] * a[2] * a[9] + a[8] * a[1] * a[6] -
    a[8] * a[2] * a[5];
  const double det = a[0] * inv[0] + a[1] * inv[4] + a[2] * inv[8] + a[3] * inv[12];
  // Singular relative to Hadamard's bound (|det| is at most the product of the row lengths, and of
  // the column lengths): unlike a bound from the largest entry it ignores how far a translation
  // reaches, so that a grid far from the eye (a view matrix's large offset) stays invertible.
  double rows = 1.0, columns = 1.0;
  for (int i = 0; i < 4; ++i)
  {
    double r = 0.0, c = 0.0;
    for (int j = 0; j < 4; ++j)
    {
      r += a[4 * i + j] * a[4 * i + j];
      c += a[4 * j + i] * a[4 * j + i];
    }
    rows *= std::sqrt(r);
    columns *= std::sqrt(c);
  }
  if (!std::isfinite(det) || !(std::fabs(det) > 1e-12 * std::min(rows, columns)))
  {
    return false;
  }
  for (int i = 0; i < 16; ++i)
  {
    out[i] = inv[i] / det;
  }
  return true;
}

// The point m * (p, 1), divided by w.
SK_HOT vec3 Project(const Mat4& m, double x, double y, double z)
{
  const double w = m[12] * x + m[13] * y + m[14] * z + m[15];
  return vec3(m[0] * x + m[1] * y + m[2] * z + m[3], m[4] * x + m[5] * y + m[6] * z + m[7],
              m[8] * x + m[9] * y + m[10] * z + m[11]) *
    (1.0 / w);
}

// The 3x3 part of an affine row-major 4x4 times v.
SK_HOT vec3 Linear(const Mat4& m, const vec3& v)
{
  return { m[0] * v.x + m[1] * v.y + m[2] * v.z, m[4] * v.x + m[5] * v.y + m[6] * v.z,
           m[8] * v.x + m[9] * v.y + m[10] * v.z };
}

// Its transpose times v.
SK_HOT vec3 LinearTransposed(const Mat4& m, const vec3& v)
{
  return { m[0] * v.x + m[4] * v.y + m[8] * v.z, m[1] * v.x + m[5] * v.y + m[9] * v.z,
           m[2] * v.x + m[6] * v.y + m[10] * v.z };
}

// The interval of t where o + t d lies in the box [lo, hi], intersected with [t0, t1].
bool Slab(const vec3& o, const vec3& d, const vec3& lo, const vec3& hi, double& t0, double& t1)
{
  for (int a = 0; a < 3; ++a)
  {
    if (d[a] == 0.0)
    {
      if (o[a] < lo[a] || o[a] > hi[a])
      {
        return false;
      }
      continue;
    }
    double ta = (lo[a] - o[a]) / d[a];
    double tb = (hi[a] - o[a]) / d[a];
    if (ta > tb)
    {
      std::swap(ta, tb);
    }
    t0 = std::max(t0, ta);
    t1 = std::min(t1, tb);
  }
  return t0 <= t1;
}

// A deterministic value in [0, 1) per pixel and seed (a murmur3 finaliser).
double Hash01(int x, int y, std::uint32_t seed)
{
  std::uint32_t h = (seed * 0x9E3779B1u) ^ (static_cast<std::uint32_t>(x) * 0x85EBCA77u) ^
    (static_cast<std::uint32_t>(y) * 0xC2B2AE3Du);
  h ^= h >> 16;
  h *= 0x85EBCA6Bu;
  h ^= h >> 13;
  h *= 0xC2B2AE35u;
  h ^= h >> 16;
  return static_cast<double>(h >> 8) * (1.0 / 16777216.0);
}

//------------------------------------------------------------------------------
// Reconstruction of the field at a point in index coordinates (clamped to the grid).
struct Field
{
  const float* S = nullptr;
  int D[3] = { 1, 1, 1 };
  std::ptrdiff_t Stride[3] = { 1, 1, 1 };
  double Hi[3] = { 0, 0, 0 };           // D - 1
  std::ptrdiff_t Step[3] = { 0, 0, 0 }; // to the cell's far corner: Stride, or 0 for one voxel
  int MaxCell[3] = { 0, 0, 0 };         // the last cell's lower corner
  // Optional, 3 per voxel: its central differences v[+stride] - v[-stride] along i, j, k (as
  // floats, the very values IndexGradient's interior path forms), for voxels inside the faces.
  const float* Differences = nullptr;
  const std::uint8_t* Bytes = nullptr; // Grid::Bytes

  explicit Field(const Grid& grid)
  {
    this->S = grid.Scalars;
    this->Bytes = grid.Bytes;
    for (int a = 0; a < 3; ++a)
    {
      this->D[a] = grid.Dimensions[a];
      this->Hi[a] = grid.Dimensions[a] - 1.0;
    }
    this->Stride[0] = 1;
    this->Stride[1] = this->D[0];
    this->Stride[2] = static_cast<std::ptrdiff_t>(this->D[0]) * this->D[1];
    for (int a = 0; a < 3; ++a)
    {
      this->Step[a] = this->D[a] > 1 ? this->Stride[a] : 0;
      this->MaxCell[a] = std::max(this->D[a] - 2, 0);
    }
  }

  double Clamp(double x, int a) const { return std::min(std::max(x, 0.0), this->Hi[a]); }

  double Nearest(const vec3& p) const
  {
    std::ptrdiff_t offset = 0;
    for (int a = 0; a < 3; ++a)
    {
      offset += static_cast<std::ptrdiff_t>(this->Clamp(p[a], a) + 0.5) * this->Stride[a];
    }
    return this->S[offset];
  }

  SK_HOT double Trilinear(const vec3& p) const
  {
    std::ptrdiff_t offset = 0;
    double f[3];
    for (int a = 0; a < 3; ++a)
    {
      const double x = this->Clamp(p[a], a);
      const int i = std::min(static_cast<int>(x), this->MaxCell[a]);
      f[a] = x - i;
      offset += i * this->Stride[a];
    }
    const std::ptrdiff_t* step = this->Step;
    const float* s = this->S + offset;
    const double c00 = s[0] + f[0] * (s[step[0]] - s[0]);
    const double c10 = s[step[1]] + f[0] * (s[step[1] + step[0]] - s[step[1]]);
    const double c01 = s[step[2]] + f[0] * (s[step[2] + step[0]] - s[step[2]]);
    const double c11 = s[step[2] + step[1]] + f[0] * (s[step[2] + step[1] + step[0]] - s[step[2] + step[1]]);
    const double c0 = c00 + f[1] * (c10 - c00);
    const double c1 = c01 + f[1] * (c11 - c01);
    return c0 + f[2] * (c1 - c0);
  }

  double Tricubic(const vec3& p) const
  {
    std::ptrdiff_t off[3][4];
    double w[3][4];
    for (int a = 0; a < 3; ++a)
    {
      const double x = this->Clamp(p[a], a);
      int i = static_cast<int>(x);
      if (i > this->D[a] - 2)
      {
        i = std::max(this->D[a] - 2, 0);
      }
      const double t = x - i;
      // Catmull-Rom weights of voxels i - 1 .. i + 2.
      w[a][0] = 0.5 * ((-t + 2.0) * t - 1.0) * t;
      w[a][1] = 0.5 * ((3.0 * t - 5.0) * t * t + 2.0);
      w[a][2] = 0.5 * ((-3.0 * t + 4.0) * t + 1.0) * t;
      w[a][3] = 0.5 * (t - 1.0) * t * t;
      for (int n = 0; n < 4; ++n)
      {
        const int j = std::min(std::max(i - 1 + n, 0), this->D[a] - 1);
        off[a][n] = j * this->Stride[a];
      }
    }
    double sum = 0.0;
    for (int kz = 0; kz < 4; ++kz)
    {
      double sy = 0.0;
      for (int ky = 0; ky < 4; ++ky)
      {
        const float* row = this->S + off[2][kz] + off[1][ky];
        const double sx =
          w[0][0] * row[off[0][0]] + w[0][1] * row[off[0][1]] + w[0][2] * row[off[0][2]] + w[0][3] * row[off[0][3]];
        sy += w[1][ky] * sx;
      }
      sum += w[2][kz] * sy;
    }
    return sum;
  }
};

// A field's voxels as floats, or as the bytes that hold the same values.
template <class Voxel>
const Voxel* VoxelsOf(const Field& f);
template <>
const float* VoxelsOf<float>(const Field& f)
{
  return f.S;
}
template <>
const std::uint8_t* VoxelsOf<std::uint8_t>(const Field& f)
{
  return f.Bytes;
}

struct NearestTag
{
  static double Sample(const Field& f, const vec3& p) { return f.Nearest(p); }
};
struct TrilinearTag
{
  static SK_HOT double Sample(const Field& f, const vec3& p) { return f.Trilinear(p); }
};
struct TricubicTag
{
  static double Sample(const Field& f, const vec3& p) { return f.Tricubic(p); }
};

// The index-space gradient: central differences of the interpolated field, one index step.
template <class Interp>
vec3 IndexGradient(const Field& f, const vec3& p)
{
  vec3 g;
  if (std::is_same<Interp, TrilinearTag>::value && f.D[0] > 3 && f.D[1] > 3 && f.D[2] > 3 && p.x >= 1.0 && p.y >= 1.0 &&
      p.z >= 1.0 && p.x < f.Hi[0] - 1.0 && p.y < f.Hi[1] - 1.0 && p.z < f.Hi[2] - 1.0)
  {
    // Away from the faces the same differences, gathered at once: the trilinear interpolation of
    // the voxels' central differences over the sample's cell (48 reads instead of six samples).
    const int i = static_cast<int>(p.x), j = static_cast<int>(p.y), k = static_cast<int>(p.z);
    const double fr[3] = { p.x - i, p.y - j, p.z - k };
    const std::ptrdiff_t* st = f.Stride;
    const std::ptrdiff_t offset = i + j * st[1] + k * st[2];
    if (f.Differences)
    {
      // The same differences read instead of formed: the same arithmetic on the same floats.
      const float* dv = f.Differences + 3 * offset;
      for (int a = 0; a < 3; ++a)
      {
        const int b = (a + 1) % 3, c = (a + 2) % 3;
        const std::ptrdiff_t s = 3 * st[a];
        auto diff = [&](const float* v) { return (1.0 - fr[a]) * v[a] + fr[a] * v[s + a]; };
        const double d00 = diff(dv), d10 = diff(dv + 3 * st[b]), d01 = diff(dv + 3 * st[c]),
                     d11 = diff(dv + 3 * (st[b] + st[c]));
        const double d0 = d00 + fr[b] * (d10 - d00), d1 = d01 + fr[b] * (d11 - d01);
        g[a] = 0.5 * (d0 + fr[c] * (d1 - d0));
      }
      return g;
    }
    const float* base = f.S + offset;
    for (int a = 0; a < 3; ++a)
    {
      const int b = (a + 1) % 3, c = (a + 2) % 3;
      const std::ptrdiff_t s = st[a];
      auto diff = [&](const float* v) { return (1.0 - fr[a]) * (v[s] - v[-s]) + fr[a] * (v[2 * s] - v[0]); };
      const double d00 = diff(base), d10 = diff(base + st[b]), d01 = diff(base + st[c]),
                   d11 = diff(base + st[b] + st[c]);
      const double d0 = d00 + fr[b] * (d10 - d00), d1 = d01 + fr[b] * (d11 - d01);
      g[a] = 0.5 * (d0 + fr[c] * (d1 - d0));
    }
    return g;
  }
  for (int a = 0; a < 3; ++a)
  {
    if (f.D[a] < 2)
    {
      continue;
    }
    const double x = f.Clamp(p[a], a);
    vec3 lo = p, hi = p;
    lo[a] = std::max(x - 1.0, 0.0);
    hi[a] = std::min(x + 1.0, f.Hi[a]);
    g[a] = (Interp::Sample(f, hi) - Interp::Sample(f, lo)) / (hi[a] - lo[a]);
  }
  return g;
}

//------------------------------------------------------------------------------
// A table over [r0, r1], linearly interpolated.
struct Table
{
  double R0 = 0.0, Scale = 1.0;
  int N = 2;
  explicit Table(const TransferFunction& tf, std::size_t n)
    : R0(tf.Range[0])
    , Scale((static_cast<double>(n) - 1.0) / (tf.Range[1] - tf.Range[0]))
    , N(static_cast<int>(n))
  {
  }
  // The entry below the value and the fraction towards the next.
  int Locate(double v, double& frac) const
  {
    double u = (v - this->R0) * this->Scale;
    u = u < 0.0 ? 0.0 : (u > this->N - 1.0 ? this->N - 1.0 : u);
    int i = static_cast<int>(u);
    if (i > this->N - 2)
    {
      i = this->N - 2;
    }
    frac = u - i;
    return i;
  }
  double Position(double v) const
  {
    const double u = (v - this->R0) * this->Scale;
    return u < 0.0 ? 0.0 : (u > this->N - 1.0 ? this->N - 1.0 : u);
  }
};

// The pre-integrated table of one transfer function and one segment length.
struct PreIntegrated
{
  TransferFunction Key; // what it was built for
  double Length = 0.0;
  int P = 0;
  std::vector<std::array<float, 4>> RGBA; // P x P, [front * P + back], premultiplied
};

//------------------------------------------------------------------------------
// The lighting core's equation with the invariants of a render hoisted; see Lighting's comment.
class Shader
{
public:
  Shader(const Lighting& lighting, const Settings& settings)
    : L(lighting)
    , Blend(settings.ScatteringBlend)
    , G(settings.Anisotropy)
  {
    this->TowardsViewer = vtkShadeKitGLSL::sk_normalize_or(lighting.Viewer.Direction, vec3(0.0, 0.0, 1.0));
    const double shininess = lighting.Material.Shininess;
    if (shininess >= 1.0 && shininess <= 1024.0 && shininess == std::floor(shininess))
    {
      this->WholeShininess = static_cast<int>(shininess);
    }
    for (const vtkShadeKitLight& light : lighting.Lights)
    {
      Hoisted h;
      h.CosCutoff = vtkShadeKitLightingEquation::CosCutoff(light);
      if (!light.IsPositional())
      {
        const double len = vtkShadeKitGLSL::length(light.Direction);
        h.ConstantL = len > vtkShadeKitGLSL::SK_TINY_LENGTH;
        if (h.ConstantL)
        {
          h.L = -light.Direction * (1.0 / len);
          if (!lighting.Model.LocalViewer)
          {
            h.ConstantH = true;
            h.H = vtkShadeKitGLSL::sk_normalize_or(h.L + this->TowardsViewer, vec3(0.0, 0.0, 0.0));
          }
        }
      }
      this->Lights.push_back(h);
    }
    // Directional lights only, seen from infinity, a classic reflection model, nothing that
    // scales a light: the equation reduces to constants per light (ShadeDirectional).
    const vtkShadeKitMaterial::Reflection model = lighting.Material.Model;
    this->Directional = !lighting.Model.LocalViewer && !settings.Shadows && this->Blend == 0.0 &&
      (model == vtkShadeKitMaterial::Reflection::Lambert || model == vtkShadeKitMaterial::Reflection::Phong ||
       model == vtkShadeKitMaterial::Reflection::Blinn);
    this->AmbientSum = lighting.Model.GlobalAmbient;
    for (std::size_t i = 0; i < lighting.Lights.size(); ++i)
    {
      const vtkShadeKitLight& light = lighting.Lights[i];
      this->Directional = this->Directional && !light.IsPositional() && this->Lights[i].ConstantL;
      this->AmbientSum += light.Ambient;
      this->Lights[i].Diffuse = lighting.Material.Diffuse * light.Diffuse;
      this->Lights[i].Specular = lighting.Material.Specular * light.Specular;
    }
    this->AmbientSum = this->AmbientSum * lighting.Material.Ambient;
  }

  std::size_t LightCount() const { return this->Lights.size(); }

  // sk_power(x, Shininess); a whole exponent (VTK's SpecularPower usually is) by squarings, a
  // few roundings from pow's result at a tenth of its cost.
  double Power(double x) const
  {
    if (this->WholeShininess <= 0)
    {
      return vtkShadeKitGLSL::sk_power(x, this->L.Material.Shininess);
    }
    if (x <= 0.0)
    {
      return 0.0;
    }
    double base = std::min(x, 1.0), result = 1.0;
    for (int e = this->WholeShininess; e > 0; e >>= 1)
    {
      if (e & 1)
      {
        result *= base;
      }
      base *= base;
    }
    return result;
  }

  // The unit vector to light i from p, and its distance (0 for directional).
  vec3 DirectionToLight(std::size_t i, const vec3& p, const vec3& N, double& distance) const
  {
    const vtkShadeKitLight& light = this->L.Lights[i];
    if (!light.IsPositional())
    {
      distance = 0.0;
      return this->Lights[i].ConstantL ? this->Lights[i].L : N;
    }
    const vec3 toLight = light.Position - p;
    distance = vtkShadeKitGLSL::length(toLight);
    return vtkShadeKitGLSL::sk_normalize_or(toLight, N);
  }

  vec3 Viewer(const vec3& p) const
  {
    return this->L.Model.LocalViewer
      ? vtkShadeKitGLSL::sk_normalize_or(this->L.Viewer.Position - p, this->TowardsViewer)
      : this->TowardsViewer;
  }

  // Light i's scale (attenuation times spot) at p, with L towards it.
  double Scale(std::size_t i, const vec3& Ldir, double distance) const
  {
    const vtkShadeKitLight& light = this->L.Lights[i];
    double scale = 1.0;
    if (light.IsPositional())
    {
      scale = vtkShadeKitGLSL::sk_attenuation(light.Attenuation, distance);
    }
    if (light.Kind == vtkShadeKitLight::Type::Spot)
    {
      scale *= vtkShadeKitGLSL::sk_spot(Ldir, vtkShadeKitGLSL::sk_normalize_or(light.Direction, -Ldir),
                                        this->Lights[i].CosCutoff, light.SpotExponent);
    }
    return scale;
  }

  // `transmittance(i, Ldir, distance)` gives light i's transmittance; it is asked only for
  // lights that reach the sample.
  template <class TransmittanceFn>
  vec3 Shade(const vec3& colour, const vec3& p, const vec3& gradient, TransmittanceFn&& transmittance) const
  {
    return this->Directional ? this->ShadeDirectional(colour, gradient)
                             : this->ShadeGeneral(colour, p, gradient, transmittance);
  }

  // Shade() when every light is directional, the viewer at infinity, the model Lambert, Phong or
  // Blinn and no light scaled (no shadows, no scattering): the same terms as ShadeGeneral, the
  // products of material and light colours formed once per render (a few roundings apart).
  vec3 ShadeDirectional(const vec3& colour, const vec3& gradient) const
  {
    using namespace vtkShadeKitGLSL;
    const vtkShadeKitMaterial& mat = this->L.Material;
    const vec3& V = this->TowardsViewer;
    vec3 N = sk_normalize_or(-gradient, V);
    if (this->L.Model.TwoSided && dot(N, V) < 0.0)
    {
      N = -N;
    }
    vec3 total = mat.Emission + colour * this->AmbientSum;
    for (const Hoisted& h : this->Lights)
    {
      const double NL = dot(N, h.L);
      if (NL <= 0.0)
      {
        continue;
      }
      total += colour * h.Diffuse * NL;
      if (mat.Model == vtkShadeKitMaterial::Reflection::Blinn)
      {
        total += h.Specular * this->Power(dot(N, h.H));
      }
      else if (mat.Model == vtkShadeKitMaterial::Reflection::Phong)
      {
        total += h.Specular * this->Power(dot(N * (2.0 * NL) - h.L, V));
      }
    }
    return total;
  }

  template <class TransmittanceFn>
  vec3 ShadeGeneral(const vec3& colour, const vec3& p, const vec3& gradient, TransmittanceFn&& transmittance) const
  {
    using namespace vtkShadeKitGLSL;
    const vtkShadeKitMaterial& mat = this->L.Material;
    const vec3 V = this->Viewer(p);
    vec3 N = sk_normalize_or(-gradient, V);
    if (this->L.Model.TwoSided && dot(N, V) < 0.0)
    {
      N = -N;
    }
    const vec3 ambientColour = mat.Ambient * colour;
    const vec3 diffuseColour = mat.Diffuse * colour;
    vec3 total = mat.Emission + ambientColour * this->L.Model.GlobalAmbient;
    const bool attenuateAmbient = this->L.Model.AttenuationConvention == vtkShadeKitLightingModel::Attenuation::OpenGL;
    for (std::size_t i = 0; i < this->Lights.size(); ++i)
    {
      const vtkShadeKitLight& light = this->L.Lights[i];
      const Hoisted& h = this->Lights[i];
      double distance = 0.0;
      const vec3 Ldir = this->DirectionToLight(i, p, N, distance);
      const double scale = this->Scale(i, Ldir, distance);
      const vec3 ambient = ambientColour * light.Ambient;
      total += attenuateAmbient ? ambient * scale : ambient;
      if (scale == 0.0)
      {
        continue;
      }

      vec3 diffuse = diffuseColour * light.Diffuse * sk_lambert(N, Ldir);
      vec3 specular;
      const vec3 highlight = mat.Specular * light.Specular;
      switch (mat.Model)
      {
        case vtkShadeKitMaterial::Reflection::Lambert:
          break;
        case vtkShadeKitMaterial::Reflection::Phong:
          specular = highlight * sk_phong_specular(N, Ldir, V, mat.Shininess);
          break;
        case vtkShadeKitMaterial::Reflection::Blinn:
          if (h.ConstantH)
          {
            // sk_blinn_specular with its half vector computed once per render.
            specular = dot(N, Ldir) <= 0.0 ? vec3() : highlight * this->Power(dot(N, h.H));
          }
          else
          {
            specular = highlight * sk_blinn_specular(N, Ldir, V, mat.Shininess);
          }
          break;
        case vtkShadeKitMaterial::Reflection::CookTorrance:
        {
          const double cosH = dot(sk_normalize_or(Ldir + V, N), V);
          const double dielectric = mat.FresnelModel == vtkShadeKitMaterial::Fresnel::Exact
            ? sk_fresnel_exact(cosH, mat.IndexOfRefraction)
            : sk_fresnel_schlick(cosH, mat.IndexOfRefraction);
          const vec3 metal = sk_fresnel_schlick_f0(cosH, diffuseColour);
          const vec3 F = mix(vec3(dielectric), metal, mat.Metallic);
          specular = highlight * F * sk_cook_torrance_specular(N, Ldir, V, mat.Roughness);
          diffuse = diffuse * (vec3(1.0) - F) * (1.0 - mat.Metallic);
          break;
        }
      }
      vec3 lit = (diffuse + specular) * scale;
      if (this->Blend > 0.0)
      {
        const double phase = 4.0 * SK_PI * HenyeyGreenstein(-dot(Ldir, V), this->G);
        lit = lit * (1.0 - this->Blend) + diffuseColour * light.Diffuse * (this->Blend * phase * scale);
      }
      const double T = transmittance(i, Ldir, distance);
      total += T == 1.0 ? lit : lit * T;
    }
    return total;
  }

private:
  struct Hoisted
  {
    bool ConstantL = false, ConstantH = false;
    vec3 L, H;
    double CosCutoff = -1.0;
    vec3 Diffuse, Specular; // material times light
  };
  const Lighting& L;
  bool Directional = false;
  vec3 AmbientSum;        // material ambient times (global ambient + every light's ambient)
  int WholeShininess = 0; // Shininess when a whole number in [1, 1024], else 0
  double Blend, G;
  vec3 TowardsViewer;
  std::vector<Hoisted> Lights;
};

//------------------------------------------------------------------------------
// Everything a render shares between its rays.
struct Context
{
  const Grid& G;
  const TransferFunction& TF;
  const Settings& S;
  Field F;
  Mat4 FrameToIndex;
  Table ColourTable, OpacityTable;
  std::vector<float> Corrected;               // opacity of one step
  std::vector<float> Sigma;                   // extinction per frame unit
  std::vector<int> OpacitySum;                // OpacitySum[i] = entries < i with non-zero opacity
  std::vector<std::array<float, 4>> Combined; // colour and Corrected, when the tables match
  double Dt = 1.0;
  double ShadowDt = 1.0;
  std::shared_ptr<const PreIntegrated> Pre;
  // Empty-space blocks.
  int NB[3] = { 1, 1, 1 };
  std::vector<float> BlockMin, BlockMax;
  std::vector<unsigned char> BlockEmpty;   // Composite: zero opacity; Isosurface: no crossing
  std::vector<unsigned char> OpacityEmpty; // zero opacity: shadow rays skip it too
  // Maximum and Minimum, with early termination: bounds of every sample the grid can give (over
  // the blocks' ranges, which include the tricubic overshoot), else infinite.
  double GridLow = -std::numeric_limits<double>::infinity();
  double GridHigh = std::numeric_limits<double>::infinity();
  // Composite, per block: its chessboard distance in blocks to the nearest block that is not
  // empty (0 for those, at most 255), so that every block within BlockDistance - 1 of it is
  // empty: the walk crosses that whole cube of blocks in one step.
  std::shared_ptr<const std::vector<unsigned char>> BlockDistance;
  // Composite, trilinear: per cell (at its first voxel's offset), 1 where every value the cell
  // interpolates has zero opacity, so that its samples need neither the voxels nor the tables.
  std::shared_ptr<const std::vector<unsigned char>> CellZero;
  // Shaded trilinear: what F.Differences points into.
  std::shared_ptr<const std::vector<float>> Differences;

  Context(const Grid& grid, const TransferFunction& tf, const Settings& settings)
    : G(grid)
    , TF(tf)
    , S(settings)
    , F(grid)
    , ColourTable(tf, tf.Colour.size())
    , OpacityTable(tf, tf.Opacity.size())
  {
    Invert4(grid.IndexToFrame, this->FrameToIndex);
    this->Dt = settings.SampleDistance;
    this->ShadowDt = settings.ShadowSampleDistance > 0.0 ? settings.ShadowSampleDistance : settings.SampleDistance;
    const std::size_t n = tf.Opacity.size();
    this->Corrected.resize(n);
    this->Sigma.resize(n);
    this->OpacitySum.assign(n + 1, 0);
    const double exponent = this->Dt / tf.UnitDistance;
    for (std::size_t i = 0; i < n; ++i)
    {
      const double a = std::min(std::max(static_cast<double>(tf.Opacity[i]), 0.0), 1.0);
      this->Corrected[i] = static_cast<float>(1.0 - std::pow(1.0 - a, exponent));
      this->Sigma[i] = static_cast<float>(std::min(-std::log1p(-a), SigmaCap) / tf.UnitDistance);
      this->OpacitySum[i + 1] = this->OpacitySum[i] + (a > 0.0 ? 1 : 0);
    }
    if (tf.Colour.size() == n)
    {
      this->Combined.resize(n);
      for (std::size_t i = 0; i < n; ++i)
      {
        this->Combined[i] = { { tf.Colour[i][0], tf.Colour[i][1], tf.Colour[i][2], this->Corrected[i] } };
      }
    }
  }

  // Colour and step opacity at once: one search when the two tables have the same size.
  SK_HOT double Classify(double v, vec3& colour) const
  {
    if (this->Combined.empty())
    {
      const double a = this->CorrectedOpacity(v);
      colour = a > 0.0 ? this->Colour(v) : vec3();
      return a;
    }
    double f;
    const int i = this->OpacityTable.Locate(v, f);
    const std::array<float, 4>& lo = this->Combined[i];
    const std::array<float, 4>& hi = this->Combined[i + 1];
    const double a = lo[3] + f * (hi[3] - lo[3]);
    if (a > 0.0)
    {
      colour = vec3(lo[0] + f * (hi[0] - lo[0]), lo[1] + f * (hi[1] - lo[1]), lo[2] + f * (hi[2] - lo[2]));
    }
    return a;
  }

  vec3 Colour(double v) const
  {
    double f;
    const int i = this->ColourTable.Locate(v, f);
    const std::array<float, 3>& a = this->TF.Colour[i];
    const std::array<float, 3>& b = this->TF.Colour[i + 1];
    return { a[0] + f * (b[0] - a[0]), a[1] + f * (b[1] - a[1]), a[2] + f * (b[2] - a[2]) };
  }
  static double Lerp(const std::vector<float>& t, int i, double f) { return t[i] + f * (t[i + 1] - t[i]); }
  double CorrectedOpacity(double v) const
  {
    double f;
    const int i = this->OpacityTable.Locate(v, f);
    return Lerp(this->Corrected, i, f);
  }
  double RawOpacity(double v) const
  {
    double f;
    const int i = this->OpacityTable.Locate(v, f);
    return Lerp(this->TF.Opacity, i, f);
  }
  double SigmaOf(double v) const
  {
    double f;
    const int i = this->OpacityTable.Locate(v, f);
    return Lerp(this->Sigma, i, f);
  }
  // Whether the interpolated opacity is zero for every value in [lo, hi].
  bool OpacityZeroOver(double lo, double hi) const
  {
    const int n = this->OpacityTable.N;
    const int i0 = static_cast<int>(std::floor(this->OpacityTable.Position(lo)));
    const int i1 = std::min(static_cast<int>(std::ceil(this->OpacityTable.Position(hi))), n - 1);
    return this->OpacitySum[i1 + 1] - this->OpacitySum[i0] == 0;
  }

  std::array<float, 4> PreLookup(double front, double back) const
  {
    const PreIntegrated& pre = *this->Pre;
    const double scale = (pre.P - 1.0) / (this->TF.Range[1] - this->TF.Range[0]);
    auto locate = [&](double v, double& f)
    {
      double u = (v - this->TF.Range[0]) * scale;
      u = u < 0.0 ? 0.0 : (u > pre.P - 1.0 ? pre.P - 1.0 : u);
      int i = std::min(static_cast<int>(u), pre.P - 2);
      f = u - i;
      return i;
    };
    double fa, fb;
    const int ia = locate(front, fa), ib = locate(back, fb);
    const std::array<float, 4>* r0 = &pre.RGBA[static_cast<std::size_t>(ia) * pre.P + ib];
    const std::array<float, 4>* r1 = r0 + pre.P;
    std::array<float, 4> out;
    for (int c = 0; c < 4; ++c)
    {
      const double lo = r0[0][c] + fb * (r0[1][c] - r0[0][c]);
      const double hi = r1[0][c] + fb * (r1[1][c] - r1[0][c]);
      out[c] = static_cast<float>(lo + fa * (hi - lo));
    }
    return out;
  }

  // The block ranges of the last grid that had a Version, for the renders that follow it.
  struct BlockCache
  {
    const float* Scalars = nullptr;
    std::array<int, 3> Dimensions{ { 0, 0, 0 } };
    std::uint64_t Version = 0;
    int Apron = 0;
    bool Cubic = false;
    std::vector<float> Min, Max;
  };

  void BuildBlocks(int apron, bool cubic)
  {
    static std::mutex mutex;
    static BlockCache cache;
    const bool reusable = this->G.Version != 0;
    if (reusable)
    {
      std::lock_guard<std::mutex> lock(mutex);
      if (cache.Scalars == this->G.Scalars && cache.Dimensions == this->G.Dimensions &&
          cache.Version == this->G.Version && cache.Apron == apron && cache.Cubic == cubic)
      {
        for (int a = 0; a < 3; ++a)
        {
          this->NB[a] = std::max(1, (this->F.D[a] - 2) / BlockCells + 1);
        }
        this->BlockMin = cache.Min;
        this->BlockMax = cache.Max;
        this->ClassifyBlocks();
        return;
      }
    }
    this->ComputeBlockRanges(apron, cubic);
    if (reusable)
    {
      std::lock_guard<std::mutex> lock(mutex);
      cache.Scalars = this->G.Scalars;
      cache.Dimensions = this->G.Dimensions;
      cache.Version = this->G.Version;
      cache.Apron = apron;
      cache.Cubic = cubic;
      cache.Min = this->BlockMin;
      cache.Max = this->BlockMax;
    }
    this->ClassifyBlocks();
  }

  void ComputeBlockRanges(int apron, bool cubic)
  {
    for (int a = 0; a < 3; ++a)
    {
      this->NB[a] = std::max(1, (this->F.D[a] - 2) / BlockCells + 1);
    }
    const std::size_t count = static_cast<std::size_t>(this->NB[0]) * this->NB[1] * this->NB[2];
    // Separable: the range over each block's window along x, then y, then z, so that each voxel
    // is read once however wide the apron.
    const int* D = this->F.D;
    auto window = [&](int b, int a, int& lo, int& hi)
    {
      lo = std::max(b * BlockCells - apron, 0);
      hi = std::min((b + 1) * BlockCells + apron, D[a] - 1);
    };
    const std::size_t rows = static_cast<std::size_t>(D[1]) * D[2];
    std::vector<float> xMin(rows * this->NB[0]), xMax(rows * this->NB[0]);
    vtkSMPTools::For(0, static_cast<vtkIdType>(rows),
                     [&](vtkIdType r0, vtkIdType r1)
                     {
                       for (vtkIdType r = r0; r < r1; ++r)
                       {
                         const float* row = this->F.S + r * this->F.Stride[1];
                         for (int bx = 0; bx < this->NB[0]; ++bx)
                         {
                           int lo, hi;
                           window(bx, 0, lo, hi);
                           float mn = row[lo], mx = row[lo];
                           for (int i = lo + 1; i <= hi; ++i)
                           {
                             mn = std::min(mn, row[i]);
                             mx = std::max(mx, row[i]);
                           }
                           xMin[r * this->NB[0] + bx] = mn;
                           xMax[r * this->NB[0] + bx] = mx;
                         }
                       }
                     });
    // Along y: per slice k, per block (bx, by).
    const std::size_t slice = static_cast<std::size_t>(this->NB[0]) * this->NB[1];
    std::vector<float> yMin(slice * D[2]), yMax(slice * D[2]);
    vtkSMPTools::For(0, D[2],
                     [&](vtkIdType k0, vtkIdType k1)
                     {
                       for (vtkIdType k = k0; k < k1; ++k)
                       {
                         for (int by = 0; by < this->NB[1]; ++by)
                         {
                           int lo, hi;
                           window(by, 1, lo, hi);
                           for (int bx = 0; bx < this->NB[0]; ++bx)
                           {
                             float mn = std::numeric_limits<float>::infinity(), mx = -mn;
                             for (int j = lo; j <= hi; ++j)
                             {
                               const std::size_t id = (static_cast<std::size_t>(k) * D[1] + j) * this->NB[0] + bx;
                               mn = std::min(mn, xMin[id]);
                               mx = std::max(mx, xMax[id]);
                             }
                             yMin[k * slice + by * this->NB[0] + bx] = mn;
                             yMax[k * slice + by * this->NB[0] + bx] = mx;
                           }
                         }
                       }
                     });
    this->BlockMin.assign(count, 0.0f);
    this->BlockMax.assign(count, 0.0f);
    for (int bz = 0; bz < this->NB[2]; ++bz)
    {
      int lo, hi;
      window(bz, 2, lo, hi);
      for (std::size_t b = 0; b < slice; ++b)
      {
        float mn = std::numeric_limits<float>::infinity(), mx = -mn;
        for (int k = lo; k <= hi; ++k)
        {
          mn = std::min(mn, yMin[k * slice + b]);
          mx = std::max(mx, yMax[k * slice + b]);
        }
        if (cubic)
        {
          // Catmull-Rom's positive weights sum to at most 1.48 in 3-D: it overshoots the voxels
          // by less than half their range.
          const float extra = 0.5f * (mx - mn);
          mn -= extra;
          mx += extra;
        }
        this->BlockMin[bz * slice + b] = mn;
        this->BlockMax[bz * slice + b] = mx;
      }
    }
  }

  // The cells of zero opacity, for the last grid (by Version) and opacity table: one pass over the
  // voxels each time either changes.
  void BuildCellZero()
  {
    struct Cache
    {
      const float* Scalars = nullptr;
      std::array<int, 3> Dimensions{ { 0, 0, 0 } };
      std::uint64_t Version = 0;
      std::array<double, 2> Range{ { 0.0, 0.0 } };
      std::vector<int> OpacitySum;
      std::shared_ptr<const std::vector<unsigned char>> Zero;
    };
    static std::mutex mutex;
    static Cache cache;
    const bool reusable = this->G.Version != 0;
    if (reusable)
    {
      std::lock_guard<std::mutex> lock(mutex);
      if (cache.Zero && cache.Scalars == this->G.Scalars && cache.Dimensions == this->G.Dimensions &&
          cache.Version == this->G.Version && cache.Range == this->TF.Range && cache.OpacitySum == this->OpacitySum)
      {
        this->CellZero = cache.Zero;
        return;
      }
    }
    const Field& field = this->F;
    auto zero = std::make_shared<std::vector<unsigned char>>(
      static_cast<std::size_t>(field.D[0]) * field.D[1] * field.D[2], static_cast<unsigned char>(0));
    const std::ptrdiff_t corner[8] = { 0,
                                       field.Step[0],
                                       field.Step[1],
                                       field.Step[1] + field.Step[0],
                                       field.Step[2],
                                       field.Step[2] + field.Step[0],
                                       field.Step[2] + field.Step[1],
                                       field.Step[2] + field.Step[1] + field.Step[0] };
    vtkSMPTools::For(0, field.MaxCell[2] + 1,
                     [&](vtkIdType k0, vtkIdType k1)
                     {
                       for (vtkIdType k = k0; k < k1; ++k)
                       {
                         for (int j = 0; j <= field.MaxCell[1]; ++j)
                         {
                           const std::ptrdiff_t row = k * field.Stride[2] + j * field.Stride[1];
                           for (int i = 0; i <= field.MaxCell[0]; ++i)
                           {
                             const float* c = field.S + row + i;
                             float mn = c[0], mx = c[0];
                             for (int n = 1; n < 8; ++n)
                             {
                               mn = std::min(mn, c[corner[n]]);
                               mx = std::max(mx, c[corner[n]]);
                             }
                             // The interpolation's roundings: a few units in the 7th digit.
                             const double margin = 1e-6 * (std::fabs(mn) + std::fabs(mx));
                             (*zero)[row + i] = this->OpacityZeroOver(mn - margin, mx + margin);
                           }
                         }
                       }
                     });
    this->CellZero = zero;
    if (reusable)
    {
      std::lock_guard<std::mutex> lock(mutex);
      cache.Scalars = this->G.Scalars;
      cache.Dimensions = this->G.Dimensions;
      cache.Version = this->G.Version;
      cache.Range = this->TF.Range;
      cache.OpacitySum = this->OpacitySum;
      cache.Zero = zero;
    }
  }

  // The voxels' central differences for the shaded samples' gradients (Field::Differences),
  // kept per grid version like the cells' flags.
  void BuildDifferences()
  {
    struct Cache
    {
      const float* Scalars = nullptr;
      std::array<int, 3> Dimensions{ { 0, 0, 0 } };
      std::uint64_t Version = 0;
      std::shared_ptr<const std::vector<float>> Differences;
    };
    static std::mutex mutex;
    static Cache cache;
    const bool reusable = this->G.Version != 0;
    if (reusable)
    {
      std::lock_guard<std::mutex> lock(mutex);
      if (cache.Differences && cache.Scalars == this->G.Scalars && cache.Dimensions == this->G.Dimensions &&
          cache.Version == this->G.Version)
      {
        this->Differences = cache.Differences;
        this->F.Differences = this->Differences->data();
        return;
      }
    }
    const Field& field = this->F;
    auto differences =
      std::make_shared<std::vector<float>>(3 * static_cast<std::size_t>(field.D[0]) * field.D[1] * field.D[2], 0.0f);
    const std::ptrdiff_t* st = field.Stride;
    vtkSMPTools::For(1, field.D[2] - 1,
                     [&](vtkIdType k0, vtkIdType k1)
                     {
                       for (vtkIdType k = k0; k < k1; ++k)
                       {
                         for (int j = 1; j < field.D[1] - 1; ++j)
                         {
                           const std::ptrdiff_t row = k * st[2] + j * st[1];
                           for (int i = 1; i < field.D[0] - 1; ++i)
                           {
                             const float* v = field.S + row + i;
                             float* out = differences->data() + 3 * (row + i);
                             for (int a = 0; a < 3; ++a)
                             {
                               out[a] = v[st[a]] - v[-st[a]];
                             }
                           }
                         }
                       }
                     });
    this->Differences = differences;
    this->F.Differences = differences->data();
    if (reusable)
    {
      std::lock_guard<std::mutex> lock(mutex);
      cache.Scalars = this->G.Scalars;
      cache.Dimensions = this->G.Dimensions;
      cache.Version = this->G.Version;
      cache.Differences = differences;
    }
  }

  // Which blocks the mode may skip whatever the ray has met so far.
  void ClassifyBlocks()
  {
    const std::size_t count = this->BlockMin.size();
    // For the zero-opacity and iso tests, the ranges widened by what roundings may add to them: a
    // float difference of two voxels, scaled (a few units in the 7th digit of the block's
    // values), and a sample that a rounding of its position puts just past the block's face,
    // reading a neighbour voxel with a weight of 1e-13 or so (a part in 1e9 of the grid's largest
    // value). A value past a table entry by such a rounding then never meets the next entry's
    // opacity in a block called empty, and no skipped block holds the iso value. (Maximum and
    // Minimum compare the plain ranges, over an apron of one voxel: a widened one would never
    // let a block of the extreme's own value be skipped.)
    double largest = 0.0;
    for (std::size_t id = 0; id < count; ++id)
    {
      largest = std::max({ largest, std::fabs(static_cast<double>(this->BlockMin[id])),
                           std::fabs(static_cast<double>(this->BlockMax[id])) });
    }
    this->OpacityEmpty.assign(count, 0);
    for (std::size_t id = 0; id < count; ++id)
    {
      const double lo = this->BlockMin[id], hi = this->BlockMax[id];
      const double margin = 1e-6 * (std::fabs(lo) + std::fabs(hi)) + 1e-9 * largest;
      this->OpacityEmpty[id] = this->OpacityZeroOver(lo - margin, hi + margin);
    }
    this->BlockEmpty.assign(count, 0);
    for (std::size_t id = 0; id < count; ++id)
    {
      if (this->S.Mode == Mode::Composite)
      {
        this->BlockEmpty[id] = this->OpacityEmpty[id];
      }
      else if (this->S.Mode == Mode::Isosurface)
      {
        const double lo = this->BlockMin[id], hi = this->BlockMax[id];
        const double margin = 1e-6 * (std::fabs(lo) + std::fabs(hi)) + 1e-9 * largest;
        this->BlockEmpty[id] = this->S.IsoValue < lo - margin || this->S.IsoValue > hi + margin;
      }
    }
    if (this->S.Mode == Mode::Composite)
    {
      this->BuildBlockDistance();
    }
  }

  // BlockDistance for the last classification by (grid Version, ranges, opacity table): two
  // passes over the blocks (a chamfer with unit weights over the 26 neighbours, which is exact
  // for the chessboard distance), done again only when one of them changes.
  void BuildBlockDistance()
  {
    struct Cache
    {
      const float* Scalars = nullptr;
      std::array<int, 3> Dimensions{ { 0, 0, 0 } };
      std::uint64_t Version = 0;
      std::vector<unsigned char> Empty;
      std::shared_ptr<const std::vector<unsigned char>> Distance;
    };
    static std::mutex mutex;
    static Cache cache;
    const bool reusable = this->G.Version != 0;
    if (reusable)
    {
      std::lock_guard<std::mutex> lock(mutex);
      if (cache.Distance && cache.Scalars == this->G.Scalars && cache.Dimensions == this->G.Dimensions &&
          cache.Version == this->G.Version && cache.Empty == this->BlockEmpty)
      {
        this->BlockDistance = cache.Distance;
        return;
      }
    }
    const int nx = this->NB[0], ny = this->NB[1], nz = this->NB[2];
    auto distance = std::make_shared<std::vector<unsigned char>>(this->BlockEmpty.size());
    std::vector<unsigned char>& d = *distance;
    for (std::size_t id = 0; id < d.size(); ++id)
    {
      d[id] = this->BlockEmpty[id] ? 255 : 0;
    }
    // Forward over the 13 neighbours before a block in x-fastest order, then backward over the
    // other 13: d = min(d, 1 + d(neighbour)).
    auto pass = [&](int sign)
    {
      const int zFirst = sign > 0 ? 0 : nz - 1, yFirst = sign > 0 ? 0 : ny - 1, xFirst = sign > 0 ? 0 : nx - 1;
      for (int z = zFirst; z >= 0 && z < nz; z += sign)
      {
        for (int y = yFirst; y >= 0 && y < ny; y += sign)
        {
          for (int x = xFirst; x >= 0 && x < nx; x += sign)
          {
            const std::size_t id = (static_cast<std::size_t>(z) * ny + y) * nx + x;
            int best = d[id];
            if (best == 0)
            {
              continue;
            }
            // The neighbours (x + dx, y + dy, z + dz) that precede this block in the pass.
            for (int dz = -1; dz <= 0; ++dz)
            {
              const int zz = z + sign * dz;
              if (zz < 0 || zz >= nz)
              {
                continue;
              }
              for (int dy = -1; dy <= 1; ++dy)
              {
                if (dz == 0 && dy > 0)
                {
                  break;
                }
                const int yy = y + sign * dy;
                if (yy < 0 || yy >= ny)
                {
                  continue;
                }
                for (int dx = -1; dx <= 1; ++dx)
                {
                  if (dz == 0 && dy == 0 && dx >= 0)
                  {
                    break;
                  }
                  const int xx = x + sign * dx;
                  if (xx < 0 || xx >= nx)
                  {
                    continue;
                  }
                  best = std::min(best, d[(static_cast<std::size_t>(zz) * ny + yy) * nx + xx] + 1);
                }
              }
            }
            d[id] = static_cast<unsigned char>(best);
          }
        }
      }
    };
    pass(1);
    pass(-1);
    this->BlockDistance = distance;
    if (reusable)
    {
      std::lock_guard<std::mutex> lock(mutex);
      cache.Scalars = this->G.Scalars;
      cache.Dimensions = this->G.Dimensions;
      cache.Version = this->G.Version;
      cache.Empty = this->BlockEmpty;
      cache.Distance = distance;
    }
  }

  // The block of an index point, and the t where the ray leaves it.
  std::size_t BlockOf(const vec3& p, int b[3]) const
  {
    for (int a = 0; a < 3; ++a)
    {
      const int cell = static_cast<int>(this->F.Clamp(p[a], a));
      b[a] = std::min(cell / BlockCells, this->NB[a] - 1);
    }
    return (static_cast<std::size_t>(b[2]) * this->NB[1] + b[1]) * this->NB[0] + b[0];
  }
  double BlockExit(const int b[3], const vec3& o, const vec3& d) const
  {
    double t = std::numeric_limits<double>::infinity();
    for (int a = 0; a < 3; ++a)
    {
      if (d[a] > 0.0)
      {
        t = std::min(t, (std::min((b[a] + 1.0) * BlockCells, this->F.Hi[a]) - o[a]) / d[a]);
      }
      else if (d[a] < 0.0)
      {
        t = std::min(t, (b[a] * static_cast<double>(BlockCells) - o[a]) / d[a]);
      }
    }
    return t;
  }

  // Transmittance from frame point p along unit direction dir, for at most maxT.
  template <class Interp>
  double Transmittance(const vec3& p, const vec3& dir, double maxT, std::int64_t& samples) const
  {
    const vec3 o =
      Linear(this->FrameToIndex, p) + vec3(this->FrameToIndex[3], this->FrameToIndex[7], this->FrameToIndex[11]);
    const vec3 d = Linear(this->FrameToIndex, dir);
    double t0 = 0.0, t1 = maxT;
    if (!Slab(o, d, vec3(0.0), vec3(this->F.Hi[0], this->F.Hi[1], this->F.Hi[2]), t0, t1))
    {
      return 1.0;
    }
    double tau = 0.0;
    // Samples at j ShadowDt, j >= 1: the sample's own step is its own opacity, not its shadow.
    const double jStart = std::max(1.0, std::ceil(t0 / this->ShadowDt));
    const bool skip = !this->OpacityEmpty.empty();
    for (double j = jStart; j * this->ShadowDt <= t1; j += 1.0)
    {
      const vec3 q = o + d * (j * this->ShadowDt);
      const double s = Interp::Sample(this->F, q);
      ++samples;
      const double sigma = this->SigmaOf(s);
      tau += sigma * this->ShadowDt;
      if (tau > ShadowTauStop)
      {
        return 0.0;
      }
      if (sigma == 0.0 && skip)
      {
        // The rest of an empty block adds exactly nothing to the optical depth.
        int b[3];
        if (this->OpacityEmpty[this->BlockOf(q, b)])
        {
          j = std::max(j, std::floor(this->BlockExit(b, o, d) / this->ShadowDt));
        }
      }
    }
    return std::exp(-tau);
  }
};

std::shared_ptr<const PreIntegrated> PreIntegratedTable(const TransferFunction& tf, double dt)
{
  // One table cached: renders of the same transfer function and step reuse it.
  static std::mutex mutex;
  static std::shared_ptr<const PreIntegrated> cached;
  {
    std::lock_guard<std::mutex> lock(mutex);
    if (cached && cached->Length == dt && cached->Key.Range == tf.Range &&
        cached->Key.UnitDistance == tf.UnitDistance && cached->Key.Colour == tf.Colour &&
        cached->Key.Opacity == tf.Opacity)
    {
      return cached;
    }
  }
  auto pre = std::make_shared<PreIntegrated>();
  pre->Key = tf;
  pre->Length = dt;
  const std::size_t nmax = std::max(tf.Colour.size(), tf.Opacity.size());
  pre->P = static_cast<int>(std::min<std::size_t>(nmax, 256));
  const int P = pre->P;
  const int q = static_cast<int>(std::ceil((nmax - 1.0) / (P - 1.0)));
  pre->RGBA.resize(static_cast<std::size_t>(P) * P);
  Settings settings;
  settings.SampleDistance = dt;
  const Grid noGrid;
  const Context context(noGrid, tf, settings);
  const double r0 = tf.Range[0], width = tf.Range[1] - tf.Range[0];
  vtkSMPTools::For(
    0, P,
    [&](vtkIdType i0, vtkIdType i1)
    {
      for (vtkIdType i = i0; i < i1; ++i)
      {
        const double front = r0 + width * i / (P - 1.0);
        for (int j = 0; j < P; ++j)
        {
          const double back = r0 + width * j / (P - 1.0);
          // The segment's scalar runs linearly from front to back: composite it finely, at the
          // transfer function's own resolution or finer.
          const int n = std::max(1, 2 * std::abs(static_cast<int>(i) - j) * q);
          const double h = dt / n;
          double A = 0.0;
          vec3 C;
          for (int m = 0; m < n; ++m)
          {
            const double v = front + (back - front) * (m + 0.5) / n;
            const double alpha = -std::expm1(-context.SigmaOf(v) * h);
            C += context.Colour(v) * ((1.0 - A) * alpha);
            A += (1.0 - A) * alpha;
          }
          pre->RGBA[static_cast<std::size_t>(i) * P + j] = { { static_cast<float>(C.x), static_cast<float>(C.y),
                                                               static_cast<float>(C.z), static_cast<float>(A) } };
        }
      }
    });
  std::lock_guard<std::mutex> lock(mutex);
  cached = pre;
  return pre;
}

//------------------------------------------------------------------------------
struct Pixel
{
  float RGBA[4] = { 0, 0, 0, 0 };
  float Value = std::numeric_limits<float>::quiet_NaN();
  float Depth = 1.0f;
};

struct Renderer
{
  const Context& C;
  const View& V;
  const Shader& Sh;
  Mat4 FrameToDevice;

  double WindowDepth(const vec3& p) const
  {
    const vec3 q = Project(this->FrameToDevice, p.x, p.y, p.z);
    return std::min(std::max(0.5 * (q.z + 1.0), 0.0), 1.0);
  }

  template <class Interp>
  vec3 Lit(const vec3& colour, const vec3& framePoint, const vec3& indexPoint, Counts& counts) const
  {
    const vec3 g = LinearTransposed(this->C.FrameToIndex, IndexGradient<Interp>(this->C.F, indexPoint));
    if (!this->C.S.Shadows)
    {
      return this->Sh.Shade(colour, framePoint, g, [](std::size_t, const vec3&, double) { return 1.0; });
    }
    return this->Sh.Shade(colour, framePoint, g,
                          [&](std::size_t, const vec3& Ldir, double distance)
                          {
                            const double maxT = distance > 0.0 ? distance : std::numeric_limits<double>::infinity();
                            return this->C.template Transmittance<Interp>(framePoint, Ldir, maxT, counts.ShadowSamples);
                          });
  }

  // What a ray's march needs: its line in index space and in the frame, and its sample lattice.
  struct March
  {
    vec3 O, D;         // index space: o + t d
    vec3 Near, Dir;    // the frame: near + t dir
    double Dt, Jitter; // samples at t = (k + jitter) dt
    double KFirst, KLast;
    bool Skip;
    vec3 InvD;    // 1 / D per axis (0 where D is 0), for the block walk
    double InvDt; // 1 / Dt
  };

  // After sample k (of zero opacity, at index point p): the last sample up to which every sample
  // lies in a block of zero opacity, crossing consecutive empty blocks without sampling them (k
  // itself when the block of p may not be skipped). kChecked becomes the last sample known to lie
  // in a block that may not be skipped, so that its samples need not ask again.
  double CrossEmpty(const March& m, double k, const vec3& p, double& kChecked) const
  {
    // From cube to cube of empty blocks along the ray (proximity clouds, Cohen and Sheffer): in
    // a block at distance r from the nearest one that is not empty, the cube of blocks within
    // r - 1 of it is empty, and the ray crosses it to its exit face at once; the next block is
    // the one beyond that face. A sample within a rounding of a face may be taken for either
    // side: the blocks' aprons cover the voxels it reads from both.
    const unsigned char* distance = this->C.BlockDistance->data();
    const int* NB = this->C.NB;
    const double* hi = this->C.F.Hi;
    int b[3];
    std::size_t id = this->C.BlockOf(p, b);
    // Where the ray leaves the blocks lo .. up along axis a.
    const auto exitAlong = [&](int a, int lo, int up)
    {
      const double d = m.D[a];
      return d > 0.0 ? (std::min((up + 1.0) * BlockCells, hi[a]) - m.O[a]) * m.InvD[a]
        : d < 0.0    ? (lo * static_cast<double>(BlockCells) - m.O[a]) * m.InvD[a]
                     : std::numeric_limits<double>::infinity();
    };
    const auto blockExit = [&]()
    { return std::min(std::min(exitAlong(0, b[0], b[0]), exitAlong(1, b[1], b[1])), exitAlong(2, b[2], b[2])); };
    if (distance[id] == 0)
    {
      // Its last sample may round into the next block: not asking there again only forgoes a skip.
      kChecked = std::min(std::floor(blockExit() * m.InvDt - m.Jitter), m.KLast);
      return k;
    }
    // Only the exit of the last empty cube crossed matters: the samples up to it are skipped.
    const double tStop = (m.KLast + m.Jitter) * m.Dt;
    double tEmpty = -std::numeric_limits<double>::infinity();
    // Blocks at distance 1 (an empty block beside one that is not) are crossed by the
    // incremental walk of Amanatides and Woo, the cheaper step; its state in scalars, so that it
    // stays in registers.
    const std::ptrdiff_t stride[3] = { 1, NB[0], static_cast<std::ptrdiff_t>(NB[0]) * NB[1] };
    int step[3];
    double tDelta[3];
    for (int a = 0; a < 3; ++a)
    {
      step[a] = m.D[a] > 0.0 ? 1 : -1;
      tDelta[a] = m.D[a] != 0.0 ? BlockCells * std::fabs(m.InvD[a]) : std::numeric_limits<double>::infinity();
    }
    double tx = exitAlong(0, b[0], b[0]), ty = exitAlong(1, b[1], b[1]), tz = exitAlong(2, b[2], b[2]);
    int bx = b[0], by = b[1], bz = b[2];
    for (;;)
    {
      const int r = distance[id];
      if (r == 0)
      {
        kChecked = std::min(std::floor(std::min(std::min(tx, ty), tz) * m.InvDt - m.Jitter), m.KLast);
        break;
      }
      if (r == 1)
      {
        const int a = tx < ty ? (tx < tz ? 0 : 2) : (ty < tz ? 1 : 2);
        if (a == 0)
        {
          tEmpty = tx;
          bx += step[0];
          if (tEmpty >= tStop || bx < 0 || bx >= NB[0])
          {
            break;
          }
          id += step[0];
          tx += tDelta[0];
        }
        else if (a == 1)
        {
          tEmpty = ty;
          by += step[1];
          if (tEmpty >= tStop || by < 0 || by >= NB[1])
          {
            break;
          }
          id += step[1] * stride[1];
          ty += tDelta[1];
        }
        else
        {
          tEmpty = tz;
          bz += step[2];
          if (tEmpty >= tStop || bz < 0 || bz >= NB[2])
          {
            break;
          }
          id += step[2] * stride[2];
          tz += tDelta[2];
        }
        continue;
      }
      int lo[3], up[3];
      const int centre[3] = { bx, by, bz };
      double tExit = std::numeric_limits<double>::infinity();
      int axis = 0;
      for (int a = 0; a < 3; ++a)
      {
        lo[a] = std::max(centre[a] - (r - 1), 0);
        up[a] = std::min(centre[a] + (r - 1), NB[a] - 1);
        const double t = exitAlong(a, lo[a], up[a]);
        if (t < tExit)
        {
          tExit = t;
          axis = a;
        }
      }
      tEmpty = std::max(tEmpty, tExit);
      const int next = step[axis] > 0 ? up[axis] + 1 : lo[axis] - 1;
      if (tEmpty >= tStop || next < 0 || next >= NB[axis])
      {
        break;
      }
      // The block beyond the exit face: along the other axes, where the ray is there, within
      // the cube (a rounding may put it a hair outside); the walk starts again from it.
      const vec3 q = m.O + m.D * tEmpty;
      for (int a = 0; a < 3; ++a)
      {
        b[a] =
          a == axis ? next : std::min(std::max(static_cast<int>(this->C.F.Clamp(q[a], a)) / BlockCells, lo[a]), up[a]);
      }
      bx = b[0];
      by = b[1];
      bz = b[2];
      tx = exitAlong(0, bx, bx);
      ty = exitAlong(1, by, by);
      tz = exitAlong(2, bz, bz);
      id = (static_cast<std::size_t>(bz) * NB[1] + by) * NB[0] + bx;
    }
    return tEmpty == -std::numeric_limits<double>::infinity()
      ? k
      : std::max(k, std::min(std::floor(tEmpty * m.InvDt - m.Jitter), m.KLast));
  }

  // Composite's march, on its own (not inlined into Ray) so that the compiler keeps its few
  // values in registers instead of spilling the other modes'.
  template <class Interp, bool Pre>
#if defined(__GNUC__)
  __attribute__((noinline))
#endif
  void
  Composite(const March& m, Pixel& out, Counts& counts, std::int64_t& sampleCount) const
  {
    const Settings& S = this->C.S;
    const Field field = this->C.F;
    const vec3 o = m.O, d = m.D;
    const double dt = m.Dt, jitter = m.Jitter, kLast = m.KLast;
    const bool skip = m.Skip, shade = S.Shade, early = S.EarlyTermination;
    const double stop = S.TerminationOpacity;
    std::int64_t samples = 0, skipped = 0;
    double A = 0.0;
    vec3 Csum;
    double previous = 0.0;
    bool first = true;
    // Samples up to kChecked lie in a block already found not skippable: no need to ask again.
    double kChecked = -std::numeric_limits<double>::infinity();
    for (double k = m.KFirst; k <= kLast; k += 1.0)
    {
      const double t = (k + jitter) * dt;
      const vec3 p = o + d * t;
      const double s = Interp::Sample(field, p);
      ++samples;
      double a;
      vec3 colour;
      if (Pre)
      {
        const std::array<float, 4> seg = this->C.PreLookup(first ? s : previous, s);
        a = seg[3];
        colour = a > 0.0 ? vec3(seg[0], seg[1], seg[2]) * (1.0 / a) : vec3();
        previous = s;
        first = false;
      }
      else
      {
        a = this->C.Classify(s, colour);
      }
      if (a > 0.0)
      {
        if (shade)
        {
          colour = this->Lit<Interp>(colour, m.Near + m.Dir * t, p, counts);
        }
        Csum += colour * ((1.0 - A) * a);
        A += (1.0 - A) * a;
        if (A >= stop)
        {
          if (out.Depth == 1.0f)
          {
            out.Depth = static_cast<float>(this->WindowDepth(m.Near + m.Dir * t));
          }
          if (early)
          {
            ++counts.TerminatedRays;
            break;
          }
        }
      }
      else if (skip && k > kChecked)
      {
        const double last = this->CrossEmpty(m, k, p, kChecked);
        if (last > k)
        {
          // Every sample up to `last` has zero opacity (its segments too): only the last one's
          // scalar is needed, as the front of the next pre-integrated segment.
          skipped += static_cast<std::int64_t>(last - k);
          k = last;
          if (Pre)
          {
            previous = Interp::Sample(field, o + d * ((k + jitter) * dt));
            ++samples;
            --skipped;
          }
        }
      }
    }
    sampleCount += samples;
    counts.SkippedSamples += skipped;
    out.RGBA[0] = static_cast<float>(Csum.x);
    out.RGBA[1] = static_cast<float>(Csum.y);
    out.RGBA[2] = static_cast<float>(Csum.z);
    out.RGBA[3] = static_cast<float>(A);
  }

  // Composite, trilinear, plain tables of one size (what the mapper gives): Composite<> with
  // Field::Trilinear and Context::Classify written out over local copies of what they read, the
  // same arithmetic in the same order (the same image), in a third of the instructions: nothing in
  // the loop is read through a pointer that a store might change. Voxel: float (Field::S), or
  // std::uint8_t (Field::Bytes, the same values).
  template <class Voxel>
#if defined(__GNUC__)
  __attribute__((noinline))
#endif
  void
  CompositeTrilinear(const March& m, Pixel& out, Counts& counts, std::int64_t& sampleCount) const
  {
    const Settings& S = this->C.S;
    const Field& F = this->C.F;
    const Voxel* const scalars = VoxelsOf<Voxel>(F);
    const std::ptrdiff_t sy = F.Stride[1], sz = F.Stride[2];
    const std::ptrdiff_t ex = F.Step[0], ey = F.Step[1], ez = F.Step[2];
    const double hx = F.Hi[0], hy = F.Hi[1], hz = F.Hi[2];
    const int mx = F.MaxCell[0], my = F.MaxCell[1], mz = F.MaxCell[2];
    const float* const table = this->C.Combined.front().data();
    const double r0 = this->C.OpacityTable.R0, scale = this->C.OpacityTable.Scale;
    const double uMax = this->C.OpacityTable.N - 1.0;
    const int eMax = this->C.OpacityTable.N - 2;
    const unsigned char* const empty = this->C.BlockEmpty.empty() ? nullptr : this->C.BlockEmpty.data();
    const unsigned char* const cellZero = this->C.CellZero ? this->C.CellZero->data() : nullptr;
    const double ox = m.O.x, oy = m.O.y, oz = m.O.z, dx = m.D.x, dy = m.D.y, dz = m.D.z;
    const double dt = m.Dt, jitter = m.Jitter, kLast = m.KLast;
    const bool skip = m.Skip && empty, shade = S.Shade, early = S.EarlyTermination;
    const double stop = S.TerminationOpacity;
    std::int64_t samples = 0, skipped = 0;
    double A = 0.0, cr = 0.0, cg = 0.0, cb = 0.0;
    float depth = 1.0f;
    bool terminated = false;
    double kChecked = -std::numeric_limits<double>::infinity();
    for (double k = m.KFirst; k <= kLast; k += 1.0)
    {
      const double t = (k + jitter) * dt;
      const double px = ox + dx * t, py = oy + dy * t, pz = oz + dz * t;
      const double x = std::min(std::max(px, 0.0), hx);
      const double y = std::min(std::max(py, 0.0), hy);
      const double z = std::min(std::max(pz, 0.0), hz);
      const int i = std::min(static_cast<int>(x), mx);
      const int j = std::min(static_cast<int>(y), my);
      const int l = std::min(static_cast<int>(z), mz);
      const double fx = x - i, fy = y - j, fz = z - l;
      const std::ptrdiff_t offset = i + j * sy + l * sz;
      if (cellZero && cellZero[offset])
      {
        // Zero opacity wherever in the cell: the sample is classified without its voxels.
        ++samples;
        if (skip && k > kChecked)
        {
          const double last = this->CrossEmpty(m, k, vec3(px, py, pz), kChecked);
          skipped += static_cast<std::int64_t>(last - k);
          k = last;
        }
        continue;
      }
      // As floats, as Field::Trilinear reads them: a byte's difference is then the same float.
      const Voxel* c = scalars + offset;
      const auto v = [c](std::ptrdiff_t o) { return static_cast<float>(c[o]); };
      const double c00 = v(0) + fx * (v(ex) - v(0));
      const double c10 = v(ey) + fx * (v(ey + ex) - v(ey));
      const double c01 = v(ez) + fx * (v(ez + ex) - v(ez));
      const double c11 = v(ez + ey) + fx * (v(ez + ey + ex) - v(ez + ey));
      const double c0 = c00 + fy * (c10 - c00);
      const double c1 = c01 + fy * (c11 - c01);
      const double s = c0 + fz * (c1 - c0);
      ++samples;
      double u = (s - r0) * scale;
      u = u < 0.0 ? 0.0 : (u > uMax ? uMax : u);
      int e = static_cast<int>(u);
      e = e > eMax ? eMax : e;
      const double f = u - e;
      const float* lo = table + 4 * e;
      const double a = lo[3] + f * (lo[7] - lo[3]);
      if (a > 0.0)
      {
        vec3 colour(lo[0] + f * (lo[4] - lo[0]), lo[1] + f * (lo[5] - lo[1]), lo[2] + f * (lo[6] - lo[2]));
        if (shade)
        {
          colour = this->Lit<TrilinearTag>(colour, m.Near + m.Dir * t, vec3(px, py, pz), counts);
        }
        const double w = (1.0 - A) * a;
        cr += colour.x * w;
        cg += colour.y * w;
        cb += colour.z * w;
        A += w;
        if (A >= stop)
        {
          if (depth == 1.0f && out.Depth == 1.0f)
          {
            depth = static_cast<float>(this->WindowDepth(m.Near + m.Dir * t));
          }
          if (early)
          {
            terminated = true;
            break;
          }
        }
      }
      else if (skip && k > kChecked)
      {
        const double last = this->CrossEmpty(m, k, vec3(px, py, pz), kChecked);
        skipped += static_cast<std::int64_t>(last - k);
        k = last;
      }
    }
    sampleCount += samples;
    counts.SkippedSamples += skipped;
    counts.TerminatedRays += terminated ? 1 : 0;
    if (depth != 1.0f)
    {
      out.Depth = depth;
    }
    out.RGBA[0] = static_cast<float>(cr);
    out.RGBA[1] = static_cast<float>(cg);
    out.RGBA[2] = static_cast<float>(cb);
    out.RGBA[3] = static_cast<float>(A);
  }

  template <class Interp>
  void Ray(int x, int y, Pixel& out, Counts& counts) const
  {
    const Settings& S = this->C.S;
    const double nx = 2.0 * (x + 0.5) / this->V.Width - 1.0;
    const double ny = 2.0 * (y + 0.5) / this->V.Height - 1.0;
    const vec3 nearP = Project(this->V.DeviceToFrame, nx, ny, -1.0);
    const vec3 farP = Project(this->V.DeviceToFrame, nx, ny, 1.0);
    vec3 dir = farP - nearP;
    const double len = vtkShadeKitGLSL::length(dir);
    if (!(len > 0.0) || !std::isfinite(len))
    {
      return;
    }
    dir = dir * (1.0 / len);
    double tEnd = len;
    if (this->V.Depth)
    {
      const double d = this->V.Depth[static_cast<std::size_t>(y) * this->V.Width + x];
      if (d < 1.0)
      {
        const vec3 hit = Project(this->V.DeviceToFrame, nx, ny, 2.0 * d - 1.0);
        tEnd = std::min(tEnd, vtkShadeKitGLSL::dot(hit - nearP, dir));
      }
    }
    const Mat4& M = this->C.FrameToIndex;
    const vec3 o = Linear(M, nearP) + vec3(M[3], M[7], M[11]);
    const vec3 d = Linear(M, dir);
    double t0 = 0.0, t1 = tEnd;
    // The grid's box by the inverse direction: three divisions a ray, not six.
    const vec3 invD(d.x != 0.0 ? 1.0 / d.x : 0.0, d.y != 0.0 ? 1.0 / d.y : 0.0, d.z != 0.0 ? 1.0 / d.z : 0.0);
    for (int a = 0; a < 3; ++a)
    {
      if (d[a] == 0.0)
      {
        if (o[a] < 0.0 || o[a] > this->C.F.Hi[a])
        {
          return;
        }
        continue;
      }
      double ta = -o[a] * invD[a];
      double tb = (this->C.F.Hi[a] - o[a]) * invD[a];
      if (ta > tb)
      {
        std::swap(ta, tb);
      }
      t0 = std::max(t0, ta);
      t1 = std::min(t1, tb);
    }
    if (!(t0 <= t1))
    {
      return;
    }
    ++counts.Rays;
    // Locals, not members: the compiler then knows that the counts' and the pixel's stores do not
    // change them, and keeps them in registers through the march.
    const Field field = this->C.F;
    std::int64_t samples = 0;
    struct AddOnExit
    {
      std::int64_t& To;
      const std::int64_t& From;
      ~AddOnExit() { this->To += this->From; }
    } addSamples{ counts.Samples, samples };
    const double dt = this->C.Dt;
    const double jitter = S.Jitter ? Hash01(x, y, S.Seed) : 0.0;
    const double kFirst = std::ceil(t0 / dt - jitter);
    const double kLast = std::floor(t1 / dt - jitter);
    auto indexAt = [&](double t) { return o + d * t; };
    auto frameAt = [&](double t) { return nearP + dir * t; };
    const bool skip = S.EmptySpaceSkipping && S.Mode != Mode::Average;
    // After the sample at k, in a block it may skip: the last sample k' still in that block.
    // Samples up to kAsked lie in a block already asked about and not skipped: it is not asked
    // again (for Maximum and Minimum a block may become skippable as the extreme grows inside
    // it; not asking only forgoes that skip), so that a block costs one question, not one a
    // sample.
    double kAsked = -std::numeric_limits<double>::infinity();
    auto skipTo = [&](double k, const vec3& p, double extreme, bool& can)
    {
      can = false;
      if (k <= kAsked)
      {
        return k;
      }
      int b[3];
      const std::size_t id = this->C.BlockOf(p, b);
      if (S.Mode == Mode::Composite || S.Mode == Mode::Isosurface)
      {
        can = this->C.BlockEmpty[id] != 0;
      }
      else if (S.Mode == Mode::Maximum)
      {
        can = this->C.BlockMax[id] <= extreme;
      }
      else
      {
        can = this->C.BlockMin[id] >= extreme;
      }
      const double last = std::min(std::floor(this->C.BlockExit(b, o, d) / dt - jitter), kLast);
      can = can && last > k + 1.0;
      if (!can)
      {
        kAsked = last;
        return k;
      }
      return last;
    };

    switch (S.Mode)
    {
      case Mode::Composite:
        if (S.PreIntegrated)
        {
          this->Composite<Interp, true>({ o, d, nearP, dir, dt, jitter, kFirst, kLast, skip, invD, 1.0 / dt }, out,
                                        counts, samples);
        }
        else if (std::is_same<Interp, TrilinearTag>::value && !this->C.Combined.empty())
        {
          const March march{ o, d, nearP, dir, dt, jitter, kFirst, kLast, skip, invD, 1.0 / dt };
          if (field.Bytes)
          {
            this->CompositeTrilinear<std::uint8_t>(march, out, counts, samples);
          }
          else
          {
            this->CompositeTrilinear<float>(march, out, counts, samples);
          }
        }
        else
        {
          this->Composite<Interp, false>({ o, d, nearP, dir, dt, jitter, kFirst, kLast, skip, invD, 1.0 / dt }, out,
                                         counts, samples);
        }
        break;
      case Mode::Maximum:
      case Mode::Minimum:
      {
        const bool isMax = S.Mode == Mode::Maximum;
        double best = isMax ? -std::numeric_limits<double>::infinity() : std::numeric_limits<double>::infinity();
        bool any = false;
        for (double k = kFirst; k <= kLast; k += 1.0)
        {
          const vec3 p = indexAt((k + jitter) * dt);
          const double s = Interp::Sample(field, p);
          ++samples;
          best = isMax ? std::max(best, s) : std::min(best, s);
          any = true;
          if (isMax ? best >= this->C.GridHigh : best <= this->C.GridLow)
          {
            // No sample can pass the whole grid's extreme: the rest of the ray changes nothing.
            ++counts.TerminatedRays;
            break;
          }
          if (skip)
          {
            bool can = false;
            const double last = skipTo(k, p, best, can);
            if (can)
            {
              // The block cannot beat the extreme so far: none of its samples changes it.
              counts.SkippedSamples += static_cast<std::int64_t>(last - k);
              k = last;
            }
          }
        }
        if (any)
        {
          out.Value = static_cast<float>(best);
          const vec3 c = this->C.Colour(best);
          const double a = this->C.RawOpacity(best);
          out.RGBA[0] = static_cast<float>(c.x * a);
          out.RGBA[1] = static_cast<float>(c.y * a);
          out.RGBA[2] = static_cast<float>(c.z * a);
          out.RGBA[3] = static_cast<float>(a);
        }
        break;
      }
      case Mode::Average:
      {
        // Trapezoids over entry, samples and exit.
        double tPrev = t0;
        double fPrev = Interp::Sample(field, indexAt(t0));
        double integral = 0.0;
        for (double k = kFirst; k <= kLast; k += 1.0)
        {
          const double t = (k + jitter) * dt;
          const double s = Interp::Sample(field, indexAt(t));
          ++samples;
          integral += 0.5 * (t - tPrev) * (s + fPrev);
          tPrev = t;
          fPrev = s;
        }
        const double fEnd = Interp::Sample(field, indexAt(t1));
        integral += 0.5 * (t1 - tPrev) * (fEnd + fPrev);
        const double mean = t1 > t0 ? integral / (t1 - t0) : fEnd;
        out.Value = static_cast<float>(integral);
        const vec3 c = this->C.Colour(mean);
        const double a = this->C.RawOpacity(mean);
        out.RGBA[0] = static_cast<float>(c.x * a);
        out.RGBA[1] = static_cast<float>(c.y * a);
        out.RGBA[2] = static_cast<float>(c.z * a);
        out.RGBA[3] = static_cast<float>(a);
        break;
      }
      case Mode::Isosurface:
      {
        const double iso = S.IsoValue;
        bool havePrevious = false;
        double previous = 0.0, tPrevious = 0.0;
        for (double k = kFirst; k <= kLast; k += 1.0)
        {
          const double t = (k + jitter) * dt;
          const vec3 p = indexAt(t);
          const double s = Interp::Sample(field, p);
          ++samples;
          if (havePrevious && ((previous < iso) != (s < iso)))
          {
            // Bisection on the interpolated field to 1e-6 of a step.
            double ta = tPrevious, tb = t, fa = previous - iso;
            while (tb - ta > 1e-6 * dt)
            {
              const double tm = 0.5 * (ta + tb);
              const double fm = Interp::Sample(field, indexAt(tm)) - iso;
              if ((fm < 0.0) == (fa < 0.0))
              {
                ta = tm;
                fa = fm;
              }
              else
              {
                tb = tm;
              }
            }
            const double th = 0.5 * (ta + tb);
            const vec3 ph = indexAt(th);
            const vec3 fp = frameAt(th);
            vec3 colour = this->C.Colour(iso);
            if (S.Shade)
            {
              colour = this->Lit<Interp>(colour, fp, ph, counts);
            }
            out.RGBA[0] = static_cast<float>(colour.x);
            out.RGBA[1] = static_cast<float>(colour.y);
            out.RGBA[2] = static_cast<float>(colour.z);
            out.RGBA[3] = 1.0f;
            out.Value = static_cast<float>(Interp::Sample(field, ph));
            out.Depth = static_cast<float>(this->WindowDepth(fp));
            return;
          }
          havePrevious = true;
          previous = s;
          tPrevious = t;
          if (skip)
          {
            bool can = false;
            const double last = skipTo(k, p, 0.0, can);
            if (can)
            {
              // No sample of the block reaches the iso value: all lie on this sample's side.
              counts.SkippedSamples += static_cast<std::int64_t>(last - k - 1.0);
              k = last;
              tPrevious = (k + jitter) * dt;
              previous = Interp::Sample(field, indexAt(tPrevious));
              ++samples;
            }
          }
        }
        break;
      }
    }
  }
};

// Rays in square tiles rather than rows: neighbouring rays read the same voxels, and a tile's
// rays meet them while they are still in the cache (a row's first rays are long gone from it when
// the next row comes; on the liver, 100 MB of floats, tiles save a fifth of the frame).
constexpr int TileSide = 16;

template <class Interp>
void RenderTiles(const Renderer& r, Image& image, std::vector<Counts>& tileCounts)
{
  const int across = (image.Width + TileSide - 1) / TileSide;
  const int down = (image.Height + TileSide - 1) / TileSide;
  tileCounts.assign(static_cast<std::size_t>(across) * down, Counts());
  auto tiles = [&](vtkIdType t0, vtkIdType t1)
  {
    for (vtkIdType t = t0; t < t1; ++t)
    {
      Counts& counts = tileCounts[static_cast<std::size_t>(t)];
      const int x0 = static_cast<int>(t % across) * TileSide, y0 = static_cast<int>(t / across) * TileSide;
      const int x1 = std::min(x0 + TileSide, image.Width), y1 = std::min(y0 + TileSide, image.Height);
      for (int y = y0; y < y1; ++y)
      {
        for (int x = x0; x < x1; ++x)
        {
          // Every field of every pixel is written: the image needs no clearing beforehand.
          Pixel pixel;
          r.Ray<Interp>(x, y, pixel, counts);
          const std::size_t id = static_cast<std::size_t>(y) * image.Width + x;
          std::copy(pixel.RGBA, pixel.RGBA + 4, &image.RGBA[4 * id]);
          image.Value[id] = pixel.Value;
          image.Depth[id] = pixel.Depth;
        }
      }
    }
  };
  vtkSMPTools::For(0, static_cast<vtkIdType>(tileCounts.size()), 1, tiles);
}

bool AllFinite(const double* v, std::size_t n)
{
  for (std::size_t i = 0; i < n; ++i)
  {
    if (!std::isfinite(v[i]))
    {
      return false;
    }
  }
  return true;
}
} // namespace

//------------------------------------------------------------------------------
std::string Check(const Grid& grid, const TransferFunction& transfer, const Settings& settings, const View& view)
{
  std::ostringstream err;
  const std::array<int, 3>& D = grid.Dimensions;
  if (D[0] < 1 || D[1] < 1 || D[2] < 1)
  {
    err << "grid: dimensions " << D[0] << " x " << D[1] << " x " << D[2] << " must each be at least 1";
    return err.str();
  }
  const double voxels = static_cast<double>(D[0]) * D[1] * D[2];
  if (voxels > 8.0e9 || D[0] > (1 << 20) || D[1] > (1 << 20) || D[2] > (1 << 20))
  {
    err << "grid: dimensions " << D[0] << " x " << D[1] << " x " << D[2] << " are absurdly large";
    return err.str();
  }
  if (!grid.Scalars)
  {
    return "grid: no scalars";
  }
  const std::array<double, 16>& M = grid.IndexToFrame;
  if (!AllFinite(M.data(), 16))
  {
    return "grid: IndexToFrame holds a NaN or infinite entry";
  }
  if (M[12] != 0.0 || M[13] != 0.0 || M[14] != 0.0 || M[15] != 1.0)
  {
    return "grid: IndexToFrame is not affine (its last row must be 0 0 0 1)";
  }
  Mat4 inverse;
  if (!Invert4(M, inverse))
  {
    return "grid: IndexToFrame is singular (a zero spacing or a degenerate direction matrix)";
  }

  if (!std::isfinite(transfer.Range[0]) || !std::isfinite(transfer.Range[1]) ||
      !(transfer.Range[0] < transfer.Range[1]))
  {
    err << "transfer function: range [" << transfer.Range[0] << ", " << transfer.Range[1]
        << "] must be finite and increasing";
    return err.str();
  }
  if (transfer.Colour.size() < 2 || transfer.Opacity.size() < 2)
  {
    err << "transfer function: the colour table (" << transfer.Colour.size() << " entries) and the opacity table ("
        << transfer.Opacity.size() << " entries) need at least 2 entries each";
    return err.str();
  }
  if (transfer.Colour.size() > (1u << 24) || transfer.Opacity.size() > (1u << 24))
  {
    return "transfer function: tables longer than 2^24 entries are absurd";
  }
  for (std::size_t i = 0; i < transfer.Colour.size(); ++i)
  {
    for (float c : transfer.Colour[i])
    {
      if (!std::isfinite(c))
      {
        err << "transfer function: colour entry " << i << " is NaN or infinite";
        return err.str();
      }
    }
  }
  for (std::size_t i = 0; i < transfer.Opacity.size(); ++i)
  {
    const float a = transfer.Opacity[i];
    if (!(a >= 0.0f && a <= 1.0f))
    {
      err << "transfer function: opacity entry " << i << " is " << a << ", not in [0, 1]";
      return err.str();
    }
  }
  if (!std::isfinite(transfer.UnitDistance) || !(transfer.UnitDistance > 0.0))
  {
    err << "transfer function: unit distance " << transfer.UnitDistance << " must be a positive finite number";
    return err.str();
  }

  if (!std::isfinite(settings.SampleDistance) || !(settings.SampleDistance > 0.0))
  {
    err << "settings: sample distance " << settings.SampleDistance << " must be a positive finite number";
    return err.str();
  }
  if (!std::isfinite(settings.ShadowSampleDistance))
  {
    return "settings: shadow sample distance is NaN or infinite";
  }
  // No chord of the grid is longer than the sum of its edges in the frame.
  double diagonal = 0.0;
  for (int a = 0; a < 3; ++a)
  {
    vtkShadeKitGLSL::vec3 edge;
    edge[a] = D[a] - 1.0;
    diagonal += vtkShadeKitGLSL::length(Linear(M, edge));
  }
  const double shadowDt = settings.ShadowSampleDistance > 0.0 ? settings.ShadowSampleDistance : settings.SampleDistance;
  if (diagonal / settings.SampleDistance > 1.0e7 || (settings.Shadows && diagonal / shadowDt > 1.0e7))
  {
    err << "settings: sample distance " << std::min(settings.SampleDistance, shadowDt)
        << " is absurdly small for a grid about " << diagonal << " across (over 1e7 samples per ray)";
    return err.str();
  }
  if (!std::isfinite(settings.IsoValue))
  {
    return "settings: iso value is NaN or infinite";
  }
  if (!(settings.TerminationOpacity > 0.0 && settings.TerminationOpacity <= 1.0))
  {
    err << "settings: termination opacity " << settings.TerminationOpacity << " must be in (0, 1]";
    return err.str();
  }
  if (!(settings.ScatteringBlend >= 0.0 && settings.ScatteringBlend <= 1.0))
  {
    err << "settings: scattering blend " << settings.ScatteringBlend << " must be in [0, 1]";
    return err.str();
  }
  if (!(settings.Anisotropy > -1.0 && settings.Anisotropy < 1.0))
  {
    err << "settings: anisotropy " << settings.Anisotropy << " must be in (-1, 1)";
    return err.str();
  }

  if (view.Width < 1 || view.Height < 1)
  {
    err << "view: size " << view.Width << " x " << view.Height << " is empty";
    return err.str();
  }
  if (view.Width > 65536 || view.Height > 65536 || static_cast<double>(view.Width) * view.Height > 1.0e9)
  {
    err << "view: size " << view.Width << " x " << view.Height << " is absurdly large";
    return err.str();
  }
  if (!AllFinite(view.DeviceToFrame.data(), 16))
  {
    return "view: DeviceToFrame holds a NaN or infinite entry";
  }
  if (!Invert4(view.DeviceToFrame, inverse))
  {
    return "view: DeviceToFrame is singular";
  }
  return std::string();
}

//------------------------------------------------------------------------------
Image Render(const Grid& grid, const TransferFunction& transfer, const Settings& settings, const View& view,
             const Lighting& lighting, Counts* counts)
{
  Image image;
  Render(grid, transfer, settings, view, lighting, image, counts);
  return image;
}

void Render(const Grid& grid, const TransferFunction& transfer, const Settings& settings, const View& view,
            const Lighting& lighting, Image& image, Counts* counts)
{
  image.Width = view.Width;
  image.Height = view.Height;
  // Sized, not filled: every pixel is written (RenderTiles). Kept buffers of the same size are
  // reused as they are, without the page faults of fresh ones.
  const std::size_t pixels = static_cast<std::size_t>(view.Width) * view.Height;
  image.RGBA.resize(4 * pixels);
  image.Value.resize(pixels);
  image.Depth.resize(pixels);

  Context context(grid, transfer, settings);
  if (settings.Mode == Mode::Composite && settings.PreIntegrated)
  {
    context.Pre = PreIntegratedTable(transfer, settings.SampleDistance);
  }
  const bool cubic = settings.Interpolation == Interpolation::Tricubic;
  if (settings.EmptySpaceSkipping && settings.Mode != Mode::Average)
  {
    // A sample in block b lies in cells 4b .. 4b + 3, or a rounding past a face: trilinear and
    // nearest read voxels 4b .. 4b + 4, and a neighbour with a weight of a rounding, which the
    // ranges' margins cover (ClassifyBlocks), or for Maximum and Minimum an apron of one voxel;
    // Catmull-Rom reads one more each side, and two for its weights' roundings.
    const bool extreme = settings.Mode == Mode::Maximum || settings.Mode == Mode::Minimum;
    context.BuildBlocks(cubic ? 2 : (extreme ? 1 : 0), cubic);
    if (extreme && settings.EarlyTermination && !context.BlockMin.empty())
    {
      context.GridLow = *std::min_element(context.BlockMin.begin(), context.BlockMin.end());
      context.GridHigh = *std::max_element(context.BlockMax.begin(), context.BlockMax.end());
    }
    // The cells' test costs a pass over the voxels per grid and opacity table: for grids that a
    // later render reuses it for (Version), or small enough that one pass is cheap.
    const double voxels = static_cast<double>(grid.Dimensions[0]) * grid.Dimensions[1] * grid.Dimensions[2];
    if (settings.Mode == Mode::Composite && !settings.PreIntegrated &&
        settings.Interpolation == Interpolation::Trilinear && !context.Combined.empty() &&
        ((grid.Version != 0 && voxels <= 64.0e6) || voxels <= 1.0e6))
    {
      context.BuildCellZero();
    }
  }
  {
    // The differences cost a pass and 12 bytes per voxel: for grids up to 256^3 that later renders reuse them
    // for (Version), or small enough that one pass is cheap; the interior gradient needs D >= 4.
    const double voxels = static_cast<double>(grid.Dimensions[0]) * grid.Dimensions[1] * grid.Dimensions[2];
    if (settings.Shade && settings.Interpolation == Interpolation::Trilinear && grid.Dimensions[0] > 3 &&
        grid.Dimensions[1] > 3 && grid.Dimensions[2] > 3 &&
        ((grid.Version != 0 && voxels <= 256.0 * 256.0 * 256.0) || voxels <= 1.0e6))
    {
      context.BuildDifferences();
    }
  }
  const Shader shader(lighting, settings);
  Renderer renderer{ context, view, shader, {} };
  Invert4(view.DeviceToFrame, renderer.FrameToDevice);

  std::vector<Counts> tileCounts;
  switch (settings.Interpolation)
  {
    case Interpolation::Nearest:
      RenderTiles<NearestTag>(renderer, image, tileCounts);
      break;
    case Interpolation::Trilinear:
      RenderTiles<TrilinearTag>(renderer, image, tileCounts);
      break;
    case Interpolation::Tricubic:
      RenderTiles<TricubicTag>(renderer, image, tileCounts);
      break;
  }
  if (counts)
  {
    *counts = Counts();
    for (const Counts& c : tileCounts)
    {
      counts->Rays += c.Rays;
      counts->Samples += c.Samples;
      counts->SkippedSamples += c.SkippedSamples;
      counts->TerminatedRays += c.TerminatedRays;
      counts->ShadowSamples += c.ShadowSamples;
    }
  }
}

//------------------------------------------------------------------------------
std::array<double, 3> ShadeSample(const Lighting& lighting, const Settings& settings,
                                  const std::array<double, 3>& colour, const std::array<double, 3>& point,
                                  const std::array<double, 3>& gradient, const double* transmittance)
{
  const Shader shader(lighting, settings);
  const vec3 albedo(colour[0], colour[1], colour[2]), p(point[0], point[1], point[2]),
    g(gradient[0], gradient[1], gradient[2]);
  // Given transmittances scale the lights: the general path, which asks for them.
  const vec3 c = transmittance
    ? shader.ShadeGeneral(albedo, p, g, [&](std::size_t i, const vec3&, double) { return transmittance[i]; })
    : shader.Shade(albedo, p, g, [](std::size_t, const vec3&, double) { return 1.0; });
  return { { c.x, c.y, c.z } };
}

//------------------------------------------------------------------------------
double HenyeyGreenstein(double cosTheta, double g)
{
  const double denominator = 1.0 + g * g - 2.0 * g * cosTheta;
  return (1.0 - g * g) / (4.0 * vtkShadeKitGLSL::SK_PI * denominator * std::sqrt(denominator));
}

//------------------------------------------------------------------------------
double Transmittance(const Grid& grid, const TransferFunction& transfer, const Settings& settings,
                     const vtkShadeKitLight& light, const std::array<double, 3>& point)
{
  const Context context(grid, transfer, settings);
  const vec3 p(point[0], point[1], point[2]);
  vec3 dir;
  double maxT = std::numeric_limits<double>::infinity();
  if (light.IsPositional())
  {
    const vec3 toLight = light.Position - p;
    maxT = vtkShadeKitGLSL::length(toLight);
    if (!(maxT > 0.0))
    {
      return 1.0;
    }
    dir = toLight * (1.0 / maxT);
  }
  else
  {
    dir = vtkShadeKitGLSL::sk_normalize_or(-light.Direction, vec3());
    if (vtkShadeKitGLSL::dot(dir, dir) == 0.0)
    {
      return 1.0;
    }
  }
  std::int64_t samples = 0;
  switch (settings.Interpolation)
  {
    case Interpolation::Nearest:
      return context.Transmittance<NearestTag>(p, dir, maxT, samples);
    case Interpolation::Tricubic:
      return context.Transmittance<TricubicTag>(p, dir, maxT, samples);
    default:
      return context.Transmittance<TrilinearTag>(p, dir, maxT, samples);
  }
}
} // namespace vtkShadeKitVolumeRayCaster
