#include "vtkShadeKitShadingPredictor.h"

#include "vtkActor.h"
#include "vtkBoundingBox.h"
#include "vtkCamera.h"
#include "vtkCellArray.h"
#include "vtkDataArray.h"
#include "vtkMath.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkRenderer.h"

#include <algorithm>
#include <cmath>

namespace
{
double MaxChannel(const vtkShadeKitGLSL::vec3& v)
{
  return std::max({ v.x, v.y, v.z });
}
} // namespace

//------------------------------------------------------------------------------
double vtkShadeKitShadingPredictor::SilhouetteError(double delta, double r, double edgeColour)
{
  if (!(r > 0.0))
  {
    return 0.0;
  }
  const double pi = vtkMath::Pi();
  const double sagitta = r * (1 - std::cos(delta / 2));
  const double wrong = 4 * pi / 3 * r * sagitta;
  return std::max(edgeColour, 0.1) * std::sqrt(wrong / (pi * r * r + wrong));
}

std::array<double, 4> vtkShadeKitShadingPredictor::PredictErrors(const vtkShadeKitMaterial& m,
                                                                 const std::vector<vtkShadeKitLight>& lights,
                                                                 double delta, double radiusPixels, double ambient)
{
  if (lights.empty())
  {
    return { 0.0, 0.0, 0.0, 0.0 }; // unlit: every model draws the same colour
  }
  double D = 0, S = 0;
  for (const vtkShadeKitLight& l : lights)
  {
    D = std::max(D, MaxChannel(m.Diffuse * l.Diffuse));
    S = std::max(S, MaxChannel(m.Specular * l.Specular));
  }
  if (m.Model == vtkShadeKitMaterial::Reflection::Lambert)
  {
    S = 0;
  }
  double n = std::max(m.Shininess, 1e-3);
  if (m.Model == vtkShadeKitMaterial::Reflection::Blinn)
  {
    n = std::max(n / 4, 1e-3);
  }
  else if (m.Model == vtkShadeKitMaterial::Reflection::CookTorrance)
  {
    const double alpha = std::max(m.Roughness * m.Roughness, 1e-3);
    n = std::max(2 / (alpha * alpha) - 2, 1e-3);
  }
  const double halfMaximum = std::acos(std::pow(0.5, 1 / n));
  const double f = std::pow(std::sin(halfMaximum), 2);
  const double L = static_cast<double>(lights.size());
  const double gouraudPeak = S * (1 - std::pow(std::cos(delta / 2), n));
  const double gouraud = std::hypot(D * delta * delta / 8, std::sqrt(L * f) * gouraudPeak);
  const double flat = std::hypot(D * std::sin(delta / 2) / std::sqrt(3.0), std::sqrt(L * f) * S);
  const double constant = 0.3 * D + std::sqrt(L * f) * S;
  const double silhouette = SilhouetteError(delta, radiusPixels, ambient + 0.3 * D);
  return { std::hypot(constant, silhouette), std::hypot(flat, silhouette), std::hypot(gouraud, silhouette),
           silhouette };
}

//------------------------------------------------------------------------------
vtkShadeKitShadingPredictor::Shading vtkShadeKitShadingPredictor::Choose(const std::array<double, 4>& errors,
                                                                         double budget)
{
  for (Shading s : { Shading::Constant, Shading::Gouraud, Shading::Flat })
  {
    if (errors[static_cast<int>(s)] <= budget)
    {
      return s;
    }
  }
  return Shading::Phong;
}

//------------------------------------------------------------------------------
double vtkShadeKitShadingPredictor::MeanNormalDeviation(vtkPolyData* mesh)
{
  vtkDataArray* normals = mesh ? mesh->GetPointData()->GetNormals() : nullptr;
  if (!normals || mesh->GetNumberOfPolys() == 0)
  {
    return 0.0;
  }
  double sum = 0;
  vtkIdType count = 0;
  const vtkIdType* ids = nullptr;
  vtkIdType size = 0;
  vtkCellArray* polys = mesh->GetPolys();
  for (polys->InitTraversal(); polys->GetNextCell(size, ids);)
  {
    double worst = 0;
    for (vtkIdType a = 0; a < size; ++a)
    {
      for (vtkIdType b = a + 1; b < size; ++b)
      {
        double na[3], nb[3];
        normals->GetTuple(ids[a], na);
        normals->GetTuple(ids[b], nb);
        worst = std::max(worst, vtkMath::AngleBetweenVectors(na, nb));
      }
    }
    sum += worst;
    ++count;
  }
  return count > 0 ? sum / count : 0.0;
}

//------------------------------------------------------------------------------
double vtkShadeKitShadingPredictor::ScreenRadius(vtkActor* actor, vtkRenderer* renderer)
{
  const double* bounds = actor->GetBounds(); // null without a mapper
  if (!bounds || !vtkBoundingBox(bounds).IsValid())
  {
    return 0.0; // nothing on screen
  }
  const vtkBoundingBox box(bounds);
  const double radius = 0.5 * box.GetDiagonalLength() / std::sqrt(3.0); // a sphere's inscribed in its box
  vtkCamera* camera = renderer->GetActiveCamera();
  double worldHeight = 2 * camera->GetParallelScale();
  if (!camera->GetParallelProjection())
  {
    const double distance = std::sqrt(vtkMath::Distance2BetweenPoints(actor->GetCenter(), camera->GetPosition()));
    worldHeight = 2 * distance * std::tan(vtkMath::RadiansFromDegrees(camera->GetViewAngle() / 2));
  }
  return worldHeight > 0 ? radius * renderer->GetSize()[1] / worldHeight : 0.0;
}
