#include "vtkShadeKitRayTracer.h"

#include "vtkShadeKitLightingFormulas.h"
#include "vtkShadeKitPathIntegrator.h"
#include "vtkShadeKitRaySceneGeometry.h"
#include "vtkShadeKitWhittedIntegrator.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <memory>
#include <mutex>
#include <thread>

using namespace vtkShadeKitGLSL;

namespace
{
constexpr int TileSize = 16;

// The camera's frame and the ray through a point of the image plane.
struct CameraRays
{
  explicit CameraRays(const vtkShadeKitRayScene& scene)
    : Scene(scene)
  {
    const auto& c = scene.View;
    this->Forward = sk_normalize_or(c.FocalPoint - c.Position, vec3(0.0, 0.0, -1.0));
    this->Right = sk_normalize_or(cross(this->Forward, c.ViewUp), vec3(1.0, 0.0, 0.0));
    this->Up = cross(this->Right, this->Forward);
    const double aspect = static_cast<double>(scene.Width) / scene.Height;
    const double halfHeight =
      c.Parallel ? c.ParallelScale : std::tan(0.5 * c.ViewAngle * vtkShadeKitRandom::Pi / 180.0);
    this->HalfWidth = halfHeight * aspect;
    this->HalfHeight = halfHeight;
  }
  vtkShadeKitRayAccelerator::Ray At(double x, double y) const
  {
    // (x, y) in pixels from the bottom-left corner.
    const double sx = (2.0 * x / this->Scene.Width - 1.0) * this->HalfWidth;
    const double sy = (2.0 * y / this->Scene.Height - 1.0) * this->HalfHeight;
    vtkShadeKitRayAccelerator::Ray ray;
    if (this->Scene.View.Parallel)
    {
      ray.Origin = this->Scene.View.Position + this->Right * sx + this->Up * sy;
      ray.Direction = this->Forward;
    }
    else
    {
      ray.Origin = this->Scene.View.Position;
      ray.Direction = normalize(this->Forward + this->Right * sx + this->Up * sy);
    }
    return ray;
  }
  const vtkShadeKitRayScene& Scene;
  vec3 Forward, Right, Up;
  double HalfWidth = 1.0, HalfHeight = 1.0;
};
} // namespace

