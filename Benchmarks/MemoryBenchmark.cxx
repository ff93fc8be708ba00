// Peak memory of `shadekit render` on a large mesh, against the memory the mesh itself needs.
//
// The mesh: a smooth height field of N x N vertices and 2 (N - 1)^2 triangles, written as a
// binary PLY (float x y z, uchar-int faces) without normals, the common case of scanned data: the
// render reads it, computes its normals (ShadeKit's defaults: Newell, angle-weighted, split at
// 30 degrees) and draws it at 64x64. Each benchmark runs `shadekit render` as a child process and
// reads its peak resident memory (getrusage RUSAGE_CHILDREN, ru_maxrss), so the figure is the
// whole program's: reader, normals, mapper, the driver's copy of the buffers.
//
// What the mesh needs: its points and normals as floats (24 bytes a point) and its triangles as
// 32-bit ids with their offsets (16 bytes a triangle): what a VTK pipeline must hold to draw it.
// Reported: peak_MiB, mesh_MiB, ratio = (peak - the same render of a 2-triangle mesh) / mesh,
// and the render's wall time. The goal of the hostile-input work: ratio <= 2. With prepare=1 the
// child only reads the mesh and computes its normals (no OpenGL): ShadeKit's own share, without
// the driver's copies of the buffers and its work during the draw (llvmpipe keeps them in RAM).
#include "vtkNew.h"
#include "vtkRenderer.h"
#include "vtkShadeKitScene.h"

#include <benchmark/benchmark.h>

#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

