// Every shading model against the lighting core, on the mesh the GPU draws: for each pixel the
// test finds the triangle under the pixel's centre and its barycentric coordinates, and computes
// what the model defines in double precision (constant: ambient + diffuse; flat: the face lit
// once; Gouraud: the vertices lit, clamped, then interpolated; Phong: the interpolated normal,
// re-normalised, lit at the point), for every reflection model and light type.
#include "ShadeKitGLSLActiveCode.h"
#include "vtkShadeKitLightingFormulas.h"
#include "vtkShadeKitPolyDataMapper.h"
#include "vtkShadeKitTriangleRasterizer.h"

#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkCameraPass.h"
#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkFloatArray.h"
#include "vtkLight.h"
#include "vtkMatrix4x4.h"
#include "vtkNew.h"
#include "vtkOpenGLRenderer.h"
#include "vtkPlaneSource.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkProperty.h"
#include "vtkRenderPassCollection.h"
#include "vtkRenderer.h"
#include "vtkSequencePass.h"
#include "vtkShadeKitEGLRenderWindow.h"
#include "vtkShadeKitLightingEquation.h"
#include "vtkShadowMapBakerPass.h"
#include "vtkShadowMapPass.h"
#include "vtkSmartPointer.h"
#include "vtkSphereSource.h"
#include "vtkTriangleFilter.h"
#include "vtkUnsignedCharArray.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <iostream>
#include <string>

using vtkShadeKitGLSL::vec3;
using Shading = vtkShadeKitPolyDataMapper::Shading;
using Reflection = vtkShadeKitPolyDataMapper::Reflection;

namespace
{
const int Size = 101;

using Hit = vtkShadeKitTriangleRasterizer::Hit;

std::vector<Hit> Rasterize(vtkPolyData* mesh, vtkRenderer* renderer)
{
  return vtkShadeKitTriangleRasterizer::Rasterize(
    mesh, renderer->GetActiveCamera()->GetCompositeProjectionTransformMatrix(1.0, -1.0, 1.0), Size, Size);
}

struct Scene
{
  vtkNew<vtkShadeKitEGLRenderWindow> Window;
  vtkNew<vtkRenderer> Renderer;
  vtkNew<vtkActor> Actor;
  vtkNew<vtkShadeKitPolyDataMapper> Mapper;
  vtkSmartPointer<vtkPolyData> Mesh;

  explicit Scene(vtkPolyData* mesh)
    : Mesh(mesh)
  {
    this->Mapper->SetInputData(mesh);
    this->Actor->SetMapper(this->Mapper);
    vtkProperty* p = this->Actor->GetProperty();
    p->SetAmbient(1.0);
    p->SetAmbientColor(0.1, 0.1, 0.2);
    p->SetDiffuse(1.0);
    p->SetDiffuseColor(0.7, 0.4, 0.2);
    p->SetSpecular(0.5);
    p->SetSpecularColor(1, 1, 1);
    p->SetSpecularPower(40);
    this->Mapper->SetPhysicalMaterial(vtkShadeKitMaterial::Fresnel::Exact, 1.5, 0.3, 0.0);
    vtkShadeKitLightingModel model; // one-sided, OpenGL's
    model.GlobalAmbient = vec3(0.2);
    this->Mapper->SetLightingModel(model);
    this->Renderer->AddActor(this->Actor);
    this->Renderer->AutomaticLightCreationOff();
    this->Window->SetSize(Size, Size);
    this->Window->SetMultiSamples(0);
    this->Window->AddRenderer(this->Renderer);
  }

  void LookFrom(const vec3& eye, bool parallel)
  {
    vtkCamera* camera = this->Renderer->GetActiveCamera();
    camera->SetPosition(eye.x, eye.y, eye.z);
    camera->SetFocalPoint(0, 0, 0);
    camera->SetViewUp(0, 1, 0);
    camera->SetParallelProjection(parallel);
    camera->SetParallelScale(1.1);
    camera->SetViewAngle(30);
    this->Renderer->ResetCameraClippingRange();
  }

  void SetLight(const std::string& kind)
  {
    this->Renderer->RemoveAllLights();
    vtkNew<vtkLight> light;
    light->SetLightTypeToSceneLight();
    light->SetDiffuseColor(0.9, 0.85, 0.8);
    light->SetSpecularColor(1, 1, 1);
    light->SetFocalPoint(0, 0, 0);
    if (kind == "directional")
    {
      light->PositionalOff();
      light->SetPosition(-1, 1, 1);
    }
    else
    {
      light->PositionalOn();
      light->SetPosition(1.5, 1.0, 2.5);
      light->SetAttenuationValues(1, 0.1, 0.02);
      light->SetConeAngle(kind == "spot" ? 18 : 180);
      light->SetExponent(kind == "spot" ? 6 : 0);
    }
    this->Renderer->AddLight(light);
  }

  vtkSmartPointer<vtkFloatArray> Render()
  {
    this->Window->Render();
    auto pixels = vtkSmartPointer<vtkFloatArray>::New();
    pixels->SetNumberOfComponents(4);
    this->Window->GetRGBAPixelData(0, 0, Size - 1, Size - 1, 1, pixels);
    return pixels;
  }

  // The corners of the triangle `hit` covers, and their normals, in eye coordinates.
  void Corners(const Hit& hit, vec3 P[3], vec3 N[3]) const
  {
    vtkMatrix4x4* view = this->Renderer->GetActiveCamera()->GetModelViewTransformMatrix();
    vtkDataArray* normals = this->Mesh->GetPointData()->GetNormals();
    for (int k = 0; k < 3; ++k)
    {
      double p[4] = { 0, 0, 0, 1 }, e[4];
      this->Mesh->GetPoint(hit.Points[k], p);
      view->MultiplyPoint(p, e);
      P[k] = vec3(e[0], e[1], e[2]);
      double n[4] = { 0, 0, 0, 0 };
      if (normals)
      {
        normals->GetTuple(hit.Points[k], n);
      }
      view->MultiplyPoint(n, e); // a rotation: normals transform as points without translation
      N[k] = vec3(e[0], e[1], e[2]);
    }
  }

  // The lighting core's clamped colour at P with normal N for `material` (eye coordinates).
  vec3 Core(const vtkShadeKitMaterial& material, const vec3& P, const vec3& N) const
  {
    vtkShadeKitLightingEquation::Viewer viewer; // eye coordinates: eye at 0, looking down -z
    viewer.Position = vec3(0.0);
    viewer.Direction = vec3(0, 0, 1);
    return vtkShadeKitLightingEquation::Clamp(vtkShadeKitLightingEquation::Colour(
      this->Mapper->LightingModelOf(this->Renderer), this->Mapper->LightsOf(this->Renderer), material, P, N, viewer));
  }

