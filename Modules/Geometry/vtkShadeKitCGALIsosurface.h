/**
 * @file vtkShadeKitCGALIsosurface.h
 * @brief The surface of a voxel grid meshed by CGAL's Mesh_3 (private to ShadeKit::Geometry).
 *
 * Plain C++ types in, plain arrays out, so that Mesh_3's heavy templates stay in one
 * translation unit (vtkShadeKitCGALIsosurface.cxx) and vtkShadeKitImageIsosurface compiles
 * fast. The grid's nodes sit at index * spacing (no origin, no direction: the caller places the
 * result). A grey field is meshed as the boundary of {f > iso}, with CGAL's trilinear
 * interpolation of the nodes; a label map as the boundary of each label's region, between the
 * label and anything else. Facets are Delaunay facets restricted to that boundary, refined
 * until each meets the angle, size and distance bounds, then oriented out of the region.
 */
#ifndef vtkShadeKitCGALIsosurface_h
#define vtkShadeKitCGALIsosurface_h

#include <cstdint>
#include <string>
#include <vector>

namespace vtkShadeKitCGALIsosurface
{
struct Criteria
{
  double FacetAngle = 30.0;   // lower bound on the facets' smallest angle, degrees
  double FacetSize = 1.0;     // upper bound on the facets' circumradius
  double FacetDistance = 0.1; // upper bound on the distance of a facet's circumcentre to the surface
  // Precision of the surface crossings, relative to the grid's bounding box; CGAL's default
  // (1e-3) would stop the convergence on fine grids.
  double RelativeErrorBound = 1e-6;
};

struct Surface
{
  int Label = 0;                       // the region's label (1 for a grey field)
  std::vector<double> Points;          // x, y, z per vertex
  std::vector<std::int64_t> Triangles; // three vertex ids per facet, oriented out of the region
};

/**
 * The boundary of {values > iso}; `values` has dims[0] * dims[1] * dims[2] nodes, x fastest.
 * Outside the grid the field is taken below the iso value, so the surface is closed. False (and
 * `why`) where CGAL fails.
 */
bool MeshGray(const float* values, const int dims[3], const double spacing[3], double iso, const Criteria& criteria,
              Surface& surface, std::string& why);

/**
 * Each wanted label's boundary (label 0 is the background); a label with no facet gives an
 * empty surface, in the order of `wanted`.
 */
bool MeshLabels(const std::int32_t* labels, const int dims[3], const double spacing[3], const std::vector<int>& wanted,
                const Criteria& criteria, std::vector<Surface>& surfaces, std::string& why);
}

#endif
