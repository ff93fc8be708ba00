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

#include "vtkShadeKitLightingModel.h" // the core's enumerations the scene chooses from
#include "vtkShadeKitMaterial.h"
#include "vtkShadeKitPathPolicy.h"         // for the folders a scene may read
#include "vtkShadeKitTextureEnvironment.h" // the texture modes

#include <array>
#include <cstddef>
#include <map>
#include <set>
#include <string>
#include <utility>
#include <vector>

using vtkShadeKitColor = std::array<double, 3>;
using vtkShadeKitVector = std::array<double, 3>;

struct vtkShadeKitSceneDescription
{
  // The choices a scene makes; the core's own enumerations where it has one (reflection,
  // Fresnel, attenuation convention). Their names in the file are in vtkShadeKitSceneNames below.
  enum class LightType
  {
    Directional,
    Point,
    Spot,
    Headlight, // follows the camera (VTK's headlight)
    Area       // a shape that emits light (rectangle, disc, sphere): AreaShape
  };
  enum class AreaShape
  {
    Rectangle,
    Disc,
    Sphere
  };
  // Who makes the image ("renderer"): the scanline (OpenGL) path, or a CPU reference.
  enum class Renderer
  {
    Raster,    // OpenGL through VTK: the local model, shadow maps, blended transparency
    RayTrace,  // Whitted: shadow rays, mirror reflection, refraction, area lights sampled
    PathTrace, // Monte Carlo light transport: the unbiased reference
    Radiosity, // diffuse interreflection solved over patches, drawn with Gouraud shading
    Auto       // the cheapest of raster, raytrace and pathtrace within ErrorBudget of the reference
  };
  enum class FormFactorMethod
  {
    Hemicube,  // Cohen and Greenberg's hemicube, a z-buffer per shooting patch
    RayCasting // visibility and the point-to-disc form factor sampled by rays
  };
  enum class Shading
  {
    Constant,
    Flat,
    Gouraud,
    Phong,
    Auto // the cheapest model within the object's error budget
  };
  enum class FlatRule
  {
    Centroid,       // the face lit once at its centroid with its geometric normal
    ProvokingVertex // OpenGL's GL_FLAT: the last vertex lit with its own normal
  };
  enum class Interpolation
  {
    Perspective,
    ScreenSpace // the lecture's anomaly
  };
  enum class Culling
  {
    Auto, // a closed surface seen from outside drawn without its hidden faces (the same image)
    None  // every face drawn
  };
  enum class NormalMethod
  {
    File, // the mesh's own normals
    Triangle,
    Newell,
    ThreeVertex
  };
  enum class NormalWeighting
  {
    Uniform,
    Area,
    Angle
  };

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
    vtkShadeKitLightingModel::Attenuation Attenuation = vtkShadeKitLightingModel::Attenuation::OpenGL;
  };

  struct Light
  {
    LightType Type = LightType::Directional;
    vtkShadeKitVector Position{ { 0.0, 0.0, 1.0 } };
    vtkShadeKitVector Direction{ { 0.0, 0.0, -1.0 } }; // the direction the light travels
    vtkShadeKitColor Ambient{ { 0.0, 0.0, 0.0 } };
    vtkShadeKitColor Diffuse{ { 1.0, 1.0, 1.0 } };
    vtkShadeKitColor Specular{ { 1.0, 1.0, 1.0 } };
    std::array<double, 3> Attenuation{ { 1.0, 0.0, 0.0 } }; // c0, c1, c2
    double SpotCutoff = 180.0;
    double SpotExponent = 0.0;
    // "shadows": a shadow map (vtkShadeKitShadowMapPass). LightSize is a spot or point light's
    // disc diameter in world units, or a directional light's angular diameter in degrees; 0 is a
    // point source (hard shadows, softened only by the filter).
    struct Shadows
    {
      bool On = false;
      int MapSize = 2048;  // 0: "auto", a texel no wider than a pixel at the scene's centre
      double Filter = 1.0; // the percentage-closer filter's radius, in texels
      double LightSize = 0.0;
    } Shadow;
    // "area": centred at Position, it emits its Diffuse colour as radiance (what a camera sees
    // looking at it) from its side facing Direction; a sphere from all of it. Attenuation is the
    // physical inverse square of the distance, so the "attenuation" key is refused. The raster
    // renderer draws it as a light of the same power at its centre (see Data/Scenes/README.md).
    AreaShape Shape = AreaShape::Rectangle;
    std::array<double, 2> Size{ { 1.0, 1.0 } }; // rectangle: width, height; disc, sphere: diameter (twice)
    vtkShadeKitVector Up{ { 0.0, 0.0, 0.0 } };  // a rectangle's height direction; zero: chosen
  };

  // The CPU renderers' settings (top-level keys beside "renderer").
  struct GlobalIllumination
  {
    vtkShadeKitSceneDescription::Renderer Method = vtkShadeKitSceneDescription::Renderer::Raster;
    int SamplesPerPixel = 0;     // 0: the renderer's default (raytrace 1, pathtrace 64)
    int MaxDepth = 8;            // rays per path (reflections, refractions, bounces), 1 to 64
    unsigned long long Seed = 0; // 0 to 2^53: the CPU renderers' random numbers
    double ErrorBudget = 0.02;   // "auto": the RMSE allowed against the path-traced reference
  };
  // "radiosity": the radiosity renderer's solver.
  struct Radiosity
  {
    FormFactorMethod FormFactors = FormFactorMethod::Hemicube;
    int HemicubeResolution = 128; // the hemicube's top face, in cells
    int Rays = 64;                // ray casting: rays per receiving patch and shooter
    double PatchSize = 0.0;       // the longest edge of an initial patch; 0: a twentieth of the scene
    double Subdivision = 0.1;     // split where neighbouring radiosities differ by more than this share
    double Convergence = 1.0e-3;  // stop when the unshot energy is this share of the emitted
    int MaxIterations = 100000;   // shots
  };

  enum class TextureFilter
  {
    Nearest,
    Linear,     // bilinear, no mipmaps
    Mipmap,     // trilinear: bilinear in the two nearest mipmap levels
    Anisotropic // trilinear with up to 16 anisotropic samples, where the driver has them
  };
  enum class TextureWrap
  {
    Repeat,
    Clamp, // to the edge texels
    Mirror
  };
  enum class TextureCoordinates
  {
    Mesh, // the mesh's own (OBJ vt, PLY, glTF TEXCOORD_0, a source's)
    Planar,
    Cylindrical,
    Spherical
  };
  enum class ColourSpace
  {
    File, // what the image declares (else sRGB for integer samples, linear for floating-point)
    SRGB, // decoded to linear before lighting
    Linear
  };
  // An image on the surface ("material.texture").
  struct Texture
  {
    std::string File; // absolute path; empty: no texture
    vtkShadeKitTextureEnvironment::Mode Mode = vtkShadeKitTextureEnvironment::Mode::Modulate;
    TextureFilter Filter = TextureFilter::Mipmap;
    TextureWrap Wrap = TextureWrap::Repeat;
    TextureCoordinates Coordinates = TextureCoordinates::Mesh;
    ColourSpace Space = ColourSpace::File;
    std::array<double, 2> Scale{ { 1.0, 1.0 } }; // repeats along u and v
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
    vtkShadeKitMaterial::Fresnel Fresnel = vtkShadeKitMaterial::Fresnel::Exact;
    double IndexOfRefraction = 1.5;
    double Roughness = 0.5;
    double Metallic = 0.0;
    Texture Map;
    // A normal map ("material.normal_map"): tangent-space normals, its texels read as linear
    // data; Strength scales their tilt (VTK's NormalScale). Uses the texture's coordinates.
    Texture NormalMap;
    double NormalStrength = 1.0;
    // Thin-shell transparency ("thin_shell", Kay and Greenberg): the opacity at grazing angles
    // (< 0: none) and the exponent of the angle's term.
    double EdgeOpacity = -1.0;
    double ShellExponent = 2.0;
    // "vertex_colours": the mesh's own per-vertex colours (PLY red, green, blue) replace the
    // ambient and diffuse colours, and their alpha multiplies the opacity.
    bool VertexColours = false;
    // The CPU renderers' global effects: the share of light mirrored (perfect specular
    // reflection) and refracted (Snell's law, Fresnel, IndexOfRefraction), per channel; and
    // Beer's absorption coefficient inside the medium, per world unit. The raster renderer has
    // none of them (Opacity is its transparency: the lecture's linear blend).
    vtkShadeKitColor Reflectivity{ { 0.0, 0.0, 0.0 } };
    vtkShadeKitColor Transmission{ { 0.0, 0.0, 0.0 } };
    vtkShadeKitColor Absorption{ { 0.0, 0.0, 0.0 } };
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
    NormalMethod Method = NormalMethod::Newell;
    NormalWeighting Weighting = NormalWeighting::Angle;
    double FeatureAngle = -1.0; // degrees; < 0: no splitting
  };

  // A volume or isosurface object's grid: a volume file, or the Shepp-Logan phantom sampled.
  struct Grid
  {
    std::string File;                                       // absolute path; empty: the phantom
    std::array<int, 3> PhantomDimensions{ { 64, 64, 64 } }; // voxels along x, y, z
    double PhantomSize = 2.0;                               // the phantom's [-1, 1]^3 box, this wide
    int PhantomSupersampling = 1;                           // n^3 point samples averaged per voxel
    bool PhantomSlice = false;                              // one voxel thick, at PhantomSliceZ: an axial slice
    double PhantomSliceZ = 0.0;                             // in the phantom's [-1, 1] units
  };

  enum class VolumeMode
  {
    Composite,
    Maximum,
    Minimum,
    Average,
    Isosurface
  };
  enum class VolumeInterpolation
  {
    Nearest,
    Trilinear,
    Tricubic
  };

  // How a volume object is ray cast ("volume" key); the material's ambient, diffuse and specular
  // colours' first component, and its shininess, are the shading coefficients.
  struct Volume
  {
    std::vector<std::array<double, 4>> Colour;  // [scalar, r, g, b], scalars strictly increasing
    std::vector<std::array<double, 2>> Opacity; // [scalar, opacity], scalars strictly increasing
    double OpacityUnitDistance = 1.0;           // the slab thickness the opacities are for
    VolumeMode Mode = VolumeMode::Composite;
    double SampleDistance = 0.0; // world units; 0: half the smallest voxel spacing
    VolumeInterpolation Interpolation = VolumeInterpolation::Trilinear;
    bool Shade = true;
    double IsoValue = 0.0; // mode "isosurface"
    bool Jitter = false;
    bool PreIntegrated = false;
    bool Shadows = false;
    double ScatteringBlend = 0.0;
    double Anisotropy = 0.0;
  };

  enum class IsosurfaceMethod
  {
    FlyingEdges,
    MarchingCubes,
    CGALMesher
  };
  enum class IsosurfaceNormals
  {
    Mesh,
    Gradient
  };

  // How an isosurface object's mesh is extracted ("isosurface" key), then shaded as a mesh.
  struct Isosurface
  {
    bool ByLabel = false;    // a label map: each label's surface
    double IsoValue = 0.0;   // without labels
    std::vector<int> Labels; // with labels; empty: every label but 0
    IsosurfaceMethod Method = IsosurfaceMethod::FlyingEdges;
    int SmoothingIterations = 0; // windowed-sinc smoothing; 0: none
    IsosurfaceNormals Normals = IsosurfaceNormals::Mesh;
  };

  // How a surface's polygons are drawn ("representation"), the lecture's wireframe versus shaded.
  enum class Representation
  {
    Surface,
    Wireframe,       // the polygons' edges as lines, lit as the surface would be there
    Points,          // the vertices, lit
    SurfaceWithEdges // the lit surface with its polygons' edges drawn over it, unlit
  };

  enum class ObjectKind
  {
    Surface,   // a mesh file or a source
    Volume,    // a grid, ray cast
    Isosurface // a grid's isosurface, as a mesh
  };

  struct Object
  {
    std::string Name;
    ObjectKind Kind = ObjectKind::Surface;
    vtkShadeKitSceneDescription::Grid Data;                      // Volume and Isosurface
    vtkShadeKitSceneDescription::Volume VolumeStyle;             // Volume
    vtkShadeKitSceneDescription::Isosurface Extraction;          // Isosurface
    std::string Mesh;                                            // absolute path, empty for a source
    std::string SourceType;                                      // "sphere" | "plane" | "cube" | "cylinder" | "torus"
    std::map<std::string, std::vector<double>> SourceParameters; // filled with defaults
    Material Surface;
    vtkShadeKitSceneDescription::Shading Shading = vtkShadeKitSceneDescription::Shading::Gouraud;
    double ErrorBudget = 0.01; // "auto": the RMSE the choice must stay within
    vtkShadeKitMaterial::Reflection Reflection = vtkShadeKitMaterial::Reflection::Blinn;
    vtkShadeKitSceneDescription::FlatRule FlatRule = vtkShadeKitSceneDescription::FlatRule::Centroid;
    vtkShadeKitSceneDescription::Interpolation Interpolation = vtkShadeKitSceneDescription::Interpolation::Perspective;
    vtkShadeKitSceneDescription::Culling HiddenFaces = vtkShadeKitSceneDescription::Culling::Auto;
    Normals Normal;
    vtkShadeKitSceneDescription::Representation Drawn = vtkShadeKitSceneDescription::Representation::Surface;
    double LineWidth = 1.0;                           // pixels: wireframe lines and drawn edges
    double PointSize = 1.0;                           // pixels
    vtkShadeKitColor EdgeColour{ { 0.0, 0.0, 0.0 } }; // surface_with_edges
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
  // Wireframe lines hidden by the scene's surfaces are not drawn (VTK's hidden-line removal:
  // every wireframe object is drawn as a surface into the depth buffer first).
  bool HiddenLineRemoval = false;
  // How translucent surfaces are blended ("transparency").
  enum class TransparencyMethod
  {
    Exact,    // every fragment kept, sorted per pixel: the reference
    Peeling,  // VTK's dual depth peeling, Peels layers (0: until none is left)
    Weighted, // McGuire and Bavoil's weighted blended transparency: one pass, approximate
    Average,  // VTK's weighted average (by alpha only): one pass, approximate
    Unsorted, // blended in the order drawn (VTK's plain translucent pass): wrong where they overlap
    Auto      // the cheapest of unsorted, weighted and exact whose predicted error fits ErrorBudget
  };
  struct Transparency
  {
    TransparencyMethod Method = TransparencyMethod::Exact;
    int Peels = 0;
    double ErrorBudget = 0.01; // "auto": the RMSE the choice must stay within
  };
  Transparency Translucency;
  GlobalIllumination Global;
  vtkShadeKitSceneDescription::Radiosity RadiositySolver;
};