  // What the shading model defines for the pixel `hit` covers.
  vec3 Expected(const Hit& hit, bool perspectiveCorrect, bool provoking) const
  {
    const auto material = this->Mapper->MaterialOf(this->Actor);
    const bool normals = this->Mesh->GetPointData()->GetNormals() != nullptr;
    vec3 P[3], N[3];
    this->Corners(hit, P, N);
    const auto& b = perspectiveCorrect ? hit.Perspective : hit.Screen;
    const auto colour = [&](const vec3& p, const vec3& n) { return this->Core(material, p, n); };
    switch (this->Mapper->GetShadingModelFor(this->Actor))
    {
      case Shading::Constant:
        return vtkShadeKitLightingEquation::Clamp(material.Ambient + material.Diffuse);
      case Shading::Flat:
      {
        const vec3 face = normalize(cross(P[1] - P[0], P[2] - P[0]));
        return provoking ? colour(P[2], normals ? N[2] : face) : colour((P[0] + P[1] + P[2]) * (1.0 / 3.0), face);
      }
      case Shading::Gouraud:
        return b[0] * colour(P[0], N[0]) + b[1] * colour(P[1], N[1]) + b[2] * colour(P[2], N[2]);
      case Shading::Phong:
      default:
        return colour(b[0] * P[0] + b[1] * P[1] + b[2] * P[2], b[0] * N[0] + b[1] * N[1] + b[2] * N[2]);
    }
  }

  // Renders, and gives the fraction of covered pixels within `tolerance` (per channel) of
  // reference(hit), the colour the test defines for the pixel.
  template <class Reference>
  double FractionMatching(Reference reference, double tolerance, double* worst, int* covered)
  {
    const auto pixels = this->Render();
    const auto hits = Rasterize(this->Mesh, this->Renderer);
    int good = 0;
    *covered = 0;
    *worst = 0;
    for (int k = 0; k < Size * Size; ++k)
    {
      if (hits[k].Cell < 0)
      {
        continue;
      }
      const vec3 expected = reference(hits[k]);
      double error = 0;
      for (int c = 0; c < 3; ++c)
      {
        error = std::max(error, std::fabs(pixels->GetComponent(k, c) - expected[c]));
      }
      *worst = std::max(*worst, error);
      ++*covered;
      good += error <= tolerance ? 1 : 0;
    }
    return *covered > 0 ? static_cast<double>(good) / *covered : 0.0;
  }

  // The same against the shading model's definition.
  double FractionWithin(double tolerance, double* worst, int* covered, bool perspectiveCorrect = true,
                        bool provoking = false)
  {
    return this->FractionMatching([&](const Hit& hit) { return this->Expected(hit, perspectiveCorrect, provoking); },
                                  tolerance, worst, covered);
  }
};

vtkSmartPointer<vtkPolyData> Sphere(int resolution)
{
  vtkNew<vtkSphereSource> sphere;
  sphere->SetRadius(1.0);
  sphere->SetThetaResolution(resolution);
  sphere->SetPhiResolution(resolution);
  sphere->Update();
  return sphere->GetOutput();
}

const char* Name(Shading s)
{
  static const char* const names[] = { "constant", "flat", "gouraud", "phong" };
  return names[static_cast<int>(s)];
}

const char* Name(Reflection r)
{
  static const char* const names[] = { "lambert", "phong", "blinn", "cook-torrance" };
  return names[static_cast<int>(r)];
}
} // namespace

TEST(ShadingAccuracy, EveryShadingReflectionAndLightMatchesTheCore)
{
  // A coarse sphere, so that the shading models differ visibly from each other.
  Scene scene(Sphere(20));
  scene.LookFrom(vec3(0, 0, 5), true);
  for (const char* light : { "directional", "point", "spot" })
  {
    scene.SetLight(light);
    for (auto shading : { Shading::Constant, Shading::Flat, Shading::Gouraud, Shading::Phong })
    {
      scene.Mapper->SetShadingModel(shading);
      for (auto reflection : { Reflection::Lambert, Reflection::Phong, Reflection::Blinn, Reflection::CookTorrance })
      {
        scene.Mapper->SetReflection(reflection);
        double worst = 0;
        int covered = 0;
        const double fraction = scene.FractionWithin(2.0 / 255, &worst, &covered);
        std::cout << Name(shading) << " shading, " << Name(reflection) << " reflection, " << light
                  << " light: " << fraction * 100 << "% of " << covered << " pixels within 2/255, worst " << worst * 255
                  << "/255\n";
        EXPECT_GT(covered, 6000); // pi / (2.2 / 101)^2 = 6620 pixels, less the edges
        EXPECT_GE(fraction, 0.999) << Name(shading) << " " << Name(reflection) << " " << light << ": "
                                   << scene.Mapper->GetLastFeatures().Describe();
      }
      if (shading == Shading::Constant)
      {
        EXPECT_EQ(scene.Mapper->GetLastFeatures().ShadingModel, Shading::Constant);
      }
    }
  }
}

TEST(ShadingAccuracy, FlatIsOneColourPerFaceWhateverThePropertySays)
{
  // SetShadingModelToFlat() on a mesh with vertex normals and a Gouraud property: still the face
  // lit once at its centroid, by a point light (whose direction differs across the face), at
  // each triangle's provoking vertex of the copy (the default) and in the geometry shader.
  Scene scene(Sphere(12));
  scene.LookFrom(vec3(0, 0, 5), true);
  scene.SetLight("point");
  scene.Actor->GetProperty()->SetInterpolationToGouraud();
  scene.Mapper->SetShadingModelToFlat();
  for (auto where : { vtkShadeKitPolyDataMapper::FlatLighting::Auto, vtkShadeKitPolyDataMapper::FlatLighting::PerFace })
  {
    scene.Mapper->SetFlatLighting(where);
    double worst = 0;
    int covered = 0;
    EXPECT_GE(scene.FractionWithin(2.0 / 255, &worst, &covered), 0.999) << "worst " << worst * 255 << "/255";
    EXPECT_FALSE(scene.Mapper->GetLastFeatures().LitPerFragment);
    EXPECT_EQ(scene.Mapper->GetLastFragmentShader().find("sk_shade("), std::string::npos) << "no lighting per fragment";
  }
  EXPECT_NE(scene.Mapper->GetLastGeometryShader().find("sk_face_colours(vertexVCVSOutput"), std::string::npos);
}

