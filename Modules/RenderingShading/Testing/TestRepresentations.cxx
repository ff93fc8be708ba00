// vtkShadeKitPolyDataMapper drawing a sphere as a wireframe, as points and with its edges, under
// each shading model: the lines and points are lit by the same equation as the surface under
// them, flat lines and points take their provoking vertex's colour, edges are the edge colour
// blended over the lit surface, and hidden-line removal leaves only the lines in front.
#include "vtkShadeKitPolyDataMapper.h"

#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkFloatArray.h"
#include "vtkLight.h"
#include "vtkNew.h"
#include "vtkOpenGLPolyDataMapper.h"
#include "vtkProperty.h"
#include "vtkRenderer.h"
#include "vtkShadeKitEGLRenderWindow.h"
#include "vtkSmartPointer.h"
#include "vtkSphereSource.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <iostream>
#include <set>
#include <vector>

namespace
{
const int Size = 121;
using Shading = vtkShadeKitPolyDataMapper::Shading;
using RGB = std::array<double, 3>;

struct Options
{
  Shading Model = Shading::Phong;
  int Representation = VTK_SURFACE;
  bool Edges = false;
  bool HiddenLineRemoval = false;
  double LineWidth = 1.0;
  bool StockVTK = false; // VTK's own mapper instead of ShadeKit's
  // vtkProperty's interpolation; -1: the one of the shading model. (VTK uploads no point normals
  // under VTK_FLAT, so flat lines and points lit per vertex need the property's Gouraud.)
  int PropertyInterpolation = -1;
};

struct Image
{
  std::vector<RGB> Pixels;
  std::string VertexShader, GeometryShader, FragmentShader, Features;

  bool Lit(int k) const { return Pixels[k][0] + Pixels[k][1] + Pixels[k][2] > 0.0; }
  int LitCount() const
  {
    int n = 0;
    for (int k = 0; k < Size * Size; ++k)
      n += this->Lit(k) ? 1 : 0;
    return n;
  }
  void Dump() const
  {
    if (std::getenv("SHADEKIT_DUMP_SHADERS"))
      std::cout << Features << "\n--- VS\n"
                << VertexShader << "\n--- GS\n"
                << GeometryShader << "\n--- FS\n"
                << FragmentShader << "\n";
  }
};

double Difference(const RGB& a, const RGB& b)
{
  return std::max({ std::fabs(a[0] - b[0]), std::fabs(a[1] - b[1]), std::fabs(a[2] - b[2]) });
}

// A sphere of 16 x 12 facets seen from +z under parallel projection, one directional light from
// the upper left and a specular highlight, on black.
Image Draw(const Options& o)
{
  vtkNew<vtkSphereSource> sphere;
  sphere->SetThetaResolution(16);
  sphere->SetPhiResolution(12);
  vtkSmartPointer<vtkOpenGLPolyDataMapper> mapper;
  vtkSmartPointer<vtkShadeKitPolyDataMapper> shadeKit;
  if (o.StockVTK)
  {
    mapper = vtkSmartPointer<vtkOpenGLPolyDataMapper>::New();
  }
  else
  {
    shadeKit = vtkSmartPointer<vtkShadeKitPolyDataMapper>::New();
    shadeKit->SetShadingModel(o.Model);
    mapper = shadeKit;
  }
  mapper->SetInputConnection(sphere->GetOutputPort());
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  vtkProperty* p = actor->GetProperty();
  p->SetAmbient(1.0);
  p->SetAmbientColor(0.1, 0.1, 0.15);
  p->SetDiffuseColor(0.7, 0.4, 0.2);
  p->SetSpecular(0.4);
  p->SetSpecularPower(20);
  p->SetInterpolation(o.PropertyInterpolation >= 0    ? o.PropertyInterpolation
                        : o.Model == Shading::Flat    ? VTK_FLAT
                        : o.Model == Shading::Gouraud ? VTK_GOURAUD
                                                      : VTK_PHONG);
  p->SetRepresentation(o.Representation);
  p->SetEdgeVisibility(o.Edges);
  p->SetEdgeColor(0.0, 0.2, 1.0);
  p->SetLineWidth(o.LineWidth);
  p->SetPointSize(3);
  vtkNew<vtkRenderer> renderer;
  renderer->AddActor(actor);
  renderer->SetUseHiddenLineRemoval(o.HiddenLineRemoval);
  renderer->AutomaticLightCreationOff();
  vtkNew<vtkLight> sun;
  sun->SetLightTypeToSceneLight();
  sun->PositionalOff();
  sun->SetPosition(-1, 1, 1);
  sun->SetFocalPoint(0, 0, 0);
  sun->SetDiffuseColor(0.9, 0.9, 0.9);
  renderer->AddLight(sun);
  vtkCamera* camera = renderer->GetActiveCamera();
  camera->SetPosition(0, 0, 5);
  camera->SetFocalPoint(0, 0, 0);
  camera->SetViewUp(0, 1, 0);
  camera->ParallelProjectionOn();
  camera->SetParallelScale(0.6);
  camera->SetClippingRange(1, 10);
  vtkNew<vtkShadeKitEGLRenderWindow> window;
  window->SetSize(Size, Size);
  window->SetMultiSamples(0);
  window->AddRenderer(renderer);
  window->Render();
  vtkNew<vtkFloatArray> pixels;
  pixels->SetNumberOfComponents(4);
  window->GetRGBAPixelData(0, 0, Size - 1, Size - 1, 1, pixels);
  Image image;
  image.Pixels.resize(Size * Size);
  for (int k = 0; k < Size * Size; ++k)
    for (int c = 0; c < 3; ++c)
      image.Pixels[k][c] = pixels->GetComponent(k, c);
  if (shadeKit)
  {
    image.VertexShader = shadeKit->GetLastVertexShader();
    image.GeometryShader = shadeKit->GetLastGeometryShader();
    image.FragmentShader = shadeKit->GetLastFragmentShader();
    image.Features = shadeKit->GetLastFeatures().Describe();
  }
  return image;
}

Options With(Shading model, int representation)
{
  Options o;
  o.Model = model;
  o.Representation = representation;
  return o;
}
} // namespace