/**
 * The name of each choice in a scene file, one table per enumeration, in the order messages list
 * them: the parser reads the file with them and names the allowed values from them, and the CLI
 * takes its overrides (--shading, --reflection) the same way.
 */
template <typename Enum>
struct vtkShadeKitSceneNames;

#define VTK_SHADEKIT_SCENE_NAMES(Enum, ...)                                                                            \
  template <>                                                                                                          \
  struct vtkShadeKitSceneNames<Enum>                                                                                   \
  {                                                                                                                    \
    static constexpr std::pair<Enum, const char*> Table[] = { __VA_ARGS__ };                                           \
  }

VTK_SHADEKIT_SCENE_NAMES(vtkShadeKitSceneDescription::LightType,
                         { vtkShadeKitSceneDescription::LightType::Directional, "directional" },
                         { vtkShadeKitSceneDescription::LightType::Point, "point" },
                         { vtkShadeKitSceneDescription::LightType::Spot, "spot" },
                         { vtkShadeKitSceneDescription::LightType::Headlight, "headlight" },
                         { vtkShadeKitSceneDescription::LightType::Area, "area" });
VTK_SHADEKIT_SCENE_NAMES(vtkShadeKitSceneDescription::AreaShape,
                         { vtkShadeKitSceneDescription::AreaShape::Rectangle, "rectangle" },
                         { vtkShadeKitSceneDescription::AreaShape::Disc, "disc" },
                         { vtkShadeKitSceneDescription::AreaShape::Sphere, "sphere" });