// A sphere seen from +z in parallel projection, lit flat by the directional light.
void LightFlat(Scene& scene, vtkShadeKitPolyDataMapper::FlatLighting where)
{
  scene.LookFrom(vec3(0, 0, 5), true);
  scene.SetLight("directional");
  scene.Mapper->SetShadingModelToFlat();
  scene.Mapper->SetFlatLighting(where);
}

// Every reflection model against the core, each checked further by `check`; Blinn after it.
template <class Check>
void ExpectEveryReflectionModel(Scene& scene, Check check)
{
  for (auto reflection : { Reflection::Lambert, Reflection::Phong, Reflection::Blinn, Reflection::CookTorrance })
  {
    scene.Mapper->SetReflection(reflection);
    double worst = 0;
    int covered = 0;
    EXPECT_GE(scene.FractionWithin(2.0 / 255, &worst, &covered), 0.999)
      << Name(reflection) << ": worst " << worst * 255 << "/255";
    EXPECT_GT(covered, 5000);
    check();
  }
  scene.Mapper->SetReflection(Reflection::Blinn);
}

// The largest difference between two renders, per channel, and how many values of `b` are lit.
double LargestDifference(vtkFloatArray* a, vtkFloatArray* b, int* lit)
{
  EXPECT_EQ(a->GetNumberOfValues(), b->GetNumberOfValues());
  double largest = 0.0;
  *lit = 0;
  for (vtkIdType i = 0; i < std::min(a->GetNumberOfValues(), b->GetNumberOfValues()); ++i)
  {
    largest = std::max(largest, std::fabs(double(a->GetValue(i)) - b->GetValue(i)));
    *lit += b->GetValue(i) > 0.05f ? 1 : 0;
  }
  return largest;
}

// Flat shading lit per fragment, with the face's normal from the screen derivatives, is the
// face's one colour wherever that colour depends on the normal alone (directional lights, an
// infinite viewer): the same image as lighting each face once, without the geometry shader.
// Elsewhere (a point light) it stays per face. Auto takes it for a mesh of several triangles a
// pixel, per vertex for a coarser one (FlatPerVertexIsTheFacesColour).
TEST(ShadingAccuracy, FlatPerFragmentIsTheFacesColour)
{
  using Where = vtkShadeKitPolyDataMapper::FlatLighting;
  Scene scene(Sphere(20));
  LightFlat(scene, Where::PerFragment);
  ExpectEveryReflectionModel(scene,
                             [&]
                             {
                               EXPECT_TRUE(scene.Mapper->GetLastFeatures().LitPerFragment);
                               EXPECT_TRUE(scene.Mapper->GetLastGeometryShader().empty());
                               EXPECT_NE(scene.Mapper->GetLastFragmentShader().find("sk_shade("), std::string::npos);
                             });
  scene.SetLight("point");
  double worst = 0;
  int covered = 0;
  EXPECT_GE(scene.FractionWithin(2.0 / 255, &worst, &covered), 0.999) << "worst " << worst * 255 << "/255";
  EXPECT_FALSE(scene.Mapper->GetLastFeatures().LitPerFragment) << "a point light: per face";

  // Auto: 760 triangles over some 6600 pixels, not per fragment; 79600, per fragment, and there
  // the same image as per face, pixel for pixel (its triangles are smaller than the pixels, so
  // the reference's face at a pixel's centre is not always the one rasterised there).
  scene.SetLight("directional");
  scene.Mapper->SetFlatLighting(Where::Auto);
  scene.FractionWithin(2.0 / 255, &worst, &covered);
  EXPECT_FALSE(scene.Mapper->GetLastFeatures().LitPerFragment);
  Scene dense(Sphere(200));
  LightFlat(dense, Where::Auto);
  const auto automatic = dense.Render();
  EXPECT_TRUE(dense.Mapper->GetLastFeatures().LitPerFragment);
  dense.Mapper->SetFlatLighting(Where::PerFace);
  const auto perFace = dense.Render();
  EXPECT_FALSE(dense.Mapper->GetLastFeatures().LitPerFragment);
  int lit = 0;
  const double largest = LargestDifference(automatic, perFace, &lit);
  EXPECT_GT(lit, 6000);
  EXPECT_LE(largest, 2.0 / 255) << "per fragment against per face, largest difference " << largest * 255 << "/255";
}