TEST(Representations, WireframeLinesInFrontAreLitAsTheSurfaceUnderThem)
{
  // With hidden lines removed, every line pixel lies on the visible surface: under Gouraud and
  // Phong its colour is the surface's there (both interpolate the same vertex colours or
  // normals along the edge), up to where the line's pixels sample the edge.
  for (Shading model : { Shading::Gouraud, Shading::Phong })
  {
    Options o = With(model, VTK_WIREFRAME);
    o.HiddenLineRemoval = true;
    const Image lines = Draw(o);
    const Image surface = Draw(With(model, VTK_SURFACE));
    lines.Dump();
    int count = 0, close = 0;
    double sum = 0;
    for (int k = 0; k < Size * Size; ++k)
    {
      if (!lines.Lit(k) || !surface.Lit(k))
        continue;
      const double d = Difference(lines.Pixels[k], surface.Pixels[k]);
      ++count;
      sum += d;
      close += d <= 0.03 ? 1 : 0;
    }
    std::cout << lines.Features << ": " << count << " line pixels, mean difference " << sum / count << "\n";
    EXPECT_GT(count, 600) << lines.Features;
    EXPECT_LT(sum / count, 0.012) << lines.Features;
    EXPECT_GT(close, 0.95 * count) << lines.Features;
  }
}

TEST(Representations, FlatLinesAndPointsTakeAVertexsColour)
{
  // Points lit per vertex are the vertices' colours: Gouraud's points are the reference. Flat
  // shading colours a whole line by its provoking vertex (OpenGL's GL_FLAT), so each of its
  // pixels is some vertex's colour, as each of flat's points is; Phong's points, lit per
  // fragment at the one vertex, are the same colours too.
  const Image vertices = Draw(With(Shading::Gouraud, VTK_POINTS));
  std::vector<RGB> colours;
  for (int k = 0; k < Size * Size; ++k)
    if (vertices.Lit(k))
      colours.push_back(vertices.Pixels[k]);
  ASSERT_GT(colours.size(), 300u);
  const auto isAVertexColour = [&](const RGB& c)
  { return std::any_of(colours.begin(), colours.end(), [&](const RGB& v) { return Difference(c, v) < 1.5 / 255; }); };
  Options flatLines = With(Shading::Flat, VTK_WIREFRAME), flatPoints = With(Shading::Flat, VTK_POINTS);
  flatLines.PropertyInterpolation = flatPoints.PropertyInterpolation = VTK_GOURAUD;
  flatLines.HiddenLineRemoval = true; // the back vertices, hidden among the points, colour back lines
  for (const Options& o : { flatLines, flatPoints, With(Shading::Phong, VTK_POINTS) })
  {
    const Image image = Draw(o);
    image.Dump();
    int lit = 0, matched = 0;
    std::set<std::array<int, 3>> distinct;
    for (int k = 0; k < Size * Size; ++k)
    {
      if (!image.Lit(k))
        continue;
      ++lit;
      matched += isAVertexColour(image.Pixels[k]) ? 1 : 0;
      distinct.insert({ static_cast<int>(image.Pixels[k][0] * 255 + 0.5),
                        static_cast<int>(image.Pixels[k][1] * 255 + 0.5),
                        static_cast<int>(image.Pixels[k][2] * 255 + 0.5) });
    }
    std::cout << image.Features << ": " << lit << " lit pixels, " << distinct.size() << " colours\n";
    EXPECT_GT(lit, o.Representation == VTK_POINTS ? 300 : 1500) << image.Features;
    EXPECT_GE(matched, 0.99 * lit) << image.Features;
    EXPECT_LE(distinct.size(), 16u * 11 + 2) << image.Features << ": at most one colour per vertex";
  }
  // Points are lit: the unlit colour (ambient plus diffuse, 0.8 0.5 0.35) is no vertex's.
  EXPECT_FALSE(isAVertexColour({ 0.8, 0.5, 0.35 }));
  // With the property's flat interpolation there are no normals to light the vertices with;
  // the wireframe is still drawn (lit as facing the viewer).
  const Image withoutNormals = Draw(With(Shading::Flat, VTK_WIREFRAME));
  EXPECT_GT(withoutNormals.LitCount(), 1500) << withoutNormals.Features;
}

