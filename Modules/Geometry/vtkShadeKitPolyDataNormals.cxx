#include "vtkShadeKitPolyDataNormals.h"

#include "vtkShadeKitNormalFormulas.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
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

// Union-find over the corners of faces, for grouping the corners of a vertex into smooth fans.
struct Groups
{
  std::vector<vtkIdType> Parent;
  explicit Groups(size_t n)
    : Parent(n)
  {
    std::iota(this->Parent.begin(), this->Parent.end(), 0);
  }
  vtkIdType Find(vtkIdType i)
  {
    while (this->Parent[i] != i)
    {
      this->Parent[i] = this->Parent[this->Parent[i]];
      i = this->Parent[i];
    }
    return i;
  }
  void Join(vtkIdType a, vtkIdType b) { this->Parent[this->Find(a)] = this->Find(b); }
};

void AddCount(vtkFieldData* field, const char* name, vtkIdType value)
{
  vtkNew<vtkIdTypeArray> a;
  a->SetName(name);
  a->InsertNextValue(value);
  field->AddArray(a);
}
} // namespace

//------------------------------------------------------------------------------
vtkShadeKitPolyDataNormals::vtkShadeKitPolyDataNormals() = default;

//------------------------------------------------------------------------------
int vtkShadeKitPolyDataNormals::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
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
  const vtkIdType numberOfPoints = input->GetNumberOfPoints();
  std::vector<vec3> points(numberOfPoints);
  std::vector<char> finite(numberOfPoints);
  for (vtkIdType i = 0; i < numberOfPoints; ++i)
  {
    double p[3];
    input->GetPoint(i, p);
    points[i] = vec3(p[0], p[1], p[2]);
    finite[i] = Finite(points[i]);
    this->NonFinitePoints += finite[i] ? 0 : 1;
  }

  // Each face's vertices as given (Offsets/Ids), and the distinct ones its normal is made of
  // (Corner*: one corner per distinct vertex, in order).
  vtkCellArray* polys = input->GetPolys();
  const vtkIdType numberOfFaces = polys->GetNumberOfCells();
  std::vector<vtkIdType> offsets{ 0 }, ids, cornerOffsets{ 0 }, cornerVertex;
  std::vector<vtkIdType> cornerOfId; // for each given vertex of a face, its corner (-1: none)
  const vtkIdType connectivity = polys->GetNumberOfConnectivityIds();
  offsets.reserve(numberOfFaces + 1);
  cornerOffsets.reserve(numberOfFaces + 1);
  ids.reserve(connectivity);
  cornerOfId.reserve(connectivity);
  cornerVertex.reserve(connectivity);
  std::vector<vec3> faceNormal(numberOfFaces, vec3(0.0));
  std::vector<char> valid(numberOfFaces, 0);
  const auto method = static_cast<vtkShadeKitNormals::FaceMethod>(this->FaceMethod);
  {
    const vtkIdType* cell = nullptr;
    vtkIdType size = 0;
    std::vector<vec3> p;
    polys->InitTraversal();
    for (vtkIdType f = 0; polys->GetNextCell(size, cell); ++f)
    {
      const vtkIdType firstCorner = static_cast<vtkIdType>(cornerVertex.size());
      bool allFinite = true;
      for (vtkIdType k = 0; k < size; ++k)
      {
        ids.push_back(cell[k]);
        allFinite = allFinite && finite[cell[k]];
        // A vertex already in this face (a b a c, or a a b c) is ignored.
        vtkIdType corner = -1;
        for (vtkIdType c = firstCorner; c < static_cast<vtkIdType>(cornerVertex.size()); ++c)
        {
          corner = cornerVertex[c] == cell[k] ? c : corner;
        }
        if (corner < 0)
        {
          corner = static_cast<vtkIdType>(cornerVertex.size());
          cornerVertex.push_back(cell[k]);
        }
        else
        {
          ++this->RepeatedVertices;
        }
        cornerOfId.push_back(corner);
      }
      offsets.push_back(static_cast<vtkIdType>(ids.size()));
      cornerOffsets.push_back(static_cast<vtkIdType>(cornerVertex.size()));
      const size_t corners = cornerVertex.size() - firstCorner;
      if (!allFinite)
      {
        ++this->NonFiniteFaces;
        continue;
      }
      p.clear();
      for (size_t c = 0; c < corners; ++c)
      {
        p.push_back(points[cornerVertex[firstCorner + c]]);
      }
      const vec3 n = corners >= 3 ? vtkShadeKitNormals::PolygonNormal(p.data(), corners, method) : vec3(0.0);
      const double length = vtkShadeKitGLSL::length(n);
      if (corners < 3 || Collinear(p) || !(length > 0.0) || !std::isfinite(length))
      {
        ++this->DegenerateFaces;
        continue;
      }
      faceNormal[f] = n;
      valid[f] = 1;
    }
  }

  // Edges of valid faces, bucketed by their lower vertex (then sorted within each small
  // bucket), to find the faces that share each edge.
  struct HalfEdge
  {
    vtkIdType High, Face;
    bool Forward; // the face runs it from the lower vertex to the higher
    bool operator<(const HalfEdge& o) const { return this->High < o.High || (this->High == o.High && this->Face < o.Face); }
  };
  std::vector<vtkIdType> bucket(numberOfPoints + 1, 0);
  const auto forEachEdge = [&](auto&& visit) {
    for (vtkIdType f = 0; f < numberOfFaces; ++f)
    {
      if (!valid[f])
      {
        continue;
      }
      const vtkIdType begin = cornerOffsets[f], n = cornerOffsets[f + 1] - begin;
      for (vtkIdType c = 0; c < n; ++c)
      {
        visit(f, cornerVertex[begin + c], cornerVertex[begin + (c + 1) % n]);
      }
    }
  };
  forEachEdge([&](vtkIdType, vtkIdType a, vtkIdType b) { ++bucket[std::min(a, b) + 1]; });
  std::partial_sum(bucket.begin(), bucket.end(), bucket.begin());
  std::vector<HalfEdge> halfEdges(bucket.back());
  {
    std::vector<vtkIdType> cursor(bucket.begin(), bucket.end() - 1);
    forEachEdge([&](vtkIdType f, vtkIdType a, vtkIdType b) {
      halfEdges[cursor[std::min(a, b)]++] = { std::max(a, b), f, a < b };
    });
  }
  // The manifold edges: exactly two faces.
  struct Shared
  {
    vtkIdType A, B, F, G;
    bool SameDirection;
  };
  std::vector<Shared> shared;
  shared.reserve(halfEdges.size() / 2);
  std::vector<char> closedFace(numberOfFaces, 1); // every edge of the face has two faces
  for (vtkIdType low = 0; low < numberOfPoints; ++low)
  {
    const auto begin = halfEdges.begin() + bucket[low], last = halfEdges.begin() + bucket[low + 1];
    std::sort(begin, last);
    for (auto i = begin; i != last;)
    {
      auto j = i;
      while (j != last && j->High == i->High)
      {
        ++j;
      }
      if (j - i == 2)
      {
        shared.push_back({ low, i->High, i->Face, (i + 1)->Face, i->Forward == (i + 1)->Forward });
      }
      else
      {
        this->NonManifoldEdges += j - i > 2 ? 1 : 0;
        for (auto k = i; k != j; ++k)
        {
          closedFace[k->Face] = 0;
        }
      }
      i = j;
    }
  }

  // Consistent orientation: across each manifold edge the two faces must run it in opposite
  // directions. Breadth-first from each unvisited face; then a closed component whose signed
  // volume is negative is turned outwards.
  std::vector<char> flip(numberOfFaces, 0);
  if (this->Consistency)
  {
    // Each face's neighbours across manifold edges, in one array (first[f] .. first[f + 1]).
    std::vector<vtkIdType> first(numberOfFaces + 1, 0);
    for (const Shared& e : shared)
    {
      ++first[e.F + 1];
      ++first[e.G + 1];
    }
    std::partial_sum(first.begin(), first.end(), first.begin());
    std::vector<std::pair<vtkIdType, bool>> across(first.back());
    {
      std::vector<vtkIdType> cursor(first.begin(), first.end() - 1);
      for (const Shared& e : shared)
      {
        across[cursor[e.F]++] = { e.G, e.SameDirection };
        across[cursor[e.G]++] = { e.F, e.SameDirection };
      }
    }
    std::vector<char> visited(numberOfFaces, 0);
    std::vector<vtkIdType> component;
    for (vtkIdType start = 0; start < numberOfFaces; ++start)
    {
      if (!valid[start] || visited[start])
      {
        continue;
      }
      component.assign(1, start);
      visited[start] = 1;
      bool closed = true;
      for (size_t k = 0; k < component.size(); ++k)
      {
        const vtkIdType f = component[k];
        closed = closed && closedFace[f];
        for (vtkIdType a = first[f]; a < first[f + 1]; ++a)
        {
          const auto [g, sameDirection] = across[a];
          if (!visited[g])
          {
            visited[g] = 1;
            flip[g] = static_cast<char>(flip[f] ^ (sameDirection ? 1 : 0));
            component.push_back(g);
          }
        }
      }
      if (closed)
      {
        double volume = 0; // six times the signed volume
        for (vtkIdType f : component)
        {
          const vec3& p0 = points[cornerVertex[cornerOffsets[f]]];
          volume += (flip[f] ? -1.0 : 1.0) * vtkShadeKitGLSL::dot(p0, faceNormal[f]);
        }
        if (volume < 0)
        {
          for (vtkIdType f : component)
          {
            flip[f] = static_cast<char>(!flip[f]);
          }
        }
      }
    }
    for (vtkIdType f = 0; f < numberOfFaces; ++f)
    {
      if (flip[f])
      {
        faceNormal[f] = -faceNormal[f];
        ++this->FlippedFaces;
      }
    }
  }

  // The corners of each vertex fall into groups that share a normal: all of them, or, with a
  // feature angle, those joined through edges where the faces turn by at most that angle.
  const vtkIdType numberOfCorners = static_cast<vtkIdType>(cornerVertex.size());
  Groups groups(numberOfCorners);
  const auto cornerOf = [&](vtkIdType f, vtkIdType vertex) {
    for (vtkIdType c = cornerOffsets[f]; c < cornerOffsets[f + 1]; ++c)
    {
      if (cornerVertex[c] == vertex)
      {
        return c;
      }
    }
    return vtkIdType(-1);
  };
  if (this->FeatureAngle < 0)
  {
    std::vector<vtkIdType> firstCorner(numberOfPoints, -1);
    for (vtkIdType f = 0; f < numberOfFaces; ++f)
    {
      for (vtkIdType c = cornerOffsets[f]; valid[f] && c < cornerOffsets[f + 1]; ++c)
      {
        vtkIdType& first = firstCorner[cornerVertex[c]];
        first < 0 ? (void)(first = c) : groups.Join(c, first);
      }
    }
  }
  else
  {
    for (const Shared& s : shared)
    {
      const vec3 u = normalize(faceNormal[s.F]), v = normalize(faceNormal[s.G]);
      if (vtkShadeKitNormals::AngleBetween(u, v) <= this->FeatureAngle)
      {
        groups.Join(cornerOf(s.F, s.A), cornerOf(s.G, s.A));
        groups.Join(cornerOf(s.F, s.B), cornerOf(s.G, s.B));
      }
    }
  }

  // Each group becomes an output point: the vertex's first group keeps its id, others are copies.
  std::vector<vtkIdType> pointOfGroup(numberOfCorners, -1), copiedFrom;
  std::vector<char> vertexUsed(numberOfPoints, 0);
  vtkIdType nextPoint = numberOfPoints;
  for (vtkIdType f = 0; f < numberOfFaces; ++f)
  {
    for (vtkIdType c = cornerOffsets[f]; valid[f] && c < cornerOffsets[f + 1]; ++c)
    {
      const vtkIdType root = groups.Find(c);
      if (pointOfGroup[root] < 0)
      {
        const vtkIdType vertex = cornerVertex[c];
        if (!vertexUsed[vertex])
        {
          vertexUsed[vertex] = 1;
          pointOfGroup[root] = vertex;
        }
        else
        {
          pointOfGroup[root] = nextPoint++;
          copiedFrom.push_back(vertex);
        }
      }
    }
  }
  this->SplitVertices = nextPoint - numberOfPoints;

  // Vertex normals: the weighted sum of the unit normals of each group's faces.
  const auto weighting = static_cast<vtkShadeKitNormals::Weighting>(this->Weighting);
  std::vector<vec3> pointNormal(nextPoint, vec3(0.0));
  for (vtkIdType f = 0; f < numberOfFaces; ++f)
  {
    if (!valid[f])
    {
      continue;
    }
    const vec3 unit = normalize(faceNormal[f]);
    const vtkIdType begin = cornerOffsets[f], n = cornerOffsets[f + 1] - begin;
    for (vtkIdType c = 0; c < n; ++c)
    {
      const double angle = weighting == vtkShadeKitNormals::Weighting::Angle
        ? vtkShadeKitNormals::CornerAngle(points[cornerVertex[begin + (c + n - 1) % n]],
            points[cornerVertex[begin + c]], points[cornerVertex[begin + (c + 1) % n]])
        : 0.0;
      pointNormal[pointOfGroup[groups.Find(begin + c)]] +=
        unit * vtkShadeKitNormals::FaceWeight(weighting, faceNormal[f], angle);
    }
  }
  vtkNew<vtkFloatArray> normals;
  normals->SetName("Normals");
  normals->SetNumberOfComponents(3);
  normals->SetNumberOfTuples(nextPoint);
  for (vtkIdType i = 0; i < nextPoint; ++i)
  {
    const double length = vtkShadeKitGLSL::length(pointNormal[i]);
    if (length > 0.0 && std::isfinite(length))
    {
      pointNormal[i] = pointNormal[i] * (1.0 / length);
    }
    else
    {
      pointNormal[i] = vec3(0.0, 0.0, 1.0);
      ++this->VerticesWithoutNormal;
    }
    normals->SetTuple3(i, pointNormal[i].x, pointNormal[i].y, pointNormal[i].z);
  }

  // The faces, re-oriented and re-indexed; a skipped face keeps its vertices' first points.
  vtkNew<vtkCellArray> outPolys;
  outPolys->AllocateExact(numberOfFaces, static_cast<vtkIdType>(ids.size()));
  vtkNew<vtkFloatArray> cellNormals;
  cellNormals->SetName("Normals");
  cellNormals->SetNumberOfComponents(3);
  cellNormals->SetNumberOfTuples(numberOfFaces);
  std::vector<vtkIdType> cell;
  for (vtkIdType f = 0; f < numberOfFaces; ++f)
  {
    cell.clear();
    vec3 mean(0.0);
    for (vtkIdType k = offsets[f]; k < offsets[f + 1]; ++k)
    {
      const vtkIdType point = valid[f] ? pointOfGroup[groups.Find(cornerOfId[k])] : ids[k];
      cell.push_back(point);
      mean += pointNormal[point];
    }
    if (flip[f])
    {
      std::reverse(cell.begin() + 1, cell.end()); // keeps the first vertex, as VTK reverses
    }
    outPolys->InsertNextCell(static_cast<vtkIdType>(cell.size()), cell.data());
    vec3 n = valid[f] ? faceNormal[f] : mean;
    const double length = vtkShadeKitGLSL::length(n);
    n = length > 0.0 && std::isfinite(length) ? n * (1.0 / length) : vec3(0.0, 0.0, 1.0);
    cellNormals->SetTuple3(f, n.x, n.y, n.z);
  }

  // Points and point data, with the copies of split vertices.
  vtkNew<vtkPoints> outPoints;
  outPoints->SetDataType(input->GetPoints()->GetDataType());
  outPoints->SetNumberOfPoints(nextPoint);
  vtkPointData* inPD = input->GetPointData();
  vtkPointData* outPD = output->GetPointData();
  outPD->CopyNormalsOff();
  outPD->CopyAllocate(inPD, nextPoint);
  for (vtkIdType i = 0; i < numberOfPoints; ++i)
  {
    outPoints->SetPoint(i, input->GetPoint(i));
    outPD->CopyData(inPD, i, i);
  }
  for (vtkIdType k = 0; k < static_cast<vtkIdType>(copiedFrom.size()); ++k)
  {
    outPoints->SetPoint(numberOfPoints + k, input->GetPoint(copiedFrom[k]));
    outPD->CopyData(inPD, copiedFrom[k], numberOfPoints + k);
  }
  output->SetPoints(outPoints);
  outPD->SetNormals(normals);
  output->SetVerts(input->GetVerts());
  output->SetLines(input->GetLines());
  output->SetPolys(outPolys);
  output->SetStrips(input->GetStrips());
  vtkCellData* outCD = output->GetCellData();
  outCD->CopyNormalsOff();
  outCD->PassData(input->GetCellData());
  if (this->ComputeCellNormals && input->GetNumberOfCells() == numberOfFaces)
  {
    outCD->SetNormals(cellNormals);
  }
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
     << ", RepeatedVertices: " << this->RepeatedVertices << ", NonManifoldEdges: " << this->NonManifoldEdges
     << "\n";
}
