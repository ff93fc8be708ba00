// CGAL in ShadeKit::Geometry: Loop subdivision and isotropic remeshing, on
// the real data that libcgal-demo ships (extracted by the build; its OFF meshes read by
// ShadeKit's own reader), and meshes CGAL rejects.
#include "vtkShadeKitIsotropicRemeshing.h"
#include "vtkShadeKitLoopSubdivision.h"
#include "vtkShadeKitMeshFileReader.h"

#include "vtkCellArray.h"
#include "vtkDataArray.h"
#include "vtkMath.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

namespace
{
const std::string Cgal = std::string(SHADEKIT_EXTERNAL_DATA_DIR) + "/cgal/";

vtkSmartPointer<vtkPolyData> ReadOFF(const std::string& file)
{
  vtkNew<vtkShadeKitMeshFileReader> reader;
  reader->SetFileName(file);
  EXPECT_TRUE(reader->Read()) << reader->GetErrorMessage();
  auto mesh = vtkSmartPointer<vtkPolyData>::New();
  mesh->ShallowCopy(reader->GetOutput());
  return mesh;
}

double MeanEdge(vtkPolyData* mesh)
{
  double sum = 0;
  long count = 0;
  const vtkIdType* ids = nullptr;
  vtkIdType size = 0;
  for (mesh->GetPolys()->InitTraversal(); mesh->GetPolys()->GetNextCell(size, ids);)
  {
    for (vtkIdType k = 0; k < size; ++k)
    {
      double a[3], b[3];
      mesh->GetPoint(ids[k], a);
      mesh->GetPoint(ids[(k + 1) % size], b);
      sum += std::sqrt(vtkMath::Distance2BetweenPoints(a, b));
      ++count;
    }
  }
  return sum / count;
}

// Three triangles on one edge: non-manifold, which CGAL will not make a mesh of.
vtkSmartPointer<vtkPolyData> Fin()
{
  vtkNew<vtkPoints> points;
  const double p[][3] = { { 0, 0, 0 }, { 1, 0, 0 }, { 0.5, 1, 0 }, { 0.5, -1, 0 }, { 0.5, 0, 1 } };
  for (const auto& q : p)
  {
    points->InsertNextPoint(q);
  }
  vtkNew<vtkCellArray> polys;
  const vtkIdType f[][3] = { { 0, 1, 2 }, { 1, 0, 3 }, { 0, 1, 4 } };
  for (const auto& t : f)
  {
    polys->InsertNextCell(3, t);
  }
  auto mesh = vtkSmartPointer<vtkPolyData>::New();
  mesh->SetPoints(points);
  mesh->SetPolys(polys);
  return mesh;
}
} // namespace

TEST(CGALGeometry, ReadsTheRealOFFMeshes)
{
  const struct
  {
    const char* File;
    vtkIdType Points, Faces;
  } meshes[] = { { "fandisk.off", 6475, 12946 },
                 { "elephant.off", 2775, 5558 },
                 { "bunny00.off", 37706, 75408 },
                 { "sphere966.off", 926, 1848 } };
  for (const auto& m : meshes)
  {
    auto mesh = ReadOFF(Cgal + m.File);
    EXPECT_EQ(mesh->GetNumberOfPoints(), m.Points) << m.File;
    EXPECT_EQ(mesh->GetNumberOfPolys(), m.Faces) << m.File;
  }
}

TEST(CGALGeometry, LoopSubdivisionQuadruplesAndSmooths)
{
  auto sphere = ReadOFF(Cgal + "sphere966.off"); // radius 10
  vtkNew<vtkShadeKitLoopSubdivision> loop;
  loop->SetInputData(sphere);
  loop->SetNumberOfSubdivisions(2);
  loop->Update();
  EXPECT_EQ(loop->GetFallbackReason(), "");
  EXPECT_EQ(loop->GetOutput()->GetNumberOfPolys(), 16 * sphere->GetNumberOfPolys());
  // Loop's limit surface of a sphere mesh shrinks a little but stays round: every new vertex
  // within 2% of the radius of the original vertices.
  for (vtkIdType i = 0; i < loop->GetOutput()->GetNumberOfPoints(); ++i)
  {
    double p[3];
    loop->GetOutput()->GetPoint(i, p);
    EXPECT_NEAR(vtkMath::Norm(p), 10.0, 0.2) << i;
  }
  // A non-manifold fin: CGAL refuses; VTK's linear subdivision does it, and says why.
  vtkNew<vtkShadeKitLoopSubdivision> fallback;
  fallback->SetInputData(Fin());
  fallback->SetNumberOfSubdivisions(1);
  fallback->Update();
  EXPECT_NE(fallback->GetFallbackReason().find("non-manifold"), std::string::npos) << fallback->GetFallbackReason();
  EXPECT_EQ(fallback->GetOutput()->GetNumberOfPolys(), 12);
}

TEST(CGALGeometry, IsotropicRemeshingReachesTheTargetEdgeLength)
{
  auto fandisk = ReadOFF(Cgal + "fandisk.off");
  for (double target : { 0.04, 0.02 })
  {
    vtkNew<vtkShadeKitIsotropicRemeshing> remesh;
    remesh->SetInputData(fandisk);
    remesh->SetTargetEdgeLength(target);
    remesh->Update();
    EXPECT_EQ(remesh->GetFallbackReason(), "");
    const double mean = MeanEdge(remesh->GetOutput());
    std::cout << "fandisk remeshed to " << target << ": mean edge " << mean << ", "
              << remesh->GetOutput()->GetNumberOfPolys() << " triangles\n";
    EXPECT_NEAR(mean, target, 0.25 * target);
  }
  vtkNew<vtkShadeKitIsotropicRemeshing> fallback;
  fallback->SetInputData(Fin());
  fallback->SetTargetEdgeLength(0.3);
  fallback->Update();
  EXPECT_NE(fallback->GetFallbackReason().find("non-manifold"), std::string::npos) << fallback->GetFallbackReason();
  EXPECT_LE(MeanEdge(fallback->GetOutput()), 0.3 * 1.5);
}
