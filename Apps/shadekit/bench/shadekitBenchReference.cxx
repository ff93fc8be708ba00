#include "shadekitBenchReference.h"

#include "shadekitBenchShapes.h"

#include "vtkShadeKitLightingEquation.h"
#include "vtkShadeKitTriangleRasterizer.h"
#include "vtkShadeKitVTKAdapter.h"

#include "vtkCamera.h"
#include "vtkDataArray.h"
#include "vtkMatrix4x4.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkProperty.h"
#include "vtkRenderer.h"

namespace shadekit::bench
{
namespace
{
using Equation = vtkShadeKitLightingEquation;

// The lighting of a scene, in eye coordinates, as the core sees it.
struct Lighting
{
  std::vector<vtkShadeKitLight> Lights;
  vtkShadeKitMaterial Material;
  vtkShadeKitLightingModel Model; // OpenGL's, one-sided
  Equation::Viewer Viewer;

  // The colour at `point` (world) with the normal `normal`.
  ReferencePixel At(const vec3& point, const vec3& normal) const
  {
    return { ReferencePixel::Coverage::Surface,
             Equation::Clamp(Equation::Colour(this->Model, this->Lights, this->Material, point - vec3(0, 0, Eye),
                                              normal, this->Viewer)) };
  }
};

// The real mesh's finest tessellation, its normals interpolated at the exact point of each pixel.
void RasterizeMesh(const SceneSpec& spec, vtkCamera* camera, const Lighting& lighting,
                   std::vector<ReferencePixel>& image)
{
  vtkPolyData* finest = RealMesh(spec.Shape, ReferenceLoopLevels);
  const auto hits = vtkShadeKitTriangleRasterizer::Rasterize(
    finest, camera->GetCompositeProjectionTransformMatrix(1.0, -1.0, 1.0), spec.Size, spec.Size);
  vtkDataArray* normals = finest->GetPointData()->GetNormals();
  for (size_t k = 0; k < hits.size(); ++k)
  {
    const auto& hit = hits[k];
    if (hit.Ambiguous)
    {
      image[k].What = ReferencePixel::Coverage::Edge;
      continue;
    }
    if (hit.Cell < 0)
    {
      continue;
    }
    vec3 point(0.0), normal(0.0);
    for (int v = 0; v < 3; ++v)
    {
      double p[3], n[3];
      finest->GetPoint(hit.Points[v], p);
      normals->GetTuple(hit.Points[v], n);
      point = point + vec3(p[0], p[1], p[2]) * hit.Perspective[v];
      normal = normal + vec3(n[0], n[1], n[2]) * hit.Perspective[v];
    }
    image[k] = lighting.At(point, normal);
  }
}

// The analytic sphere or torus at the centre of each pixel.
void TraceShape(const SceneSpec& spec, const Lighting& lighting, std::vector<ReferencePixel>& image)
{
  const double scale = spec.Scale();
  for (int j = 0; j < spec.Size; ++j)
  {
    for (int i = 0; i < spec.Size; ++i)
    {
      const double x = ((i + 0.5) / spec.Size * 2 - 1) * scale, y = ((j + 0.5) / spec.Size * 2 - 1) * scale;
      vec3 point, normal;
      if (ExactSurface(spec.Shape, x, y, point, normal))
      {
        image[static_cast<size_t>(j) * spec.Size + i] = lighting.At(point, normal);
      }
    }
  }
}
} // namespace

std::vector<ReferencePixel> Reference(const SceneSpec& spec)
{
  vtkNew<vtkRenderer> renderer;
  AddLights(renderer, spec.Lights);
  vtkCamera* camera = renderer->GetActiveCamera();
  PlaceCamera(camera, spec);
  vtkNew<vtkProperty> property;
  SetMaterial(property, spec.Shininess);
  Lighting lighting;
  lighting.Lights = vtkShadeKitVTKAdapter::LightsOf(renderer); // in eye coordinates
  lighting.Material = vtkShadeKitVTKAdapter::MaterialOf(property, PhysicalMaterial(spec), spec.Shininess);
  lighting.Viewer.Position = vec3(0.0);
  std::vector<ReferencePixel> image(static_cast<size_t>(spec.Size) * spec.Size);
  if (spec.IsMesh())
  {
    RasterizeMesh(spec, camera, lighting, image);
  }
  else
  {
    TraceShape(spec, lighting, image);
  }
  return image;
}
} // namespace shadekit::bench