namespace
{
std::string Shadekit()
{
  // The shadekit beside this benchmark (build/bin).
  char self[4096];
  const ssize_t n = readlink("/proc/self/exe", self, sizeof(self) - 1);
  std::string dir = n > 0 ? std::string(self, static_cast<size_t>(n)) : std::string("./x");
  return dir.substr(0, dir.find_last_of('/')) + "/shadekit";
}

std::string TempFolder()
{
  static const std::string folder = []
  {
    std::string pattern = "/tmp/shadekit-memory-XXXXXX";
    if (!mkdtemp(&pattern[0]))
    {
      std::perror("mkdtemp");
      std::exit(1);
    }
    return pattern;
  }();
  return folder;
}

// A binary little-endian PLY of an N x N height field (with its analytic normals when asked);
// returns its path.
std::string WriteHeightField(int n, bool normals = false)
{
  const std::string path = TempFolder() + "/field" + std::to_string(n) + (normals ? "n" : "") + ".ply";
  if (access(path.c_str(), R_OK) == 0)
  {
    return path;
  }
  FILE* out = std::fopen(path.c_str(), "wb");
  const long long vertices = static_cast<long long>(n) * n;
  const long long triangles = 2ll * (n - 1) * (n - 1);
  std::fprintf(out,
               "ply\nformat binary_little_endian 1.0\nelement vertex %lld\nproperty float x\nproperty float y\n"
               "property float z\n%selement face %lld\nproperty list uchar int vertex_indices\nend_header\n",
               vertices, normals ? "property float nx\nproperty float ny\nproperty float nz\n" : "", triangles);
  const size_t stride = normals ? 6 : 3;
  std::vector<float> row(static_cast<size_t>(n) * stride);
  for (int j = 0; j < n; ++j)
  {
    for (int i = 0; i < n; ++i)
    {
      const float x = static_cast<float>(i) / (n - 1) * 2 - 1, y = static_cast<float>(j) / (n - 1) * 2 - 1;
      float* v = &row[static_cast<size_t>(i) * stride];
      v[0] = x;
      v[1] = y;
      v[2] = 0.1f * std::sin(3 * x) * std::cos(3 * y);
      if (normals)
      {
        // -dz/dx, -dz/dy, 1, normalised
        const float dx = 0.3f * std::cos(3 * x) * std::cos(3 * y), dy = -0.3f * std::sin(3 * x) * std::sin(3 * y);
        const float length = std::sqrt(dx * dx + dy * dy + 1);
        v[3] = -dx / length;
        v[4] = -dy / length;
        v[5] = 1 / length;
      }
    }
    std::fwrite(row.data(), sizeof(float), row.size(), out);
  }
  std::vector<unsigned char> faces(static_cast<size_t>(n - 1) * 2 * 13);
  for (int j = 0; j + 1 < n; ++j)
  {
    unsigned char* p = faces.data();
    for (int i = 0; i + 1 < n; ++i)
    {
      const std::int32_t a = j * n + i, b = a + 1, c = a + n, d = c + 1;
      const std::int32_t quads[2][3] = { { a, b, d }, { a, d, c } };
      for (const auto& t : quads)
      {
        *p++ = 3;
        std::memcpy(p, t, 12);
        p += 12;
      }
    }
    std::fwrite(faces.data(), 1, faces.size(), out);
  }
  std::fclose(out);
  return path;
}

struct Run
{
  double PeakMiB = 0;
  double Seconds = 0;
  int Status = -1;
};

// Runs `shadekit render MESH -o OUT --size 64x64` and returns its peak resident memory.
Run Render(const std::string& mesh)
{
  const std::string output = TempFolder() + "/out.png";
  const auto start = std::chrono::steady_clock::now();
  const pid_t child = fork();
  if (child == 0)
  {
    unsetenv("DISPLAY");
    const std::string program = Shadekit();
    execl(program.c_str(), program.c_str(), "render", mesh.c_str(), "-o", output.c_str(), "--size", "64x64",
          static_cast<char*>(nullptr));
    _exit(127);
  }
  int status = 0;
  struct rusage usage;
  wait4(child, &status, 0, &usage);
  Run run;
  run.Seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  run.PeakMiB = usage.ru_maxrss / 1024.0; // kilobytes on Linux
  run.Status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return run;
}

// ShadeKit's own part, without OpenGL: the mesh read and given its normals (what `shadekit
// render` does before it draws), in a forked child.
Run Prepare(const std::string& mesh)
{
  const auto start = std::chrono::steady_clock::now();
  const pid_t child = fork();
  if (child == 0)
  {
    vtkNew<vtkShadeKitScene> scene;
    vtkNew<vtkRenderer> renderer;
    _exit(scene->LoadMesh(mesh) && scene->Populate(renderer) ? 0 : 2);
  }
  int status = 0;
  struct rusage usage;
  wait4(child, &status, 0, &usage);
  Run run;
  run.Seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  run.PeakMiB = usage.ru_maxrss / 1024.0;
  run.Status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return run;
}

void RenderLargePLY(benchmark::State& state)
{
  const int n = static_cast<int>(state.range(0));
  const bool normals = state.range(1) != 0;
  const std::string big = WriteHeightField(n, normals), tiny = WriteHeightField(2, normals);
  const double points = static_cast<double>(n) * n, triangles = 2.0 * (n - 1) * (n - 1);
  const double meshMiB = (points * 24 + triangles * 16) / (1024.0 * 1024.0);
  const bool prepareOnly = state.range(2) != 0;
  Run run, baseline;
  for (auto _ : state)
  {
    baseline = prepareOnly ? Prepare(tiny) : Render(tiny);
    run = prepareOnly ? Prepare(big) : Render(big);
    state.SetIterationTime(run.Seconds);
    if (run.Status != 0 || baseline.Status != 0)
    {
      state.SkipWithError("shadekit render failed");
      return;
    }
  }
  state.counters["triangles"] = triangles;
  state.counters["peak_MiB"] = run.PeakMiB;
  state.counters["baseline_MiB"] = baseline.PeakMiB;
  state.counters["mesh_MiB"] = meshMiB;
  state.counters["ratio"] = (run.PeakMiB - baseline.PeakMiB) / meshMiB;
  state.counters["render_s"] = run.Seconds;
}
} // namespace

// 2 (N-1)^2 triangles: 2e5, 2e6 and 2e7 (the last is the hostile-input issue's 20-million case);
// without normals in the file (ShadeKit computes them) and with them (reading and drawing only).
// prepare=1: reading and normals only (ShadeKit's part, without the OpenGL driver's copies).
BENCHMARK(RenderLargePLY)
  ->ArgsProduct({ { 317, 1001, 3163 }, { 0, 1 }, { 0, 1 } })
  ->ArgNames({ "n", "file_normals", "prepare" })
  ->Iterations(1)
  ->UseManualTime()
  ->Unit(benchmark::kSecond);

BENCHMARK_MAIN();
