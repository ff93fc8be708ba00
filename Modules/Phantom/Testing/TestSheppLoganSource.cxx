// vtkShadeKitSheppLoganSource: each voxel is the phantom at the physical point of VTK's
// index-to-physical mapping (anisotropic spacing, rotated and oblique direction matrices), the
// grid centred on the phantom, supersampling's partial volumes converge to the exact mass, and
// bad settings give an error message and an empty output.
#include "vtkShadeKitSheppLoganSource.h"

#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkMatrix3x3.h"
#include "vtkNew.h"
#include "vtkPointData.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>
#include <set>

using Phantom = vtkShadeKitSheppLoganPhantom;

namespace
{
constexpr double Pi = 3.14159265358979323846;

float* Values(vtkImageData* image)
{
  auto* array = vtkFloatArray::SafeDownCast(image->GetPointData()->GetScalars());
  return array ? array->GetPointer(0) : nullptr;
}

// Every voxel against the phantom at the point `physical` gives for its index.
void ExpectVoxelsAre(vtkImageData* image, const Phantom& phantom,
                     const std::function<Phantom::Vec3(int, int, int)>& physical)
{
  int dims[3];
  image->GetDimensions(dims);
  const float* values = Values(image);
  ASSERT_NE(values, nullptr);
  std::set<float> levels;
  vtkIdType mismatches = 0;
  for (int k = 0; k < dims[2]; ++k)
  {
    for (int j = 0; j < dims[1]; ++j)
    {
      for (int i = 0; i < dims[0]; ++i)
      {
        const float value = values[(vtkIdType(k) * dims[1] + j) * dims[0] + i];
        mismatches += value != static_cast<float>(phantom.Density(physical(i, j, k)));
        levels.insert(value);
      }
    }
  }
  EXPECT_EQ(mismatches, 0);
  // Not a vacuous comparison: the grid sees outside, skull, brain, ventricles.
  EXPECT_GE(levels.size(), 4u);
}
} // namespace

TEST(SheppLoganSource, VoxelsAreDensitiesAtTheirPhysicalPoints)
{
  vtkNew<vtkShadeKitSheppLoganSource> source;
  source->SetDimensions(37, 23, 51);
  source->SetSpacing(5.3, 8.9, 3.7); // anisotropic
  source->SetHalfSize(90.0);
  source->SetPhantomCentre(4, -3, 2);
  source->Update();
  ASSERT_TRUE(source->GetErrorMessage().empty()) << source->GetErrorMessage();
  vtkImageData* image = source->GetOutput();
  int dims[3];
  image->GetDimensions(dims);
  EXPECT_EQ(dims[0], 37);
  EXPECT_EQ(dims[1], 23);
  EXPECT_EQ(dims[2], 51);
  EXPECT_EQ(image->GetSpacing()[1], 8.9);
  // Centred: the middle index is the phantom's centre.
  double middle[3];
  image->TransformIndexToPhysicalPoint(18, 11, 25, middle);
  EXPECT_NEAR(middle[0], 4, 1e-12);
  EXPECT_NEAR(middle[1], -3, 1e-12);
  EXPECT_NEAR(middle[2], 2, 1e-12);
  const Phantom phantom = source->GetPhantom();
  ExpectVoxelsAre(image, phantom,
                  [&](int i, int j, int k)
                  {
                    Phantom::Vec3 p;
                    image->TransformIndexToPhysicalPoint(i, j, k, p.data());
                    return p;
                  });
  EXPECT_STREQ(image->GetPointData()->GetScalars()->GetName(), "Density");

  // Not centred: the origin as given.
  source->CenterGridOff();
  source->SetOrigin(-80, -90, -100);
  source->Update();
  EXPECT_EQ(source->GetOutput()->GetOrigin()[2], -100.0);
  ExpectVoxelsAre(source->GetOutput(), phantom,
                  [&](int i, int j, int k) {
                    return Phantom::Vec3{ { -80 + 5.3 * i, -90 + 8.9 * j, -100 + 3.7 * k } };
                  });
}

