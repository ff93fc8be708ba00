#include "vtkShadeKitClosedSurface.h"

#include "vtkCellArray.h"
#include "vtkDoubleArray.h"
#include "vtkFloatArray.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkTypeInt32Array.h"
#include "vtkTypeInt64Array.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <vector>

namespace
{
using Facing = vtkShadeKitClosedSurface::Facing;

// The polygons as VTK stores them: offsets (cells + 1) into the connectivity.
template <typename Id>
struct Polygons
{
  const Id* Offsets;
  const Id* Connectivity;
  Id Cells;
  Id Points;
};

// A 64-bit mix of a directed edge (splitmix64's finaliser).
std::uint64_t EdgeHash(std::uint64_t a, std::uint64_t b)
{
  std::uint64_t x = a * 0x9E3779B97F4A7C15ull + b;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  return x ^ (x >> 31);
}

// A point's position as 64 bits (its coordinates' bits, -0 as 0): equal positions, equal keys.
template <typename Point, typename Id>
std::uint64_t PositionKey(Point& point, Id v)
{
  double p[3];
  point(v, p);
  std::uint64_t key = 0;
  for (double c : p)
  {
    const double zeroed = c == 0.0 ? 0.0 : c;
    std::uint64_t bits = 0;
    std::memcpy(&bits, &zeroed, sizeof bits);
    key = EdgeHash(key, bits);
  }
  return key;
}

// Whether the polygons are valid (3 corners or more, each a point, none repeated in a row) and
// could pair their edges: where every edge (a, b) has its (b, a), the sums of the edges' hashes
// each way are equal. Unequal sums prove a boundary without the memory of the exact test (an
// open mesh, the common case, is told at once). `key`: a corner's id, or its position where
// faces meet at duplicated points.
template <typename Id, typename Key>
bool MayPairEdges(const Polygons<Id>& m, Key key)
{
  std::uint64_t forward = 0, backward = 0;
  for (Id c = 0; c < m.Cells; ++c)
  {
    const Id first = m.Offsets[c], count = m.Offsets[c + 1] - first;
    if (count < 3)
    {
      return false; // a polygon of fewer than 3 points bounds nothing
    }
    for (Id k = 0; k < count; ++k)
    {
      const Id a = m.Connectivity[first + k], b = m.Connectivity[first + (k + 1) % count];
      if (a < 0 || a >= m.Points || a == b)
      {
        return false; // not a point, or a repeated corner
      }
    }
    // (Keys only of corners known to be points.)
    const std::uint64_t firstKey = key(m.Connectivity[first]);
    std::uint64_t previous = firstKey;
    for (Id k = 0; k < count; ++k)
    {
      const std::uint64_t next = k + 1 < count ? key(m.Connectivity[first + k + 1]) : firstKey;
      forward += EdgeHash(previous, next);
      backward += EdgeHash(next, previous);
      previous = next;
    }
  }
  return forward == backward;
}

// Every directed edge of a polygon met by exactly one reversed edge and by no copy of itself.
// `start`/`targets`: the edges by their first point (compressed rows), each row sorted.
template <typename Id>
bool PairedEdges(const Polygons<Id>& m, std::vector<Id>& start, std::vector<Id>& targets)
{
  start.assign(static_cast<size_t>(m.Points) + 1, 0);
  for (Id c = 0; c < m.Cells; ++c)
  {
    const Id first = m.Offsets[c], count = m.Offsets[c + 1] - first;
    for (Id k = 0; k < count; ++k)
    {
      ++start[static_cast<size_t>(m.Connectivity[first + k]) + 1];
    }
  }
  for (size_t v = 1; v < start.size(); ++v)
  {
    start[v] += start[v - 1];
  }
  targets.resize(static_cast<size_t>(start.back()));
  std::vector<Id> cursor(start.begin(), start.end() - 1);
  for (Id c = 0; c < m.Cells; ++c)
  {
    const Id first = m.Offsets[c], count = m.Offsets[c + 1] - first;
    for (Id k = 0; k < count; ++k)
    {
      const Id a = m.Connectivity[first + k];
      if (a == m.Connectivity[first + (k + 1) % count])
      {
        return false; // corners merged by position: a repeated corner
      }
      targets[static_cast<size_t>(cursor[static_cast<size_t>(a)]++)] = m.Connectivity[first + (k + 1) % count];
    }
  }
  const auto row = [&](Id v) { return std::make_pair(targets.begin() + start[v], targets.begin() + start[v + 1]); };
  for (Id v = 0; v < m.Points; ++v)
  {
    const auto [begin, end] = row(v);
    std::sort(begin, end);
    if (std::adjacent_find(begin, end) != end)
    {
      return false; // an edge twice the same way: a duplicated face, or faces wound against each other
    }
  }
  for (Id a = 0; a < m.Points; ++a)
  {
    for (Id i = start[a]; i < start[a + 1]; ++i)
    {
      const auto [begin, end] = row(targets[static_cast<size_t>(i)]);
      if (!std::binary_search(begin, end, a))
      {
        return false; // a boundary edge, or one whose neighbour runs the same way
      }
    }
  }
  return true;
}

template <typename Id>
Id Root(std::vector<Id>& parent, Id v)
{
  while (parent[static_cast<size_t>(v)] != v)
  {
    parent[static_cast<size_t>(v)] = parent[static_cast<size_t>(parent[static_cast<size_t>(v)])];
    v = parent[static_cast<size_t>(v)];
  }
  return v;
}

// The exact pairing (PairedEdges), and then each point's connected component (`parent`, a
// union-find forest over the points).
template <typename Id>
bool Components(const Polygons<Id>& m, std::vector<Id>& parent)
{
  std::vector<Id> start, targets;
  if (!PairedEdges(m, start, targets))
  {
    return false;
  }
  parent.resize(static_cast<size_t>(m.Points));
  for (Id v = 0; v < m.Points; ++v)
  {
    parent[static_cast<size_t>(v)] = v;
  }
  for (Id a = 0; a < m.Points; ++a)
  {
    for (Id i = start[a]; i < start[a + 1]; ++i)
    {
      const Id ra = Root(parent, a), rb = Root(parent, targets[static_cast<size_t>(i)]);
      parent[static_cast<size_t>(std::max(ra, rb))] = std::min(ra, rb);
    }
  }
  return true;
}

// Each point's representative among the points at its position (the lowest id); false where a
// point is not finite.
template <typename Id, typename Point>
bool SamePositionIds(Id points, Point& point, std::vector<Id>& representative)
{
  std::vector<std::array<double, 3>> xyz(static_cast<size_t>(points));
  for (Id v = 0; v < points; ++v)
  {
    point(v, xyz[static_cast<size_t>(v)].data());
    for (double& c : xyz[static_cast<size_t>(v)])
    {
      if (!std::isfinite(c))
      {
        return false;
      }
      c = c == 0.0 ? 0.0 : c; // -0 is 0
    }
  }
  std::vector<Id> order(static_cast<size_t>(points));
  for (Id v = 0; v < points; ++v)
  {
    order[static_cast<size_t>(v)] = v;
  }
  std::sort(order.begin(), order.end(),
            [&](Id a, Id b)
            {
              const auto& pa = xyz[static_cast<size_t>(a)];
              const auto& pb = xyz[static_cast<size_t>(b)];
              return pa != pb ? pa < pb : a < b;
            });
  representative.resize(static_cast<size_t>(points));
  for (size_t i = 0; i < order.size(); ++i)
  {
    const bool same = i > 0 && xyz[static_cast<size_t>(order[i])] == xyz[static_cast<size_t>(order[i - 1])];
    representative[static_cast<size_t>(order[i])] = same ? representative[static_cast<size_t>(order[i - 1])] : order[i];
  }
  return true;
}

template <typename Id, typename Point>
Facing ClassifyPolygons(const Polygons<Id>& given, Point point, const double bounds[6])
{
  // By id, and where that fails, by position: faces that meet at duplicated points (a seam of
  // texture coordinates, a normal per face) close up as well.
  const bool byId = MayPairEdges(given, [](Id v) { return static_cast<std::uint64_t>(v); });
  if (!byId && !MayPairEdges(given, [&point](Id v) { return PositionKey(point, v); }))
  {
    return Facing::None;
  }
  Polygons<Id> m = given;
  std::vector<Id> parent, merged;
  if (!byId || !Components(m, parent))
  {
    std::vector<Id> representative;
    if (!SamePositionIds(m.Points, point, representative))
    {
      return Facing::None;
    }
    merged.resize(static_cast<size_t>(m.Offsets[m.Cells]));
    for (size_t k = 0; k < merged.size(); ++k)
    {
      merged[k] = representative[static_cast<size_t>(m.Connectivity[k])];
    }
    m.Connectivity = merged.data();
    if (!Components(m, parent))
    {
      return Facing::None;
    }
  }
  // Each component's signed volume, six times over, about the bounding box's centre (the
  // differences are small where the mesh is far from the origin).
  const double centre[3] = { 0.5 * (bounds[0] + bounds[1]), 0.5 * (bounds[2] + bounds[3]),
                             0.5 * (bounds[4] + bounds[5]) };
  std::vector<double> volume(static_cast<size_t>(m.Points), 0.0);
  const auto relative = [&](Id v, double out[3])
  {
    point(v, out);
    for (int k = 0; k < 3; ++k)
    {
      out[k] -= centre[k];
    }
  };
  for (Id c = 0; c < m.Cells; ++c)
  {
    const Id first = m.Offsets[c], count = m.Offsets[c + 1] - first;
    double p0[3], p1[3], p2[3];
    relative(m.Connectivity[first], p0);
    relative(m.Connectivity[first + 1], p1);
    double sum = 0.0;
    for (Id k = 2; k < count; ++k)
    {
      relative(m.Connectivity[first + k], p2);
      sum += p0[0] * (p1[1] * p2[2] - p1[2] * p2[1]) + p0[1] * (p1[2] * p2[0] - p1[0] * p2[2]) +
        p0[2] * (p1[0] * p2[1] - p1[1] * p2[0]);
      std::copy(p2, p2 + 3, p1);
    }
    volume[static_cast<size_t>(Root(parent, m.Connectivity[first]))] += sum;
  }
  // All one sign, none negligible against the box (a sheet wound both ways bounds nothing).
  const double dx = bounds[1] - bounds[0], dy = bounds[3] - bounds[2], dz = bounds[5] - bounds[4];
  const double diagonal = std::sqrt(dx * dx + dy * dy + dz * dz);
  const double negligible = 1e-12 * 6.0 * diagonal * diagonal * diagonal;
  if (!(diagonal > 0.0) || !std::isfinite(negligible))
  {
    return Facing::None;
  }
  bool outward = false, inward = false;
  for (Id c = 0; c < m.Cells; ++c)
  {
    const double v = volume[static_cast<size_t>(Root(parent, m.Connectivity[m.Offsets[c]]))];
    outward = outward || v > negligible;
    inward = inward || v < -negligible;
    if (!(std::fabs(v) > negligible) || (outward && inward))
    {
      return Facing::None; // negligible, not finite, or components facing both ways
    }
  }
  return outward ? Facing::Outward : Facing::Inward;
}

template <typename Id>
Facing ClassifyStorage(vtkCellArray* polys, vtkPoints* points, const double bounds[6])
{
  using Array = std::conditional_t<sizeof(Id) == 8, vtkTypeInt64Array, vtkTypeInt32Array>;
  auto* offsets = Array::SafeDownCast(polys->GetOffsetsArray());
  auto* connectivity = Array::SafeDownCast(polys->GetConnectivityArray());
  if (!offsets || !connectivity)
  {
    return Facing::None;
  }
  const Polygons<Id> m{ offsets->GetPointer(0), connectivity->GetPointer(0), static_cast<Id>(polys->GetNumberOfCells()),
                        static_cast<Id>(points->GetNumberOfPoints()) };
  // The points through their own storage where it is float or double (no virtual call a corner).
  if (auto* floats = vtkFloatArray::SafeDownCast(points->GetData()))
  {
    const float* xyz = floats->GetPointer(0);
    return ClassifyPolygons(
      m,
      [xyz](Id v, double out[3])
      {
        for (int k = 0; k < 3; ++k)
        {
          out[k] = xyz[3 * static_cast<size_t>(v) + static_cast<size_t>(k)];
        }
      },
      bounds);
  }
  if (auto* doubles = vtkDoubleArray::SafeDownCast(points->GetData()))
  {
    const double* xyz = doubles->GetPointer(0);
    return ClassifyPolygons(
      m,
      [xyz](Id v, double out[3])
      { std::copy(xyz + 3 * static_cast<size_t>(v), xyz + 3 * static_cast<size_t>(v) + 3, out); },
      bounds);
  }
  return ClassifyPolygons(
    m, [points](Id v, double out[3]) { points->GetPoint(v, out); }, bounds);
}
} // namespace

//------------------------------------------------------------------------------
vtkShadeKitClosedSurface::Facing vtkShadeKitClosedSurface::Classify(vtkPolyData* mesh)
{
  if (!mesh || !mesh->GetPoints() || mesh->GetNumberOfPolys() == 0)
  {
    return Facing::None;
  }
  double bounds[6];
  mesh->GetPoints()->GetBounds(bounds);
  vtkCellArray* polys = mesh->GetPolys();
  return polys->IsStorage64Bit() ? ClassifyStorage<vtkTypeInt64>(polys, mesh->GetPoints(), bounds)
                                 : ClassifyStorage<vtkTypeInt32>(polys, mesh->GetPoints(), bounds);
}
