/**
 * @file vtkShadeKitNormalsCore.h
 * @brief vtkShadeKitPolyDataNormals' algorithm without VTK types: points and cells in, normals,
 * flips, split vertices and degeneracy counts out.
 *
 * The mesh is given as views: points as x y z (float or double, so that a float mesh is never
 * copied), and faces as offsets and connectivity ids (32- or 64-bit, the storage of VTK's cell
 * arrays, so that every working array is as narrow as the mesh's own ids). ComputeNormals() runs
 * the phases in order; each is a named function in vtkShadeKitNormalsCore.cxx:
 *
 *   1. FinitePoints        a NaN or infinite coordinate marks a point
 *   2. BuildCorners        a face's distinct vertices (a repeated one is dropped and counted)
 *   3. ClassifyFaces       valid faces; the others are non-finite or degenerate (zero area,
 *                          decided exactly)
 *   4. BuildIncidence      the corners of valid faces at each vertex, in corner order
 *   5. LinkEdges           across each edge, the other face (manifold edges); non-manifold edges
 *   6. OrientFaces         consistent orientation, a closed component outwards
 *   7. AccumulateNormals   per vertex: corners grouped by the feature angle, weighted sums
 *   8. NumberCopies        split vertices numbered in face order
 *   9. BuildConnectivity   the faces re-indexed and re-oriented
 *  10. FaceNormals         cell normals (a skipped face: the mean of its points' normals)
 *
 * Results are bit-for-bit those of the filter before the split: every sum runs in the same order.
 */
#ifndef vtkShadeKitNormalsCore_h
#define vtkShadeKitNormalsCore_h

#include "ShadeKitGeometryModule.h" // for the export macro
#include "vtkShadeKitNormalFormulas.h"

#include <cstddef>
#include <cstdint>
#include <vector>

namespace vtkShadeKitNormalsCore
{
using vec3 = vtkShadeKitGeometry::vec3;

/** How one run is asked to run (vtkShadeKitPolyDataNormals' settings). */
struct Settings
{
  vtkShadeKitNormals::FaceMethod Method = vtkShadeKitNormals::FaceMethod::Newell;
  vtkShadeKitNormals::Weighting Weights = vtkShadeKitNormals::Weighting::Angle;
  double FeatureAngle = -1.0; // degrees; negative: no splitting
  bool Consistency = true;    // orient faces consistently, a closed mesh outwards
  bool CellNormals = true;    // also output a normal per face
};

/** What one run found and skipped (the filter's getters and field-data arrays). */
struct Counts
{
  std::int64_t DegenerateFaces = 0; // zero area: no normal of their own
  std::int64_t NonFiniteFaces = 0;  // touching a NaN or infinite point
  std::int64_t NonFinitePoints = 0;
  std::int64_t RepeatedVertices = 0;      // dropped from their face
  std::int64_t NonManifoldEdges = 0;      // shared by more than two faces
  std::int64_t FlippedFaces = 0;          // re-oriented
  std::int64_t VerticesWithoutNormal = 0; // no valid face: (0, 0, 1)
  std::int64_t SplitVertices = 0;         // copies added at feature edges
};

/** A polygon mesh, viewed (nothing is copied): face f is Ids[Offsets[f] .. Offsets[f + 1]). */
template <typename Index, typename Real>
struct Mesh
{
  const Real* Points = nullptr; // PointCount x y z
  Index PointCount = 0;
  const Index* Offsets = nullptr; // FaceCount + 1
  const Index* Ids = nullptr;
  Index FaceCount = 0;
};

/** The result. Output point i < PointCount is input point i; point PointCount + k copies input
 * point CopiedFrom[k] (a vertex split at a feature edge). */
template <typename Index>
struct Result
{
  Counts Count;
  std::vector<float> PointNormals; // 3 per input point, unit length (unless the caller's array took them)
  std::vector<float> CopyNormals;  // 3 per copy, unit length
  std::vector<float> CellNormals;  // 3 per face (Settings::CellNormals; unless the caller's array took them)
  std::vector<Index> CopiedFrom;
  std::vector<char> Flipped; // per face: 1 where re-oriented (empty without Consistency)
  // The faces' ids, with the input's offsets (a flipped face keeps its first vertex, as VTK
  // reverses; a skipped face keeps its vertices). Empty where nothing was split or flipped: the
  // input's faces are the output's.
  std::vector<Index> Ids;
};

/**
 * Every phase, in order. Index: int, long or long long (32 or 64 bits); Real: float or double. A
 * 32-bit mesh must have fewer than 2^30 connectivity ids (the split marks use the top bits).
 * pointNormals (3 floats per input point) and cellNormals (3 per face), where given, receive the
 * normals in place of the result's vectors: a caller's output array is then written once.
 */
template <typename Index, typename Real>
SHADEKITGEOMETRY_EXPORT Result<Index> ComputeNormals(const Mesh<Index, Real>& mesh, const Settings& settings,
                                                     float* pointNormals = nullptr, float* cellNormals = nullptr);

/**
 * Exactly: are the points p[0..n-1] on one line (or all one point)? A cheap floating-point test
 * with a rigorous error bound answers for clearly non-collinear points; CGAL's exact predicate
 * decides the rest, so the answer is always the exact one.
 */
SHADEKITGEOMETRY_EXPORT bool Collinear(const vec3* p, std::size_t n);
} // namespace vtkShadeKitNormalsCore

#endif
