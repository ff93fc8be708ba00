#include "shadekitBenchVolume.h"

#include "shadekitBenchPlot.h"
#include "shadekitBenchRun.h"

#include "vtkShadeKitImageIsosurface.h"
#include "vtkShadeKitLightingEquation.h"
#include "vtkShadeKitOutputFile.h"
#include "vtkShadeKitPolyDataMapper.h"
#include "vtkShadeKitSheppLoganPhantom.h"
#include "vtkShadeKitSheppLoganSource.h"
#include "vtkShadeKitVTKAdapter.h"
#include "vtkShadeKitVolumeFileReader.h"
#include "vtkShadeKitVolumeRayCastMapper.h"

#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkColorTransferFunction.h"
#include "vtkContourValues.h"
#include "vtkFixedPointVolumeRayCastMapper.h"
#include "vtkFloatArray.h"
#include "vtkGPUVolumeRayCastMapper.h"
#include "vtkImageData.h"
#include "vtkLight.h"
#include "vtkMatrix4x4.h"
#include "vtkNew.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPolyData.h"
#include "vtkProperty.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkSmartPointer.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"

#include <malloc.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <functional>
#include <iomanip>
#include <limits>

namespace shadekit::bench
{
namespace
{
using vtkShadeKitGLSL::vec3;
using Phantom = vtkShadeKitSheppLoganPhantom;

constexpr double PhantomHalfSize = 100.0; // a head 200 mm across
constexpr double Covered = 0.5 / 255.0;   // a pixel covered above half an 8-bit level
constexpr double PhantomIso = 0.5;        // the skull's outer surface (Modified amplitudes)
constexpr double SkullIso = 2.9;          // CGAL's isovalue for its skull field

// The transfer functions and shading coefficients of one volume.
struct Look
{
  vtkSmartPointer<vtkColorTransferFunction> Colour = vtkSmartPointer<vtkColorTransferFunction>::New();
  vtkSmartPointer<vtkPiecewiseFunction> Opacity = vtkSmartPointer<vtkPiecewiseFunction>::New();
  double UnitDistance = 1.0;
  double Iso = 0.0;
};

Look LookOf(const VolumeSpec& spec, double voxel)
{
  Look look;
  look.UnitDistance = voxel;
  if (spec.File.empty())
  {
    // The phantom's levels are 0 to 1: grey, opaque, so that a projection's pixel is its value.
    const double top = spec.Mode == "average" ? 0.5 : 1.0;
    look.Colour->AddRGBPoint(0.0, 0.0, 0.0, 0.0);
    look.Colour->AddRGBPoint(top, 1.0, 1.0, 1.0);
    look.Opacity->AddPoint(0.0, 1.0);
    look.Opacity->AddPoint(1.0, 1.0);
    if (spec.Mode == "isosurface")
    {
      look.Colour->RemoveAllPoints();
      look.Colour->AddRGBPoint(0.0, 0.9, 0.85, 0.7);
      look.Iso = PhantomIso;
    }
  }
  else if (spec.File.find("liver") != std::string::npos)
  {
    // Labels 0 (outside), 84, 85, 127 and 255: the small structures stand out of the liver.
    look.Colour->AddRGBPoint(0, 0, 0, 0);
    look.Colour->AddRGBPoint(84, 0.9, 0.2, 0.2);
    look.Colour->AddRGBPoint(127, 0.2, 0.5, 0.9);
    look.Colour->AddRGBPoint(255, 0.8, 0.6, 0.4);
    look.Opacity->AddPoint(0, 0.0);
    look.Opacity->AddPoint(60, 0.0);
    look.Opacity->AddPoint(84, 0.5);
    look.Opacity->AddPoint(127, 0.2);
    look.Opacity->AddPoint(255, 0.03);
  }
  else
  {
    look.Colour->AddRGBPoint(0.0, 0.8, 0.5, 0.3);
    look.Colour->AddRGBPoint(3.0, 0.95, 0.9, 0.8);
    look.Colour->AddRGBPoint(5.5, 1.0, 1.0, 1.0);
    look.Opacity->AddPoint(0.0, 0.0);
    look.Opacity->AddPoint(2.4, 0.0);
    look.Opacity->AddPoint(3.2, 0.5);
    look.Opacity->AddPoint(5.5, 0.8);
    look.Iso = SkullIso;
  }
  return look;
}

vtkSmartPointer<vtkImageData> Grid(const VolumeSpec& spec, const std::string& externalData, std::string& error)
{
  if (spec.File.empty())
  {
    vtkNew<vtkShadeKitSheppLoganSource> source;
    const int n = spec.PhantomSide;
    const double h = 2.0 * PhantomHalfSize / n;
    source->SetDimensions(n, n, n);
    source->SetSpacing(h, h, h);
    source->CenterGridOn();
    source->SetHalfSize(PhantomHalfSize);
    // An isosurface of point samples of the phantom's steps is a staircase whatever the
    // renderer; partial volumes (2^3 samples a voxel) give it a surface to converge to.
    source->SetSupersampling(spec.Mode == "isosurface" ? 2 : 1);
    source->Update();
    if (!source->GetErrorMessage().empty())
    {
      error = "phantom: " + source->GetErrorMessage();
      return nullptr;
    }
    return source->GetOutput();
  }
  vtkNew<vtkShadeKitVolumeFileReader> reader;
  reader->SetFileName(externalData + "/" + spec.File);
  reader->Update();
  if (!reader->GetErrorMessage().empty())
  {
    error = reader->GetErrorMessage();
    return nullptr;
  }
  return reader->GetOutput();
}

double SmallestSpacing(vtkImageData* grid)
{
  double s[3];
  grid->GetSpacing(s);
  return std::min({ std::abs(s[0]), std::abs(s[1]), std::abs(s[2]) });
}

// The camera of every row and of the reference: the grid's centre seen from the front, a
// little from the side and above, the whole grid in view.
void PlaceCamera(vtkRenderer* renderer, vtkImageData* grid)
{
  double b[6];
  grid->GetBounds(b);
  const double centre[3] = { 0.5 * (b[0] + b[1]), 0.5 * (b[2] + b[3]), 0.5 * (b[4] + b[5]) };
  const double radius =
    0.5 * std::sqrt((b[1] - b[0]) * (b[1] - b[0]) + (b[3] - b[2]) * (b[3] - b[2]) + (b[5] - b[4]) * (b[5] - b[4]));
  const vec3 direction = normalize(vec3(0.35, -1.0, 0.45));
  const double distance = radius / std::sin(0.5 * 30.0 * M_PI / 180.0);
  vtkCamera* camera = renderer->GetActiveCamera();
  camera->SetFocalPoint(centre);
  camera->SetPosition(centre[0] + distance * direction.x, centre[1] + distance * direction.y,
                      centre[2] + distance * direction.z);
  camera->SetViewUp(0, 0, 1);
  camera->SetViewAngle(30);
  camera->SetClippingRange(distance - 1.05 * radius, distance + 1.05 * radius);
}

void AddLight(vtkRenderer* renderer)
{
  renderer->AutomaticLightCreationOff();
  vtkNew<vtkLight> light; // a headlight, as VTK's default light
  light->SetLightTypeToHeadlight();
  renderer->AddLight(light);
}

void ApplyLook(vtkVolumeProperty* property, const Look& look, const VolumeSpec& spec)
{
  property->SetColor(look.Colour);
  property->SetScalarOpacity(look.Opacity);
  property->SetScalarOpacityUnitDistance(look.UnitDistance);
  property->SetShade(spec.Shade ? 1 : 0);
  property->SetAmbient(0.2);
  property->SetDiffuse(0.8);
  property->SetSpecular(0.2);
  property->SetSpecularPower(20);
  property->SetInterpolationTypeToLinear();
  property->GetIsoSurfaceValues()->SetValue(0, look.Iso);
}

int BlendModeOf(const std::string& mode)
{
  return mode == "maximum" ? vtkVolumeMapper::MAXIMUM_INTENSITY_BLEND
    : mode == "average"    ? vtkVolumeMapper::AVERAGE_INTENSITY_BLEND
    : mode == "isosurface" ? vtkVolumeMapper::ISOSURFACE_BLEND
                           : vtkVolumeMapper::COMPOSITE_BLEND;
}

// Heap bytes in use (malloc'd and mmapped): what a mapper holds after its first frame, against
// before it was made. llvmpipe's textures come from the same heap.
double HeapInUse()
{
  const struct mallinfo2 info = mallinfo2();
  return static_cast<double>(info.uordblks) + static_cast<double>(info.hblkhd);
}

// The closed-form image of the phantom seen by `renderer`'s camera: for each pixel's ray inside
// the grid's box, the maximum, the mean or the lit first crossing, through the transfer functions.
std::vector<float> PhantomReference(const VolumeSpec& spec, vtkImageData* grid, const Look& look, vtkRenderer* renderer,
                                    const vtkVolumeProperty* property)
{
  const int n = spec.Size;
  const Phantom phantom(Phantom::Amplitudes::Modified, PhantomHalfSize);
  double b[6];
  grid->GetBounds(b);
  const Phantom::Box box{ { { b[0], b[2], b[4] } }, { { b[1], b[3], b[5] } } };
  vtkCamera* camera = renderer->GetActiveCamera();
  vtkNew<vtkMatrix4x4> deviceToWorld;
  deviceToWorld->DeepCopy(camera->GetCompositeProjectionTransformMatrix(1.0, -1, 1));
  deviceToWorld->Invert();
  vtkMatrix4x4* view = camera->GetViewTransformMatrix();
  const std::vector<vtkShadeKitLight> lights = vtkShadeKitVTKAdapter::LightsOf(renderer);
  const vtkShadeKitLightingModel model = vtkShadeKitVTKAdapter::LightingModelOf(renderer);
  auto* prop = const_cast<vtkVolumeProperty*>(property);
  const auto unproject = [&](double x, double y, double z)
  {
    double in[4] = { x, y, z, 1.0 }, out[4];
    deviceToWorld->MultiplyPoint(in, out);
    return Phantom::Vec3{ { out[0] / out[3], out[1] / out[3], out[2] / out[3] } };
  };
  const auto toEye = [&](const Phantom::Vec3& p, double w)
  {
    double in[4] = { p[0], p[1], p[2], w }, out[4];
    view->MultiplyPoint(in, out);
    return vec3(out[0], out[1], out[2]);
  };
  std::vector<float> rgba(4 * static_cast<size_t>(n) * n, 0.0f);
  for (int y = 0; y < n; ++y)
  {
    for (int x = 0; x < n; ++x)
    {
      const double dx = 2.0 * (x + 0.5) / n - 1.0, dy = 2.0 * (y + 0.5) / n - 1.0;
      const Phantom::Vec3 near = unproject(dx, dy, -1.0), far = unproject(dx, dy, 1.0);
      Phantom::Ray ray;
      ray.Origin = near;
      ray.Direction = { { far[0] - near[0], far[1] - near[1], far[2] - near[2] } };
      ray.T0 = 0.0;
      ray.T1 = 1.0;
      const Phantom::Ray inside = Phantom::Clip(ray, box);
      if (inside.T1 < inside.T0)
      {
        continue;
      }
      float* out = &rgba[4 * (static_cast<size_t>(y) * n + x)];
      if (spec.Mode == "isosurface")
      {
        const double t = phantom.FirstCrossing(inside, look.Iso);
        if (std::isnan(t))
        {
          continue;
        }
        const Phantom::Vec3 p{ { ray.Origin[0] + t * ray.Direction[0], ray.Origin[1] + t * ray.Direction[1],
                                 ray.Origin[2] + t * ray.Direction[2] } };
        // The surface met: the ellipsoid entered at t.
        int surface = 0;
        double nearest = std::numeric_limits<double>::infinity();
        for (const Phantom::Crossing& c : phantom.Crossings(inside))
        {
          if (std::abs(c.T - t) < nearest)
          {
            nearest = std::abs(c.T - t);
            surface = c.Ellipsoid;
          }
        }
        const Phantom::Vec3 normal = phantom.SurfaceNormal(surface, p);
        double c[3];
        look.Colour->GetColor(look.Iso, c);
        vtkShadeKitMaterial material;
        material.Ambient = vec3(c[0], c[1], c[2]) * prop->GetAmbient();
        material.Diffuse = vec3(c[0], c[1], c[2]) * prop->GetDiffuse();
        material.Specular = vec3(prop->GetSpecular());
        material.Shininess = prop->GetSpecularPower();
        const vec3 lit = vtkShadeKitLightingEquation::Clamp(vtkShadeKitLightingEquation::Colour(
          model, lights, material, toEye(p, 1.0), toEye(normal, 0.0), { vec3(0.0), vec3(0.0, 0.0, 1.0) }));
        out[0] = static_cast<float>(lit.x);
        out[1] = static_cast<float>(lit.y);
        out[2] = static_cast<float>(lit.z);
        out[3] = 1.0f;
        continue;
      }
      const double v = spec.Mode == "average" ? phantom.Mean(inside) : phantom.Maximum(inside);
      double c[3];
      look.Colour->GetColor(v, c);
      const double a = look.Opacity->GetValue(v);
      out[0] = static_cast<float>(c[0] * a);
      out[1] = static_cast<float>(c[1] * a);
      out[2] = static_cast<float>(c[2] * a);
      out[3] = static_cast<float>(a);
    }
  }
  return rgba;
}

void Errors(vtkFloatArray* pixels, const std::vector<float>& reference, VolumeRow& row)
{
  double sum = 0;
  long count = 0;
  const vtkIdType n = pixels->GetNumberOfTuples();
  for (vtkIdType p = 0; p < n; ++p)
  {
    const float* want = &reference[4 * static_cast<size_t>(p)];
    const double got[3] = { pixels->GetComponent(p, 0), pixels->GetComponent(p, 1), pixels->GetComponent(p, 2) };
    if (want[3] <= Covered && got[0] + got[1] + got[2] <= Covered)
    {
      continue;
    }
    for (int c = 0; c < 3; ++c)
    {
      const double e = std::abs(got[c] - want[c]);
      sum += e * e;
      row.MaxError = std::max(row.MaxError, e);
    }
    ++count;
  }
  row.Rmse = count ? std::sqrt(sum / (3.0 * count)) : 0.0;
}

std::string InterpolationName(vtkShadeKitVolumeRayCaster::Interpolation i)
{
  return i == vtkShadeKitVolumeRayCaster::Interpolation::Nearest ? "nearest"
    : i == vtkShadeKitVolumeRayCaster::Interpolation::Trilinear  ? "trilinear"
                                                                 : "tricubic";
}

// One method: a renderer holding the grid drawn the method's way, timed over `frames`.
struct Method
{
  std::string Name, Interpolation;
  double Distance = 1.0; // voxels
  std::function<vtkSmartPointer<vtkProp>(vtkImageData*, vtkVolumeProperty*, double voxel)> Make;
};

std::vector<Method> MethodsFor(const VolumeSpec& spec, bool quick, double budget)
{
  std::vector<Method> methods;
  const bool iso = spec.Mode == "isosurface";
  const auto shadekit =
    [&](const std::string& interpolation, double distance, bool preIntegrated, bool accelerated = true)
  {
    Method m;
    m.Name = std::string("shadekit") + (preIntegrated ? " pre-integrated" : "") + (accelerated ? "" : " unaccelerated");
    m.Interpolation = interpolation;
    m.Distance = distance;
    m.Make = [=, &spec](vtkImageData* grid, vtkVolumeProperty* property, double voxel)
    {
      vtkNew<vtkShadeKitVolumeRayCastMapper> mapper;
      mapper->SetInputData(grid);
      mapper->SetBlendMode(BlendModeOf(spec.Mode));
      mapper->SetSampleDistance(distance * voxel);
      mapper->SetTricubic(interpolation == "tricubic");
      mapper->SetPreIntegrated(preIntegrated);
      mapper->SetShadows(spec.Shadows);
      mapper->SetEarlyTermination(accelerated);
      mapper->SetEmptySpaceSkipping(accelerated);
      property->SetInterpolationType(interpolation == "nearest" ? VTK_NEAREST_INTERPOLATION : VTK_LINEAR_INTERPOLATION);
      auto volume = vtkSmartPointer<vtkVolume>::New();
      volume->SetMapper(mapper);
      volume->SetProperty(property);
      return vtkSmartPointer<vtkProp>(volume);
    };
    methods.push_back(m);
  };
  const auto vtkMapper = [&](const std::string& name, double distance)
  {
    Method m;
    m.Name = name;
    m.Interpolation = "trilinear";
    m.Distance = distance;
    m.Make = [=, &spec](vtkImageData* grid, vtkVolumeProperty* property, double voxel)
    {
      vtkSmartPointer<vtkVolumeMapper> mapper;
      if (name == "vtk-fixed-point")
      {
        auto fixed = vtkSmartPointer<vtkFixedPointVolumeRayCastMapper>::New();
        fixed->AutoAdjustSampleDistancesOff();
        fixed->SetSampleDistance(distance * voxel);
        fixed->SetInteractiveSampleDistance(distance * voxel);
        fixed->SetImageSampleDistance(1.0);
        mapper = fixed;
      }
      else
      {
        auto gpu = vtkSmartPointer<vtkGPUVolumeRayCastMapper>::New();
        gpu->AutoAdjustSampleDistancesOff();
        gpu->SetSampleDistance(distance * voxel);
        gpu->UseJitteringOff();
        mapper = gpu;
      }
      mapper->SetInputData(grid);
      mapper->SetBlendMode(BlendModeOf(spec.Mode));
      property->SetInterpolationTypeToLinear();
      auto volume = vtkSmartPointer<vtkVolume>::New();
      volume->SetMapper(mapper);
      volume->SetProperty(property);
      return vtkSmartPointer<vtkProp>(volume);
    };
    methods.push_back(m);
  };
  if (!iso && spec.Mode != "average")
  {
    // VTK 9.1's fixed-point mapper has no isosurface mode, and draws nothing in average mode.
    for (double d : quick ? std::vector<double>{ 1.0 } : std::vector<double>{ 2.0, 1.0, 0.5 })
    {
      vtkMapper("vtk-fixed-point", d);
    }
  }
  vtkMapper("vtk-gpu", 1.0);
  for (double d : quick ? std::vector<double>{ 2.0, 1.0, 0.5 } : std::vector<double>{ 2.0, 1.0, 0.5, 0.25 })
  {
    shadekit("trilinear", d, false);
  }
  for (double d : quick ? std::vector<double>{ 1.0 } : std::vector<double>{ 2.0, 1.0, 0.5 })
  {
    shadekit("nearest", d, false);
  }
  // (Quick too: a budget of 0.01 takes tricubic at half a voxel on the skull, and the choice is
  // judged against the rows.)
  for (double d : quick ? std::vector<double>{ 1.0, 0.5 } : std::vector<double>{ 2.0, 1.0, 0.5 })
  {
    shadekit("tricubic", d, false);
  }
  if (spec.Mode == "composite" && !quick)
  {
    // What early termination and empty-space skipping save together (they change no pixel).
    shadekit("trilinear", 1.0, false, false);
  }
  if (spec.Mode == "composite" && !spec.Shadows)
  {
    for (double d : quick ? std::vector<double>{ 2.0 } : std::vector<double>{ 2.0, 1.0 })
    {
      shadekit("trilinear", d, true);
    }
  }
  if (iso)
  {
    // Surface rendering of the same grid: flying edges at the same isovalue, Phong-shaded.
    Method m;
    m.Name = "mesh";
    m.Interpolation = "-";
    m.Distance = 0.0;
    m.Make = [](vtkImageData* grid, vtkVolumeProperty* property, double)
    {
      vtkNew<vtkShadeKitImageIsosurface> surface;
      surface->SetInputData(grid);
      surface->SetIsoValue(property->GetIsoSurfaceValues()->GetValue(0));
      surface->Update();
      vtkNew<vtkShadeKitPolyDataMapper> mapper;
      mapper->SetInputData(surface->GetOutput());
      mapper->SetShadingModelToPhong();
      mapper->ScalarVisibilityOff();
      mapper->SetShininess(property->GetSpecularPower());
      auto actor = vtkSmartPointer<vtkActor>::New();
      actor->SetMapper(mapper);
      double c[3];
      property->GetRGBTransferFunction()->GetColor(property->GetIsoSurfaceValues()->GetValue(0), c);
      vtkProperty* p = actor->GetProperty();
      p->SetColor(c);
      p->SetAmbient(property->GetAmbient());
      p->SetDiffuse(property->GetDiffuse());
      p->SetSpecular(property->GetSpecular());
      p->SetSpecularColor(1, 1, 1);
      p->SetSpecularPower(property->GetSpecularPower());
      p->SetInterpolationToPhong();
      return vtkSmartPointer<vtkProp>(actor);
    };
    methods.push_back(m);
  }
  Method automatic;
  automatic.Name = "auto";
  automatic.Interpolation = "auto";
  automatic.Distance = 0.0;
  automatic.Make = [budget, &spec](vtkImageData* grid, vtkVolumeProperty* property, double)
  {
    vtkNew<vtkShadeKitVolumeRayCastMapper> mapper;
    mapper->SetInputData(grid);
    mapper->SetBlendMode(BlendModeOf(spec.Mode));
    mapper->AutomaticSamplingOn();
    mapper->SetErrorBudget(budget);
    mapper->SetShadows(spec.Shadows);
    property->SetInterpolationTypeToLinear();
    auto volume = vtkSmartPointer<vtkVolume>::New();
    volume->SetMapper(mapper);
    volume->SetProperty(property);
    return vtkSmartPointer<vtkProp>(volume);
  };
  methods.push_back(automatic);
  return methods;
}
} // namespace

std::vector<VolumeSpec> VolumeMatrix(bool quick)
{
  if (quick)
  {
    return { { "phantom64_maximum_128", "", 64, "maximum", false, 128 },
             { "phantom64_isosurface_128", "", 64, "isosurface", true, 128 },
             { "skull_composite_128", "cgal/skull_2.9.inr", 0, "composite", true, 128 } };
  }
  return { { "phantom128_maximum_512", "", 128, "maximum", false, 512 },
           { "phantom128_average_512", "", 128, "average", false, 512 },
           { "phantom128_isosurface_512", "", 128, "isosurface", true, 512 },
           { "skull_composite_512", "cgal/skull_2.9.inr", 0, "composite", true, 512 },
           { "skull_shadows_256", "cgal/skull_2.9.inr", 0, "composite", true, 256, true },
           { "liver_composite_512", "cgal/liver.inr.gz", 0, "composite", false, 512 } };
}

std::vector<VolumeRow> MeasureVolume(const VolumeSpec& spec, const std::string& externalData, double budget, int frames,
                                     std::string& error)
{
  const vtkSmartPointer<vtkImageData> grid = Grid(spec, externalData, error);
  if (!grid)
  {
    return {};
  }
  const double voxel = SmallestSpacing(grid);
  const Look look = LookOf(spec, voxel);
  vtkNew<vtkRenderWindow> window; // the headless EGL window, through ShadeKit's factory
  window->SetSize(spec.Size, spec.Size);
  window->SetMultiSamples(0);

  // The reference: closed form for the phantom; else ShadeKit's ray caster at an eighth of a
  // voxel, tricubic, with exactly the lights and camera of the rows.
  std::vector<float> reference;
  {
    vtkNew<vtkRenderer> renderer;
    AddLight(renderer);
    PlaceCamera(renderer, grid);
    vtkNew<vtkVolumeProperty> property;
    ApplyLook(property, look, spec);
    window->AddRenderer(renderer);
    // A headlight follows the camera once a frame starts: place it now, as a render would.
    renderer->UpdateLightsGeometryToFollowCamera();
    if (spec.File.empty())
    {
      reference = PhantomReference(spec, grid, look, renderer, property);
    }
    else
    {
      vtkNew<vtkShadeKitVolumeRayCastMapper> mapper;
      mapper->SetInputData(grid);
      mapper->SetBlendMode(BlendModeOf(spec.Mode));
      mapper->SetSampleDistance(voxel / 8.0);
      mapper->TricubicOn();
      mapper->SetShadows(spec.Shadows);
      vtkNew<vtkVolume> volume;
      volume->SetMapper(mapper);
      volume->SetProperty(property);
      if (!mapper->RenderImage(renderer, volume, nullptr))
      {
        error = spec.Name + ": reference: " + mapper->GetErrorMessage();
        return {};
      }
      reference = mapper->GetLastImage().RGBA;
    }
    window->RemoveRenderer(renderer);
  }

  std::vector<VolumeRow> rows;
  std::vector<float> rayCast; // ShadeKit's trilinear image at one voxel, for the mesh's comparison
  const bool quick = spec.Size <= 128;
  for (const Method& method : MethodsFor(spec, quick, budget))
  {
    vtkNew<vtkRenderer> renderer;
    renderer->SetBackground(0, 0, 0);
    AddLight(renderer);
    PlaceCamera(renderer, grid);
    vtkNew<vtkVolumeProperty> property;
    ApplyLook(property, look, spec);
    const double heapBefore = HeapInUse();
    const auto began = std::chrono::steady_clock::now();
    vtkSmartPointer<vtkProp> prop = method.Make(grid, property, voxel); // (an isosurface: the mesh)
    const double making = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - began).count();
    renderer->AddViewProp(prop);
    window->AddRenderer(renderer);
    vtkNew<vtkFloatArray> pixels;
    VolumeRow row;
    const FrameTimes times =
      TimeFrames(window, spec.Size, frames, pixels, [&]() { row.HeapBytes = std::max(0.0, HeapInUse() - heapBefore); });
    row.First = making + times.First;
    row.Median = times.Median;
    row.Min = times.Min;
    row.Max = times.Max;
    row.Volume = spec.Name;
    row.Shadows = spec.Shadows;
    row.Method = method.Name;
    row.Interpolation = method.Interpolation;
    row.SampleDistance = method.Distance;
    row.Width = row.Height = spec.Size;
    if (method.Name == "auto")
    {
      auto* volume = vtkVolume::SafeDownCast(prop);
      auto* mapper = vtkShadeKitVolumeRayCastMapper::SafeDownCast(volume->GetMapper());
      const auto& chosen = mapper->GetLastChoice().Chosen;
      row.SampleDistance = chosen.SampleDistance / voxel;
      row.Chose = InterpolationName(chosen.Interpolation) + " " + std::to_string(row.SampleDistance).substr(0, 5);
    }
    Errors(pixels, reference, row);
    // Volume against surface at the same isovalue: the two images compared with each other.
    std::vector<float> image(pixels->GetPointer(0), pixels->GetPointer(0) + pixels->GetNumberOfValues());
    if (method.Name == "shadekit" && method.Interpolation == "trilinear" && method.Distance == 1.0)
    {
      rayCast = image;
      for (size_t p = 3; p < rayCast.size(); p += 4)
      {
        rayCast[p] = rayCast[p - 1] + rayCast[p - 2] + rayCast[p - 3] > Covered ? 1.0f : 0.0f; // its footprint
      }
    }
    if (method.Name == "mesh" && !rayCast.empty())
    {
      VolumeRow difference;
      vtkNew<vtkFloatArray> mesh;
      mesh->SetNumberOfComponents(4);
      mesh->SetArray(image.data(), static_cast<vtkIdType>(image.size()), 1);
      Errors(mesh, rayCast, difference);
      row.FromRayCast = difference.Rmse;
    }
    window->RemoveRenderer(renderer);
    rows.push_back(row);
  }
  return rows;
}