TEST(SheppLoganSource, DirectionMatrixSamplesTheSamePhysicalPhantom)
{
  // A quarter turn about z, exact: index (i, j, k) of the turned grid is index (n - 1 - j, i, k)
  // of the plain one when their origins are put so; the two images hold the same values.
  const int n0 = 31, n1 = 27, n2 = 19;
  const double s = 6.1, t = 9.7;
  vtkNew<vtkShadeKitSheppLoganSource> plain, turned;
  plain->SetDimensions(n0, n1, n2);
  plain->SetSpacing(s, s, t);
  plain->CenterGridOff();
  plain->SetOrigin(-90, -80, -85);
  turned->SetDimensions(n1, n0, n2);
  turned->SetSpacing(s, s, t);
  turned->CenterGridOff();
  turned->SetOrigin(-90 + (n0 - 1) * s, -80, -85);
  const double quarter[9] = { 0, -1, 0, 1, 0, 0, 0, 0, 1 };
  turned->SetDirectionMatrix(quarter);
  plain->Update();
  turned->Update();
  ASSERT_TRUE(turned->GetErrorMessage().empty());
  const float* a = Values(plain->GetOutput());
  const float* b = Values(turned->GetOutput());
  ASSERT_TRUE(a && b);
  vtkIdType mismatches = 0;
  for (int k = 0; k < n2; ++k)
  {
    for (int j = 0; j < n0; ++j)
    {
      for (int i = 0; i < n1; ++i)
      {
        const float vb = b[(vtkIdType(k) * n0 + j) * n1 + i];
        const float va = a[(vtkIdType(k) * n1 + i) * n0 + (n0 - 1 - j)];
        mismatches += va != vb;
      }
    }
  }
  EXPECT_EQ(mismatches, 0);
  const double* direction = turned->GetOutput()->GetDirectionMatrix()->GetData();
  EXPECT_EQ(direction[1], -1.0);

  // An oblique rotation (40 degrees about (1, 2, 2) / 3), centred: each voxel against the phantom
  // at origin + D (i sx, j sy, k sz) computed here.
  const double w = 40 * Pi / 180, c = std::cos(w), si = std::sin(w);
  const double u[3] = { 1.0 / 3, 2.0 / 3, 2.0 / 3 };
  double D[9];
  for (int r = 0; r < 3; ++r)
  {
    for (int q = 0; q < 3; ++q)
    {
      const double cross = r == q ? 0 : ((q - r + 3) % 3 == 1 ? -1 : 1) * u[3 - r - q];
      D[3 * r + q] = (r == q ? c : 0) + (1 - c) * u[r] * u[q] + si * cross;
    }
  }
  vtkNew<vtkShadeKitSheppLoganSource> oblique;
  oblique->SetDimensions(29, 33, 25);
  oblique->SetSpacing(6.5, 5.5, 7.5);
  oblique->SetDirectionMatrix(D);
  oblique->Update();
  ASSERT_TRUE(oblique->GetErrorMessage().empty());
  double origin[3];
  oblique->GetOutputOrigin(origin);
  const double spacing[3] = { 6.5, 5.5, 7.5 };
  ExpectVoxelsAre(oblique->GetOutput(), oblique->GetPhantom(),
                  [&](int i, int j, int k)
                  {
                    const int index[3] = { i, j, k };
                    Phantom::Vec3 p;
                    for (int r = 0; r < 3; ++r)
                    {
                      p[r] = origin[r];
                      for (int q = 0; q < 3; ++q)
                      {
                        p[r] += D[3 * r + q] * index[q] * spacing[q];
                      }
                    }
                    return p;
                  });
  // Centred also with a direction: the middle voxel is the phantom's centre.
  double middle[3];
  oblique->GetOutput()->TransformIndexToPhysicalPoint(14, 16, 12, middle);
  EXPECT_NEAR(middle[0], 0.0, 1e-12);
  EXPECT_NEAR(middle[2], 0.0, 1e-12);
}

TEST(SheppLoganSource, SupersamplingConvergesToTheExactMass)
{
  // The grid's cells tile the phantom's box exactly: the sum of voxels times the voxel volume
  // tends to the integral of the density, sum of A times each ellipsoid's volume.
  const Phantom phantom(Phantom::Amplitudes::Modified, 100.0);
  double exact = 0.0;
  for (int i = 0; i < phantom.GetNumberOfEllipsoids(); ++i)
  {
    exact += phantom.GetUnitEllipsoid(i).Density * phantom.Volume(i);
  }
  const int n = 24;
  const double h = 200.0 / n;
  double errors[4];
  const int levels[4] = { 1, 2, 4, 8 };
  for (int l = 0; l < 4; ++l)
  {
    vtkNew<vtkShadeKitSheppLoganSource> source;
    source->SetDimensions(n, n, n);
    source->SetSpacing(h, h, h);
    source->SetSupersampling(levels[l]);
    source->Update();
    ASSERT_TRUE(source->GetErrorMessage().empty());
    const float* values = Values(source->GetOutput());
    double mass = 0.0;
    for (vtkIdType v = 0; v < vtkIdType(n) * n * n; ++v)
    {
      mass += values[v];
    }
    mass *= h * h * h;
    errors[l] = std::abs(mass - exact) / exact;
    std::cout << "supersampling " << levels[l] << ": mass " << mass << " exact " << exact << " relative error "
              << errors[l] << "\n";
  }
  // Each level is a finer midpoint rule of the same integral: at 8^3 per voxel (192^3 samples
  // over the box) the error is below 0.1 %, against 2 % for point samples.
  EXPECT_LT(errors[3], 1e-3);
  EXPECT_LT(errors[3], 0.1 * errors[0]);
  // A voxel straddling the head's surface takes a value between outside and skull.
  vtkNew<vtkShadeKitSheppLoganSource> edge;
  edge->SetDimensions(1, 1, 1);
  edge->SetSpacing(2, 2, 2);
  edge->CenterGridOff();
  edge->SetOrigin(0, 92, 0); // the top of the head, y = 92
  edge->SetSupersampling(16);
  edge->Update();
  const float value = Values(edge->GetOutput())[0];
  EXPECT_GT(value, 0.3f);
  EXPECT_LT(value, 0.7f);
}