bool vtkShadeKitRayTracer::Render(const vtkShadeKitRayScene& scene, const Settings& settings, std::vector<float>& rgba)
{
  this->Error.clear();
  this->Stats = Statistics();
  if (scene.Width < 1 || scene.Height < 1 || scene.Width > MaxImageSide || scene.Height > MaxImageSide)
  {
    this->Error = "an image of " + std::to_string(scene.Width) + " x " + std::to_string(scene.Height) +
      " pixels: each side must be from 1 to " + std::to_string(MaxImageSide);
    return false;
  }
  if (settings.SamplesPerPixel < 1 || settings.SamplesPerPixel > MaxSamplesPerPixel)
  {
    this->Error = "samples per pixel must be from 1 to " + std::to_string(MaxSamplesPerPixel) + ", not " +
      std::to_string(settings.SamplesPerPixel);
    return false;
  }
  if (settings.MaxDepth < 1 || settings.MaxDepth > MaxDepthLimit)
  {
    this->Error = "the maximum depth must be from 1 to " + std::to_string(MaxDepthLimit) + ", not " +
      std::to_string(settings.MaxDepth);
    return false;
  }
  if (settings.AreaLightSamples < 1 || settings.AreaLightSamples > 4096)
  {
    this->Error = "area light samples must be from 1 to 4096";
    return false;
  }
  const auto& c = scene.View;
  if (!std::isfinite(c.Position.x + c.Position.y + c.Position.z + c.FocalPoint.x + c.FocalPoint.y + c.FocalPoint.z) ||
      length(c.FocalPoint - c.Position) == 0.0 || (!c.Parallel && !(c.ViewAngle > 0.0 && c.ViewAngle < 180.0)) ||
      (c.Parallel && !(c.ParallelScale > 0.0)))
  {
    this->Error = "the camera has no view (position, focal point, view angle or parallel scale)";
    return false;
  }

  const auto start = std::chrono::steady_clock::now();
  vtkShadeKitRaySceneGeometry geometry;
  if (!geometry.Build(scene))
  {
    this->Error = geometry.GetError();
    return false;
  }
  std::unique_ptr<vtkShadeKitRayIntegrator> integrator;
  if (settings.Integrator == Method::Whitted)
  {
    integrator.reset(new vtkShadeKitWhittedIntegrator(geometry, settings.MaxDepth, settings.AreaLightSamples));
  }
  else
  {
    integrator.reset(new vtkShadeKitPathIntegrator(geometry, settings.MaxDepth));
  }
  const CameraRays camera(scene);

  const int tilesX = (scene.Width + TileSize - 1) / TileSize;
  const int tilesY = (scene.Height + TileSize - 1) / TileSize;
  const int tiles = tilesX * tilesY;
  std::vector<float> image(static_cast<size_t>(scene.Width) * scene.Height * 4, 0.0f);
  std::atomic<int> nextTile{ 0 };
  std::atomic<int> doneTiles{ 0 };
  std::atomic<bool> stopped{ false };
  // The caller's thread sleeps until the last tile is done (or a progress report is due).
  std::mutex finishing;
  std::condition_variable finished;
  const int spp = settings.SamplesPerPixel;
  const int grid = static_cast<int>(std::lround(std::sqrt(static_cast<double>(spp))));
  const bool stratified = grid * grid == spp && spp > 1 && !settings.PixelCentres;
  const bool jittered = spp > 1 && !settings.PixelCentres;

  auto work = [&]()
  {
    for (;;)
    {
      if (settings.Abort && settings.Abort->load())
      {
        stopped = true;
        return;
      }
      const int tile = nextTile++;
      if (tile >= tiles)
      {
        return;
      }
      const int x0 = (tile % tilesX) * TileSize, y0 = (tile / tilesX) * TileSize;
      for (int y = y0; y < std::min(y0 + TileSize, scene.Height); ++y)
      {
        for (int x = x0; x < std::min(x0 + TileSize, scene.Width); ++x)
        {
          // A tile of thousands of samples a pixel takes seconds: an abort stops at the next pixel.
          if (stopped.load(std::memory_order_relaxed))
          {
            return;
          }
          const std::uint64_t pixel = static_cast<std::uint64_t>(y) * scene.Width + x;
          vtkShadeKitRandom::Generator random(vtkShadeKitRandom::Hash(settings.Seed, pixel), pixel);
          vec3 sum(0.0);
          for (int s = 0; s < spp; ++s)
          {
            double dx = 0.5, dy = 0.5;
            if (stratified)
            {
              dx = ((s % grid) + random.Uniform()) / grid;
              dy = ((s / grid) + random.Uniform()) / grid;
            }
            else if (jittered)
            {
              dx = random.Uniform();
              dy = random.Uniform();
            }
            const auto ray = camera.At(x + dx, y + dy);
            sum += integrator->Radiance(ray, camera.Forward, random, s);
          }
          float* p = &image[4 * pixel];
          p[0] = static_cast<float>(sum.x / spp);
          p[1] = static_cast<float>(sum.y / spp);
          p[2] = static_cast<float>(sum.z / spp);
          p[3] = 1.0f; // opaque, as the raster renderer's frame
        }
      }
      ++doneTiles;
      if (doneTiles.load() == tiles)
      {
        std::lock_guard<std::mutex> lock(finishing);
        finished.notify_all();
      }
    }
  };

  int threads = settings.Threads > 0 ? settings.Threads : static_cast<int>(std::thread::hardware_concurrency());
  threads = std::max(1, std::min(threads, tiles));
  std::vector<std::thread> pool;
  for (int t = 0; t < threads; ++t)
  {
    pool.emplace_back(work);
  }
  // The caller's thread reports progress while the pool works, and wakes as soon as it is done.
  while (doneTiles.load() < tiles && !stopped.load())
  {
    {
      std::unique_lock<std::mutex> lock(finishing);
      finished.wait_for(lock, std::chrono::milliseconds(100),
                        [&]() { return doneTiles.load() == tiles || stopped.load(); });
    }
    if (settings.Progress)
    {
      settings.Progress(static_cast<double>(doneTiles.load()) / tiles);
    }
    if (settings.Abort && settings.Abort->load())
    {
      stopped = true;
    }
  }
  for (auto& thread : pool)
  {
    thread.join();
  }
  if (stopped.load() || (settings.Abort && settings.Abort->load()))
  {
    this->Error = "aborted";
    return false;
  }
  for (size_t i = 0; i < image.size(); ++i)
  {
    if (!std::isfinite(image[i]))
    {
      const size_t pixel = i / 4;
      this->Error = "pixel (" + std::to_string(pixel % scene.Width) + ", " + std::to_string(pixel / scene.Width) +
        ") is not finite";
      return false;
    }
  }
  if (settings.Progress)
  {
    settings.Progress(1.0);
  }
  rgba.swap(image);
  this->Stats.Seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  this->Stats.Threads = threads;
  this->Stats.CameraRays = static_cast<std::uint64_t>(scene.Width) * scene.Height * spp;
  return true;
}
