#include "vtkShadeKitCGALIsosurface.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Image_3.h>
#include <CGAL/Labeled_mesh_domain_3.h>
#include <CGAL/Mesh_complex_3_in_triangulation_3.h>
#include <CGAL/Mesh_criteria_3.h>
#include <CGAL/Mesh_triangulation_3.h>
#include <CGAL/make_mesh_3.h>

#include <cstring>
#include <exception>
#include <map>

namespace
{
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Domain = CGAL::Labeled_mesh_domain_3<Kernel>;
using Triangulation = CGAL::Mesh_triangulation_3<Domain, CGAL::Default, CGAL::Sequential_tag>::type;
using Complex = CGAL::Mesh_complex_3_in_triangulation_3<Triangulation>;
using MeshCriteria = CGAL::Mesh_criteria_3<Triangulation>;
namespace params = CGAL::parameters;

// A CGAL image owning a copy of the nodes; tx, ty, tz stay 0 (nodes at index * spacing).
template <typename T>
CGAL::Image_3 MakeImage(const T* values, const int dims[3], const double spacing[3], WORD_KIND kind, SIGN sign)
{
  _image* image =
    ::_createImage(dims[0], dims[1], dims[2], 1, spacing[0], spacing[1], spacing[2], sizeof(T), kind, sign);
  const std::size_t count = static_cast<std::size_t>(dims[0]) * dims[1] * dims[2];
  std::memcpy(image->data, values, count * sizeof(T));
  return CGAL::Image_3(image);
}

Complex Refine(const Domain& domain, const vtkShadeKitCGALIsosurface::Criteria& c)
{
  // Only the surface matters: no cell size, and no perturbation or exudation of the tetrahedra.
  const MeshCriteria criteria(params::facet_angle = c.FacetAngle, params::facet_size = c.FacetSize,
                              params::facet_distance = c.FacetDistance, params::cell_radius_edge_ratio = 3.0);
  return CGAL::make_mesh_3<Complex>(domain, criteria, params::no_perturb(), params::no_exude());
}

// The facets of the complex between `label`'s cells and any other, each oriented out of the
// label's cell; vertices shared between the facets.
void Collect(const Complex& complex, int label, vtkShadeKitCGALIsosurface::Surface& surface)
{
  const Triangulation& tr = complex.triangulation();
  std::map<Triangulation::Vertex_handle, std::int64_t> ids;
  surface = vtkShadeKitCGALIsosurface::Surface();
  surface.Label = label;
  for (auto f = complex.facets_in_complex_begin(); f != complex.facets_in_complex_end(); ++f)
  {
    auto cell = f->first;
    int index = f->second;
    const auto mirror = tr.mirror_facet(*f);
    const int inside = complex.is_in_complex(cell) ? static_cast<int>(complex.subdomain_index(cell)) : 0;
    const int other = complex.is_in_complex(mirror.first) ? static_cast<int>(complex.subdomain_index(mirror.first)) : 0;
    if ((inside == label) == (other == label))
    {
      continue;
    }
    if (inside != label)
    {
      cell = mirror.first;
      index = mirror.second;
    }
    // vertex_triple_index orders the facet so that its normal points into `cell`: reversed, it
    // points out of the label's region.
    std::int64_t tri[3];
    for (int j = 0; j < 3; ++j)
    {
      const auto v = cell->vertex(Triangulation::vertex_triple_index(index, 2 - j));
      const auto found = ids.find(v);
      if (found != ids.end())
      {
        tri[j] = found->second;
        continue;
      }
      const auto& p = tr.geom_traits().construct_point_3_object()(v->point());
      tri[j] = static_cast<std::int64_t>(ids.size());
      ids.emplace(v, tri[j]);
      surface.Points.insert(surface.Points.end(), { p.x(), p.y(), p.z() });
    }
    surface.Triangles.insert(surface.Triangles.end(), tri, tri + 3);
  }
}
} // namespace

namespace vtkShadeKitCGALIsosurface
{
bool MeshGray(const float* values, const int dims[3], const double spacing[3], double iso, const Criteria& criteria,
              Surface& surface, std::string& why)
{
  try
  {
    const CGAL::Image_3 image = MakeImage(values, dims, spacing, WK_FLOAT, SGN_UNKNOWN);
    CGAL::Random random(0); // the same mesh on every run
    const Domain domain = Domain::create_gray_image_mesh_domain(
      image, params::iso_value = iso, params::value_outside = iso - 1.0,
      params::relative_error_bound = criteria.RelativeErrorBound, params::p_rng = &random);
    const Complex complex = Refine(domain, criteria);
    Collect(complex, 1, surface);
    return true;
  }
  catch (const std::exception& e)
  {
    why = std::string("CGAL's mesher failed: ") + e.what();
    return false;
  }
}

bool MeshLabels(const std::int32_t* labels, const int dims[3], const double spacing[3], const std::vector<int>& wanted,
                const Criteria& criteria, std::vector<Surface>& surfaces, std::string& why)
{
  try
  {
    const CGAL::Image_3 image = MakeImage(labels, dims, spacing, WK_FIXED, SGN_SIGNED);
    CGAL::Random random(0);
    const Domain domain = Domain::create_labeled_image_mesh_domain(
      image, params::relative_error_bound = criteria.RelativeErrorBound, params::p_rng = &random);
    const Complex complex = Refine(domain, criteria);
    surfaces.assign(wanted.size(), Surface());
    for (std::size_t i = 0; i < wanted.size(); ++i)
    {
      Collect(complex, wanted[i], surfaces[i]);
    }
    return true;
  }
  catch (const std::exception& e)
  {
    why = std::string("CGAL's mesher failed: ") + e.what();
    return false;
  }
}
}