VolumeReport::VolumeReport(int frames, double budget)
  : Budget(budget)
{
  this->Csv << "volume,method,interpolation,sample_distance_voxels,chose,width,height,ms_median,ms_min,ms_max,"
               "first_ms,heap_bytes,rmse,max_error,baseline\n";
  this->Markdown
    << "# shadekit bench: volumes\n\nFrame times in ms (median of " << frames
    << " warm frames; first: the first frame, with the mapper's set-up), heap held after the first "
       "frame, errors (RMSE and maximum of the colour over the volume's footprint) against the "
       "phantom's closed form or ShadeKit at 1/8 voxel, tricubic; baseline: VTK's fixed-point mapper "
       "at one voxel. Sample distances in voxels of the smallest spacing. Automatic choice within "
    << budget
    << ".\n\n| volume | method | interpolation | distance | ms | x fixed-point | first ms | heap MB | RMSE | "
       "max |\n|---|---|---|---|---|---|---|---|---|---|\n";
}

void VolumeReport::Add(std::vector<VolumeRow>& rows)
{
  if (rows.empty())
  {
    return;
  }
  ++this->Volumes;
  const VolumeRow* baseline = nullptr;
  const VolumeRow* shadekitOne = nullptr;
  for (const VolumeRow& r : rows)
  {
    if (r.Method == "vtk-fixed-point" && r.SampleDistance == 1.0)
    {
      baseline = &r;
    }
    if (r.Method == "shadekit" && r.Interpolation == "trilinear" && r.SampleDistance == 1.0)
    {
      shadekitOne = &r;
    }
  }
  if (!baseline)
  {
    baseline = shadekitOne;
  }
  for (VolumeRow& r : rows)
  {
    r.Baseline = baseline ? baseline->Median : 0.0;
    this->Csv << r.Volume << "," << r.Method << "," << r.Interpolation << "," << r.SampleDistance << "," << r.Chose
              << "," << r.Width << "," << r.Height << "," << r.Median << "," << r.Min << "," << r.Max << "," << r.First
              << "," << r.HeapBytes << "," << r.Rmse << "," << r.MaxError << "," << r.Baseline << "\n";
    this->Markdown << "| " << r.Volume << " | " << r.Method << (r.Chose.empty() ? "" : " (" + r.Chose + ")") << " | "
                   << r.Interpolation << " | " << r.SampleDistance << " | " << std::fixed << std::setprecision(1)
                   << r.Median << " | " << std::setprecision(2) << (r.Baseline > 0 ? r.Median / r.Baseline : 0.0)
                   << " | " << std::setprecision(1) << r.First << " | " << r.HeapBytes / 1e6 << " | "
                   << std::setprecision(4) << r.Rmse << " | " << r.MaxError << " |\n"
                   << std::defaultfloat;
  }
  for (const VolumeRow& r : rows)
  {
    if (shadekitOne && r.Method == "shadekit unaccelerated" && shadekitOne->Median > 0)
    {
      this->Saved.emplace_back(r.Volume, r.Median / shadekitOne->Median);
    }
    if (r.FromRayCast >= 0)
    {
      this->MeshAgainstVolume.emplace_back(r.Volume, r.FromRayCast);
    }
  }
  // (Not where ShadeKit casts shadows: VTK 9.1's fixed-point mapper has none, so it does less.)
  if (baseline && shadekitOne && baseline != shadekitOne && !shadekitOne->Shadows)
  {
    this->FixedPoint.push_back(shadekitOne->Median / baseline->Median);
    if (shadekitOne->Rmse < baseline->Rmse)
    {
      this->Better.push_back(rows.front().Volume);
    }
  }
  // The automatic choice against the cheapest ShadeKit row within the budget.
  const VolumeRow& automatic = rows.back();
  const VolumeRow* cheapest = nullptr;
  for (const VolumeRow& r : rows)
  {
    if (r.Method.rfind("shadekit", 0) == 0 && r.Rmse <= this->Budget && (!cheapest || r.Median < cheapest->Median))
    {
      cheapest = &r;
    }
  }
  if (cheapest)
  {
    ++this->Judged;
    this->Met += automatic.Rmse <= this->Budget ? 1 : 0;
    this->Ratios.push_back(automatic.Median / cheapest->Median);
  }
}

