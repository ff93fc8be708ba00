// vtkShadeKitNormalsCore on its own, without VTK: plain arrays in; counts, flips, split vertices
// and normals out.
#include "vtkShadeKitNormalsCore.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <vector>

namespace Core = vtkShadeKitNormalsCore;
using vtkShadeKitGeometry::vec3;

namespace
{
// A polygon mesh that owns its arrays, viewed as the core's Mesh.
template <typename Index, typename Real>
struct Soup
{
  std::vector<Real> Points;
  std::vector<Index> Offsets{ 0 }, Ids;

  void Point(double x, double y, double z)
  {
    this->Points.insert(this->Points.end(), { static_cast<Real>(x), static_cast<Real>(y), static_cast<Real>(z) });
  }
  void Face(std::vector<Index> ids)
  {
    this->Ids.insert(this->Ids.end(), ids.begin(), ids.end());
    this->Offsets.push_back(static_cast<Index>(this->Ids.size()));
  }
  Core::Mesh<Index, Real> View() const
  {
    Core::Mesh<Index, Real> mesh;
    mesh.Points = this->Points.data();
    mesh.PointCount = static_cast<Index>(this->Points.size() / 3);
    mesh.Offsets = this->Offsets.data();
    mesh.Ids = this->Ids.data();
    mesh.FaceCount = static_cast<Index>(this->Offsets.size() - 1);
    return mesh;
  }
};

// The unit cube [-1, 1]^3 (corners at +-1), 12 triangles seen counter-clockwise from outside.
template <typename Index = std::int32_t, typename Real = float>
Soup<Index, Real> Cube()
{
  Soup<Index, Real> cube;
  for (int i = 0; i < 8; ++i)
  {
    cube.Point(i & 1 ? 1 : -1, i & 2 ? 1 : -1, i & 4 ? 1 : -1);
  }
  const Index quads[6][4] = { { 0, 2, 3, 1 }, { 4, 5, 7, 6 }, { 0, 1, 5, 4 },
                              { 2, 6, 7, 3 }, { 0, 4, 6, 2 }, { 1, 3, 7, 5 } };
  for (const auto& q : quads)
  {
    cube.Face({ q[0], q[1], q[2] });
    cube.Face({ q[0], q[2], q[3] });
  }
  return cube;
}

vec3 Normal(const std::vector<float>& normals, std::size_t i)
{
  return vec3(normals[3 * i], normals[3 * i + 1], normals[3 * i + 2]);
}

// Output point i's normal: an input point's, or a copy's.
template <typename Index>
vec3 PointNormal(const Core::Result<Index>& r, std::size_t i)
{
  const std::size_t inputPoints = r.PointNormals.size() / 3;
  return i < inputPoints ? Normal(r.PointNormals, i) : Normal(r.CopyNormals, i - inputPoints);
}

double Degrees(const vec3& a, const vec3& b)
{
  return vtkShadeKitNormals::AngleBetween(normalize(a), normalize(b));
}
} // namespace

TEST(NormalsCore, ACubesVertexNormalsAreItsDiagonals)
{
  const auto cube = Cube();
  const Core::Result<std::int32_t> r = Core::ComputeNormals(cube.View(), Core::Settings());
  EXPECT_EQ(r.Count.DegenerateFaces + r.Count.NonFiniteFaces + r.Count.NonFinitePoints + r.Count.RepeatedVertices +
              r.Count.NonManifoldEdges + r.Count.FlippedFaces + r.Count.VerticesWithoutNormal + r.Count.SplitVertices,
            0);
  ASSERT_EQ(r.PointNormals.size(), 3u * 8);
  EXPECT_TRUE(r.Ids.empty()) << "nothing changed: the input's faces serve";
  EXPECT_TRUE(r.CopiedFrom.empty());
  for (std::size_t i = 0; i < 8; ++i)
  {
    const vec3 p(cube.Points[3 * i], cube.Points[3 * i + 1], cube.Points[3 * i + 2]);
    EXPECT_LT(Degrees(Normal(r.PointNormals, i), p), 1e-5) << i;
  }
  // Cell normals: the faces' own, outwards along an axis.
  ASSERT_EQ(r.CellNormals.size(), 3u * 12);
  EXPECT_EQ(Normal(r.CellNormals, 0).z, -1.0f); // the first quad is the face z = -1
}

