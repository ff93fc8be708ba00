// shadekit bench: what one scene of the study is, and the camera, lights and material that the
// runs and the reference both use.
#ifndef shadekitBenchScene_h
#define shadekitBenchScene_h

#include "vtkShadeKitMaterial.h"

#include <string>

class vtkCamera;
class vtkProperty;
class vtkRenderer;

namespace shadekit::bench
{
using Reflection = vtkShadeKitMaterial::Reflection;

// The analytic shapes' names; any other shape is a real mesh (RealMesh()).
constexpr const char* SphereShape = "sphere";
constexpr const char* TorusShape = "torus";

// The camera sits at (0, 0, Eye), looking down -z, parallel projection.
constexpr double Eye = 5.0;

struct SceneSpec
{
  std::string Shape; // SphereShape, TorusShape or a real mesh's name
  int Resolution;    // the sphere's and torus's segments around; a real mesh's Loop levels
  double Shininess;
  int Lights;
  Reflection Model;
  int Size;    // the image is Size x Size pixels
  int Samples; // multisampling; 0: none

  std::string Name() const; // e.g. sphere64_n10_l1_blinn_256, torus48_n100_l4_blinn_512_msaa4
  double Scale() const;     // half the view's height
  bool IsMesh() const;
};

// The camera of every run and of the reference: at (0, 0, Eye), framing the shape.
void PlaceCamera(vtkCamera* camera, const SceneSpec& spec);

// `count` lights around the shape: directional, point and spot in turn, their total the same.
void AddLights(vtkRenderer* renderer, int count);

// The material's colours, in vtkProperty.
void SetMaterial(vtkProperty* property, double shininess);

// What of the material vtkProperty does not hold: the reflection model and Cook-Torrance's
// parameters (Schlick's Fresnel for glass, roughness 0.3), for the renders and the reference alike.
vtkShadeKitMaterial PhysicalMaterial(const SceneSpec& spec);
} // namespace shadekit::bench

#endif