VTK_SHADEKIT_SCENE_NAMES(vtkShadeKitSceneDescription::Renderer,
                         { vtkShadeKitSceneDescription::Renderer::Raster, "raster" },
                         { vtkShadeKitSceneDescription::Renderer::RayTrace, "raytrace" },
                         { vtkShadeKitSceneDescription::Renderer::PathTrace, "pathtrace" },
                         { vtkShadeKitSceneDescription::Renderer::Radiosity, "radiosity" },
                         { vtkShadeKitSceneDescription::Renderer::Auto, "auto" });
VTK_SHADEKIT_SCENE_NAMES(vtkShadeKitSceneDescription::FormFactorMethod,
                         { vtkShadeKitSceneDescription::FormFactorMethod::Hemicube, "hemicube" },
                         { vtkShadeKitSceneDescription::FormFactorMethod::RayCasting, "ray_casting" });
VTK_SHADEKIT_SCENE_NAMES(vtkShadeKitSceneDescription::Shading,
                         { vtkShadeKitSceneDescription::Shading::Constant, "constant" },
                         { vtkShadeKitSceneDescription::Shading::Flat, "flat" },
                         { vtkShadeKitSceneDescription::Shading::Gouraud, "gouraud" },
                         { vtkShadeKitSceneDescription::Shading::Phong, "phong" },
                         { vtkShadeKitSceneDescription::Shading::Auto, "auto" });