// Flat shading lit per vertex: the mapper draws a copy of the mesh in which each triangle has a
// provoking vertex of its own carrying the face's normal, and lights each vertex, without a
// geometry shader. Under directional lights and an infinite viewer it is each face's one
// colour, the same image as lighting each face once, also when the actor is rotated (the face
// normals go through the normal matrix); with a point light it stays per face. Auto takes it
// for a coarse mesh, and per fragment for a dense one.
TEST(ShadingAccuracy, FlatPerVertexIsTheFacesColour)
{
  using Where = vtkShadeKitPolyDataMapper::FlatLighting;
  Scene scene(Sphere(20));
  LightFlat(scene, Where::PerVertex);
  ExpectEveryReflectionModel(scene,
                             [&]
                             {
                               EXPECT_TRUE(scene.Mapper->GetLastFeatures().LitPerVertex);
                               EXPECT_FALSE(scene.Mapper->GetLastFeatures().LitPerFragment);
                               EXPECT_TRUE(scene.Mapper->GetLastGeometryShader().empty());
                               EXPECT_NE(scene.Mapper->GetLastVertexShader().find("normalMatrix * skFaceNormalMC"),
                                         std::string::npos);
                               EXPECT_EQ(scene.Mapper->GetLastFragmentShader().find("sk_shade("), std::string::npos);
                             });

  // Rotated, two-sided, against the geometry shader's faces.
  vtkShadeKitLightingModel twoSided;
  twoSided.GlobalAmbient = vec3(0.2);
  twoSided.TwoSided = true;
  scene.Mapper->SetLightingModel(twoSided);
  scene.Actor->RotateX(35);
  scene.Actor->RotateY(-60);
  const auto perVertex = scene.Render();
  EXPECT_TRUE(scene.Mapper->GetLastFeatures().LitPerVertex);
  scene.Mapper->SetFlatLighting(Where::PerFace);
  const auto perFace = scene.Render();
  EXPECT_FALSE(scene.Mapper->GetLastFeatures().LitPerVertex);
  EXPECT_FALSE(scene.Mapper->GetLastGeometryShader().empty());
  int lit = 0;
  const double largest = LargestDifference(perVertex, perFace, &lit);
  EXPECT_GT(lit, 5000);
  EXPECT_LE(largest, 1.0 / 255) << "per vertex against per face, largest difference " << largest * 255 << "/255";
  // The same with a point light, lit at the faces' centroids.
  scene.SetLight("point");
  scene.Mapper->SetFlatLighting(Where::PerVertex);
  const auto pointPerVertex = scene.Render();
  EXPECT_TRUE(scene.Mapper->GetLastFeatures().LitPerVertex);
  scene.Mapper->SetFlatLighting(Where::PerFace);
  const auto pointPerFace = scene.Render();
  EXPECT_FALSE(scene.Mapper->GetLastFeatures().LitPerVertex);
  const double largestPoint = LargestDifference(pointPerVertex, pointPerFace, &lit);
  EXPECT_GT(lit, 5000);
  EXPECT_LE(largestPoint, 1.0 / 255) << "a point light, per vertex against per face, largest difference "
                                     << largestPoint * 255 << "/255";
  scene.Actor->SetOrientation(0, 0, 0);
  vtkShadeKitLightingModel oneSided;
  oneSided.GlobalAmbient = vec3(0.2);
  scene.Mapper->SetLightingModel(oneSided);

  // Point and spot lights: the colour depends on where the face is lit, so the copy carries the
  // offset from each provoking vertex to its face's centroid, and each face is lit there.
  scene.Mapper->SetFlatLighting(Where::PerVertex);
  double worst = 0;
  int covered = 0;
  for (const char* light : { "point", "spot" })
  {
    scene.SetLight(light);
    EXPECT_GE(scene.FractionWithin(2.0 / 255, &worst, &covered), 0.999) << light << ": worst " << worst * 255 << "/255";
    EXPECT_TRUE(scene.Mapper->GetLastFeatures().LitPerVertex) << light;
    EXPECT_TRUE(scene.Mapper->GetLastGeometryShader().empty()) << light;
    EXPECT_NE(scene.Mapper->GetLastVertexShader().find("vertexMC.xyz + skVertexScale * skFaceCentroidMC"),
              std::string::npos)
      << light;
  }
  // A local viewer, in perspective: the view direction from the centroid too.
  vtkShadeKitLightingModel local = oneSided;
  local.LocalViewer = true;
  scene.Mapper->SetLightingModel(local);
  scene.LookFrom(vec3(0, 0, 5), false);
  scene.SetLight("directional");
  EXPECT_GE(scene.FractionWithin(2.0 / 255, &worst, &covered), 0.999) << "local viewer: worst " << worst * 255;
  EXPECT_TRUE(scene.Mapper->GetLastFeatures().LitPerVertex);
  EXPECT_TRUE(scene.Mapper->GetLastFeatures().LocalViewer);
  scene.Mapper->SetLightingModel(oneSided);
  scene.LookFrom(vec3(0, 0, 5), true);
  // With directional lights and an infinite viewer the centroids are not read.
  scene.Render();
  EXPECT_EQ(scene.Mapper->GetLastVertexShader().find("skFaceCentroidMC"), std::string::npos);

  // Auto: 760 triangles, per vertex; 79600, per fragment.
  scene.SetLight("directional");
  scene.Mapper->SetFlatLighting(Where::Auto);
  EXPECT_GE(scene.FractionWithin(2.0 / 255, &worst, &covered), 0.999) << "worst " << worst * 255 << "/255";
  EXPECT_TRUE(scene.Mapper->GetLastFeatures().LitPerVertex);
  Scene dense(Sphere(200));
  LightFlat(dense, Where::Auto);
  dense.Render();
  EXPECT_TRUE(dense.Mapper->GetLastFeatures().LitPerFragment);
  EXPECT_FALSE(dense.Mapper->GetLastFeatures().LitPerVertex);
  // With a point light, per vertex at any density: the alternative is the geometry shader.
  dense.SetLight("point");
  dense.Render();
  EXPECT_TRUE(dense.Mapper->GetLastFeatures().LitPerVertex);
  // About a triangle a pixel (7080 over some 6600): per vertex. Zoomed out to 6 a pixel it
  // keeps the copy it made (up to 8); at 10, per fragment; back at 6 it does not make it again
  // (from 4); at 1, per vertex again.
  Scene medium(Sphere(60));
  LightFlat(medium, Where::Auto);
  const auto where = [&](double scale)
  {
    medium.Renderer->GetActiveCamera()->SetParallelScale(scale);
    medium.Render();
    const auto& f = medium.Mapper->GetLastFeatures();
    return f.LitPerVertex ? "vertex" : f.LitPerFragment ? "fragment" : "face";
  };
  EXPECT_STREQ(where(1.1), "vertex");
  EXPECT_STREQ(where(2.6), "vertex");
  EXPECT_STREQ(where(3.4), "fragment");
  EXPECT_STREQ(where(2.6), "fragment");
  EXPECT_STREQ(where(1.1), "vertex");

  // Point scalars are averaged over the face: per face.
  vtkSmartPointer<vtkPolyData> coloured = Sphere(20);
  vtkNew<vtkUnsignedCharArray> colours;
  colours->SetNumberOfComponents(3);
  for (vtkIdType i = 0; i < coloured->GetNumberOfPoints(); ++i)
  {
    colours->InsertNextTuple3(static_cast<double>(i % 256), 128, 200);
  }
  coloured->GetPointData()->SetScalars(colours);
  Scene scalars(coloured);
  LightFlat(scalars, Where::Auto);
  scalars.Render();
  EXPECT_FALSE(scalars.Mapper->GetLastFeatures().LitPerVertex);
  EXPECT_FALSE(scalars.Mapper->GetLastGeometryShader().empty());
}

