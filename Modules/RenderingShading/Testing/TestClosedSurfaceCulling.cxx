// The mapper's closed-surface culling: where it leaves out the faces turned away, the image must
// be the one drawn with every face; where a face turned away could show, nothing is culled.
#include "vtkShadeKitPolyDataMapper.h"

#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkCubeSource.h"
#include "vtkFloatArray.h"
#include "vtkLight.h"
#include "vtkMatrix4x4.h"
#include "vtkNew.h"
#include "vtkPlane.h"
#include "vtkPolyData.h"
#include "vtkProperty.h"
#include "vtkRenderer.h"
#include "vtkReverseSense.h"
#include "vtkShadeKitEGLRenderWindow.h"
#include "vtkSmartPointer.h"
#include "vtkSphereSource.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>

namespace
{
using Culling = vtkShadeKitPolyDataMapper::Culling;
const int Size = 101;

vtkSmartPointer<vtkPolyData> Sphere(double endPhi = 180.0)
{
  vtkNew<vtkSphereSource> sphere;
  sphere->SetRadius(1.0);
  sphere->SetThetaResolution(40);
  sphere->SetPhiResolution(30);
  sphere->SetEndPhi(endPhi);
  sphere->Update();
  return sphere->GetOutput();
}

// A Phong sphere under VTK's default two-sided lighting (back faces lit with their own colour),
// a directional and a point light, in perspective from outside.
struct CullScene
{
  vtkNew<vtkShadeKitEGLRenderWindow> Window;
  vtkNew<vtkRenderer> Renderer;
  vtkNew<vtkActor> Actor;
  vtkNew<vtkShadeKitPolyDataMapper> Mapper;

  explicit CullScene(vtkPolyData* mesh)
  {
    this->Mapper->SetInputData(mesh);
    this->Mapper->SetShadingModel(vtkShadeKitPolyDataMapper::Shading::Phong);
    this->Actor->SetMapper(this->Mapper);
    this->Actor->GetProperty()->SetDiffuseColor(0.7, 0.4, 0.2);
    this->Actor->GetProperty()->SetSpecular(0.4);
    this->Actor->GetProperty()->SetSpecularPower(20);
    this->Actor->GetProperty()->SetAmbient(0.2);
    this->Renderer->AddActor(this->Actor);
    this->Renderer->AutomaticLightCreationOff();
    vtkNew<vtkLight> sun;
    sun->SetLightTypeToSceneLight();
    sun->SetPosition(-1, 1, 1);
    sun->SetFocalPoint(0, 0, 0);
    this->Renderer->AddLight(sun);
    vtkNew<vtkLight> lamp;
    lamp->SetLightTypeToSceneLight();
    lamp->PositionalOn();
    lamp->SetConeAngle(180);
    lamp->SetPosition(0.2, -0.3, 0.1); // inside the sphere: the back faces are lit
    lamp->SetDiffuseColor(0.2, 0.5, 0.9);
    this->Renderer->AddLight(lamp);
    this->LookFrom(0, 0.4, 4);
    this->Window->SetSize(Size, Size);
    this->Window->SetMultiSamples(0);
    this->Window->AddRenderer(this->Renderer);
  }

  void LookFrom(double x, double y, double z)
  {
    vtkCamera* camera = this->Renderer->GetActiveCamera();
    camera->SetPosition(x, y, z);
    camera->SetFocalPoint(0, 0, 0);
    camera->SetViewUp(0, 1, 0);
    camera->SetViewAngle(40);
    this->Renderer->ResetCameraClippingRange();
  }

  vtkSmartPointer<vtkFloatArray> Render(bool cull)
  {
    this->Mapper->SetClosedSurfaceCulling(cull);
    this->Window->Render();
    auto pixels = vtkSmartPointer<vtkFloatArray>::New();
    pixels->SetNumberOfComponents(4);
    this->Window->GetRGBAPixelData(0, 0, Size - 1, Size - 1, 1, pixels);
    return pixels;
  }

  // Draws with culling and without; what the culled draw left out, and whether the images agree:
  // at most `ties` pixels differ (by more than 1/255), where a face turned away and one turned
  // towards the viewer meet on the silhouette at the same depth.
  Culling ExpectSameImage(const char* what, int ties = 0)
  {
    const auto culled = this->Render(true);
    const Culling culling = this->Mapper->GetLastCulling();
    const auto all = this->Render(false);
    EXPECT_EQ(this->Mapper->GetLastCulling(), Culling::None);
    int differing = 0, lit = 0;
    double largest = 0;
    for (vtkIdType i = 0; i < Size * Size; ++i)
    {
      double difference = 0;
      for (int c = 0; c < 3; ++c)
      {
        difference = std::max(difference, std::fabs(double(culled->GetComponent(i, c)) - all->GetComponent(i, c)));
      }
      largest = std::max(largest, difference);
      differing += difference > 1.0 / 255 ? 1 : 0;
      lit += all->GetComponent(i, 0) + all->GetComponent(i, 1) + all->GetComponent(i, 2) > 0.05 ? 1 : 0;
    }
    std::cout << what << ": " << differing << " pixels differ, largest " << largest * 255 << "/255, " << lit
              << " lit\n";
    EXPECT_LE(differing, ties) << what;
    EXPECT_GT(lit, 1000) << what;
    return culling;
  }
};
} // namespace

