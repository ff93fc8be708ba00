#include "vtkShadeKitPolyDataNormals.h"

#include "vtkShadeKitNormalFormulas.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkIdTypeArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <vector>

vtkStandardNewMacro(vtkShadeKitPolyDataNormals);

namespace
{
using vtkShadeKitNormals::vec3;
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;

bool Finite(const vec3& v)
{
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

// Exactly: are all these points on one line (or one point)? CGAL's filtered exact predicate,
// so that a sliver is not called degenerate by rounding, nor a degenerate face a sliver.
bool Collinear(const std::vector<vec3>& p)
{
  const auto point = [](const vec3& v) { return Kernel::Point_3(v.x, v.y, v.z); };
  size_t second = 1;
  while (second < p.size() && point(p[second]) == point(p[0]))
  {
    ++second;
  }
  for (size_t i = second + 1; i < p.size(); ++i)
  {
    if (!CGAL::collinear(point(p[0]), point(p[second]), point(p[i])))
    {
      return false;
    }
  }
  return true;
}

void AddCount(vtkFieldData* field, const char* name, vtkIdType value)
{
  vtkNew<vtkIdTypeArray> a;
  a->SetName(name);
  a->InsertNextValue(value);
  field->AddArray(a);
}

// What one run counts, and how it is asked to run.
struct Settings
{
  vtkShadeKitNormals::FaceMethod Method;
  vtkShadeKitNormals::Weighting Weights;
  double FeatureAngle;
  bool Consistency;
  bool CellNormals;
};

struct Counts
{
  vtkIdType DegenerateFaces = 0, NonFiniteFaces = 0, NonFinitePoints = 0, RepeatedVertices = 0;
  vtkIdType NonManifoldEdges = 0, FlippedFaces = 0, VerticesWithoutNormal = 0, SplitVertices = 0;
};

// The points in double precision, read where they are (no copy of a large mesh's points).
class PointReader
{
public:
  explicit PointReader(vtkDataArray* data)
    : Data(data)
    , Floats(vtkFloatArray::SafeDownCast(data) ? vtkFloatArray::SafeDownCast(data)->GetPointer(0) : nullptr)
    , Doubles(vtkDoubleArray::SafeDownCast(data) ? vtkDoubleArray::SafeDownCast(data)->GetPointer(0) : nullptr)
  {
  }
  vec3 operator()(vtkIdType i) const
  {
    if (this->Floats)
    {
      const float* p = this->Floats + 3 * i;
      return vec3(p[0], p[1], p[2]);
    }
    if (this->Doubles)
    {
      const double* p = this->Doubles + 3 * i;
      return vec3(p[0], p[1], p[2]);
    }
    double p[3];
    this->Data->GetTuple(i, p);
    return vec3(p[0], p[1], p[2]);
  }

private:
  vtkDataArray* Data;
  const float* Floats;
  const double* Doubles;
};

// The filter, on cells stored with ids of type Index (VTK's 32- or 64-bit storage), so that every
// array it needs is as narrow as the mesh's own. Memory, for a triangle mesh of F faces and about
// F / 2 points: the face flags (3 bytes a face), an incidence list of corners by vertex (one Index
// a corner) and the output's normals; the output shares the input's points and cells when
// nothing is split or re-oriented.
template <typename Index>
class LeanNormals
{
public:
  LeanNormals(vtkPolyData* input, const Settings& settings, Counts& counts)
    : Input(input)
    , Set(settings)
    , Count(counts)
    , Points(input->GetPoints()->GetData())
  {
  }

  void Run(vtkPolyData* output);

private:
  using OffsetArray = vtkAOSDataArrayTemplate<Index>;

  // Face f's distinct vertices ("corners"): [CornerBegin(f), CornerEnd(f)) into Vertex().
  Index CornerBegin(Index f) const { return this->CornerOffsets[f]; }
  Index CornerEnd(Index f) const { return this->CornerOffsets[f + 1]; }
  Index Vertex(Index c) const { return this->CornerVertex[c]; }
  Index FaceOf(Index c) const
  {
    if (this->AllTriangles)
    {
      return c / 3;
    }
    return static_cast<Index>(std::upper_bound(this->CornerOffsets, this->CornerOffsets + this->Faces + 1, c) -
                              this->CornerOffsets - 1);
  }
  Index Next(Index c) const
  {
    const Index f = this->FaceOf(c);
    return c + 1 == this->CornerEnd(f) ? this->CornerBegin(f) : c + 1;
  }
  Index Previous(Index c) const
  {
    const Index f = this->FaceOf(c);
    return c == this->CornerBegin(f) ? this->CornerEnd(f) - 1 : c - 1;
  }

  // The face's normal by the method, recomputed where needed (not stored: 24 bytes a face).
  vec3 FaceNormal(Index f) const
  {
    vec3 p[64];
    std::vector<vec3> many;
    const Index begin = this->CornerBegin(f), n = this->CornerEnd(f) - begin;
    vec3* at = p;
    if (n > 64)
    {
      many.resize(static_cast<size_t>(n));
      at = many.data();
    }
    for (Index c = 0; c < n; ++c)
    {
      at[c] = this->Points(this->Vertex(begin + c));
    }
    const vec3 normal = vtkShadeKitNormals::PolygonNormal(at, static_cast<size_t>(n), this->Set.Method);
    return this->Flip.empty() || !this->Flip[f] ? normal : -normal;
  }

  // The faces that share corner c's edge (c to Next(c)): appended to `faces` with each one's
  // corner at the edge's first vertex and whether it runs the edge the same way.
  struct EdgeUse
  {
    Index Face, Corner;
    bool Same;
  };
  void EdgeUses(Index c, std::vector<EdgeUse>& uses) const
  {
    uses.clear();
    const Index a = this->Vertex(c), b = this->Vertex(this->Next(c));
    for (Index k = this->IncidenceOffsets[a]; k < this->IncidenceOffsets[a + 1]; ++k)
    {
      const Index d = this->Incidence[k];
      if (this->Vertex(this->Next(d)) == b)
      {
        uses.push_back({ this->FaceOf(d), d, true });
      }
      else if (this->Vertex(this->Previous(d)) == b)
      {
        uses.push_back({ this->FaceOf(d), d, false });
      }
    }
  }

  vtkPolyData* Input;
  const Settings& Set;
  Counts& Count;
  PointReader Points;
  Index Faces = 0, PointCount = 0;
  bool AllTriangles = true;
  // Corners: views of the input's cells, or (a face repeats a vertex) owned copies.
  const Index* CornerOffsets = nullptr;
  const Index* CornerVertex = nullptr;
  std::vector<Index> OwnedCornerOffsets, OwnedCornerVertex, CornerOfId;
  std::vector<char> Valid, Flip;
  // The corners of valid faces at each vertex, in corner order.
  std::vector<Index> IncidenceOffsets, Incidence;
};

template <typename Index>
void LeanNormals<Index>::Run(vtkPolyData* output)
{
  vtkCellArray* polys = this->Input->GetPolys();
  auto* offsetArray = static_cast<OffsetArray*>(polys->GetOffsetsArray());
  auto* idArray = static_cast<OffsetArray*>(polys->GetConnectivityArray());
  const Index* offsets = offsetArray->GetPointer(0);
  const Index* ids = idArray->GetPointer(0);
  this->Faces = static_cast<Index>(polys->GetNumberOfCells());
  this->PointCount = static_cast<Index>(this->Input->GetNumberOfPoints());
  const Index idCount = offsets[this->Faces];

  // Finite points.
  std::vector<char> finite(static_cast<size_t>(this->PointCount));
  for (Index i = 0; i < this->PointCount; ++i)
  {
    finite[i] = Finite(this->Points(i));
    this->Count.NonFinitePoints += finite[i] ? 0 : 1;
  }

  // Corners: a vertex already in its face (a b a c, or a a b c) is dropped.
  bool repeats = false;
  for (Index f = 0; f < this->Faces && !repeats; ++f)
  {
    for (Index k = offsets[f]; k < offsets[f + 1] && !repeats; ++k)
    {
      for (Index j = offsets[f]; j < k; ++j)
      {
        repeats = repeats || ids[j] == ids[k];
      }
    }
  }
  if (!repeats)
  {
    this->CornerOffsets = offsets;
    this->CornerVertex = ids;
  }
  else
  {
    this->OwnedCornerOffsets.reserve(static_cast<size_t>(this->Faces) + 1);
    this->OwnedCornerOffsets.push_back(0);
    this->OwnedCornerVertex.reserve(static_cast<size_t>(idCount));
    this->CornerOfId.reserve(static_cast<size_t>(idCount));
    for (Index f = 0; f < this->Faces; ++f)
    {
      const Index first = static_cast<Index>(this->OwnedCornerVertex.size());
      for (Index k = offsets[f]; k < offsets[f + 1]; ++k)
      {
        Index corner = -1;
        for (Index c = first; c < static_cast<Index>(this->OwnedCornerVertex.size()); ++c)
        {
          corner = this->OwnedCornerVertex[c] == ids[k] ? c : corner;
        }
        if (corner < 0)
        {
          corner = static_cast<Index>(this->OwnedCornerVertex.size());
          this->OwnedCornerVertex.push_back(ids[k]);
        }
        else
        {
          ++this->Count.RepeatedVertices;
        }
        this->CornerOfId.push_back(corner);
      }
      this->OwnedCornerOffsets.push_back(static_cast<Index>(this->OwnedCornerVertex.size()));
    }
    this->CornerOffsets = this->OwnedCornerOffsets.data();
    this->CornerVertex = this->OwnedCornerVertex.data();
  }
  const Index corners = this->CornerOffsets[this->Faces];
  for (Index f = 0; f < this->Faces && this->AllTriangles; ++f)
  {
    this->AllTriangles = this->CornerEnd(f) - this->CornerBegin(f) == 3 && this->CornerBegin(f) == 3 * f;
  }

  // Valid faces: finite, at least three distinct corners, not collinear (exactly).
  this->Valid.assign(static_cast<size_t>(this->Faces), 0);
  {
    std::vector<vec3> p;
    for (Index f = 0; f < this->Faces; ++f)
    {
      bool allFinite = true;
      for (Index k = offsets[f]; k < offsets[f + 1]; ++k)
      {
        allFinite = allFinite && finite[ids[k]];
      }
      if (!allFinite)
      {
        ++this->Count.NonFiniteFaces;
        continue;
      }
      p.clear();
      for (Index c = this->CornerBegin(f); c < this->CornerEnd(f); ++c)
      {
        p.push_back(this->Points(this->Vertex(c)));
      }
      const vec3 n =
        p.size() >= 3 ? vtkShadeKitNormals::PolygonNormal(p.data(), p.size(), this->Set.Method) : vec3(0.0);
      const double length = vtkShadeKitGeometry::length(n);
      if (p.size() < 3 || Collinear(p) || !(length > 0.0) || !std::isfinite(length))
      {
        ++this->Count.DegenerateFaces;
        continue;
      }
      this->Valid[f] = 1;
    }
  }
  std::vector<char>().swap(finite);

  // Incidence: the corners of valid faces at each vertex, in corner order (a counting sort).
  this->IncidenceOffsets.assign(static_cast<size_t>(this->PointCount) + 1, 0);
  for (Index f = 0; f < this->Faces; ++f)
  {
    for (Index c = this->CornerBegin(f); this->Valid[f] && c < this->CornerEnd(f); ++c)
    {
      ++this->IncidenceOffsets[this->Vertex(c) + 1];
    }
  }
  std::partial_sum(this->IncidenceOffsets.begin(), this->IncidenceOffsets.end(), this->IncidenceOffsets.begin());
  this->Incidence.resize(static_cast<size_t>(this->IncidenceOffsets.back()));
  {
    std::vector<Index> cursor(this->IncidenceOffsets.begin(), this->IncidenceOffsets.end() - 1);
    for (Index f = 0; f < this->Faces; ++f)
    {
      for (Index c = this->CornerBegin(f); this->Valid[f] && c < this->CornerEnd(f); ++c)
      {
        this->Incidence[cursor[this->Vertex(c)]++] = c;
      }
    }
  }

  // Non-manifold edges (more than two faces), each counted once: at its lowest corner.
  std::vector<EdgeUse> uses;
  for (Index c = 0; c < corners; ++c)
  {
    if (!this->Valid[this->FaceOf(c)])
    {
      continue;
    }
    this->EdgeUses(c, uses);
    // Each face's half-edge of it starts at its corner at a (same direction) or at the corner
    // before (the other direction): the edge is counted at the lowest of those corners.
    Index lowest = c;
    const Index total = static_cast<Index>(uses.size());
    for (const EdgeUse& u : uses)
    {
      lowest = std::min(lowest, u.Same ? u.Corner : this->Previous(u.Corner));
    }
    if (lowest == c && total > 2)
    {
      ++this->Count.NonManifoldEdges;
    }
  }

  // Consistent orientation: across each manifold edge (exactly two faces) the faces must run it
  // in opposite directions. Breadth-first from each unvisited valid face; then a closed component
  // (every edge manifold) whose signed volume is negative is turned outwards.
  this->Flip.assign(static_cast<size_t>(this->Faces), 0);
  if (this->Set.Consistency)
  {
    std::vector<char> visited(static_cast<size_t>(this->Faces), 0);
    std::vector<Index> component;
    for (Index start = 0; start < this->Faces; ++start)
    {
      if (!this->Valid[start] || visited[start])
      {
        continue;
      }
      component.assign(1, start);
      visited[start] = 1;
      bool closed = true;
      for (size_t k = 0; k < component.size(); ++k)
      {
        const Index f = component[k];
        for (Index c = this->CornerBegin(f); c < this->CornerEnd(f); ++c)
        {
          this->EdgeUses(c, uses);
          if (uses.size() != 2)
          {
            closed = false;
            continue;
          }
          const EdgeUse& other = uses[0].Face == f && uses[0].Corner == c ? uses[1] : uses[0];
          const bool sameDirection = other.Same; // this face runs it a -> b
          const Index g = other.Face;
          if (!visited[g])
          {
            visited[g] = 1;
            this->Flip[g] = static_cast<char>(this->Flip[f] ^ (sameDirection ? 1 : 0));
            component.push_back(g);
          }
        }
      }
      if (closed)
      {
        double volume = 0; // six times the signed volume
        for (Index f : component)
        {
          volume += vtkShadeKitGeometry::dot(this->Points(this->Vertex(this->CornerBegin(f))), this->FaceNormal(f));
        }
        if (volume < 0)
        {
          for (Index f : component)
          {
            this->Flip[f] = static_cast<char>(!this->Flip[f]);
          }
        }
      }
    }
    for (Index f = 0; f < this->Faces; ++f)
    {
      this->Count.FlippedFaces += this->Flip[f] ? 1 : 0;
    }
  }
  const bool anyFlip = this->Count.FlippedFaces > 0;

  // Around each vertex, its corners fall into groups that share a normal: all of them, or, with
  // a feature angle, those joined through edges where the faces turn by at most that angle. The
  // group of the vertex's first corner keeps the vertex's id; the others become copies, numbered
  // in the order of their first corners (below). Each group's normal is the weighted sum of its
  // faces' unit normals, in corner order.
  const Index copyMark = Index(1) << (sizeof(Index) * 8 - 2);
  std::vector<Index> pointOfCorner;           // corner -> output point, or copyMark | the group's first corner
  std::vector<std::pair<Index, vec3>> copies; // first corner of a copy group, its normal
  vtkNew<vtkFloatArray> normals;
  normals->SetName("Normals");
  normals->SetNumberOfComponents(3);
  normals->SetNumberOfTuples(this->PointCount);
  std::vector<Index> local, parent;
  std::vector<vec3> sums;
  for (Index v = 0; v < this->PointCount; ++v)
  {
    const Index begin = this->IncidenceOffsets[v], end = this->IncidenceOffsets[v + 1];
    const Index n = end - begin;
    parent.resize(static_cast<size_t>(n));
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
    if (this->Set.FeatureAngle < 0)
    {
      for (Index i = 1; i < n; ++i)
      {
        parent[i] = 0;
      }
    }
    else
    {
      // Join this corner with the other face's corner at v across each of its two edges at v.
      const auto localOf = [&](Index corner)
      {
        return static_cast<Index>(
          std::lower_bound(this->Incidence.begin() + begin, this->Incidence.begin() + end, corner) -
          (this->Incidence.begin() + begin));
      };
      for (Index i = 0; i < n; ++i)
      {
        const Index c = this->Incidence[begin + i];
        for (const Index edge : { c, this->Previous(c) }) // v -> next, previous -> v
        {
          this->EdgeUses(edge, uses);
          if (uses.size() != 2)
          {
            continue;
          }
          const Index f = this->FaceOf(c);
          const EdgeUse& other = uses[0].Face == f ? uses[1] : uses[0];
          if (other.Face == f)
          {
            continue;
          }
          const vec3 u = normalize(this->FaceNormal(f)), w = normalize(this->FaceNormal(other.Face));
          if (vtkShadeKitNormals::AngleBetween(u, w) <= this->Set.FeatureAngle)
          {
            // The other face's corner at v: its corner at the edge's first vertex, or the next.
            const Index at = this->Vertex(other.Corner) == v ? other.Corner
              : this->Vertex(this->Next(other.Corner)) == v  ? this->Next(other.Corner)
                                                             : this->Previous(other.Corner);
            parent[find(i)] = find(localOf(at));
          }
        }
      }
    }
    // The groups, in the order of their first corners; their normals.
    local.assign(static_cast<size_t>(n), Index(-1)); // local root -> group number
    sums.clear();
    for (Index i = 0; i < n; ++i)
    {
      const Index root = find(i);
      if (local[root] < 0)
      {
        local[root] = static_cast<Index>(sums.size());
        sums.push_back(vec3(0.0));
      }
      const Index c = this->Incidence[begin + i];
      const Index f = this->FaceOf(c);
      const vec3 faceNormal = this->FaceNormal(f);
      const double angle = this->Set.Weights == vtkShadeKitNormals::Weighting::Angle
        ? vtkShadeKitNormals::CornerAngle(this->Points(this->Vertex(this->Previous(c))), this->Points(v),
                                          this->Points(this->Vertex(this->Next(c))))
        : 0.0;
      sums[local[root]] += normalize(faceNormal) * vtkShadeKitNormals::FaceWeight(this->Set.Weights, faceNormal, angle);
    }
    const auto unit = [&](vec3 sum)
    {
      const double length = vtkShadeKitGeometry::length(sum);
      if (length > 0.0 && std::isfinite(length))
      {
        return sum * (1.0 / length);
      }
      ++this->Count.VerticesWithoutNormal;
      return vec3(0.0, 0.0, 1.0);
    };
    const vec3 first = unit(sums.empty() ? vec3(0.0) : sums[0]);
    normals->SetTuple3(v, first.x, first.y, first.z);
    if (sums.size() > 1)
    {
      if (pointOfCorner.empty())
      {
        pointOfCorner.resize(static_cast<size_t>(corners));
        for (Index c = 0; c < corners; ++c)
        {
          pointOfCorner[c] = this->Vertex(c);
        }
      }
      std::vector<Index> firstCornerOfGroup(sums.size(), Index(-1));
      for (Index i = 0; i < n; ++i)
      {
        const Index group = local[find(i)];
        const Index c = this->Incidence[begin + i];
        if (firstCornerOfGroup[group] < 0)
        {
          firstCornerOfGroup[group] = c;
          if (group > 0)
          {
            copies.emplace_back(c, unit(sums[group]));
          }
        }
        pointOfCorner[c] = group == 0 ? v : (copyMark | firstCornerOfGroup[group]);
      }
    }
  }
  std::vector<Index>().swap(this->Incidence);
  std::vector<Index>().swap(this->IncidenceOffsets);

  // Copies are numbered in the order of their first corners (the order faces list them).
  std::vector<Index> copiedFrom;
  if (!copies.empty())
  {
    std::sort(copies.begin(), copies.end(),
              [](const std::pair<Index, vec3>& a, const std::pair<Index, vec3>& b) { return a.first < b.first; });
    Index next = this->PointCount;
    size_t nextCopy = 0;
    for (Index c = 0; c < corners; ++c)
    {
      Index& point = pointOfCorner[c];
      if (point & copyMark)
      {
        const Index firstCorner = point & ~copyMark;
        if (firstCorner == c)
        {
          point = next++;
          copiedFrom.push_back(this->Vertex(c));
          const vec3& n = copies[nextCopy++].second;
          normals->InsertNextTuple3(n.x, n.y, n.z);
        }
        else
        {
          point = pointOfCorner[firstCorner]; // numbered already: firstCorner < c
        }
      }
    }
    this->Count.SplitVertices = next - this->PointCount;
  }

  // The faces: shared with the input when nothing changed, else re-indexed and re-oriented (a
  // flipped face keeps its first vertex, as VTK reverses); a skipped face keeps its vertices.
  vtkSmartPointer<vtkCellArray> outPolys = polys;
  if (!pointOfCorner.empty() || anyFlip)
  {
    vtkNew<OffsetArray> outIds;
    outIds->SetNumberOfValues(idCount);
    Index* out = outIds->GetPointer(0);
    for (Index f = 0; f < this->Faces; ++f)
    {
      for (Index k = offsets[f]; k < offsets[f + 1]; ++k)
      {
        const Index corner = repeats ? this->CornerOfId[k] : k;
        out[k] = this->Valid[f] && !pointOfCorner.empty() ? pointOfCorner[corner] : ids[k];
      }
      if (this->Flip[f])
      {
        std::reverse(out + offsets[f] + 1, out + offsets[f + 1]);
      }
    }
    outPolys = vtkSmartPointer<vtkCellArray>::New();
    outPolys->SetData(offsetArray, outIds);
  }

  // Cell normals: a valid face's own, a skipped face's the mean of its points' normals.
  vtkNew<vtkFloatArray> cellNormals;
  if (this->Set.CellNormals)
  {
    cellNormals->SetName("Normals");
    cellNormals->SetNumberOfComponents(3);
    cellNormals->SetNumberOfTuples(this->Faces);
    for (Index f = 0; f < this->Faces; ++f)
    {
      vec3 n(0.0);
      if (this->Valid[f])
      {
        n = this->FaceNormal(f);
      }
      else
      {
        vtkIdType size = 0;
        const vtkIdType* points = nullptr;
        outPolys->GetCellAtId(f, size, points);
        for (vtkIdType k = 0; k < size; ++k)
        {
          double m[3];
          normals->GetTuple(points[k], m);
          n += vec3(m[0], m[1], m[2]);
        }
      }
      const double length = vtkShadeKitGeometry::length(n);
      n = length > 0.0 && std::isfinite(length) ? n * (1.0 / length) : vec3(0.0, 0.0, 1.0);
      cellNormals->SetTuple3(f, n.x, n.y, n.z);
    }
  }

  // Points and point data: the input's, plus the copies of split vertices.
  vtkPointData* inPD = this->Input->GetPointData();
  vtkPointData* outPD = output->GetPointData();
  outPD->CopyNormalsOff();
  if (copiedFrom.empty())
  {
    output->SetPoints(this->Input->GetPoints());
    outPD->PassData(inPD);
  }
  else
  {
    const vtkIdType total = this->PointCount + static_cast<vtkIdType>(copiedFrom.size());
    vtkNew<vtkPoints> outPoints;
    outPoints->SetDataType(this->Input->GetPoints()->GetDataType());
    outPoints->SetNumberOfPoints(total);
    outPD->CopyAllocate(inPD, total);
    for (Index i = 0; i < this->PointCount; ++i)
    {
      outPoints->SetPoint(i, this->Input->GetPoint(i));
      outPD->CopyData(inPD, i, i);
    }
    for (size_t k = 0; k < copiedFrom.size(); ++k)
    {
      const vtkIdType to = this->PointCount + static_cast<vtkIdType>(k);
      outPoints->SetPoint(to, this->Input->GetPoint(copiedFrom[k]));
      outPD->CopyData(inPD, copiedFrom[k], to);
    }
    output->SetPoints(outPoints);
  }
  outPD->SetNormals(normals);
  output->SetVerts(this->Input->GetVerts());
  output->SetLines(this->Input->GetLines());
  output->SetPolys(outPolys);
  output->SetStrips(this->Input->GetStrips());
  vtkCellData* outCD = output->GetCellData();
  outCD->CopyNormalsOff();
  outCD->PassData(this->Input->GetCellData());
  if (this->Set.CellNormals && this->Input->GetNumberOfCells() == this->Faces)
  {
    outCD->SetNormals(cellNormals);
  }
}
} // namespace

//------------------------------------------------------------------------------
vtkShadeKitPolyDataNormals::vtkShadeKitPolyDataNormals() = default;

//------------------------------------------------------------------------------
int vtkShadeKitPolyDataNormals::RequestData(vtkInformation*, vtkInformationVector** inputVector,
                                            vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0]);
  vtkPolyData* output = vtkPolyData::GetData(outputVector);
  this->DegenerateFaces = this->NonFiniteFaces = this->NonFinitePoints = this->RepeatedVertices = 0;
  this->NonManifoldEdges = this->FlippedFaces = this->VerticesWithoutNormal = this->SplitVertices = 0;
  if (!input->GetPoints() || input->GetNumberOfPolys() == 0)
  {
    output->ShallowCopy(input);
    return 1;
  }
  const Settings settings{ static_cast<vtkShadeKitNormals::FaceMethod>(this->FaceMethod),
                           static_cast<vtkShadeKitNormals::Weighting>(this->Weighting), this->FeatureAngle,
                           this->Consistency, this->ComputeCellNormals };
  Counts counts;
  // 32-bit cells with more than 2^30 corners would collide with the copy mark: run them wide.
  vtkSmartPointer<vtkPolyData> wide;
  if (!input->GetPolys()->IsStorage64Bit() && input->GetPolys()->GetNumberOfConnectivityIds() >= (1 << 30))
  {
    wide = vtkSmartPointer<vtkPolyData>::New();
    wide->ShallowCopy(input);
    vtkNew<vtkCellArray> polys;
    polys->DeepCopy(input->GetPolys());
    polys->ConvertTo64BitStorage();
    wide->SetPolys(polys);
    input = wide;
  }
  if (input->GetPolys()->IsStorage64Bit())
  {
    LeanNormals<vtkTypeInt64>(input, settings, counts).Run(output);
  }
  else
  {
    LeanNormals<vtkTypeInt32>(input, settings, counts).Run(output);
  }
  this->DegenerateFaces = counts.DegenerateFaces;
  this->NonFiniteFaces = counts.NonFiniteFaces;
  this->NonFinitePoints = counts.NonFinitePoints;
  this->RepeatedVertices = counts.RepeatedVertices;
  this->NonManifoldEdges = counts.NonManifoldEdges;
  this->FlippedFaces = counts.FlippedFaces;
  this->VerticesWithoutNormal = counts.VerticesWithoutNormal;
  this->SplitVertices = counts.SplitVertices;
  output->GetFieldData()->PassData(input->GetFieldData());
  vtkFieldData* field = output->GetFieldData();
  AddCount(field, "DegenerateFaces", this->DegenerateFaces);
  AddCount(field, "NonFiniteFaces", this->NonFiniteFaces);
  AddCount(field, "NonFinitePoints", this->NonFinitePoints);
  AddCount(field, "RepeatedVertices", this->RepeatedVertices);
  AddCount(field, "NonManifoldEdges", this->NonManifoldEdges);
  AddCount(field, "FlippedFaces", this->FlippedFaces);
  AddCount(field, "VerticesWithoutNormal", this->VerticesWithoutNormal);
  AddCount(field, "SplitVertices", this->SplitVertices);
  return 1;
}

//------------------------------------------------------------------------------
void vtkShadeKitPolyDataNormals::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FaceMethod: " << this->FaceMethod << "\n"
     << indent << "Weighting: " << this->Weighting << "\n"
     << indent << "FeatureAngle: " << this->FeatureAngle << "\n"
     << indent << "Consistency: " << this->Consistency << "\n"
     << indent << "DegenerateFaces: " << this->DegenerateFaces << ", NonFiniteFaces: " << this->NonFiniteFaces
     << ", RepeatedVertices: " << this->RepeatedVertices << ", NonManifoldEdges: " << this->NonManifoldEdges << "\n";
}
