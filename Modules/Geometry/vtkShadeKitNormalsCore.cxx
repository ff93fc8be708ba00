#include "vtkShadeKitNormalsCore.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <numeric>
#include <type_traits>

namespace vtkShadeKitNormalsCore
{
namespace
{
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using vtkShadeKitNormals::FaceMethod;
using vtkShadeKitNormals::Weighting;

bool Finite(const vec3& v)
{
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

// Certainly not collinear: one of the three projections of (b - a) x (c - a) is non-zero by more
// than its rounding error (Shewchuk's bound for orient2d, 3.33e-16 of the terms, rounded up; the
// margin of 1e-300 covers underflow). Overflow gives NaN or infinity, which fail the test: the
// exact predicate then decides.
bool ClearlyNotCollinear(const vec3& a, const vec3& b, const vec3& c)
{
  const vec3 u = b - a, v = c - a;
  const auto apart = [](double p, double q, double r, double s)
  {
    const double left = p * s, right = q * r;
    return std::abs(left - right) > 4e-16 * (std::abs(left) + std::abs(right)) + 1e-300;
  };
  return apart(u.x, u.y, v.x, v.y) || apart(u.y, u.z, v.y, v.z) || apart(u.x, u.z, v.x, v.z);
}

bool ExactlyCollinear(const vec3& a, const vec3& b, const vec3& c)
{
  return CGAL::collinear(Kernel::Point_3(a.x, a.y, a.z), Kernel::Point_3(b.x, b.y, b.z),
                         Kernel::Point_3(c.x, c.y, c.z));
}

bool Same(const vec3& a, const vec3& b)
{
  return a.x == b.x && a.y == b.y && a.z == b.z;
}

// The state the phases share. Corners are a face's distinct vertices: [CornerBegin(f),
// CornerEnd(f)) into Vertex(); views of the input's cells, or (a face repeats a vertex) owned
// copies.
template <typename Index, typename Real>
struct Work
{
  Work(const Mesh<Index, Real>& mesh, const Settings& settings, Result<Index>& result)
    : In(mesh)
    , Set(settings)
    , Out(result)
    , Count(result.Count)
  {
  }

  vec3 Point(Index i) const
  {
    const Real* p = this->In.Points + 3 * static_cast<std::size_t>(i);
    return vec3(p[0], p[1], p[2]);
  }
  Index CornerBegin(Index f) const { return this->CornerOffsets[f]; }
  Index CornerEnd(Index f) const { return this->CornerOffsets[f + 1]; }
  Index Vertex(Index c) const { return this->CornerVertex[c]; }
  Index FaceOf(Index c) const
  {
    if (this->AllTriangles)
    {
      return c / 3;
    }
    return static_cast<Index>(std::upper_bound(this->CornerOffsets, this->CornerOffsets + this->In.FaceCount + 1, c) -
                              this->CornerOffsets - 1);
  }
  Index Next(Index c) const
  {
    if (this->AllTriangles)
    {
      return c % 3 == 2 ? c - 2 : c + 1;
    }
    const Index f = this->FaceOf(c);
    return c + 1 == this->CornerEnd(f) ? this->CornerBegin(f) : c + 1;
  }
  Index Previous(Index c) const
  {
    if (this->AllTriangles)
    {
      return c % 3 == 0 ? c + 2 : c - 1;
    }
    const Index f = this->FaceOf(c);
    return c == this->CornerBegin(f) ? this->CornerEnd(f) - 1 : c - 1;
  }

  // The face's normal by the method, as oriented, recomputed where needed (not stored: 24 bytes
  // a face). A triangle's is the triangle formula whatever the method.
  vec3 RawFaceNormal(Index f) const
  {
    const Index begin = this->CornerBegin(f), n = this->CornerEnd(f) - begin;
    if (n == 3)
    {
      return vtkShadeKitNormals::TriangleNormal(this->Point(this->Vertex(begin)), this->Point(this->Vertex(begin + 1)),
                                                this->Point(this->Vertex(begin + 2)));
    }
    this->Scratch.resize(static_cast<std::size_t>(n));
    for (Index c = 0; c < n; ++c)
    {
      this->Scratch[c] = this->Point(this->Vertex(begin + c));
    }
    return vtkShadeKitNormals::PolygonNormal(this->Scratch.data(), static_cast<std::size_t>(n), this->Set.Method);
  }
  vec3 FaceNormal(Index f) const
  {
    const vec3 normal = this->RawFaceNormal(f);
    return this->Flip.empty() || !this->Flip[f] ? normal : -normal;
  }

  const Mesh<Index, Real>& In;
  const Settings& Set;
  Result<Index>& Out;
  Counts& Count;
  std::vector<char> IsFinite; // per point
  bool Repeats = false, AllTriangles = true;
  const Index* CornerOffsets = nullptr;
  const Index* CornerVertex = nullptr;
  Index Corners = 0;
  std::vector<Index> OwnedCornerOffsets, OwnedCornerVertex, CornerOfId;
  std::vector<char> Valid, Flip;
  // The corners of valid faces at each vertex v: [IncidenceOffsets[v], IncidenceOffsets[v + 1])
  // into Incidence. Written once each, so not zeroed first (nor is Mate).
  std::vector<Index> IncidenceOffsets;
  std::unique_ptr<Index[]> Incidence;
  // Across corner c's edge (c to Next(c)): the other face's corner at Vertex(c), where exactly two
  // valid faces share the edge; else NoMate.
  static constexpr Index NoMate = -1;
  std::unique_ptr<Index[]> Mate;
  // Corner -> output point: the group's vertex or copy (AccumulateNormals, NumberCopies).
  static constexpr Index CopyMark = Index(1) << (sizeof(Index) * 8 - 2);
  std::vector<Index> PointOfCorner;
  std::vector<std::pair<Index, vec3>> Copies; // first corner of a copy group, its normal
  mutable std::vector<vec3> Scratch;
  float* PointNormals = nullptr; // 3 per input point: the caller's, or the result's
  float* CellNormals = nullptr;  // 3 per face
};

// 1. Finite points.
template <typename Index, typename Real>
void FinitePoints(Work<Index, Real>& w)
{
  w.IsFinite.resize(static_cast<std::size_t>(w.In.PointCount));
  for (Index i = 0; i < w.In.PointCount; ++i)
  {
    w.IsFinite[i] = Finite(w.Point(i));
    w.Count.NonFinitePoints += w.IsFinite[i] ? 0 : 1;
  }
}

// 2. Corners: a vertex already in its face (a b a c, or a a b c) is dropped. The input's cells
// are used as they are unless some face repeats a vertex.
template <typename Index, typename Real>
void BuildCorners(Work<Index, Real>& w)
{
  const Index* offsets = w.In.Offsets;
  const Index* ids = w.In.Ids;
  const Index faces = w.In.FaceCount;
  for (Index f = 0; f < faces && !w.Repeats; ++f)
  {
    for (Index k = offsets[f] + 1; k < offsets[f + 1] && !w.Repeats; ++k)
    {
      for (Index j = offsets[f]; j < k; ++j)
      {
        w.Repeats = w.Repeats || ids[j] == ids[k];
      }
    }
  }
  if (!w.Repeats)
  {
    w.CornerOffsets = offsets;
    w.CornerVertex = ids;
  }
  else
  {
    const Index idCount = offsets[faces];
    w.OwnedCornerOffsets.reserve(static_cast<std::size_t>(faces) + 1);
    w.OwnedCornerOffsets.push_back(0);
    w.OwnedCornerVertex.reserve(static_cast<std::size_t>(idCount));
    w.CornerOfId.reserve(static_cast<std::size_t>(idCount));
    for (Index f = 0; f < faces; ++f)
    {
      const Index first = static_cast<Index>(w.OwnedCornerVertex.size());
      for (Index k = offsets[f]; k < offsets[f + 1]; ++k)
      {
        Index corner = -1;
        for (Index c = first; c < static_cast<Index>(w.OwnedCornerVertex.size()); ++c)
        {
          corner = w.OwnedCornerVertex[c] == ids[k] ? c : corner;
        }
        if (corner < 0)
        {
          corner = static_cast<Index>(w.OwnedCornerVertex.size());
          w.OwnedCornerVertex.push_back(ids[k]);
        }
        else
        {
          ++w.Count.RepeatedVertices;
        }
        w.CornerOfId.push_back(corner);
      }
      w.OwnedCornerOffsets.push_back(static_cast<Index>(w.OwnedCornerVertex.size()));
    }
    w.CornerOffsets = w.OwnedCornerOffsets.data();
    w.CornerVertex = w.OwnedCornerVertex.data();
  }
  w.Corners = w.CornerOffsets[faces];
  for (Index f = 0; f < faces && w.AllTriangles; ++f)
  {
    w.AllTriangles = w.CornerEnd(f) - w.CornerBegin(f) == 3 && w.CornerBegin(f) == 3 * f;
  }
}

// 3. Valid faces: finite, at least three distinct corners, not collinear (exactly), a finite
// non-zero normal.
template <typename Index, typename Real>
void ClassifyFaces(Work<Index, Real>& w)
{
  const Index* offsets = w.In.Offsets;
  const Index* ids = w.In.Ids;
  w.Valid.assign(static_cast<std::size_t>(w.In.FaceCount), 0);
  std::vector<vec3> p;
  for (Index f = 0; f < w.In.FaceCount; ++f)
  {
    bool allFinite = true;
    for (Index k = offsets[f]; k < offsets[f + 1]; ++k)
    {
      allFinite = allFinite && w.IsFinite[ids[k]];
    }
    if (!allFinite)
    {
      ++w.Count.NonFiniteFaces;
      continue;
    }
    const Index begin = w.CornerBegin(f), n = w.CornerEnd(f) - begin;
    p.resize(static_cast<std::size_t>(n));
    for (Index c = 0; c < n; ++c)
    {
      p[c] = w.Point(w.Vertex(begin + c));
    }
    const vec3 normal = n >= 3 ? vtkShadeKitNormals::PolygonNormal(p.data(), p.size(), w.Set.Method) : vec3(0.0);
    const double length = vtkShadeKitGeometry::length(normal);
    if (n < 3 || Collinear(p.data(), p.size()) || !(length > 0.0) || !std::isfinite(length))
    {
      ++w.Count.DegenerateFaces;
      continue;
    }
    w.Valid[f] = 1;
  }
  std::vector<char>().swap(w.IsFinite);
}

// 4. Incidence: the corners of valid faces at each vertex, in corner order (a counting sort).
template <typename Index, typename Real>
void BuildIncidence(Work<Index, Real>& w)
{
  w.IncidenceOffsets.assign(static_cast<std::size_t>(w.In.PointCount) + 1, 0);
  for (Index f = 0; f < w.In.FaceCount; ++f)
  {
    for (Index c = w.CornerBegin(f); w.Valid[f] && c < w.CornerEnd(f); ++c)
    {
      ++w.IncidenceOffsets[w.Vertex(c) + 1];
    }
  }
  std::partial_sum(w.IncidenceOffsets.begin(), w.IncidenceOffsets.end(), w.IncidenceOffsets.begin());
  w.Incidence.reset(new Index[static_cast<std::size_t>(w.IncidenceOffsets.back())]);
  // Each vertex's offset serves as its cursor, and ends at the next vertex's start: shifted back.
  Index* cursor = w.IncidenceOffsets.data();
  for (Index f = 0; f < w.In.FaceCount; ++f)
  {
    for (Index c = w.CornerBegin(f); w.Valid[f] && c < w.CornerEnd(f); ++c)
    {
      w.Incidence[cursor[w.Vertex(c)]++] = c;
    }
  }
  std::copy_backward(cursor, cursor + w.In.PointCount, cursor + w.In.PointCount + 1);
  cursor[0] = 0;
}

// The corners at one vertex v with their neighbours along their faces: the edges at v are the
// pairs (v, Next) and (Previous, v), and every face using an edge at v has a corner at v. So each
// edge's uses are found among v's few corners, without searching the mesh.
template <typename Index>
struct Fan
{
  std::vector<Index> Corner, NextVertex, PreviousVertex;
  template <typename Real>
  void Gather(const Work<Index, Real>& w, Index v)
  {
    const Index begin = w.IncidenceOffsets[v], end = w.IncidenceOffsets[v + 1];
    this->Corner.assign(w.Incidence.get() + begin, w.Incidence.get() + end);
    this->NextVertex.resize(this->Corner.size());
    this->PreviousVertex.resize(this->Corner.size());
    for (std::size_t i = 0; i < this->Corner.size(); ++i)
    {
      this->NextVertex[i] = w.Vertex(w.Next(this->Corner[i]));
      this->PreviousVertex[i] = w.Vertex(w.Previous(this->Corner[i]));
    }
  }
  std::size_t Size() const { return this->Corner.size(); }
  // The uses of edge (v, x): how many, and the first one other than local corner `self`.
  std::size_t Uses(Index x, std::size_t self, std::size_t& other) const
  {
    std::size_t uses = 0;
    other = self;
    for (std::size_t j = 0; j < this->Corner.size(); ++j)
    {
      if (this->NextVertex[j] == x || this->PreviousVertex[j] == x)
      {
        ++uses;
        other = other == self && j != self ? j : other;
      }
    }
    return uses;
  }
};

// 5. Across each edge of a valid face: the other face, where exactly two share it (Mate); and
// the edges shared by more than two faces (non-manifold), each counted once, at its lower vertex.
template <typename Index, typename Real>
void LinkEdges(Work<Index, Real>& w, bool mates)
{
  if (mates)
  {
    w.Mate.reset(new Index[static_cast<std::size_t>(w.Corners)]); // every valid face's corner is set below
  }
  Fan<Index> fan;
  for (Index v = 0; v < w.In.PointCount; ++v)
  {
    fan.Gather(w, v);
    for (std::size_t i = 0; i < fan.Size(); ++i)
    {
      std::size_t other = i;
      const std::size_t uses = fan.Uses(fan.NextVertex[i], i, other);
      if (mates)
      {
        w.Mate[fan.Corner[i]] = uses == 2 ? fan.Corner[other] : Work<Index, Real>::NoMate;
      }
      // Counted at the first of v's corners that uses the edge, from the lower vertex.
      for (const Index x : { fan.NextVertex[i], fan.PreviousVertex[i] })
      {
        if (x <= v)
        {
          continue;
        }
        bool first = true;
        for (std::size_t j = 0; j < i && first; ++j)
        {
          first = fan.NextVertex[j] != x && fan.PreviousVertex[j] != x;
        }
        if (first && fan.Uses(x, i, other) > 2)
        {
          ++w.Count.NonManifoldEdges;
        }
      }
    }
  }
}

// 6. Consistent orientation: across each manifold edge (exactly two faces) the faces must run it
// in opposite directions. Breadth-first from each unvisited valid face; then a closed component
// (every edge manifold) whose signed volume is negative is turned outwards.
template <typename Index, typename Real>
void OrientFaces(Work<Index, Real>& w)
{
  const Index faces = w.In.FaceCount;
  w.Flip.assign(static_cast<std::size_t>(faces), 0);
  std::vector<char> visited(static_cast<std::size_t>(faces), 0);
  std::vector<Index> component;
  for (Index start = 0; start < faces; ++start)
  {
    if (!w.Valid[start] || visited[start])
    {
      continue;
    }
    component.assign(1, start);
    visited[start] = 1;
    bool closed = true;
    for (std::size_t k = 0; k < component.size(); ++k)
    {
      const Index f = component[k];
      for (Index c = w.CornerBegin(f); c < w.CornerEnd(f); ++c)
      {
        const Index d = w.Mate[c];
        if (d == Work<Index, Real>::NoMate)
        {
          closed = false;
          continue;
        }
        // The other face runs the edge the same way (a -> b) where its next vertex is b.
        const bool sameDirection = w.Vertex(w.Next(d)) == w.Vertex(w.Next(c));
        const Index g = w.FaceOf(d);
        if (!visited[g])
        {
          visited[g] = 1;
          w.Flip[g] = static_cast<char>(w.Flip[f] ^ (sameDirection ? 1 : 0));
          component.push_back(g);
        }
      }
    }
    if (closed)
    {
      double volume = 0; // six times the signed volume
      for (Index f : component)
      {
        volume += vtkShadeKitGeometry::dot(w.Point(w.Vertex(w.CornerBegin(f))), w.FaceNormal(f));
      }
      if (volume < 0)
      {
        for (Index f : component)
        {
          w.Flip[f] = static_cast<char>(!w.Flip[f]);
        }
      }
    }
  }
  for (Index f = 0; f < faces; ++f)
  {
    w.Count.FlippedFaces += w.Flip[f] ? 1 : 0;
  }
}

// 7. Around each vertex, its corners fall into groups that share a normal: all of them, or, with
// a feature angle, those joined through edges where the faces turn by at most that angle. The
// group of the vertex's first corner keeps the vertex's id; the others become copies. Each
// group's normal is the weighted sum of its faces' unit normals, in corner order.
template <typename Index, typename Real>
void AccumulateNormals(Work<Index, Real>& w)
{
  const Index points = w.In.PointCount;
  float* normals = w.PointNormals;
  const bool split = !(w.Set.FeatureAngle < 0); // NaN: no face pair is joined, every corner split
  const bool angle = w.Set.Weights == Weighting::Angle;
  const auto unit = [&](vec3 sum)
  {
    const double length = vtkShadeKitGeometry::length(sum);
    if (length > 0.0 && std::isfinite(length))
    {
      return sum * (1.0 / length);
    }
    ++w.Count.VerticesWithoutNormal;
    return vec3(0.0, 0.0, 1.0);
  };
  // A corner's contribution: its face's unit normal by the face's weight.
  const auto contribution = [&](Index c, Index v)
  {
    if (w.AllTriangles)
    {
      // The same formulas on the triangle's three points, each read once.
      const Index base = c - c % 3, k = c - base;
      const vec3 p[3] = { w.Point(w.Vertex(base)), w.Point(w.Vertex(base + 1)), w.Point(w.Vertex(base + 2)) };
      const vec3 raw = vtkShadeKitNormals::TriangleNormal(p[0], p[1], p[2]);
      const vec3 faceNormal = w.Flip.empty() || !w.Flip[base / 3] ? raw : -raw;
      const double cornerAngle = angle ? vtkShadeKitNormals::CornerAngle(p[(k + 2) % 3], p[k], p[(k + 1) % 3]) : 0.0;
      return normalize(faceNormal) * vtkShadeKitNormals::FaceWeight(w.Set.Weights, faceNormal, cornerAngle);
    }
    const vec3 faceNormal = w.FaceNormal(w.FaceOf(c));
    const double cornerAngle = angle
      ? vtkShadeKitNormals::CornerAngle(w.Point(w.Vertex(w.Previous(c))), w.Point(v), w.Point(w.Vertex(w.Next(c))))
      : 0.0;
    return normalize(faceNormal) * vtkShadeKitNormals::FaceWeight(w.Set.Weights, faceNormal, cornerAngle);
  };
  Fan<Index> fan;
  std::vector<Index> local, parent, firstCornerOfGroup;
  std::vector<vec3> sums, unitNormal;
  for (Index v = 0; v < points; ++v)
  {
    const Index begin = w.IncidenceOffsets[v], end = w.IncidenceOffsets[v + 1];
    const Index n = end - begin;
    vec3 first(0.0);
    if (!split || n < 2)
    {
      // One group: the sum in corner order.
      for (Index i = begin; i < end; ++i)
      {
        first += contribution(w.Incidence[i], v);
      }
      first = unit(first);
      normals[3 * v] = static_cast<float>(first.x);
      normals[3 * v + 1] = static_cast<float>(first.y);
      normals[3 * v + 2] = static_cast<float>(first.z);
      continue;
    }
    parent.resize(static_cast<std::size_t>(n));
    std::iota(parent.begin(), parent.end(), Index(0));
    const auto find = [&](Index i)
    {
      while (parent[i] != i)
      {
        parent[i] = parent[parent[i]];
        i = parent[i];
      }
      return i;
    };
    // Join each corner with the other face's corner at v across each of its two edges at v,
    // where exactly two faces share the edge and turn by at most the feature angle. The groups
    // depend only on which corners are joined, not on the order of the joins.
    fan.Gather(w, v);
    unitNormal.resize(fan.Size());
    for (std::size_t i = 0; i < fan.Size(); ++i)
    {
      unitNormal[i] = normalize(w.FaceNormal(w.FaceOf(fan.Corner[i])));
    }
    for (std::size_t i = 0; i < fan.Size(); ++i)
    {
      for (const Index x : { fan.NextVertex[i], fan.PreviousVertex[i] })
      {
        std::size_t other = i;
        if (fan.Uses(x, i, other) != 2 || other == i)
        {
          continue;
        }
        if (vtkShadeKitNormals::AngleBetween(unitNormal[i], unitNormal[other]) <= w.Set.FeatureAngle)
        {
          parent[find(static_cast<Index>(i))] = find(static_cast<Index>(other));
        }
      }
    }
    // The groups, in the order of their first corners; their normals.
    local.assign(static_cast<std::size_t>(n), Index(-1)); // local root -> group number
    sums.clear();
    for (Index i = 0; i < n; ++i)
    {
      const Index root = find(i);
      if (local[root] < 0)
      {
        local[root] = static_cast<Index>(sums.size());
        sums.push_back(vec3(0.0));
      }
      sums[local[root]] += contribution(w.Incidence[begin + i], v);
    }
    first = unit(sums[0]);
    normals[3 * v] = static_cast<float>(first.x);
    normals[3 * v + 1] = static_cast<float>(first.y);
    normals[3 * v + 2] = static_cast<float>(first.z);
    if (sums.size() > 1)
    {
      if (w.PointOfCorner.empty())
      {
        w.PointOfCorner.assign(w.CornerVertex, w.CornerVertex + w.Corners);
      }
      firstCornerOfGroup.assign(sums.size(), Index(-1));
      for (Index i = 0; i < n; ++i)
      {
        const Index group = local[find(i)];
        const Index c = w.Incidence[begin + i];
        if (firstCornerOfGroup[group] < 0)
        {
          firstCornerOfGroup[group] = c;
          if (group > 0)
          {
            w.Copies.emplace_back(c, unit(sums[group]));
          }
        }
        w.PointOfCorner[c] = group == 0 ? v : (Work<Index, Real>::CopyMark | firstCornerOfGroup[group]);
      }
    }
  }
  w.Incidence.reset();
  std::vector<Index>().swap(w.IncidenceOffsets);
}

// 8. Copies are numbered in the order of their first corners (the order faces list them).
template <typename Index, typename Real>
void NumberCopies(Work<Index, Real>& w)
{
  if (w.Copies.empty())
  {
    return;
  }
  std::sort(w.Copies.begin(), w.Copies.end(),
            [](const std::pair<Index, vec3>& a, const std::pair<Index, vec3>& b) { return a.first < b.first; });
  std::vector<float>& normals = w.Out.CopyNormals;
  normals.reserve(3 * w.Copies.size());
  Index next = w.In.PointCount;
  std::size_t nextCopy = 0;
  for (Index c = 0; c < w.Corners; ++c)
  {
    Index& point = w.PointOfCorner[c];
    if (point & Work<Index, Real>::CopyMark)
    {
      const Index firstCorner = point & ~Work<Index, Real>::CopyMark;
      if (firstCorner == c)
      {
        point = next++;
        w.Out.CopiedFrom.push_back(w.Vertex(c));
        const vec3& n = w.Copies[nextCopy++].second;
        normals.push_back(static_cast<float>(n.x));
        normals.push_back(static_cast<float>(n.y));
        normals.push_back(static_cast<float>(n.z));
      }
      else
      {
        point = w.PointOfCorner[firstCorner]; // numbered already: firstCorner < c
      }
    }
  }
  w.Count.SplitVertices = next - w.In.PointCount;
  std::vector<std::pair<Index, vec3>>().swap(w.Copies);
}

// 9. The faces, where anything changed: re-indexed and re-oriented (a flipped face keeps its first
// vertex, as VTK reverses); a skipped face keeps its vertices.
template <typename Index, typename Real>
void BuildConnectivity(Work<Index, Real>& w)
{
  if (w.PointOfCorner.empty() && w.Count.FlippedFaces == 0)
  {
    return;
  }
  const Index* offsets = w.In.Offsets;
  const Index* ids = w.In.Ids;
  w.Out.Ids.resize(static_cast<std::size_t>(offsets[w.In.FaceCount]));
  Index* out = w.Out.Ids.data();
  for (Index f = 0; f < w.In.FaceCount; ++f)
  {
    for (Index k = offsets[f]; k < offsets[f + 1]; ++k)
    {
      const Index corner = w.Repeats ? w.CornerOfId[k] : k;
      out[k] = w.Valid[f] && !w.PointOfCorner.empty() ? w.PointOfCorner[corner] : ids[k];
    }
    if (!w.Flip.empty() && w.Flip[f])
    {
      std::reverse(out + offsets[f] + 1, out + offsets[f + 1]);
    }
  }
  std::vector<Index>().swap(w.PointOfCorner);
}

// 10. Cell normals: a valid face's own, a skipped face's the mean of its points' (output) normals.
template <typename Index, typename Real>
void FaceNormals(Work<Index, Real>& w)
{
  const Index* offsets = w.In.Offsets;
  const Index* ids = w.In.Ids; // a skipped face's output ids are its input ids
  const float* normals = w.PointNormals;
  float* out = w.CellNormals;
  for (Index f = 0; f < w.In.FaceCount; ++f)
  {
    vec3 n(0.0);
    if (w.Valid[f])
    {
      n = w.FaceNormal(f);
    }
    else
    {
      for (Index k = offsets[f]; k < offsets[f + 1]; ++k)
      {
        const float* m = normals + 3 * static_cast<std::size_t>(ids[k]);
        n += vec3(m[0], m[1], m[2]);
      }
    }
    const double length = vtkShadeKitGeometry::length(n);
    n = length > 0.0 && std::isfinite(length) ? n * (1.0 / length) : vec3(0.0, 0.0, 1.0);
    out[3 * f] = static_cast<float>(n.x);
    out[3 * f + 1] = static_cast<float>(n.y);
    out[3 * f + 2] = static_cast<float>(n.z);
  }
}
} // namespace

bool Collinear(const vec3* p, std::size_t n)
{
  std::size_t second = 1;
  while (second < n && Same(p[second], p[0]))
  {
    ++second;
  }
  for (std::size_t i = second + 1; i < n; ++i)
  {
    if (ClearlyNotCollinear(p[0], p[second], p[i]) || !ExactlyCollinear(p[0], p[second], p[i]))
    {
      return false;
    }
  }
  return true;
}

template <typename Index, typename Real>
Result<Index> ComputeNormals(const Mesh<Index, Real>& mesh, const Settings& settings, float* pointNormals,
                             float* cellNormals)
{
  static_assert(std::is_signed<Index>::value && (sizeof(Index) == 4 || sizeof(Index) == 8), "32 or 64 bits");
  Result<Index> result;
  Work<Index, Real> w(mesh, settings, result);
  if (!pointNormals)
  {
    result.PointNormals.resize(3 * static_cast<std::size_t>(mesh.PointCount));
    pointNormals = result.PointNormals.data();
  }
  if (!cellNormals && settings.CellNormals)
  {
    result.CellNormals.resize(3 * static_cast<std::size_t>(mesh.FaceCount));
    cellNormals = result.CellNormals.data();
  }
  w.PointNormals = pointNormals;
  w.CellNormals = cellNormals;
  FinitePoints(w);
  BuildCorners(w);
  ClassifyFaces(w);
  BuildIncidence(w);
  LinkEdges(w, settings.Consistency);
  if (settings.Consistency)
  {
    // Orientation needs only the mates: the incidence (a corner each) is freed meanwhile and
    // built again after, the same: one per-corner array the fewer at the orientation's peak.
    w.Incidence.reset();
    OrientFaces(w);
    w.Mate.reset();
    BuildIncidence(w);
  }
  AccumulateNormals(w);
  NumberCopies(w);
  BuildConnectivity(w);
  if (settings.CellNormals)
  {
    FaceNormals(w);
  }
  result.Flipped = std::move(w.Flip);
  return result;
}

// Every signed type of 32 or 64 bits, so that VTK's vtkTypeInt64 (long long) and std::int64_t
// (long, on LP64) both are.
#define SHADEKIT_NORMALS_CORE(Index, Real)                                                                             \
  template SHADEKITGEOMETRY_EXPORT Result<Index> ComputeNormals(const Mesh<Index, Real>&, const Settings&, float*,     \
                                                                float*);
SHADEKIT_NORMALS_CORE(int, float)
SHADEKIT_NORMALS_CORE(int, double)
SHADEKIT_NORMALS_CORE(long, float)
SHADEKIT_NORMALS_CORE(long, double)
SHADEKIT_NORMALS_CORE(long long, float)
SHADEKIT_NORMALS_CORE(long long, double)
#undef SHADEKIT_NORMALS_CORE
} // namespace vtkShadeKitNormalsCore
