/**
 * @file vtkShadeKitSceneDescription.h
 * @brief What a scene file says, validated, with every default filled in (plain data, no VTK).
 *
 * Key names and defaults are those of Data/Scenes/README.md; OpenGL's defaults where OpenGL has one.
 * Coordinates are world coordinates; angles are degrees; colours are linear RGB (values above 1
 * are allowed: lights may be HDR).
 */
#ifndef vtkShadeKitSceneDescription_h
#define vtkShadeKitSceneDescription_h

#include "vtkShadeKitPathPolicy.h" // for the folders a scene may read

#include <array>
#include <map>
#include <set>
#include <string>
#include <vector>

using vtkShadeKitColor = std::array<double, 3>;
using vtkShadeKitVector = std::array<double, 3>;

struct vtkShadeKitSceneDescription
{
  struct Image
  {
    int Width = 512;
    int Height = 512;
    vtkShadeKitColor Background{ { 0.0, 0.0, 0.0 } };
    int MultiSamples = 0; // VTK's own default is 8, which costs 3-5x on llvmpipe
  };

  struct Camera
  {
    bool Given = false; // no "camera": VTK's ResetCamera() frames every object
    vtkShadeKitVector Position{ { 0.0, 0.0, 5.0 } };
    vtkShadeKitVector FocalPoint{ { 0.0, 0.0, 0.0 } };
    vtkShadeKitVector ViewUp{ { 0.0, 1.0, 0.0 } };
    double ViewAngle = 30.0;
    bool HasClippingRange = false;
    double ClippingRange[2] = { 0.01, 1000.0 };
    bool Parallel = false;
    double ParallelScale = 1.0;
  };

  struct Lighting
  {
    vtkShadeKitColor GlobalAmbient{ { 0.2, 0.2, 0.2 } }; // GL_LIGHT_MODEL_AMBIENT
    bool LocalViewer = false;                            // GL_LIGHT_MODEL_LOCAL_VIEWER
    std::string Attenuation = "opengl";                  // "opengl" | "lecture"
  };

  struct Light
  {
    std::string Type = "directional"; // "directional" | "point" | "spot" | "headlight"
    vtkShadeKitVector Position{ { 0.0, 0.0, 1.0 } };
    vtkShadeKitVector Direction{ { 0.0, 0.0, -1.0 } }; // the direction the light travels
    vtkShadeKitColor Ambient{ { 0.0, 0.0, 0.0 } };
    vtkShadeKitColor Diffuse{ { 1.0, 1.0, 1.0 } };
    vtkShadeKitColor Specular{ { 1.0, 1.0, 1.0 } };
    std::array<double, 3> Attenuation{ { 1.0, 0.0, 0.0 } }; // c0, c1, c2
    double SpotCutoff = 180.0;
    double SpotExponent = 0.0;
  };

  struct Material
  {
    vtkShadeKitColor Ambient{ { 0.2, 0.2, 0.2 } };
    vtkShadeKitColor Diffuse{ { 0.8, 0.8, 0.8 } };
    vtkShadeKitColor Specular{ { 0.0, 0.0, 0.0 } };
    vtkShadeKitColor Emission{ { 0.0, 0.0, 0.0 } };
    double Shininess = 0.0;
    double Opacity = 1.0;
    // Cook-Torrance only
    std::string Fresnel = "exact"; // "exact" | "schlick"
    double IndexOfRefraction = 1.5;
    double Roughness = 0.5;
    double Metallic = 0.0;
    std::set<std::string> Given; // keys the scene set explicitly (a mesh's .mtl fills the others)
  };

  struct Transform
  {
    vtkShadeKitVector Translate{ { 0.0, 0.0, 0.0 } };
    double RotateAngle = 0.0; // degrees about RotateAxis, as glRotate
    vtkShadeKitVector RotateAxis{ { 0.0, 0.0, 1.0 } };
    vtkShadeKitVector Scale{ { 1.0, 1.0, 1.0 } };
  };

  // How an object's normals are made (the "normals" key); absent: the file's or the source's,
  // else computed as by Newell's method, angle-weighted, split at 30 degrees.
  struct Normals
  {
    bool Given = false;
    std::string Method = "newell";   // "file" | "triangle" | "newell" | "three_vertex"
    std::string Weighting = "angle"; // "uniform" | "area" | "angle"
    double FeatureAngle = -1.0;      // degrees; < 0: no splitting
  };

  struct Object
  {
    std::string Name;
    std::string Mesh;        // absolute path, empty for a source
    std::string SourceType;  // "sphere" | "plane" | "cube" | "cylinder" | "torus"
    std::map<std::string, std::vector<double>> SourceParameters; // filled with defaults
    Material Surface;
    std::string Shading = "gouraud"; // "constant" | "flat" | "gouraud" | "phong" | "auto"
    double ErrorBudget = 0.01;       // "auto": the RMSE the choice must stay within
    std::string Reflection = "blinn"; // "phong" | "blinn" | "lambert" | "cook-torrance"
    std::string FlatRule = "centroid"; // "centroid" | "provoking-vertex"
    std::string Interpolation = "perspective"; // "perspective" | "screen-space"
    Normals Normal;
    Transform Placement;
  };

  std::string FileName; // where it was read from, for messages
  // Where the scene's files (meshes, and the files they name) may be read from: the scene's
  // folder and the data roots it names ("@cgal/..."), unless confinement is lifted.
  vtkShadeKitPathPolicy Files;
  Image Output;
  Camera View;
  Lighting Model;
  bool LightsGiven = false; // no "lights": one headlight, as OpenGL's default GL_LIGHT0
  std::vector<Light> Lights;
  std::vector<Object> Objects;
};

#endif