// Far from the origin and large, VTK uploads positions shifted and scaled (by 1 / the mesh's size
// per axis): the centroid offsets must be scaled alike. A sphere of radius 100 whose centre is
// 4e6 from the origin, lit flat by a point light near it, per vertex, against the core.
TEST(ShadingAccuracy, FlatPerVertexFarFromTheOriginIsLitAtTheCentroids)
{
  const double centre[3] = { 4.0e6, -3.0e6, 2.0e6 };
  vtkSmartPointer<vtkPolyData> mesh = Sphere(12);
  for (vtkIdType i = 0; i < mesh->GetNumberOfPoints(); ++i)
  {
    double p[3];
    mesh->GetPoint(i, p);
    mesh->GetPoints()->SetPoint(i, centre[0] + 100 * p[0], centre[1] + 100 * p[1], centre[2] + 100 * p[2]);
  }
  Scene scene(mesh);
  vtkCamera* camera = scene.Renderer->GetActiveCamera();
  camera->SetPosition(centre[0], centre[1], centre[2] + 500);
  camera->SetFocalPoint(centre);
  camera->SetViewUp(0, 1, 0);
  camera->SetParallelProjection(true);
  camera->SetParallelScale(110);
  scene.Renderer->ResetCameraClippingRange();
  scene.Renderer->RemoveAllLights();
  vtkNew<vtkLight> light;
  light->SetLightTypeToSceneLight();
  light->PositionalOn();
  light->SetConeAngle(180);
  light->SetPosition(centre[0] + 90, centre[1] + 60, centre[2] + 130);
  light->SetFocalPoint(centre);
  scene.Renderer->AddLight(light);
  scene.Mapper->SetShadingModelToFlat();
  scene.Mapper->SetFlatLighting(vtkShadeKitPolyDataMapper::FlatLighting::PerVertex);
  double worst = 0;
  int covered = 0;
  EXPECT_GE(scene.FractionWithin(2.0 / 255, &worst, &covered), 0.999) << "worst " << worst * 255 << "/255";
  EXPECT_GT(covered, 5000); // a polygon of 12 sides in a disc of 6620 pixels
  EXPECT_TRUE(scene.Mapper->GetLastFeatures().LitPerVertex);
}

TEST(ShadingAccuracy, FlatWithTheProvokingVertexRuleIsGLFlat)
{
  Scene scene(Sphere(12));
  scene.LookFrom(vec3(0, 0, 5), true);
  scene.SetLight("point");
  scene.Mapper->SetShadingModelToFlat();
  scene.Mapper->SetFlatShadingRule(vtkShadeKitPolyDataMapper::FlatShadingRule::ProvokingVertex);
  double worst = 0;
  int covered = 0;
  EXPECT_GE(scene.FractionWithin(2.0 / 255, &worst, &covered, true, true), 0.999) << "worst " << worst * 255 << "/255";
  EXPECT_TRUE(scene.Mapper->GetLastFeatures().ProvokingVertex);
  // As OpenGL does it: each vertex lit in the vertex shader, the last one's colour kept (a flat
  // varying), with no geometry shader, where the mesh's normals are uploaded.
  EXPECT_TRUE(scene.Mapper->GetLastFeatures().LitPerVertex);
  EXPECT_TRUE(scene.Mapper->GetLastGeometryShader().empty());
  EXPECT_NE(scene.Mapper->GetLastVertexShader().find("sk_vertex_colours(vertexVCVSOutput.xyz, normalVCVSOutput"),
            std::string::npos);
  // Per face, the same image.
  scene.Mapper->SetFlatLighting(vtkShadeKitPolyDataMapper::FlatLighting::PerFace);
  EXPECT_GE(scene.FractionWithin(2.0 / 255, &worst, &covered, true, true), 0.999) << "worst " << worst * 255 << "/255";
  EXPECT_FALSE(scene.Mapper->GetLastFeatures().LitPerVertex);
  scene.Mapper->SetFlatLighting(vtkShadeKitPolyDataMapper::FlatLighting::Auto);
  // And the two rules differ on this scene.
  scene.Mapper->SetFlatShadingRule(vtkShadeKitPolyDataMapper::FlatShadingRule::FaceCentroid);
  EXPECT_LT(scene.FractionWithin(2.0 / 255, &worst, &covered, true, true), 0.5);
}

TEST(ShadingAccuracy, ScreenSpaceInterpolationShowsTheLecturesAnomaly)
{
  // A floor receding from a perspective camera, lit per vertex by a light near its far end:
  // perspective-correct interpolation and screen-space interpolation differ, and each matches
  // its own definition.
  vtkNew<vtkPlaneSource> plane;
  plane->SetOrigin(-1, -1, 0);
  plane->SetPoint1(1, -1, 0);
  plane->SetPoint2(-1, 1, 0);
  plane->SetResolution(1, 1);
  vtkNew<vtkTriangleFilter> triangles;
  triangles->SetInputConnection(plane->GetOutputPort());
  triangles->Update();
  Scene scene(triangles->GetOutput());
  scene.Actor->GetProperty()->SetSpecular(0.0);
  scene.LookFrom(vec3(0, -2.2, 0.6), false);
  scene.Renderer->RemoveAllLights();
  vtkNew<vtkLight> lamp;
  lamp->SetLightTypeToSceneLight();
  lamp->PositionalOn();
  lamp->SetConeAngle(180);
  lamp->SetPosition(0, 1, 0.3);
  lamp->SetAttenuationValues(0, 0, 1); // 1 / d^2: strong change along the floor
  lamp->SetDiffuseColor(0.4, 0.4, 0.4);
  scene.Renderer->AddLight(lamp);
  scene.Mapper->SetShadingModelToGouraud();
  double worst = 0;
  int covered = 0;
  const double correct = scene.FractionWithin(2.0 / 255, &worst, &covered, true);
  std::cout << "perspective-correct: " << correct * 100 << "% of " << covered << " within 2/255\n";
  EXPECT_GT(covered, 2000);
  EXPECT_GE(correct, 0.999) << "worst " << worst * 255 << "/255";
  EXPECT_LT(scene.FractionWithin(2.0 / 255, &worst, &covered, false), 0.9) << "the two differ";
  scene.Mapper->SetPerspectiveCorrectInterpolation(false);
  const double screen = scene.FractionWithin(2.0 / 255, &worst, &covered, false);
  std::cout << "screen-space: " << screen * 100 << "% of " << covered << " within 2/255\n";
  EXPECT_GE(screen, 0.999) << "worst " << worst * 255 << "/255";
  EXPECT_LT(scene.FractionWithin(2.0 / 255, &worst, &covered, true), 0.9) << "the two differ";
  EXPECT_TRUE(scene.Mapper->GetLastFeatures().ScreenSpaceInterpolation);
  EXPECT_NE(
    scene.Mapper->GetLastVertexShader().find("skFrontColourVSOutput_skW = skFrontColourVSOutput * gl_Position.w;"),
    std::string::npos);
  EXPECT_NE(
    scene.Mapper->GetLastFragmentShader().find("skFrontColourVSOutput = skFrontColourVSOutput_skW / skScreenW;"),
    std::string::npos);
}