VTK_SHADEKIT_SCENE_NAMES(vtkShadeKitMaterial::Reflection, { vtkShadeKitMaterial::Reflection::Phong, "phong" },
                         { vtkShadeKitMaterial::Reflection::Blinn, "blinn" },
                         { vtkShadeKitMaterial::Reflection::Lambert, "lambert" },
                         { vtkShadeKitMaterial::Reflection::CookTorrance, "cook-torrance" });
VTK_SHADEKIT_SCENE_NAMES(vtkShadeKitMaterial::Fresnel, { vtkShadeKitMaterial::Fresnel::Exact, "exact" },
                         { vtkShadeKitMaterial::Fresnel::Schlick, "schlick" });
VTK_SHADEKIT_SCENE_NAMES(vtkShadeKitLightingModel::Attenuation,
                         { vtkShadeKitLightingModel::Attenuation::OpenGL, "opengl" },
                         { vtkShadeKitLightingModel::Attenuation::Lecture, "lecture" });
VTK_SHADEKIT_SCENE_NAMES(vtkShadeKitSceneDescription::Representation,
                         { vtkShadeKitSceneDescription::Representation::Surface, "surface" },
                         { vtkShadeKitSceneDescription::Representation::Wireframe, "wireframe" },
                         { vtkShadeKitSceneDescription::Representation::Points, "points" },
                         { vtkShadeKitSceneDescription::Representation::SurfaceWithEdges, "surface_with_edges" });
