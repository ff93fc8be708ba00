/**
 * @class vtkShadeKitShaderFeatures
 * @brief What a draw needs from the lighting shader: the feature key that selects its chunks.
 *
 * Computed from the light model, the lights and the material (FromScene), so that a scene pays
 * only for what it uses: no specular code when the specular colour is zero or the model is
 * Lambert, no attenuation code when every positional light has (1, 0, 0), no spot code without
 * a spot (a spot with a 180 degree cutoff is a point light), no loop for an absent light type.
 * Key() packs it into 64 bits: equal keys, equal shaders.
 *
 * The variant a key selects is described by two tables below: vtkShadeKitShaderFeatureFlags
 * (each on/off feature: its bit, its name, its GLSL `#define`) and vtkShadeKitShaderUniforms
 * (each uniform: the feature that owns it and how its value is filled). The key, Describe(),
 * the `#define` preamble, the declarations and the uniform values are all made from them.
 */
#ifndef vtkShadeKitShaderFeatures_h
#define vtkShadeKitShaderFeatures_h

#include "ShadeKitRenderingShadingModule.h" // for the export macro
#include "vtkShadeKitLight.h"
#include "vtkShadeKitLightingModel.h"
#include "vtkShadeKitMaterial.h"
#include "vtkShadeKitTextureEnvironment.h"

#include <cstdint>
#include <string>
#include <vector>

class SHADEKITRENDERINGSHADING_EXPORT vtkShadeKitShaderFeatures
{
public:
  enum class Shading : std::uint8_t
  {
    Constant, // one colour for the object: ambient plus diffuse colour, unlit (VTK's lighting off)
    Flat,     // lit per face
    Gouraud,  // lit per vertex, colours interpolated
    Phong     // normals interpolated, lit per fragment
  };

  Shading ShadingModel = Shading::Gouraud;
  vtkShadeKitMaterial::Reflection Reflection = vtkShadeKitMaterial::Reflection::Blinn;
  vtkShadeKitMaterial::Fresnel Fresnel = vtkShadeKitMaterial::Fresnel::Exact;
  int DirectionalLights = 0;
  int PointLights = 0;
  int SpotLights = 0;
  bool Attenuation = false;   // some positional light has attenuation other than (1, 0, 0)
  bool Emission = false;      // the material emits
  bool Specular = false;      // a specular term exists (colour non-zero, model not Lambert)
  bool LightAmbient = false;  // some light has an ambient colour
  bool GlobalAmbient = false; // global ambient times material ambient is not zero
  bool LocalViewer = false;
  bool LectureAttenuation = false; // light ambient not attenuated
  bool TwoSided = false;
  // The caller defines skAmbient and skDiffuse before calling sk_shade (the mapper takes VTK's
  // per-fragment colours: scalars, colour textures, backface properties); else they are uniforms.
  bool ExternalColours = false;
  // Flat or Gouraud lit per fragment, with the face's or the interpolated normal, because the
  // draw's colours exist only per fragment (cell scalars, textures, a backface property) or,
  // for Gouraud, the mesh has no vertex normals. (Phong is always lit per fragment.)
  bool LitPerFragment = false;
  // Flat: the colour of the triangle's provoking (last) vertex, lit with its own normal, as
  // OpenGL's GL_FLAT; otherwise the face lit once at its centroid with its geometric normal.
  bool ProvokingVertex = false;
  // Flat triangles lit in the vertex shader at each triangle's provoking vertex, the colour a
  // flat varying, with no geometry shader: under the ProvokingVertex rule the mesh's own
  // vertices and normals (OpenGL's GL_FLAT exactly); under the centroid rule a copy of the mesh
  // in which every triangle has a provoking vertex of its own carrying the face's normal
  // (vtkShadeKitProvokingMesh), where the colour depends on the normal alone.
  bool LitPerVertex = false;
  // Varyings interpolated linearly in screen space (GLSL noperspective), not perspective-correct.
  bool ScreenSpaceInterpolation = false;
  // Each light's diffuse and specular terms times a shadow factor the caller sets per fragment
  // (skDirectionalShadow[i]...; the mapper takes vtkShadowMapPass's).
  bool Shadows = false;
  // The draw's primitives are lines or points (a wireframe or points representation, line or
  // vertex cells): with no face to light, flat shading lights each vertex and the primitive
  // takes its provoking (last) vertex's colour, as OpenGL's GL_FLAT does.
  bool LinesOrPoints = false;
  // The polygons' edges drawn over them (vtkProperty's EdgeVisibility, through VTK's edge
  // geometry shader): the lit colour is blended towards the edge colour by how much of the
  // fragment an edge covers. The edges themselves are unlit.
  bool Edges = false;
  // The all-features variant (AllFeaturesOf()): every point light is drawn by the spot loop.
  bool AllFeatures = false;
  // The actor's texture, applied by ShadeKit as OpenGL's texture environment does
  // (vtkShadeKitTextureEnvironment, glsl/texture_environment.glsl): to the primary colour by
  // TextureMode, the specular sum added after it (GL_SEPARATE_SPECULAR_COLOR). Gouraud and flat
  // shading keep lighting per vertex or face, the texel is read per fragment.
  bool Texture = false;
  bool TextureAlpha = false; // its image has alpha (2 or 4 components): GL_REPLACE takes it
  // The texture object has 1 or 2 components, sampled as (L, 0, 0, 1) or (L, A, 0, 1). (VTK
  // uploads images of 1 or 2 components as RGBA, which needs no conversion.)
  bool TextureLuminance = false;
  vtkShadeKitTextureEnvironment::Mode TextureMode = vtkShadeKitTextureEnvironment::Mode::Modulate;
  // Thin-shell transparency (vtkShadeKitMaterial::EdgeOpacity): each fragment's opacity from the
  // angle between its normal and the view (glsl/thin_shell.glsl).
  bool ThinShell = false;
  // No fragment can have an alpha of 0 (an opaque actor, not forced: its opacity, colours and
  // texture have none under 1): VTK's discard of fully transparent fragments is left out, which
  // on a software rasteriser also lets the depth test write early.
  bool Opaque = false;

