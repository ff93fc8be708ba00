/**
 * @class vtkShadeKitShaderFeatures
 * @brief What a draw needs from the lighting shader: the feature key that selects its chunks.
 *
 * Computed from the light model, the lights and the material (FromScene), so that a scene pays
 * only for what it uses: no specular code when the specular colour is zero or the model is
 * Lambert, no attenuation code when every positional light has (1, 0, 0), no spot code without
 * a spot (a spot with a 180 degree cutoff is a point light), no loop for an absent light type.
 * Key() packs it into 64 bits: equal keys, equal shaders.
 */
#ifndef vtkShadeKitShaderFeatures_h
#define vtkShadeKitShaderFeatures_h

#include "ShadeKitRenderingShadingModule.h" // for the export macro
#include "vtkShadeKitLight.h"
#include "vtkShadeKitLightingModel.h"
#include "vtkShadeKitMaterial.h"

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
  // Varyings interpolated linearly in screen space (GLSL noperspective), not perspective-correct.
  bool ScreenSpaceInterpolation = false;
  // Each light's diffuse and specular terms times a shadow factor the caller sets per fragment
  // (skDirectionalShadow[i]...; the mapper takes vtkShadowMapPass's).
  bool Shadows = false;
  // The all-features variant (AllFeaturesOf()): every point light is drawn by the spot loop.
  bool AllFeatures = false;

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
  /** The light types a spot with this cutoff is drawn as. */
  static bool IsSpot(const vtkShadeKitLight& light);

  /**
   * The features packed into 64 bits, from the fields and the Flags table below: equal keys,
   * equal shaders.
   */
  std::uint64_t Key() const;
  /** A readable form of the key, e.g. "phong blinn directional=1 point=2 attenuation specular". */
  std::string Describe() const;

  /** An on/off feature: its name in Describe() and its member (vtkShadeKitShaderFeatureFlags). */
  struct Flag
  {
    const char* Name;
    bool vtkShadeKitShaderFeatures::*Member;
  };

  // The key's fields, in bits.
  static constexpr int ShadingBits = 2;    // Shading's 4 values
  static constexpr int ReflectionBits = 2; // vtkShadeKitMaterial::Reflection's 4
  static constexpr int FresnelBits = 1;    // vtkShadeKitMaterial::Fresnel's 2
  static constexpr int LightCountBits = 12;
  static constexpr int MaxLightsPerType = (1 << LightCountBits) - 1;
  bool operator==(const vtkShadeKitShaderFeatures& other) const { return this->Key() == other.Key(); }
};

/**
 * Every on/off feature of the key. Key() and Describe() are made from this table, one bit each,
 * in its order; a new feature is a member above and a row here.
 */
inline constexpr vtkShadeKitShaderFeatures::Flag vtkShadeKitShaderFeatureFlags[] = {
  { "attenuation", &vtkShadeKitShaderFeatures::Attenuation },
  { "emission", &vtkShadeKitShaderFeatures::Emission },
  { "specular", &vtkShadeKitShaderFeatures::Specular },
  { "light-ambient", &vtkShadeKitShaderFeatures::LightAmbient },
  { "global-ambient", &vtkShadeKitShaderFeatures::GlobalAmbient },
  { "local-viewer", &vtkShadeKitShaderFeatures::LocalViewer },
  { "lecture", &vtkShadeKitShaderFeatures::LectureAttenuation },
  { "two-sided", &vtkShadeKitShaderFeatures::TwoSided },
  { "vtk-colours", &vtkShadeKitShaderFeatures::ExternalColours },
  { "per-fragment", &vtkShadeKitShaderFeatures::LitPerFragment },
  { "provoking-vertex", &vtkShadeKitShaderFeatures::ProvokingVertex },
  { "noperspective", &vtkShadeKitShaderFeatures::ScreenSpaceInterpolation },
  { "all-features", &vtkShadeKitShaderFeatures::AllFeatures },
  { "shadows", &vtkShadeKitShaderFeatures::Shadows },
};

#endif