TEST(SheppLoganSource, BadSettingsAreRejected)
{
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double singular[9] = { 1, 0, 0, 2, 0, 0, 0, 0, 1 };
  const double notFinite[9] = { 1, 0, 0, 0, nan, 0, 0, 0, 1 };
  struct Case
  {
    const char* Name;
    std::function<void(vtkShadeKitSheppLoganSource*)> Set;
    const char* Word; // in the message
  };
  const Case cases[] = {
    { "zero spacing", [](vtkShadeKitSheppLoganSource* s) { s->SetSpacing(1, 0, 1); }, "spacing" },
    { "negative spacing", [](vtkShadeKitSheppLoganSource* s) { s->SetSpacing(-1, 1, 1); }, "spacing" },
    { "NaN spacing", [=](vtkShadeKitSheppLoganSource* s) { s->SetSpacing(1, 1, nan); }, "spacing" },
    { "zero dimension", [](vtkShadeKitSheppLoganSource* s) { s->SetDimensions(4, 0, 4); }, "dimension" },
    { "negative dimension", [](vtkShadeKitSheppLoganSource* s) { s->SetDimensions(-3, 4, 4); }, "dimension" },
    { "huge dimension", [](vtkShadeKitSheppLoganSource* s) { s->SetDimensions(4, 4, 100000); }, "dimension" },
    { "absurd size", [](vtkShadeKitSheppLoganSource* s) { s->SetDimensions(65536, 65536, 65536); }, "maximum" },
    { "singular direction", [=](vtkShadeKitSheppLoganSource* s) { s->SetDirectionMatrix(singular); }, "singular" },
    { "NaN direction", [=](vtkShadeKitSheppLoganSource* s) { s->SetDirectionMatrix(notFinite); }, "finite" },
    { "zero half-size", [](vtkShadeKitSheppLoganSource* s) { s->SetHalfSize(0); }, "half-size" },
    { "NaN centre", [=](vtkShadeKitSheppLoganSource* s) { s->SetPhantomCentre(0, nan, 0); }, "centre" },
    { "NaN origin",
      [=](vtkShadeKitSheppLoganSource* s)
      {
        s->CenterGridOff();
        s->SetOrigin(nan, 0, 0);
      },
      "origin" },
    { "no supersampling", [](vtkShadeKitSheppLoganSource* s) { s->SetSupersampling(0); }, "supersampling" },
    { "too much supersampling", [](vtkShadeKitSheppLoganSource* s) { s->SetSupersampling(33); }, "supersampling" },
  };
  vtkObject::GlobalWarningDisplayOff();
  for (const Case& c : cases)
  {
    vtkNew<vtkShadeKitSheppLoganSource> source;
    source->SetDimensions(8, 8, 8);
    source->SetSpacing(25, 25, 25);
    // A good update first: the bad one must empty its output, not leave the old image.
    source->Update();
    ASSERT_TRUE(source->GetErrorMessage().empty()) << c.Name;
    ASSERT_EQ(source->GetOutput()->GetNumberOfPoints(), 512) << c.Name;
    c.Set(source);
    source->Update();
    EXPECT_NE(source->GetErrorMessage().find(c.Word), std::string::npos) << c.Name << ": " << source->GetErrorMessage();
    EXPECT_EQ(source->GetOutput()->GetNumberOfPoints(), 0) << c.Name;
    EXPECT_EQ(source->GetOutput()->GetPointData()->GetScalars(), nullptr) << c.Name;
  }
  vtkObject::GlobalWarningDisplayOn();
  // The limit is a setting: a small one refuses a small image.
  vtkNew<vtkShadeKitSheppLoganSource> limited;
  limited->SetDimensions(10, 10, 10);
  limited->SetMaximumVoxels(999);
  vtkObject::GlobalWarningDisplayOff();
  limited->Update();
  vtkObject::GlobalWarningDisplayOn();
  EXPECT_NE(limited->GetErrorMessage().find("1000"), std::string::npos) << limited->GetErrorMessage();
  limited->SetMaximumVoxels(1000);
  limited->Update();
  EXPECT_TRUE(limited->GetErrorMessage().empty());
  EXPECT_EQ(limited->GetOutput()->GetNumberOfPoints(), 1000);
}
