// shadekit bench: the shapes of the study. The sphere and the torus tessellated and exact, and
// the real meshes at their Loop levels.
#ifndef shadekitBenchShapes_h
#define shadekitBenchShapes_h

#include "shadekitBenchScene.h"

#include "vtkShadeKitGLSLMath.h"
#include "vtkSmartPointer.h"

#include <string>

class vtkPolyData;

namespace shadekit::bench
{
using vtkShadeKitGLSL::vec3;

constexpr double SphereRadius = 1.0;
constexpr double TorusRingRadius = 1.0; // from the axis to the middle of the tube
constexpr double TorusTubeRadius = 0.4;
// A real mesh's reference: its finest tessellation, this many Loop levels.
constexpr int ReferenceLoopLevels = 3;

// The mesh a run draws: the sphere or torus at spec.Resolution segments around, or the real mesh
// at spec.Resolution Loop levels.
vtkSmartPointer<vtkPolyData> Tessellation(const SceneSpec& spec);

// A real mesh (libcgal-demo's), centred, scaled to a bounding radius of 1, Loop-subdivided
// `levels` times, with ShadeKit's normals (sharp edges kept sharp); an empty mesh where the build
// did not extract it. Made once per name and level.
vtkPolyData* RealMesh(const std::string& name, int levels);

// The exact sphere or torus seen from +z at (x, y): its point and normal, false where there is none.
bool ExactSurface(const std::string& shape, double x, double y, vec3& point, vec3& normal);
} // namespace shadekit::bench

#endif
