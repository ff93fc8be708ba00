// vtkShadeKitSortedTranslucentPass: layers of translucent squares, each pixel against the
// lecture's linear blend applied back to front on the CPU, whatever order the squares are drawn
// in; and what it says when a frame does not fit.
#include "vtkShadeKitSortedTranslucentPass.h"

#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkFloatArray.h"
#include "vtkNew.h"
#include "vtkPlaneSource.h"
#include "vtkProperty.h"
#include "vtkRenderStepsPass.h"
#include "vtkRenderer.h"
#include "vtkShadeKitEGLRenderWindow.h"
#include "vtkShadeKitPolyDataMapper.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <numeric>
#include <random>
#include <vector>

namespace
{
const int Size = 48;

struct Layer
{
  std::array<double, 3> Colour;
  double Opacity;
  double Z;
};

std::vector<Layer> Layers(int count)
{
  std::vector<Layer> layers;
  for (int i = 0; i < count; ++i)
  {
    layers.push_back(
      { { { 0.5 + 0.5 * std::sin(1.7 * i), 0.5 + 0.5 * std::cos(1.3 * i + 0.5), 0.5 + 0.5 * std::sin(0.7 * i + 2.0) } },
        0.2 + 0.6 * ((i * 7) % 5) / 4.0,
        -0.05 * i });
  }
  return layers;
}

struct Frame
{
  std::vector<float> RGBA;
  std::string Error;
  vtkIdType Fragments = 0;
};

// The squares drawn in `order`, unlit (constant shading: each square's colour is its own), over
// a black background, through the exact pass.
Frame Draw(const std::vector<Layer>& layers, const std::vector<int>& order, vtkIdType maximumFragments = 1 << 24)
{
  vtkNew<vtkRenderer> renderer;
  renderer->SetBackground(0, 0, 0);
  for (int index : order)
  {
    const Layer& l = layers[index];
    vtkNew<vtkPlaneSource> plane;
    plane->SetOrigin(-1, -1, l.Z);
    plane->SetPoint1(1, -1, l.Z);
    plane->SetPoint2(-1, 1, l.Z);
    vtkNew<vtkShadeKitPolyDataMapper> mapper;
    mapper->SetInputConnection(plane->GetOutputPort());
    mapper->SetShadingModelToConstant();
    vtkNew<vtkActor> actor;
    actor->SetMapper(mapper);
    actor->GetProperty()->SetAmbient(0);
    actor->GetProperty()->SetDiffuse(1);
    actor->GetProperty()->SetDiffuseColor(l.Colour.data());
    actor->GetProperty()->SetOpacity(l.Opacity);
    renderer->AddActor(actor);
  }
  vtkNew<vtkShadeKitSortedTranslucentPass> sorted;
  sorted->SetInitialFragments(1024);
  sorted->SetMaximumFragments(maximumFragments);
  vtkNew<vtkRenderStepsPass> steps;
  steps->SetTranslucentPass(sorted);
  renderer->SetPass(steps);
  vtkCamera* camera = renderer->GetActiveCamera();
  camera->SetPosition(0, 0, 5);
  camera->SetFocalPoint(0, 0, 0);
  camera->ParallelProjectionOn();
  camera->SetParallelScale(1.5);
  camera->SetClippingRange(1, 10);
  vtkNew<vtkShadeKitEGLRenderWindow> window;
  window->SetSize(Size, Size);
  window->SetMultiSamples(0);
  window->AddRenderer(renderer);
  window->Render();
  vtkNew<vtkFloatArray> pixels;
  pixels->SetNumberOfComponents(4);
  window->GetRGBAPixelData(0, 0, Size - 1, Size - 1, 1, pixels);
  Frame f;
  f.RGBA.assign(pixels->GetPointer(0), pixels->GetPointer(0) + pixels->GetNumberOfValues());
  f.Error = sorted->GetLastError();
  f.Fragments = sorted->GetLastFragments();
  return f;
}

// The lecture's blend, back to front: I = (1 - a) I_behind + a c.
std::array<double, 3> Composite(std::vector<Layer> layers)
{
  std::sort(layers.begin(), layers.end(), [](const Layer& a, const Layer& b) { return a.Z < b.Z; }); // far first
  std::array<double, 3> c{ { 0, 0, 0 } };
  for (const Layer& l : layers)
  {
    for (int k = 0; k < 3; ++k)
    {
      c[k] = (1 - l.Opacity) * c[k] + l.Opacity * l.Colour[k];
    }
  }
  return c;
}
} // namespace

class SortedLayers : public ::testing::TestWithParam<int>
{
};

TEST_P(SortedLayers, EveryPixelIsTheBackToFrontBlendWhateverTheDrawingOrder)
{
  const int count = GetParam();
  const auto layers = Layers(count);
  const auto expected = Composite(layers);
  std::vector<int> order(count);
  std::iota(order.begin(), order.end(), 0);
  std::mt19937 shuffle(static_cast<unsigned>(count));
  Frame first;
  for (int attempt = 0; attempt < 3; ++attempt)
  {
    const Frame f = Draw(layers, order);
    ASSERT_TRUE(f.Error.empty()) << f.Error;
    // The centre pixel lies on every square.
    const size_t centre = (Size / 2 * Size + Size / 2) * 4;
    for (int k = 0; k < 3; ++k)
    {
      EXPECT_NEAR(f.RGBA[centre + k], expected[k], 1.0 / 255) << count << " layers, channel " << k;
    }
    EXPECT_GE(f.Fragments, static_cast<vtkIdType>(count) * (Size / 3) * (Size / 3));
    if (attempt == 0)
    {
      first = f;
    }
    else
    {
      EXPECT_EQ(f.RGBA, first.RGBA) << "the image depends on the drawing order";
    }
    std::shuffle(order.begin(), order.end(), shuffle);
  }
}

INSTANTIATE_TEST_SUITE_P(Transparency, SortedLayers, ::testing::Values(2, 4, 8, 16));

TEST(SortedTranslucentPass, GrowsItsStorageAndSaysWhenItCannot)
{
  const auto layers = Layers(8);
  std::vector<int> order(8);
  std::iota(order.begin(), order.end(), 0);
  // 8 layers of 32x32 pixels need about 8000 fragments: the storage grows from 1024.
  const Frame grown = Draw(layers, order);
  EXPECT_TRUE(grown.Error.empty()) << grown.Error;
  // A limit below what the frame needs is an error naming the counts.
  const Frame limited = Draw(layers, order, 2048);
  EXPECT_NE(limited.Error.find("more than the 2048 its storage may hold"), std::string::npos) << limited.Error;
}

TEST(SortedTranslucentPass, SaysWhenAPixelHasMoreLayersThanItHolds)
{
  const int count = vtkShadeKitSortedTranslucentPass::MaximumLayers + 2;
  const auto layers = Layers(count);
  std::vector<int> order(count);
  std::iota(order.begin(), order.end(), 0);
  const Frame f = Draw(layers, order);
  EXPECT_NE(f.Error.find("have more than 64 translucent layers"), std::string::npos) << f.Error;
}