VTK_SHADEKIT_SCENE_NAMES(vtkShadeKitSceneDescription::FlatRule,
                         { vtkShadeKitSceneDescription::FlatRule::Centroid, "centroid" },
                         { vtkShadeKitSceneDescription::FlatRule::ProvokingVertex, "provoking-vertex" });
VTK_SHADEKIT_SCENE_NAMES(vtkShadeKitSceneDescription::Culling, { vtkShadeKitSceneDescription::Culling::Auto, "auto" },
                         { vtkShadeKitSceneDescription::Culling::None, "none" });
VTK_SHADEKIT_SCENE_NAMES(vtkShadeKitSceneDescription::Interpolation,
                         { vtkShadeKitSceneDescription::Interpolation::Perspective, "perspective" },
                         { vtkShadeKitSceneDescription::Interpolation::ScreenSpace, "screen-space" });
VTK_SHADEKIT_SCENE_NAMES(vtkShadeKitSceneDescription::NormalMethod,
                         { vtkShadeKitSceneDescription::NormalMethod::File, "file" },
                         { vtkShadeKitSceneDescription::NormalMethod::Triangle, "triangle" },
                         { vtkShadeKitSceneDescription::NormalMethod::Newell, "newell" },
                         { vtkShadeKitSceneDescription::NormalMethod::ThreeVertex, "three_vertex" });
VTK_SHADEKIT_SCENE_NAMES(vtkShadeKitSceneDescription::VolumeMode,
                         { vtkShadeKitSceneDescription::VolumeMode::Composite, "composite" },
                         { vtkShadeKitSceneDescription::VolumeMode::Maximum, "maximum" },
                         { vtkShadeKitSceneDescription::VolumeMode::Minimum, "minimum" },
                         { vtkShadeKitSceneDescription::VolumeMode::Average, "average" },
                         { vtkShadeKitSceneDescription::VolumeMode::Isosurface, "isosurface" });
VTK_SHADEKIT_SCENE_NAMES(vtkShadeKitSceneDescription::VolumeInterpolation,
                         { vtkShadeKitSceneDescription::VolumeInterpolation::Nearest, "nearest" },
                         { vtkShadeKitSceneDescription::VolumeInterpolation::Trilinear, "trilinear" },
                         { vtkShadeKitSceneDescription::VolumeInterpolation::Tricubic, "tricubic" });
VTK_SHADEKIT_SCENE_NAMES(vtkShadeKitSceneDescription::IsosurfaceMethod,
                         { vtkShadeKitSceneDescription::IsosurfaceMethod::FlyingEdges, "flying-edges" },
                         { vtkShadeKitSceneDescription::IsosurfaceMethod::MarchingCubes, "marching-cubes" },
                         { vtkShadeKitSceneDescription::IsosurfaceMethod::CGALMesher, "cgal-mesher" });