  static vtkShadeKitShaderFeatures FromScene(const vtkShadeKitLightingModel& model,
                                             const std::vector<vtkShadeKitLight>& lights,
                                             const vtkShadeKitMaterial& material, Shading shading);

  /**
   * The all-features variant of `specialised`, for measuring what specialisation saves: it
   * computes the same colours (the same uniforms, zero where the scene has nothing) with every
   * term a scene could have: attenuation, emission, specular (unless Lambert), the light and
   * global ambient terms, and each positional light as a spot (a point light's cutoff is 180).
   */
  static vtkShadeKitShaderFeatures AllFeaturesOf(const vtkShadeKitShaderFeatures& specialised);

  /** Whether `light` is drawn by the spot loop of a variant with these features. */
  bool DrawsAsSpot(const vtkShadeKitLight& light) const;
  /**
   * The light loop of a variant with these features that draws `light`: 0 directional, 1 point,
   * 2 spot; its uniforms are prefixed LoopPrefix(loop) (skDirectional, skPoint, skSpot).
   */
  int LoopOf(const vtkShadeKitLight& light) const;
  static const char* LoopPrefix(int loop);
  /** The GLSL macro of a loop's light count, which also sizes its arrays (SK_POINT_LIGHTS). */
  static const char* LoopCountDefine(int loop);
  /** The light types a spot with this cutoff is drawn as. */
  static bool IsSpot(const vtkShadeKitLight& light);

  /**
   * The features packed into 64 bits, from the fields and the Flags table below: equal keys,
   * equal shaders.
   */
  std::uint64_t Key() const;
  /** A readable form of the key, e.g. "phong blinn directional=1 point=2 attenuation specular". */
  std::string Describe() const;

  /**
   * An on/off feature (vtkShadeKitShaderFeatureFlags): its name in Describe(), its member, and
   * the GLSL macro, 0 or 1, that guards its code in the chunks (`#if SK_HAS_SPECULAR`).
   */
  struct Flag
  {
    const char* Name;
    bool vtkShadeKitShaderFeatures::*Member;
    const char* Define;
  };

  /** The names of the enumerations' values, in Describe() and as GLSL macros (SK_SHADING_PHONG). */
  static constexpr const char* ShadingNames[] = { "constant", "flat", "gouraud", "phong" };
  static constexpr const char* ReflectionNames[] = { "lambert", "phong", "blinn", "cook-torrance" };
  static constexpr const char* FresnelNames[] = { "exact", "schlick" };
  static constexpr const auto& TextureModeNames = vtkShadeKitTextureEnvironment::ModeNames;

  /**
   * The GLSL preamble of this variant: every flag's macro (0 or 1), the enumerations
   * (SK_SHADING, SK_REFLECTION, SK_FRESNEL, SK_TEXTURE_MODE and their values' names) and the light counts
   * (SK_DIRECTIONAL_LIGHTS, SK_POINT_LIGHTS, SK_SPOT_LIGHTS).
   */
  std::string Defines() const;

  /** The number of lights of loop 0 (directional), 1 (point) or 2 (spot). */
  int LightsIn(int loop) const;

  // The key's fields, in bits.
  static constexpr int ShadingBits = 2;     // Shading's 4 values
  static constexpr int ReflectionBits = 2;  // vtkShadeKitMaterial::Reflection's 4
  static constexpr int FresnelBits = 1;     // vtkShadeKitMaterial::Fresnel's 2
  static constexpr int TextureModeBits = 2; // vtkShadeKitTextureEnvironment::Mode's 3
  static constexpr int LightCountBits = 11; // 2047 lights of a type: past every driver's uniform limits
  static constexpr int MaxLightsPerType = (1 << LightCountBits) - 1;
  bool operator==(const vtkShadeKitShaderFeatures& other) const { return this->Key() == other.Key(); }