TEST(NormalsCore, AFeatureAngleSplitsACubesCornersThreeWays)
{
  const auto cube = Cube();
  Core::Settings settings;
  settings.FeatureAngle = 30;
  const auto r = Core::ComputeNormals(cube.View(), settings);
  EXPECT_EQ(r.Count.SplitVertices, 16); // each corner in three faces: two copies each
  ASSERT_EQ(r.CopiedFrom.size(), 16u);
  ASSERT_EQ(r.PointNormals.size(), 3u * 8);
  ASSERT_EQ(r.CopyNormals.size(), 3u * 16);
  ASSERT_EQ(r.Ids.size(), cube.Ids.size());
  for (std::size_t f = 0; f < 12; ++f)
  {
    for (std::size_t k = 3 * f; k < 3 * f + 3; ++k)
    {
      const auto point = static_cast<std::size_t>(r.Ids[k]);
      // The same position as the input's vertex, and the face's own normal.
      EXPECT_EQ(point < 8 ? static_cast<std::int32_t>(point) : r.CopiedFrom[point - 8], cube.Ids[k]);
      EXPECT_LT(Degrees(PointNormal(r, point), Normal(r.CellNormals, f)), 1e-5) << f << " " << k;
    }
  }
  settings.FeatureAngle = 180; // never splits
  EXPECT_EQ(Core::ComputeNormals(cube.View(), settings).Count.SplitVertices, 0);
}

TEST(NormalsCore, AFlippedFaceIsFlippedBackAndAnInsideOutCubeTurned)
{
  auto cube = Cube();
  std::swap(cube.Ids[4], cube.Ids[5]); // face 1 (0 3 1) becomes (0 1 3)
  auto r = Core::ComputeNormals(cube.View(), Core::Settings());
  EXPECT_EQ(r.Count.FlippedFaces, 1);
  ASSERT_EQ(r.Flipped.size(), 12u);
  EXPECT_EQ(r.Flipped[1], 1);
  ASSERT_EQ(r.Ids.size(), cube.Ids.size());
  EXPECT_EQ(std::vector<std::int32_t>(r.Ids.begin() + 3, r.Ids.begin() + 6), (std::vector<std::int32_t>{ 0, 3, 1 }))
    << "reversed keeping its first vertex";
  EXPECT_EQ(Normal(r.CellNormals, 1).z, -1.0f);

  // Every face reversed: consistent already, but inwards; the closed cube is turned outwards.
  for (std::size_t f = 0; f < 12; ++f)
  {
    std::swap(cube.Ids[3 * f + 1], cube.Ids[3 * f + 2]);
  }
  std::swap(cube.Ids[4], cube.Ids[5]); // undo face 1's second swap: all 12 are now reversed
  r = Core::ComputeNormals(cube.View(), Core::Settings());
  EXPECT_EQ(r.Count.FlippedFaces, 12);
  for (std::size_t i = 0; i < 8; ++i)
  {
    const vec3 p(cube.Points[3 * i], cube.Points[3 * i + 1], cube.Points[3 * i + 2]);
    EXPECT_LT(Degrees(Normal(r.PointNormals, i), p), 1e-5) << "outwards at " << i;
  }

  // Without consistency the faces stay as given.
  Core::Settings keep;
  keep.Consistency = false;
  r = Core::ComputeNormals(cube.View(), keep);
  EXPECT_EQ(r.Count.FlippedFaces, 0);
  EXPECT_TRUE(r.Flipped.empty());
  EXPECT_TRUE(r.Ids.empty());
  EXPECT_LT(Degrees(Normal(r.PointNormals, 0), vec3(1, 1, 1)), 1e-5) << "inwards, as given";
}

TEST(NormalsCore, DegenerateInputIsCountedAndEveryNormalIsUnit)
{
  // Two good triangles and, around them: a zero-area triangle (collinear corners), one with a
  // repeated vertex, one touching a NaN point, and a fin making edge 0-2 non-manifold; point 7
  // is in no face.
  Soup<std::int64_t, double> mesh;
  const double coordinates[][3] = { { 0, 0, 0 }, { 1, 0, 0 },   { 1, 1, 0 },     { 0, 1, 0 },
                                    { 2, 2, 0 }, { NAN, 0, 0 }, { 0.5, 0.5, 1 }, { 5, 5, 5 } };
  for (const auto& c : coordinates)
  {
    mesh.Point(c[0], c[1], c[2]);
  }
  for (const std::vector<std::int64_t>& f :
       { std::vector<std::int64_t>{ 0, 1, 2 }, { 0, 2, 3 }, { 0, 2, 4 }, { 1, 1, 2 }, { 1, 5, 2 }, { 0, 2, 6 } })
  {
    mesh.Face(f);
  }
  const auto r = Core::ComputeNormals(mesh.View(), Core::Settings());
  EXPECT_EQ(r.Count.DegenerateFaces, 2); // collinear, and the repeated vertex's
  EXPECT_EQ(r.Count.RepeatedVertices, 1);
  EXPECT_EQ(r.Count.NonFinitePoints, 1);
  EXPECT_EQ(r.Count.NonFiniteFaces, 1);
  EXPECT_EQ(r.Count.NonManifoldEdges, 1);
  EXPECT_EQ(r.Count.VerticesWithoutNormal, 3); // 4 (only the collinear face), 5 (NaN) and 7
  ASSERT_EQ(r.PointNormals.size(), 3u * 8);
  for (const std::vector<float>* normals : { &r.PointNormals, &r.CellNormals })
  {
    for (std::size_t i = 0; i < normals->size() / 3; ++i)
    {
      const vec3 n = Normal(*normals, i);
      EXPECT_NEAR(vtkShadeKitGeometry::length(n), 1.0, 1e-6) << i;
    }
  }
  EXPECT_EQ(Normal(r.PointNormals, 7).z, 1.0f) << "no face: (0, 0, 1)";
}

