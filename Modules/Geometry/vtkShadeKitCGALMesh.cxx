#include "vtkShadeKitCGALMesh.h"

#include "vtkCellArray.h"
#include "vtkNew.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"

#include <CGAL/Polygon_mesh_processing/orient_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Polygon_mesh_processing/repair_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/triangulate_faces.h>

#include <cmath>
#include <map>

namespace PMP = CGAL::Polygon_mesh_processing;

namespace vtkShadeKitCGAL
{
bool ToSoup(vtkPolyData* input, Soup& soup, std::string& why)
{
  soup = Soup();
  if (!input || !input->GetPoints() || input->GetNumberOfPolys() + input->GetNumberOfStrips() == 0)
  {
    why = "the mesh has no polygons";
    return false;
  }
  for (vtkIdType i = 0; i < input->GetNumberOfPoints(); ++i)
  {
    double p[3];
    input->GetPoint(i, p);
    if (!std::isfinite(p[0]) || !std::isfinite(p[1]) || !std::isfinite(p[2]))
    {
      why = "point " + std::to_string(i) + " has a NaN or infinite coordinate";
      return false;
    }
    soup.Points.emplace_back(p[0], p[1], p[2]);
  }
  const vtkIdType* ids = nullptr;
  vtkIdType size = 0;
  vtkCellArray* polys = input->GetPolys();
  for (polys->InitTraversal(); polys->GetNextCell(size, ids);)
  {
    soup.Polygons.emplace_back(ids, ids + size);
  }
  vtkCellArray* strips = input->GetStrips();
  for (strips->InitTraversal(); strips->GetNextCell(size, ids);)
  {
    for (vtkIdType k = 0; k + 2 < size; ++k)
    {
      // Every other triangle of a strip runs the other way.
      soup.Polygons.push_back(
        k % 2 == 0 ? std::vector<std::size_t>{ std::size_t(ids[k]), std::size_t(ids[k + 1]), std::size_t(ids[k + 2]) }
                   : std::vector<std::size_t>{ std::size_t(ids[k + 1]), std::size_t(ids[k]), std::size_t(ids[k + 2]) });
    }
  }
  return true;
}

bool ToTriangleMesh(Soup soup, Mesh& mesh, std::string& why)
{
  mesh.clear();
  PMP::repair_polygon_soup(soup.Points, soup.Polygons);
  if (soup.Polygons.empty())
  {
    why = "no polygon is left after removing the degenerate ones";
    return false;
  }
  // Orienting duplicates the points of non-manifold edges and vertices to make a mesh: that
  // would tear the surface apart there (subdivision would open cracks), so it is refused.
  const std::size_t before = soup.Points.size();
  if (!PMP::orient_polygon_soup(soup.Points, soup.Polygons))
  {
    why = "CGAL would have to cut the mesh apart at " + std::to_string(soup.Points.size() - before) +
      " points (non-manifold edges or vertices, or faces that cannot be oriented consistently)";
    return false;
  }
  if (!PMP::is_polygon_soup_a_polygon_mesh(soup.Polygons))
  {
    why = "CGAL cannot make a polygon mesh of it (non-manifold edges, or faces that cannot be oriented consistently)";
    return false;
  }
  PMP::polygon_soup_to_polygon_mesh(soup.Points, soup.Polygons, mesh);
  if (!CGAL::is_triangle_mesh(mesh) && !PMP::triangulate_faces(mesh))
  {
    why = "CGAL could not triangulate every face";
    return false;
  }
  if (!mesh.is_valid(false))
  {
    why = "the mesh CGAL made is not valid";
    return false;
  }
  return true;
}

vtkSmartPointer<vtkPolyData> ToPolyData(const Mesh& mesh)
{
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  std::vector<vtkIdType> index(mesh.number_of_vertices() + mesh.number_of_removed_vertices(), -1);
  for (auto v : mesh.vertices())
  {
    const Point& p = mesh.point(v);
    index[v.idx()] = points->InsertNextPoint(CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z()));
  }
  vtkNew<vtkCellArray> polys;
  std::vector<vtkIdType> cell;
  for (auto f : mesh.faces())
  {
    cell.clear();
    for (auto v : CGAL::vertices_around_face(mesh.halfedge(f), mesh))
    {
      cell.push_back(index[v.idx()]);
    }
    polys->InsertNextCell(static_cast<vtkIdType>(cell.size()), cell.data());
  }
  auto output = vtkSmartPointer<vtkPolyData>::New();
  output->SetPoints(points);
  output->SetPolys(polys);
  return output;
}

vtkSmartPointer<vtkPolyData> ToPolyData(const Soup& soup)
{
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  for (const Point& p : soup.Points)
  {
    points->InsertNextPoint(CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z()));
  }
  vtkNew<vtkCellArray> polys;
  std::vector<vtkIdType> cell;
  for (const auto& polygon : soup.Polygons)
  {
    cell.assign(polygon.begin(), polygon.end());
    polys->InsertNextCell(static_cast<vtkIdType>(cell.size()), cell.data());
  }
  auto output = vtkSmartPointer<vtkPolyData>::New();
  output->SetPoints(points);
  output->SetPolys(polys);
  return output;
}

vtkSmartPointer<vtkPolyData> MidpointSubdivision(const Soup& soup, int passes)
{
  std::vector<Point> points = soup.Points;
  std::vector<std::array<std::size_t, 3>> triangles;
  for (const auto& polygon : soup.Polygons)
  {
    for (std::size_t k = 1; k + 1 < polygon.size(); ++k)
    {
      triangles.push_back({ polygon[0], polygon[k], polygon[k + 1] });
    }
  }
  for (int pass = 0; pass < passes; ++pass)
  {
    std::map<std::pair<std::size_t, std::size_t>, std::size_t> midpoints;
    const auto midpoint = [&](std::size_t a, std::size_t b)
    {
      const auto key = std::minmax(a, b);
      auto it = midpoints.find(key);
      if (it == midpoints.end())
      {
        it = midpoints.emplace(key, points.size()).first;
        points.push_back(CGAL::midpoint(points[a], points[b]));
      }
      return it->second;
    };
    std::vector<std::array<std::size_t, 3>> finer;
    finer.reserve(4 * triangles.size());
    for (const auto& t : triangles)
    {
      const std::size_t ab = midpoint(t[0], t[1]), bc = midpoint(t[1], t[2]), ca = midpoint(t[2], t[0]);
      finer.push_back({ t[0], ab, ca });
      finer.push_back({ ab, t[1], bc });
      finer.push_back({ ca, bc, t[2] });
      finer.push_back({ ab, bc, ca });
    }
    triangles.swap(finer);
  }
  Soup refined;
  refined.Points = std::move(points);
  for (const auto& t : triangles)
  {
    refined.Polygons.push_back({ t[0], t[1], t[2] });
  }
  return ToPolyData(refined);
}
}