TEST(ClosedSurfaceCulling, LeavesOutTheFacesTurnedAwayWithTheSameImage)
{
  CullScene scene(Sphere());
  EXPECT_EQ(scene.ExpectSameImage("outward sphere"), Culling::BackFaces);
  // Wound inward: its clockwise faces are the ones seen.
  vtkNew<vtkReverseSense> reverse;
  reverse->SetInputData(Sphere());
  reverse->ReverseCellsOn();
  reverse->Update();
  CullScene inward(reverse->GetOutput());
  EXPECT_EQ(inward.ExpectSameImage("inward sphere"), Culling::FrontFaces);
  // VTK's cube, whose faces have points of their own: closed by position.
  vtkNew<vtkCubeSource> cubeSource;
  cubeSource->Update();
  CullScene cube(cubeSource->GetOutput());
  cube.Actor->RotateX(30);
  cube.Actor->RotateY(40);
  cube.LookFrom(0, 0.4, 3);
  EXPECT_EQ(cube.ExpectSameImage("cube"), Culling::BackFaces);
  // A mirroring actor turns what GL calls front round.
  scene.Actor->SetScale(-1, 1, 1);
  EXPECT_EQ(scene.ExpectSameImage("mirrored"), Culling::FrontFaces);
  scene.Actor->SetScale(1, 1, 1);
  // Flat shading lit per vertex draws the provoking-vertex copy: the same surface, culled alike.
  scene.Mapper->SetShadingModel(vtkShadeKitPolyDataMapper::Shading::Flat);
  EXPECT_EQ(scene.ExpectSameImage("flat per vertex"), Culling::BackFaces);
  EXPECT_TRUE(scene.Mapper->GetLastFeatures().LitPerVertex);
  scene.Render(true);
  // Two-sided lighting's back colours are not computed where no back face is drawn.
  EXPECT_FALSE(scene.Mapper->GetLastFeatures().TwoSided);
  scene.Render(false);
  EXPECT_TRUE(scene.Mapper->GetLastFeatures().TwoSided);
}

TEST(ClosedSurfaceCulling, CullsNothingWhereAFaceTurnedAwayCouldShow)
{
  CullScene scene(Sphere());
  // From inside the sphere every face seen is turned away.
  scene.LookFrom(0, 0.2, 0.5);
  EXPECT_EQ(scene.ExpectSameImage("inside"), Culling::None);
  // The near plane cuts the sphere open.
  scene.LookFrom(0, 0.4, 4);
  scene.Renderer->GetActiveCamera()->SetClippingRange(3.5, 10); // the sphere spans 3 to 5
  EXPECT_EQ(scene.ExpectSameImage("cut by the near plane"), Culling::None);
  // The same with an explicit projection (as a shadow pass's light views have), whose near plane
  // the camera's clipping range does not say.
  scene.LookFrom(0, 0.4, 4);
  const double half = std::tan(20.0 * 3.14159265358979 / 180.0), nearest = 3.5, farthest = 10.0;
  vtkNew<vtkMatrix4x4> projection;
  projection->Zero();
  projection->SetElement(0, 0, 1.0 / half);
  projection->SetElement(1, 1, 1.0 / half);
  projection->SetElement(2, 2, -(farthest + nearest) / (farthest - nearest));
  projection->SetElement(2, 3, -2.0 * farthest * nearest / (farthest - nearest));
  projection->SetElement(3, 2, -1.0);
  vtkCamera* camera = scene.Renderer->GetActiveCamera();
  camera->SetExplicitProjectionTransformMatrix(projection);
  camera->SetUseExplicitProjectionTransformMatrix(true);
  camera->SetClippingRange(0.1, 10);
  EXPECT_EQ(scene.ExpectSameImage("cut by an explicit projection's near plane"), Culling::None);
  camera->SetUseExplicitProjectionTransformMatrix(false);
  scene.LookFrom(0, 0.4, 4);
  // A clipping plane cuts it open.
  vtkNew<vtkPlane> plane;
  plane->SetOrigin(0, 0, 0.6);
  plane->SetNormal(0, 0, -1);
  scene.Mapper->AddClippingPlane(plane);
  EXPECT_EQ(scene.ExpectSameImage("clipped"), Culling::None);
  scene.Mapper->RemoveAllClippingPlanes();
  // Translucent, a wireframe, the property's own culling.
  scene.Actor->GetProperty()->SetOpacity(0.5);
  EXPECT_EQ(scene.ExpectSameImage("translucent"), Culling::None);
  scene.Actor->GetProperty()->SetOpacity(1.0);
  scene.Actor->GetProperty()->SetRepresentationToWireframe();
  EXPECT_EQ(scene.ExpectSameImage("wireframe"), Culling::None);
  scene.Actor->GetProperty()->SetRepresentationToSurface();
  scene.Actor->GetProperty()->FrontfaceCullingOn();
  scene.Render(true);
  EXPECT_EQ(scene.Mapper->GetLastCulling(), Culling::None) << "the property's culling is VTK's";
  scene.Actor->GetProperty()->FrontfaceCullingOff();
  EXPECT_EQ(scene.ExpectSameImage("again"), Culling::BackFaces);
  // An open mesh: a hemisphere, its inside seen through its rim.
  CullScene open(Sphere(100.0));
  open.LookFrom(0, -3, 2.5);
  EXPECT_EQ(open.ExpectSameImage("hemisphere"), Culling::None);
}