TEST(NormalsCore, CollinearIsExactWhereRoundingCannotTell)
{
  // Exactly on a line, far from its first point.
  const vec3 exact[3] = { vec3(1, 2, 3), vec3(3, 6, 9), vec3(1 + 2 * 0x1p40, 2 + 4 * 0x1p40, 3 + 6 * 0x1p40) };
  EXPECT_TRUE(Core::Collinear(exact, 3));
  // One unit in the last place off the line: not collinear, though far below the rounding of a
  // floating-point cross product of these coordinates.
  vec3 off[3] = { exact[0], exact[1], exact[2] };
  off[2].y = std::nextafter(off[2].y, 0.0);
  EXPECT_FALSE(Core::Collinear(off, 3));
  // A sliver 1e-12 high is not degenerate; a point repeated is skipped; one or two points are a line.
  const vec3 sliver[3] = { vec3(0, 0, 0), vec3(1, 0, 0), vec3(0.5, 1e-12, 0) };
  EXPECT_FALSE(Core::Collinear(sliver, 3));
  const vec3 repeated[4] = { vec3(1, 1, 1), vec3(1, 1, 1), vec3(2, 3, 4), vec3(3, 5, 7) };
  EXPECT_TRUE(Core::Collinear(repeated, 4));
  EXPECT_TRUE(Core::Collinear(repeated, 2));
  const vec3 bent[4] = { vec3(1, 1, 1), vec3(2, 3, 4), vec3(3, 5, 7), vec3(4, 7, 10.5) }; // the last is off
  EXPECT_FALSE(Core::Collinear(bent, 4));
}

TEST(NormalsCore, AFoldSplitsAboveItsAngleOnly)
{
  // Two triangles meeting at edge 0-1 at a right angle (a roof): the edge's two vertices split
  // where the feature angle is below 90 degrees.
  Soup<std::int32_t, double> roof;
  roof.Point(0, 0, 0);
  roof.Point(1, 0, 0);
  roof.Point(0, 1, 0);
  roof.Point(0, 0, 1);
  roof.Face({ 0, 1, 2 });
  roof.Face({ 1, 0, 3 });
  Core::Settings settings;
  const std::vector<std::pair<double, std::int64_t>> cases = { { 30, 2 }, { 89, 2 }, { 91, 0 }, { -1, 0 } };
  for (const auto& [angle, splits] : cases)
  {
    settings.FeatureAngle = angle;
    const auto r = Core::ComputeNormals(roof.View(), settings);
    EXPECT_EQ(r.Count.SplitVertices, splits) << angle;
    EXPECT_EQ(r.CopyNormals.size(), 3u * static_cast<std::size_t>(splits)) << angle;
    EXPECT_EQ(r.Count.FlippedFaces, 0) << "consistent already; open, so not turned";
  }
}

TEST(NormalsCore, StorageWidthAndPrecisionDoNotChangeTheResult)
{
  // The same cube in 32- and 64-bit ids, float and double points (exact here): the same bits.
  Core::Settings settings;
  settings.FeatureAngle = 30;
  settings.Weights = vtkShadeKitNormals::Weighting::Area;
  const auto a = Core::ComputeNormals(Cube<std::int32_t, float>().View(), settings);
  const auto b = Core::ComputeNormals(Cube<std::int64_t, double>().View(), settings);
  EXPECT_EQ(a.PointNormals, b.PointNormals);
  EXPECT_EQ(a.CopyNormals, b.CopyNormals);
  EXPECT_EQ(a.CellNormals, b.CellNormals);
  EXPECT_EQ(std::vector<std::int64_t>(a.Ids.begin(), a.Ids.end()), b.Ids);
}

TEST(NormalsCore, TheCallersArraysReceiveTheNormalsInstead)
{
  const auto cube = Cube();
  const auto own = Core::ComputeNormals(cube.View(), Core::Settings());
  std::vector<float> points(3 * 8, -7.0f), cells(3 * 12, -7.0f);
  const auto given = Core::ComputeNormals(cube.View(), Core::Settings(), points.data(), cells.data());
  EXPECT_TRUE(given.PointNormals.empty());
  EXPECT_TRUE(given.CellNormals.empty());
  EXPECT_EQ(points, own.PointNormals);
  EXPECT_EQ(cells, own.CellNormals);
}
