#include "vtkShadeKitTriangleRasterizer.h"

#include "vtkCellArray.h"
#include "vtkMatrix4x4.h"
#include "vtkPolyData.h"

#include <algorithm>
#include <cmath>

std::vector<vtkShadeKitTriangleRasterizer::Hit> vtkShadeKitTriangleRasterizer::Rasterize(vtkPolyData* mesh,
                                                                                         vtkMatrix4x4* m, int width,
                                                                                         int height)
{
  const vtkIdType n = mesh->GetNumberOfPoints();
  std::vector<std::array<double, 4>> window(n); // pixel x, y, NDC depth, clip w
  for (vtkIdType i = 0; i < n; ++i)
  {
    double p[4] = { 0, 0, 0, 1 }, c[4];
    mesh->GetPoint(i, p);
    m->MultiplyPoint(p, c);
    window[i] = { (c[0] / c[3] + 1) * 0.5 * width, (c[1] / c[3] + 1) * 0.5 * height, c[2] / c[3], c[3] };
  }
  std::vector<Hit> hits(static_cast<size_t>(width) * height);
  std::vector<double> depth(static_cast<size_t>(width) * height, 2.0);
  vtkCellArray* polys = mesh->GetPolys();
  const vtkIdType* ids = nullptr;
  vtkIdType count = 0;
  vtkIdType cell = 0;
  for (polys->InitTraversal(); polys->GetNextCell(count, ids); ++cell)
  {
    const auto &a = window[ids[0]], &b = window[ids[1]], &c = window[ids[2]];
    const double area = (b[0] - a[0]) * (c[1] - a[1]) - (c[0] - a[0]) * (b[1] - a[1]);
    if (std::fabs(area) < 1e-12)
    {
      continue;
    }
    const int x0 = std::max(0, static_cast<int>(std::floor(std::min({ a[0], b[0], c[0] }))));
    const int x1 = std::min(width - 1, static_cast<int>(std::ceil(std::max({ a[0], b[0], c[0] }))));
    const int y0 = std::max(0, static_cast<int>(std::floor(std::min({ a[1], b[1], c[1] }))));
    const int y1 = std::min(height - 1, static_cast<int>(std::ceil(std::max({ a[1], b[1], c[1] }))));
    for (int y = y0; y <= y1; ++y)
    {
      for (int x = x0; x <= x1; ++x)
      {
        const double px = x + 0.5, py = y + 0.5;
        const double s0 = ((b[0] - px) * (c[1] - py) - (c[0] - px) * (b[1] - py)) / area;
        const double s1 = ((c[0] - px) * (a[1] - py) - (a[0] - px) * (c[1] - py)) / area;
        const double s2 = 1 - s0 - s1;
        if (std::min({ s0, s1, s2 }) < 1e-3)
        {
          if (std::min({ s0, s1, s2 }) > -1e-3)
          {
            depth[static_cast<size_t>(y) * width + x] = -2; // on an edge: ambiguous, left out
            hits[static_cast<size_t>(y) * width + x].Cell = -1;
            hits[static_cast<size_t>(y) * width + x].Ambiguous = true;
          }
          continue;
        }
        const double z = s0 * a[2] + s1 * b[2] + s2 * c[2];
        if (z < depth[static_cast<size_t>(y) * width + x])
        {
          depth[static_cast<size_t>(y) * width + x] = z;
          Hit& h = hits[static_cast<size_t>(y) * width + x];
          h.Cell = cell;
          h.Points = { ids[0], ids[1], ids[2] };
          h.Screen = { s0, s1, s2 };
          // Perspective-correct: weights over clip w, renormalised.
          const double w0 = s0 / a[3], w1 = s1 / b[3], w2 = s2 / c[3], sum = w0 + w1 + w2;
          h.Perspective = { w0 / sum, w1 / sum, w2 / sum };
        }
      }
    }
  }
  return hits;
}
