/**
 * @class vtkShadeKitTextureEnvironment
 * @brief How a texel combines with a lit fragment: OpenGL's texture environment and colour sum,
 * in double precision, the reference for the shaders' glsl/texture_environment.glsl.
 *
 * Lighting gives a fragment two colours (OpenGL 2.1, section 2.14.1, with
 * GL_SEPARATE_SPECULAR_COLOR): the primary one, emission plus ambient plus diffuse, and the
 * secondary one, the specular sum. The texture acts on the primary colour only (section 3.8.13,
 * table 3.22), then the secondary colour is added (section 3.9), so that a highlight keeps the
 * light's colour on a dark texel:
 *
 * | mode     | RGB, L (no alpha)     | RGBA, LA                             |
 * |----------|-----------------------|--------------------------------------|
 * | modulate | C = Cf Ct, A = Af     | C = Cf Ct, A = Af At                 |
 * | replace  | C = Ct, A = Af        | C = Ct, A = At                       |
 * | decal    | C = Ct, A = Af        | C = Cf (1 - At) + Ct At, A = Af      |
 *
 * (OpenGL leaves decal undefined for luminance textures; ShadeKit treats them as RGB ones.)
 * A luminance texel L is the colour (L, L, L). The sum is not clamped: an 8-bit target clamps
 * it when written, a float one keeps it (OpenGL 3's CLAMP_FRAGMENT_COLOR FIXED_ONLY).
 */
#ifndef vtkShadeKitTextureEnvironment_h
#define vtkShadeKitTextureEnvironment_h

#include "ShadeKitLightingModule.h" // for the export macro
#include "vtkShadeKitGLSLMath.h"

#include <cstdint>

class SHADEKITLIGHTING_EXPORT vtkShadeKitTextureEnvironment
{
public:
  using vec3 = vtkShadeKitGLSL::vec3;

  /** OpenGL's GL_MODULATE, GL_REPLACE and GL_DECAL. */
  enum class Mode : std::uint8_t
  {
    Modulate,
    Replace,
    Decal
  };
  static constexpr const char* ModeNames[] = { "modulate", "replace", "decal" };

  /** A texel as the texture stores it: its colour, and its alpha where the texture has one. */
  struct Texel
  {
    vec3 Colour{ 1.0, 1.0, 1.0 };
    double Alpha = 1.0;
    bool HasAlpha = false;
  };

  /** A fragment's colour and alpha. */
  struct Colour
  {
    vec3 RGB;
    double Alpha = 1.0;
  };

  /**
   * The textured fragment: `primary` (with the fragment's alpha) combined with `texel` by
   * `mode`, plus `secondary`.
   */
  static Colour Apply(Mode mode, const Colour& primary, const Texel& texel, const vec3& secondary);

  /** A texture's name for the mode ("modulate", ...); false if `name` is none of them. */
  static bool ModeFromName(const char* name, Mode& mode);
};

#endif