TEST(Representations, EdgesAreTheEdgeColourOverTheLitSurface)
{
  // VTK's edge geometry shader places the edges; ShadeKit blends the edge colour over its own
  // lit surface. So, away from the edges, the image is the surface's; on them, the edge colour
  // exactly; and the edges cover as many pixels as with VTK's stock mapper.
  Options stock = With(Shading::Phong, VTK_SURFACE);
  stock.Edges = true;
  stock.StockVTK = true;
  const Image vtk = Draw(stock);
  const RGB edge = { 0.0, 0.2, 1.0 };
  int stockEdges = 0;
  for (const RGB& c : vtk.Pixels)
    stockEdges += c[2] > 0.9 && c[0] < 0.1 ? 1 : 0;
  for (Shading model : { Shading::Flat, Shading::Gouraud, Shading::Phong })
  {
    for (double width : { 1.0, 3.0 })
    {
      Options o = With(model, VTK_SURFACE);
      o.Edges = true;
      o.LineWidth = width;
      const Image edges = Draw(o);
      edges.Dump();
      const Image surface = Draw(With(model, VTK_SURFACE));
      // Each pixel is the surface's colour s blended towards the edge colour e by one coverage
      // t for all three channels: s + t (e - s), t in [0, 1]. (VTK's geometry shader widens the
      // triangles by half a line width, which moves the surface's colours a little.)
      int exact = 0, unchanged = 0, lit = 0, blended = 0, notABlend = 0;
      for (int k = 0; k < Size * Size; ++k)
      {
        if (!surface.Lit(k))
          continue;
        ++lit;
        const RGB& c = edges.Pixels[k];
        const RGB& s = surface.Pixels[k];
        if (Difference(c, edge) < 0.5 / 255)
        {
          ++exact;
          continue;
        }
        if (Difference(c, s) < 2.0 / 255)
        {
          ++unchanged;
          continue;
        }
        ++blended;
        double low = 1, high = 0;
        for (int ch = 0; ch < 3; ++ch)
        {
          if (std::fabs(edge[ch] - s[ch]) > 0.15)
          {
            const double t = (c[ch] - s[ch]) / (edge[ch] - s[ch]);
            low = std::min(low, t);
            high = std::max(high, t);
          }
        }
        notABlend += low < -0.03 || high > 1.03 || high - low > 0.05 ? 1 : 0;
      }
      std::cout << edges.Features << " width " << width << ": " << exact << " edge pixels (stock VTK " << stockEdges
                << " at width 1), " << unchanged << " unchanged, " << blended << " blended, " << notABlend
                << " not a blend\n";
      EXPECT_NE(edges.Features.find("edges"), std::string::npos);
      EXPECT_GT(exact, width == 1.0 ? 0.5 * stockEdges : 2.0 * stockEdges) << edges.Features;
      EXPECT_GT(unchanged, (width == 1.0 ? 0.25 : 0.05) * lit) << edges.Features;
      EXPECT_LT(notABlend, 0.01 * lit) << edges.Features;
    }
  }
}

TEST(Representations, HiddenLineRemovalKeepsOnlyTheFrontLines)
{
  // A closed wireframe sphere: without removal the back half's lines show through; with it,
  // only lines on the visible hemisphere remain, each also drawn without removal.
  for (Shading model : { Shading::Flat, Shading::Gouraud, Shading::Phong })
  {
    Options o = With(model, VTK_WIREFRAME);
    const Image all = Draw(o);
    o.HiddenLineRemoval = true;
    const Image front = Draw(o);
    const int n = all.LitCount(), kept = front.LitCount();
    int alsoInAll = 0;
    for (int k = 0; k < Size * Size; ++k)
      alsoInAll += front.Lit(k) && all.Lit(k) ? 1 : 0;
    std::cout << front.Features << ": " << n << " line pixels, " << kept << " with hidden lines removed\n";
    EXPECT_GT(kept, 500) << front.Features;
    EXPECT_LT(kept, 0.8 * n) << front.Features;
    EXPECT_GE(alsoInAll, 0.98 * kept) << front.Features;
  }
}
