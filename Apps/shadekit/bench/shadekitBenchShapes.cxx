#include "shadekitBenchShapes.h"

#include "vtkShadeKitLoopSubdivision.h"
#include "vtkShadeKitMeshFileReader.h"
#include "vtkShadeKitPolyDataNormals.h"
#include "vtkShadeKitSceneParser.h"

#include "vtkNew.h"
#include "vtkParametricFunctionSource.h"
#include "vtkParametricTorus.h"
#include "vtkPolyData.h"
#include "vtkSphereSource.h"
#include "vtkTransform.h"
#include "vtkTransformPolyDataFilter.h"

#include <cmath>
#include <map>
#include <utility>

namespace shadekit::bench
{
namespace
{
constexpr double RealMeshFeatureAngle = 40; // degrees: the normals split at sharper edges
// How a real mesh is turned to face the camera.
constexpr double RealMeshTiltX = -60, RealMeshTurnY = 30;

vtkSmartPointer<vtkPolyData> Sphere(int segments)
{
  vtkNew<vtkSphereSource> sphere;
  sphere->SetRadius(SphereRadius);
  sphere->SetThetaResolution(segments);
  sphere->SetPhiResolution(segments / 2 + 1);
  sphere->Update();
  auto mesh = vtkSmartPointer<vtkPolyData>::New();
  mesh->ShallowCopy(sphere->GetOutput());
  return mesh;
}

vtkSmartPointer<vtkPolyData> Torus(int segments)
{
  vtkNew<vtkParametricTorus> torus;
  torus->SetRingRadius(TorusRingRadius);
  torus->SetCrossSectionRadius(TorusTubeRadius);
  vtkNew<vtkParametricFunctionSource> source;
  source->SetParametricFunction(torus);
  source->SetUResolution(segments);
  source->SetVResolution(segments / 2);
  source->Update();
  auto mesh = vtkSmartPointer<vtkPolyData>::New();
  mesh->ShallowCopy(source->GetOutput());
  return mesh;
}
} // namespace

vtkPolyData* RealMesh(const std::string& name, int levels)
{
  static std::map<std::pair<std::string, int>, vtkSmartPointer<vtkPolyData>> cache;
  auto& cached = cache[{ name, levels }];
  if (cached)
  {
    return cached;
  }
  cached = vtkSmartPointer<vtkPolyData>::New();
  vtkNew<vtkShadeKitMeshFileReader> reader;
  reader->SetFileName(vtkShadeKitSceneParser::ExternalDataDirectory() + "/cgal/" + name + ".off");
  if (!reader->Read()) // the build extracted these meshes: a missing one is an empty mesh
  {
    return cached;
  }
  double bounds[6];
  reader->GetOutput()->GetBounds(bounds);
  const double radius = 0.5 *
    std::sqrt(std::pow(bounds[1] - bounds[0], 2) + std::pow(bounds[3] - bounds[2], 2) +
              std::pow(bounds[5] - bounds[4], 2));
  vtkNew<vtkTransform> fit;
  fit->RotateX(RealMeshTiltX);
  fit->RotateY(RealMeshTurnY);
  fit->Scale(1 / radius, 1 / radius, 1 / radius);
  fit->Translate(-(bounds[0] + bounds[1]) / 2, -(bounds[2] + bounds[3]) / 2, -(bounds[4] + bounds[5]) / 2);
  vtkNew<vtkTransformPolyDataFilter> place;
  place->SetInputData(reader->GetOutput());
  place->SetTransform(fit);
  vtkNew<vtkShadeKitLoopSubdivision> loop;
  loop->SetInputConnection(place->GetOutputPort());
  loop->SetNumberOfSubdivisions(levels);
  vtkNew<vtkShadeKitPolyDataNormals> normals;
  normals->SetInputConnection(loop->GetOutputPort());
  normals->SetFeatureAngle(RealMeshFeatureAngle);
  normals->Update();
  cached->ShallowCopy(normals->GetOutput());
  return cached;
}

vtkSmartPointer<vtkPolyData> Tessellation(const SceneSpec& spec)
{
  if (spec.IsMesh())
  {
    return RealMesh(spec.Shape, spec.Resolution);
  }
  return spec.Shape == SphereShape ? Sphere(spec.Resolution) : Torus(spec.Resolution);
}

bool ExactSurface(const std::string& shape, double x, double y, vec3& point, vec3& normal)
{
  if (shape == SphereShape)
  {
    const double r2 = x * x + y * y;
    if (r2 >= SphereRadius * SphereRadius)
    {
      return false;
    }
    point = vec3(x, y, std::sqrt(SphereRadius * SphereRadius - r2));
    normal = point * (1.0 / SphereRadius);
    return true;
  }
  const double rho = std::sqrt(x * x + y * y), d = rho - TorusRingRadius;
  if (std::fabs(d) >= TorusTubeRadius || rho == 0.0)
  {
    return false;
  }
  point = vec3(x, y, std::sqrt(TorusTubeRadius * TorusTubeRadius - d * d));
  normal = normalize(point - vec3(x / rho, y / rho, 0.0) * TorusRingRadius);
  return true;
}
} // namespace shadekit::bench