  /** What uniform values are made from (vtkShadeKitShaderUniforms' Value). */
  struct Inputs
  {
    const vtkShadeKitLightingModel& Model;
    const vtkShadeKitMaterial& Material;
    // vtkProperty's ambient and diffuse coefficients, which scale point scalars (GL_COLOR_MATERIAL).
    double AmbientCoefficient;
    double DiffuseCoefficient;
  };

  /**
   * A uniform of the lighting code (vtkShadeKitShaderUniforms): declared and filled exactly
   * when the variant's code reads it.
   */
  struct Uniform
  {
    // The whole name, or, for a light's uniform, the part after its loop's prefix (skSpot + Axis).
    const char* Name;
    int Components; // 1 (float) or 3 (vec3)
    // 0: one value for the draw; else the light loops (bit 0 directional, 1 point, 2 spot) that
    // read it, an array with one element per light of the loop.
    int Loops;
    // The feature whose code reads it (nullptr: none in particular), and a further condition.
    bool vtkShadeKitShaderFeatures::*Owner;
    bool (*Also)(const vtkShadeKitShaderFeatures&);
    // Its value (for a light's uniform, at `light`). nullptr: not a uniform but a plain global
    // that the calling code sets before sk_shade (VTK's per-fragment colours, shadow factors).
    vtkShadeKitGLSL::vec3 (*Value)(const Inputs&, const vtkShadeKitLight& light);
  };

  /**
   * Every uniform of the lighting code, in the order they are declared (the table is in
   * vtkShadeKitShaderFeatures.cxx, beside the fill functions it names).
   */
  static const std::vector<Uniform>& UniformTable();

  /** Whether a variant with these features reads `uniform` (for a light's, in loop `loop`). */
  bool Reads(const Uniform& uniform, int loop = -1) const;
};

/**
 * Every on/off feature of the key. Key(), Describe() and the `#define`s of Defines() are made
 * from this table, one bit each, in its order; a new feature is a member above, a row here, its
 * uniforms in vtkShadeKitShaderUniforms and its code in a chunk under `#if` (README, "Adding a
 * shader feature").
 */
inline constexpr vtkShadeKitShaderFeatures::Flag vtkShadeKitShaderFeatureFlags[] = {
  { "attenuation", &vtkShadeKitShaderFeatures::Attenuation, "SK_HAS_ATTENUATION" },
  { "emission", &vtkShadeKitShaderFeatures::Emission, "SK_HAS_EMISSION" },
  { "specular", &vtkShadeKitShaderFeatures::Specular, "SK_HAS_SPECULAR" },
  { "light-ambient", &vtkShadeKitShaderFeatures::LightAmbient, "SK_HAS_LIGHT_AMBIENT" },
  { "global-ambient", &vtkShadeKitShaderFeatures::GlobalAmbient, "SK_HAS_GLOBAL_AMBIENT" },
  { "local-viewer", &vtkShadeKitShaderFeatures::LocalViewer, "SK_HAS_LOCAL_VIEWER" },
  { "lecture", &vtkShadeKitShaderFeatures::LectureAttenuation, "SK_HAS_LECTURE_ATTENUATION" },
  { "two-sided", &vtkShadeKitShaderFeatures::TwoSided, "SK_HAS_TWO_SIDED" },
  { "vtk-colours", &vtkShadeKitShaderFeatures::ExternalColours, "SK_HAS_VTK_COLOURS" },
  { "per-fragment", &vtkShadeKitShaderFeatures::LitPerFragment, "SK_HAS_PER_FRAGMENT" },
  { "provoking-vertex", &vtkShadeKitShaderFeatures::ProvokingVertex, "SK_HAS_PROVOKING_VERTEX" },
  { "per-vertex", &vtkShadeKitShaderFeatures::LitPerVertex, "SK_HAS_PER_VERTEX" },
  { "noperspective", &vtkShadeKitShaderFeatures::ScreenSpaceInterpolation, "SK_HAS_NOPERSPECTIVE" },
  { "all-features", &vtkShadeKitShaderFeatures::AllFeatures, "SK_HAS_ALL_FEATURES" },
  { "shadows", &vtkShadeKitShaderFeatures::Shadows, "SK_HAS_SHADOWS" },
  { "lines-or-points", &vtkShadeKitShaderFeatures::LinesOrPoints, "SK_HAS_LINES_OR_POINTS" },
  { "edges", &vtkShadeKitShaderFeatures::Edges, "SK_HAS_EDGES" },
  { "texture", &vtkShadeKitShaderFeatures::Texture, "SK_HAS_TEXTURE" },
  { "texture-alpha", &vtkShadeKitShaderFeatures::TextureAlpha, "SK_HAS_TEXTURE_ALPHA" },
  { "texture-luminance", &vtkShadeKitShaderFeatures::TextureLuminance, "SK_HAS_TEXTURE_LUMINANCE" },
  { "thin-shell", &vtkShadeKitShaderFeatures::ThinShell, "SK_HAS_THIN_SHELL" },
  { "opaque", &vtkShadeKitShaderFeatures::Opaque, "SK_HAS_OPAQUE" },
};

#endif