TEST(ShadingAccuracy, GouraudLightsPointScalarsPerVertex)
{
  // Colour by point scalars: the scalars are each vertex's ambient and diffuse colour, lit in
  // the vertex shader (GL_COLOR_MATERIAL); the core does the same with the vertex's colour.
  auto mesh = Sphere(16);
  vtkNew<vtkUnsignedCharArray> colours;
  colours->SetName("colours");
  colours->SetNumberOfComponents(3);
  for (vtkIdType i = 0; i < mesh->GetNumberOfPoints(); ++i)
  {
    double p[3];
    mesh->GetPoint(i, p);
    colours->InsertNextTuple3(128 + 127 * p[0], 128 + 127 * p[1], 200);
  }
  mesh->GetPointData()->SetScalars(colours);
  Scene scene(mesh);
  scene.Mapper->SetScalarModeToUsePointData();
  scene.Mapper->ScalarVisibilityOn();
  scene.Mapper->SetColorModeToDirectScalars();
  scene.LookFrom(vec3(0, 0, 5), true);
  scene.SetLight("point");
  scene.Mapper->SetShadingModelToGouraud();
  // The reference: Gouraud with each vertex's material taking its colour (Ka = Kd = 1).
  const auto reference = [&](const Hit& hit)
  {
    vec3 P[3], N[3], expected(0.0);
    scene.Corners(hit, P, N);
    for (int v = 0; v < 3; ++v)
    {
      auto material = scene.Mapper->MaterialOf(scene.Actor);
      const vtkIdType id = hit.Points[v];
      material.Ambient = material.Diffuse =
        vec3(colours->GetComponent(id, 0), colours->GetComponent(id, 1), colours->GetComponent(id, 2)) * (1.0 / 255);
      expected = expected + hit.Perspective[v] * scene.Core(material, P[v], N[v]);
    }
    return expected;
  };
  double worst = 0;
  int covered = 0;
  EXPECT_GE(scene.FractionMatching(reference, 2.0 / 255, &worst, &covered), 0.999) << "worst " << worst * 255;
  EXPECT_GT(covered, 6000);
  EXPECT_FALSE(scene.Mapper->GetLastFeatures().LitPerFragment);
  EXPECT_TRUE(scene.Mapper->GetLastFeatures().ExternalColours);
}

// The code of a shader the GLSL preprocessor keeps, without the shared formulas (in every
// variant; the compiler drops those not called).
static std::string ChunkCode(std::string shader)
{
  const std::string formulas = vtkShadeKitLightingFormulas::GLSLSource();
  const size_t at = shader.find(formulas);
  if (at != std::string::npos)
  {
    shader.erase(at, formulas.size());
  }
  return ShadeKitGLSLActiveCode(shader);
}

TEST(ShadingAccuracy, TheAllFeaturesVariantDrawsTheSameImage)
{
  // What the specialisation benchmark compares: the general shader must compute the same thing.
  Scene scene(Sphere(20));
  scene.LookFrom(vec3(0, 0, 5), true);
  scene.SetLight("point");
  scene.Actor->GetProperty()->SetAmbient(0.0); // no ambient term at all in the specialised one
  scene.Mapper->SetShaderSpecialization(false);
  for (auto shading : { Shading::Flat, Shading::Gouraud, Shading::Phong })
  {
    scene.Mapper->SetShadingModel(shading);
    double worst = 0;
    int covered = 0;
    EXPECT_GE(scene.FractionWithin(2.0 / 255, &worst, &covered), 0.999) << Name(shading) << " worst " << worst * 255;
    EXPECT_TRUE(scene.Mapper->GetLastFeatures().AllFeatures);
    // (Flat lights this coarse mesh per vertex.)
    EXPECT_EQ(scene.Mapper->GetLastFeatures().LitPerVertex, shading == Shading::Flat);
    const std::string lit = ChunkCode(shading == Shading::Phong ? scene.Mapper->GetLastFragmentShader()
                                                                : scene.Mapper->GetLastVertexShader());
    for (const char* code : { "sk_spot(", "sk_attenuation(", "skEmission", "skGlobalAmbient", "skSpotAmbient" })
    {
      EXPECT_NE(lit.find(code), std::string::npos) << Name(shading) << ": " << code;
    }
  }
  scene.Mapper->SetShaderSpecialization(true);
  scene.Render();
  const std::string specialised = ChunkCode(scene.Mapper->GetLastFragmentShader());
  for (const char* code : { "sk_spot(", "skEmission", "skGlobalAmbient", "skPointAmbient" })
  {
    EXPECT_EQ(specialised.find(code), std::string::npos) << code;
  }
}

TEST(ShadingAccuracy, SixteenLightsOfEveryType)
{
  Scene scene(Sphere(24));
  scene.LookFrom(vec3(0, 0, 5), true);
  scene.Renderer->RemoveAllLights();
  for (int i = 0; i < 16; ++i)
  {
    vtkNew<vtkLight> light;
    light->SetLightTypeToSceneLight();
    const double angle = i * 2 * 3.14159265358979 / 16;
    light->SetPosition(2 * std::cos(angle), 2 * std::sin(angle), 2.5);
    light->SetFocalPoint(0, 0, 0);
    light->SetDiffuseColor(0.05 + 0.01 * (i % 4), 0.06, 0.07 - 0.01 * (i % 3));
    light->SetSpecularColor(0.1, 0.1, 0.1);
    light->SetPositional(i % 3 != 0);
    light->SetConeAngle(i % 3 == 2 ? 25 : 180);
    light->SetExponent(i % 3 == 2 ? 4 : 0);
    light->SetAttenuationValues(1, 0.05, 0.01);
    scene.Renderer->AddLight(light);
  }
  for (auto shading : { Shading::Flat, Shading::Gouraud, Shading::Phong })
  {
    scene.Mapper->SetShadingModel(shading);
    double worst = 0;
    int covered = 0;
    EXPECT_GE(scene.FractionWithin(2.0 / 255, &worst, &covered), 0.999) << Name(shading) << " worst " << worst * 255;
    const auto& f = scene.Mapper->GetLastFeatures();
    EXPECT_EQ(f.DirectionalLights + f.PointLights + f.SpotLights, 16) << f.Describe();
    EXPECT_EQ(f.SpotLights, 5) << f.Describe();
  }
}