bool VolumeReport::Write(const std::string& folder, std::string& error) const
{
  return vtkShadeKitOutputFile::WriteWhole(folder + "/volumes.csv", this->Csv.str(), error) &&
    vtkShadeKitOutputFile::WriteWhole(folder + "/volumes.md", this->Markdown.str(), error);
}

void VolumeReport::PrintSummary(std::ostream& out, const std::string& folder) const
{
  const auto median = [](std::vector<double> v)
  {
    std::sort(v.begin(), v.end());
    return v.empty() ? 0.0 : v[v.size() / 2];
  };
  out << "wrote " << folder << "/volumes.csv and " << folder << "/volumes.md (" << this->Volumes << " volumes)\n";
  out << std::fixed << std::setprecision(2) << "volumes: ShadeKit trilinear at one voxel takes "
      << median(this->FixedPoint) << " of VTK's fixed-point time (median of " << this->FixedPoint.size()
      << "), with the smaller error on " << this->Better.size() << " of them\n";
  for (const auto& [volume, factor] : this->Saved)
  {
    out << "volumes: early termination and empty-space skipping make " << volume << " " << factor
        << " times faster (the same image)\n";
  }
  for (const auto& [volume, rmse] : this->MeshAgainstVolume)
  {
    out << "volumes: " << volume << ": the mesh and the ray-cast isosurface differ by an RMSE of "
        << std::setprecision(4) << rmse << std::setprecision(2) << "\n";
  }
  out << "volumes auto: budget met on " << this->Met << " of " << this->Judged
      << " volumes that have a ShadeKit row within it; cost ratio " << median(this->Ratios)
      << " (median, against the cheapest such row)\n"
      << std::defaultfloat;
}
} // namespace shadekit::bench
