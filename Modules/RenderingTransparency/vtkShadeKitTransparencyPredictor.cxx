#include "vtkShadeKitTransparencyPredictor.h"

#include "vtkActor.h"
#include "vtkActorCollection.h"
#include "vtkRenderer.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

int vtkShadeKitTransparencyPredictor::LayerEstimate(vtkRenderer* renderer)
{
  constexpr int Cells = 64;
  std::vector<int> count(Cells * Cells, 0);
  const int* size = renderer->GetSize();
  if (size[0] < 1 || size[1] < 1)
  {
    return 0;
  }
  vtkActorCollection* actors = renderer->GetActors();
  vtkCollectionSimpleIterator it;
  actors->InitTraversal(it);
  int most = 0;
  while (vtkActor* actor = actors->GetNextActor(it))
  {
    if (!actor->GetVisibility() || !actor->HasTranslucentPolygonalGeometry())
    {
      continue;
    }
    const double* b = actor->GetBounds();
    if (!b || b[0] > b[1])
    {
      continue;
    }
    const double extent = std::max({ b[1] - b[0], b[3] - b[2], b[5] - b[4] });
    const bool flat =
      (b[1] - b[0]) <= 1e-6 * extent || (b[3] - b[2]) <= 1e-6 * extent || (b[5] - b[4]) <= 1e-6 * extent;
    // The box's corners on screen, as viewport fractions.
    double lo[2] = { 1e300, 1e300 }, hi[2] = { -1e300, -1e300 };
    for (int corner = 0; corner < 8; ++corner)
    {
      renderer->SetWorldPoint(b[corner & 1], b[2 + ((corner >> 1) & 1)], b[4 + ((corner >> 2) & 1)], 1.0);
      renderer->WorldToView();
      double view[3];
      renderer->GetViewPoint(view);
      for (int k = 0; k < 2; ++k)
      {
        lo[k] = std::min(lo[k], 0.5 * (view[k] + 1.0));
        hi[k] = std::max(hi[k], 0.5 * (view[k] + 1.0));
      }
    }
    const int x0 = std::clamp(static_cast<int>(std::floor(lo[0] * Cells)), 0, Cells - 1);
    const int x1 = std::clamp(static_cast<int>(std::floor(hi[0] * Cells)), 0, Cells - 1);
    const int y0 = std::clamp(static_cast<int>(std::floor(lo[1] * Cells)), 0, Cells - 1);
    const int y1 = std::clamp(static_cast<int>(std::floor(hi[1] * Cells)), 0, Cells - 1);
    if (hi[0] < 0 || hi[1] < 0 || lo[0] > 1 || lo[1] > 1)
    {
      continue; // off screen
    }
    for (int y = y0; y <= y1; ++y)
    {
      for (int x = x0; x <= x1; ++x)
      {
        int& c = count[static_cast<size_t>(y) * Cells + x];
        c += flat ? 1 : 2;
        most = std::max(most, c);
      }
    }
  }
  return most;
}

double vtkShadeKitTransparencyPredictor::WeightedError(int layers)
{
  return 0.007 * std::max(layers, 0);
}

vtkShadeKitTransparencyPredictor::Choice vtkShadeKitTransparencyPredictor::Choose(int layers, double budget)
{
  if (layers <= 1)
  {
    return Choice::Unsorted;
  }
  return WeightedError(layers) <= budget ? Choice::Weighted : Choice::Exact;
}

const char* vtkShadeKitTransparencyPredictor::Name(Choice choice)
{
  switch (choice)
  {
    case Choice::Unsorted:
      return "unsorted";
    case Choice::Weighted:
      return "weighted";
    case Choice::Exact:
      break;
  }
  return "exact";
}