TEST(ShadingAccuracy, WorksWithVTKsShadowMapPass)
{
  // A ball over a floor, a directional light from above: with vtkShadowMapPass the floor under
  // the ball is dark (the light's diffuse term times the shadow factor), the rest of it lit as
  // without the pass; the ambient term is not shadowed.
  vtkNew<vtkPlaneSource> floor;
  floor->SetOrigin(-2, -1, -2); // facing up
  floor->SetPoint1(-2, -1, 2);
  floor->SetPoint2(2, -1, -2);
  floor->SetResolution(8, 8);
  vtkNew<vtkTriangleFilter> triangles;
  triangles->SetInputConnection(floor->GetOutputPort());
  triangles->Update();
  Scene scene(triangles->GetOutput());
  scene.Actor->GetProperty()->SetSpecular(0.0);
  scene.Mapper->SetShadingModelToPhong();
  vtkNew<vtkShadeKitPolyDataMapper> ballMapper;
  vtkNew<vtkSphereSource> ball;
  ball->SetRadius(0.5);
  ball->SetThetaResolution(32);
  ball->SetPhiResolution(32);
  ballMapper->SetInputConnection(ball->GetOutputPort());
  vtkNew<vtkActor> ballActor;
  ballActor->SetMapper(ballMapper);
  scene.Renderer->AddActor(ballActor);
  scene.Renderer->RemoveAllLights();
  vtkNew<vtkLight> sun;
  sun->SetLightTypeToSceneLight();
  sun->PositionalOff();
  sun->SetPosition(0, 1, 0);
  sun->SetFocalPoint(0, 0, 0);
  sun->SetDiffuseColor(0.8, 0.8, 0.8);
  scene.Renderer->AddLight(sun);
  scene.LookFrom(vec3(0, 3, 3), false);
  scene.Renderer->ResetCameraClippingRange(-2, 2, -1, 1, -2, 2);
  const auto lit = scene.Render();
  const auto shade = [&](vtkFloatArray* pixels, int x, int y) { return pixels->GetComponent(y * Size + x, 1); };

  vtkNew<vtkShadowMapPass> shadows;
  vtkNew<vtkSequencePass> sequence;
  vtkNew<vtkRenderPassCollection> passes;
  passes->AddItem(shadows->GetShadowMapBakerPass());
  passes->AddItem(shadows);
  sequence->SetPasses(passes);
  vtkNew<vtkCameraPass> camera;
  camera->SetDelegatePass(sequence);
  vtkOpenGLRenderer::SafeDownCast(scene.Renderer)->SetPass(camera);
  const auto shadowed = scene.Render();
  EXPECT_TRUE(scene.Mapper->GetLastFeatures().Shadows) << scene.Mapper->GetLastFeatures().Describe();
  EXPECT_NE(scene.Mapper->GetLastFragmentShader().find("skDirectionalShadow[0] = factor0.r;"), std::string::npos);

  // The floor's expected colours: lit, Ka Ca ga + Kd Cd * 0.8 (N.L = 1); shadowed, Ka Ca ga.
  const double litGreen = 0.1 * 0.2 + 0.4 * 0.8, darkGreen = 0.1 * 0.2;
  int darkened = 0, unchanged = 0, floorPixels = 0;
  for (int y = 0; y < Size; ++y)
  {
    for (int x = 0; x < Size; ++x)
    {
      const double before = shade(lit, x, y), after = shade(shadowed, x, y);
      if (std::fabs(before - litGreen) > 2.0 / 255)
      {
        continue; // not the lit floor (the ball, the background)
      }
      ++floorPixels;
      darkened += std::fabs(after - darkGreen) <= 2.0 / 255 ? 1 : 0;
      unchanged += std::fabs(after - before) <= 2.0 / 255 ? 1 : 0;
    }
  }
  std::cout << "floor: " << floorPixels << " pixels, " << darkened << " in the ball's shadow, " << unchanged
            << " lit as without the pass\n";
  EXPECT_GT(floorPixels, 3000);
  EXPECT_GT(darkened, 200) << "the ball's shadow";
  EXPECT_GT(darkened + unchanged, 0.95 * floorPixels) << "only the shadow (and its soft edge) changes";

  // Gouraud and flat take the shadow factor per fragment: they are then lit per fragment.
  scene.Mapper->SetShadingModelToGouraud();
  const auto gouraud = scene.Render();
  EXPECT_TRUE(scene.Mapper->GetLastFeatures().LitPerFragment) << scene.Mapper->GetLastFeatures().Describe();
  int same = 0;
  for (int k = 0; k < Size * Size; ++k)
  {
    same += std::fabs(gouraud->GetComponent(k, 1) - shadowed->GetComponent(k, 1)) <= 2.0 / 255 ? 1 : 0;
  }
  EXPECT_GT(same, 0.99 * Size * Size) << "the floor's normal is constant: the same image";
}

TEST(ShadingAccuracy, HeadlightsAndCameraLightsFollowTheCamera)
{
  // A headlight, a camera light at the camera (in camera coordinates, (0, 0, 1) looking at
  // (0, 0, 0)) and a scene light placed where the camera is: the same image, for every camera.
  Scene scene(Sphere(24));
  scene.Mapper->SetShadingModelToPhong();
  for (const vec3& eye : { vec3(0, 0, 5), vec3(3, 1, 4), vec3(-4, 2, -2) })
  {
    scene.LookFrom(eye, false);
    std::vector<vtkSmartPointer<vtkFloatArray>> images;
    for (int kind = 0; kind < 3; ++kind)
    {
      scene.Renderer->RemoveAllLights();
      vtkNew<vtkLight> light;
      light->SetDiffuseColor(0.8, 0.7, 0.6);
      if (kind == 0)
      {
        light->SetLightTypeToHeadlight();
      }
      else if (kind == 1)
      {
        light->SetLightTypeToCameraLight();
        light->SetPosition(0, 0, 1);
        light->SetFocalPoint(0, 0, 0);
      }
      else
      {
        light->SetLightTypeToSceneLight();
        light->SetPosition(eye.x, eye.y, eye.z);
        light->SetFocalPoint(0, 0, 0);
      }
      scene.Renderer->AddLight(light);
      images.push_back(scene.Render());
    }
    for (int kind = 1; kind < 3; ++kind)
    {
      int differing = 0;
      for (vtkIdType k = 0; k < Size * Size; ++k)
      {
        for (int c = 0; c < 3; ++c)
        {
          differing += std::fabs(images[kind]->GetComponent(k, c) - images[0]->GetComponent(k, c)) > 2.0 / 255 ? 1 : 0;
        }
      }
      EXPECT_EQ(differing, 0) << "light kind " << kind << ", eye " << eye.x << " " << eye.y << " " << eye.z;
    }
    // And lit: the sphere's centre faces the light.
    EXPECT_GT(images[0]->GetComponent((Size / 2) * Size + Size / 2, 0), 0.5);
  }
}