VTK_SHADEKIT_SCENE_NAMES(vtkShadeKitSceneDescription::IsosurfaceNormals,
                         { vtkShadeKitSceneDescription::IsosurfaceNormals::Mesh, "mesh" },
                         { vtkShadeKitSceneDescription::IsosurfaceNormals::Gradient, "gradient" });
VTK_SHADEKIT_SCENE_NAMES(vtkShadeKitSceneDescription::NormalWeighting,
                         { vtkShadeKitSceneDescription::NormalWeighting::Uniform, "uniform" },
                         { vtkShadeKitSceneDescription::NormalWeighting::Area, "area" },
                         { vtkShadeKitSceneDescription::NormalWeighting::Angle, "angle" });
VTK_SHADEKIT_SCENE_NAMES(vtkShadeKitTextureEnvironment::Mode,
                         { vtkShadeKitTextureEnvironment::Mode::Modulate, "modulate" },
                         { vtkShadeKitTextureEnvironment::Mode::Replace, "replace" },
                         { vtkShadeKitTextureEnvironment::Mode::Decal, "decal" });
VTK_SHADEKIT_SCENE_NAMES(vtkShadeKitSceneDescription::TextureFilter,
                         { vtkShadeKitSceneDescription::TextureFilter::Nearest, "nearest" },
                         { vtkShadeKitSceneDescription::TextureFilter::Linear, "linear" },
                         { vtkShadeKitSceneDescription::TextureFilter::Mipmap, "mipmap" },
                         { vtkShadeKitSceneDescription::TextureFilter::Anisotropic, "anisotropic" });
VTK_SHADEKIT_SCENE_NAMES(vtkShadeKitSceneDescription::TextureWrap,
                         { vtkShadeKitSceneDescription::TextureWrap::Repeat, "repeat" },
                         { vtkShadeKitSceneDescription::TextureWrap::Clamp, "clamp" },
                         { vtkShadeKitSceneDescription::TextureWrap::Mirror, "mirror" });
VTK_SHADEKIT_SCENE_NAMES(vtkShadeKitSceneDescription::TextureCoordinates,
                         { vtkShadeKitSceneDescription::TextureCoordinates::Mesh, "mesh" },
                         { vtkShadeKitSceneDescription::TextureCoordinates::Planar, "planar" },
                         { vtkShadeKitSceneDescription::TextureCoordinates::Cylindrical, "cylindrical" },
                         { vtkShadeKitSceneDescription::TextureCoordinates::Spherical, "spherical" });
VTK_SHADEKIT_SCENE_NAMES(vtkShadeKitSceneDescription::ColourSpace,
                         { vtkShadeKitSceneDescription::ColourSpace::File, "file" },
                         { vtkShadeKitSceneDescription::ColourSpace::SRGB, "srgb" },
                         { vtkShadeKitSceneDescription::ColourSpace::Linear, "linear" });
VTK_SHADEKIT_SCENE_NAMES(vtkShadeKitSceneDescription::TransparencyMethod,
                         { vtkShadeKitSceneDescription::TransparencyMethod::Exact, "exact" },
                         { vtkShadeKitSceneDescription::TransparencyMethod::Peeling, "peeling" },
                         { vtkShadeKitSceneDescription::TransparencyMethod::Weighted, "weighted" },
                         { vtkShadeKitSceneDescription::TransparencyMethod::Average, "average" },
                         { vtkShadeKitSceneDescription::TransparencyMethod::Unsorted, "unsorted" },
                         { vtkShadeKitSceneDescription::TransparencyMethod::Auto, "auto" });
#undef VTK_SHADEKIT_SCENE_NAMES

/** The file's name of `value`. */
template <typename Enum>
const char* vtkShadeKitSceneName(Enum value)
{
  for (const auto& [v, name] : vtkShadeKitSceneNames<Enum>::Table)
  {
    if (v == value)
    {
      return name;
    }
  }
  return "";
}

/** The value whose name is `name`; false if none. */
template <typename Enum>
bool vtkShadeKitSceneValue(const std::string& name, Enum& value)
{
  for (const auto& [v, n] : vtkShadeKitSceneNames<Enum>::Table)
  {
    if (name == n)
    {
      value = v;
      return true;
    }
  }
  return false;
}

/** Every name, in the table's order. */
template <typename Enum>
std::vector<std::string> vtkShadeKitSceneNameList()
{
  std::vector<std::string> names;
  for (const auto& entry : vtkShadeKitSceneNames<Enum>::Table)
  {
    names.emplace_back(entry.second);
  }
  return names;
}

#endif
