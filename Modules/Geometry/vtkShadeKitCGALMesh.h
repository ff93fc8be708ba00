/**
 * @file vtkShadeKitCGALMesh.h
 * @brief Between vtkPolyData and CGAL's Surface_mesh (private to ShadeKit::Geometry).
 *
 * A vtkPolyData's polygons become a polygon soup, repaired (duplicate points and faces,
 * degenerate faces), oriented, and made a mesh where CGAL can do so without cutting it apart;
 * where it cannot (non-manifold edges or vertices, non-orientable), the reason is returned, for
 * the callers' fallbacks.
 */
#ifndef vtkShadeKitCGALMesh_h
#define vtkShadeKitCGALMesh_h

#include "vtkSmartPointer.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <array>
#include <string>
#include <vector>

class vtkPolyData;

namespace vtkShadeKitCGAL
{
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_3;
using Mesh = CGAL::Surface_mesh<Point>;

struct Soup
{
  std::vector<Point> Points;
  std::vector<std::vector<std::size_t>> Polygons;
};

/** The polygons (and triangle strips) of `input`; false (`why`) on a NaN or infinite point. */
bool ToSoup(vtkPolyData* input, Soup& soup, std::string& why);

/** A triangle mesh from `soup`, repaired and oriented; false (`why`) where CGAL cannot. */
bool ToTriangleMesh(Soup soup, Mesh& mesh, std::string& why);

/** The mesh's faces as vtkPolyData polygons (no other data). */
vtkSmartPointer<vtkPolyData> ToPolyData(const Mesh& mesh);

/** A soup as vtkPolyData, as it is. */
vtkSmartPointer<vtkPolyData> ToPolyData(const Soup& soup);

/**
 * The fallback refinement: each triangle split in four at its edge midpoints (shared between
 * neighbours), `passes` times; any triangle soup, manifold or not, where VTK's subdivision
 * filters give up. Polygons are fanned into triangles first.
 */
vtkSmartPointer<vtkPolyData> MidpointSubdivision(const Soup& soup, int passes);
}

#endif