TEST(ShadingAccuracy, FlatColoursByPointAndCellScalars)
{
  // Point scalars: the face is lit once, with the mean of its vertices' colours (its colour at
  // the centroid). Cell scalars exist only per fragment (VTK looks them up by primitive): the
  // face's normal is then lit at each fragment, with the cell's colour.
  for (bool cells : { false, true })
  {
    auto mesh = Sphere(12);
    vtkNew<vtkUnsignedCharArray> colours;
    colours->SetNumberOfComponents(3);
    const vtkIdType n = cells ? mesh->GetNumberOfCells() : mesh->GetNumberOfPoints();
    for (vtkIdType i = 0; i < n; ++i)
    {
      colours->InsertNextTuple3(60 + (i * 37) % 190, 60 + (i * 91) % 190, 200);
    }
    if (cells)
    {
      mesh->GetCellData()->SetScalars(colours);
    }
    else
    {
      mesh->GetPointData()->SetScalars(colours);
    }
    Scene scene(mesh);
    scene.Mapper->SetScalarModeToDefault();
    scene.Mapper->SetColorModeToDirectScalars();
    scene.Mapper->SetShadingModelToFlat();
    scene.LookFrom(vec3(0, 0, 5), true);
    scene.SetLight("point");
    const auto colourOf = [&](vtkIdType id)
    {
      return vec3(colours->GetComponent(id, 0), colours->GetComponent(id, 1), colours->GetComponent(id, 2)) *
        (1.0 / 255);
    };
    const auto reference = [&](const Hit& hit)
    {
      vec3 P[3], N[3];
      scene.Corners(hit, P, N);
      auto material = scene.Mapper->MaterialOf(scene.Actor);
      material.Ambient = material.Diffuse = cells
        ? colourOf(hit.Cell)
        : (colourOf(hit.Points[0]) + colourOf(hit.Points[1]) + colourOf(hit.Points[2])) * (1.0 / 3.0);
      const auto& b = hit.Perspective;
      const vec3 at = cells ? b[0] * P[0] + b[1] * P[1] + b[2] * P[2] : (P[0] + P[1] + P[2]) * (1.0 / 3.0);
      return scene.Core(material, at, normalize(cross(P[1] - P[0], P[2] - P[0])));
    };
    double worst = 0;
    int covered = 0;
    EXPECT_GE(scene.FractionMatching(reference, 2.0 / 255, &worst, &covered), 0.999)
      << (cells ? "cell" : "point") << " scalars, worst " << worst * 255;
    EXPECT_GT(covered, 5500); // a 12-sided polygon's silhouette, less the edges
    EXPECT_EQ(scene.Mapper->GetLastFeatures().LitPerFragment, cells) << scene.Mapper->GetLastFeatures().Describe();
  }
}

TEST(ShadingAccuracy, FlatFacesWithVTKsEdges)
{
  // With edge visibility VTK draws the edges in its own geometry shader; flat shading adds its
  // face lighting to that one. Each pixel is its face's colour (the model's, to 2/255), the
  // edge colour, or one blend of the two: the faces keep their colour away from the edges, and
  // the edges are drawn.
  Scene scene(Sphere(12));
  scene.LookFrom(vec3(0, 0, 5), true);
  scene.SetLight("point");
  scene.Mapper->SetShadingModelToFlat();
  scene.Actor->GetProperty()->EdgeVisibilityOn();
  scene.Actor->GetProperty()->SetEdgeColor(0, 1, 0);
  const auto pixels = scene.Render();
  const auto hits = Rasterize(scene.Mesh, scene.Renderer);
  const vec3 edge(0, 1, 0);
  int covered = 0, face = 0, edges = 0, other = 0;
  for (int k = 0; k < Size * Size; ++k)
  {
    if (hits[k].Cell < 0)
      continue;
    ++covered;
    const vec3 expected = scene.Expected(hits[k], true, false);
    const vec3 c(pixels->GetComponent(k, 0), pixels->GetComponent(k, 1), pixels->GetComponent(k, 2));
    double error = 0, low = 1, high = 0;
    for (int ch = 0; ch < 3; ++ch)
    {
      error = std::max(error, std::fabs(c[ch] - expected[ch]));
      if (std::fabs(edge[ch] - expected[ch]) > 0.15)
      {
        const double t = (c[ch] - expected[ch]) / (edge[ch] - expected[ch]);
        low = std::min(low, t);
        high = std::max(high, t);
      }
    }
    if (error <= 2.0 / 255)
      ++face;
    else if (low > 0.99)
      ++edges;
    else if (low < -0.03 || high > 1.03 || high - low > 0.05)
      ++other;
  }
  std::cout << "flat with edges: " << covered << " pixels, " << face << " the face's colour, " << edges
            << " the edge colour, " << other << " neither nor a blend\n";
  EXPECT_GT(covered, 5000);
  EXPECT_GT(face, covered / 4) << "the faces keep their colour away from the edges";
  EXPECT_GT(edges, covered / 20) << "the edges are drawn";
  EXPECT_LT(other, covered / 200);
  const std::string& gs = scene.Mapper->GetLastGeometryShader();
  EXPECT_NE(gs.find("edgeEqn"), std::string::npos);
  EXPECT_NE(gs.find("sk_face_colours(vertexVCVSOutput"), std::string::npos);
}

TEST(ShadingAccuracy, AutomaticShadingStaysWithinItsBudget)
{
  // A fine sphere with a broad highlight: Gouraud is predicted within an RMSE of 0.02, and is
  // chosen; with a budget of 0.001 only Phong is. The choice's measured error against the
  // model's definition is then the chosen model's (as the accuracy test above measures).
  Scene scene(Sphere(96));
  scene.LookFrom(vec3(0, 0, 5), true);
  scene.SetLight("directional");
  scene.Actor->GetProperty()->SetSpecularPower(10);
  scene.Mapper->SetShininess(10);
  scene.Mapper->SetShadingModelToAuto();
  for (double budget : { 0.02, 0.001 })
  {
    scene.Mapper->SetErrorBudget(budget);
    double worst = 0;
    int covered = 0;
    EXPECT_GE(scene.FractionWithin(2.0 / 255, &worst, &covered), 0.999);
    const Shading expected = budget > 0.01 ? Shading::Gouraud : Shading::Phong;
    EXPECT_EQ(scene.Mapper->GetAutoChoice(), expected) << "budget " << budget;
    EXPECT_EQ(scene.Mapper->GetLastFeatures().ShadingModel, expected);
    const auto& e = scene.Mapper->GetPredictedErrors();
    if (expected == Shading::Gouraud)
    {
      EXPECT_LE(e[static_cast<int>(Shading::Gouraud)], budget);
    }
    else
    {
      EXPECT_GT(e[static_cast<int>(Shading::Gouraud)], budget) << "why Gouraud was not chosen";
    }
  }
}
