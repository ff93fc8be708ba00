// One light's terms at a surface point (docs/lighting.md, section 3), shared by the three light
// loops. A lit variant only: constant shading has no lights.
#if SK_SHADING != SK_SHADING_CONSTANT

// A light's optional values: its array element where the variant has the feature, else a value
// the terms never read (the compiler drops it).
#if SK_HAS_SPECULAR
#define SK_IF_SPECULAR(value) value
#else
#define SK_IF_SPECULAR(value) vec3(0.0)
#endif
#if SK_HAS_LIGHT_AMBIENT
#define SK_IF_LIGHT_AMBIENT(value) value
#else
#define SK_IF_LIGHT_AMBIENT(value) vec3(0.0)
#endif
// A light's diffuse or ambient colour times the material's: the uniforms hold the products,
// except where the material's colours are VTK's, set per vertex or per fragment (vtk-colours).
#if SK_HAS_VTK_COLOURS
#define SK_TIMES_DIFFUSE(lightColour) (skDiffuse * (lightColour))
#define SK_TIMES_AMBIENT(lightColour) (skAmbient * (lightColour))
#else
#define SK_TIMES_DIFFUSE(lightColour) (lightColour)
#define SK_TIMES_AMBIENT(lightColour) (lightColour)
#endif
#if SK_HAS_SHADOWS
#define SK_IF_SHADOWS(value) value
#else
#define SK_IF_SHADOWS(value) 1.0
#endif

#if SK_HAS_TEXTURE
// The specular sum of the point sk_shade() last lit (OpenGL's secondary colour), kept apart
// from the colour it returns for the texture environment to act on the rest only.
vec3 skSecondary;
#endif

// Two-sided lighting lit once per vertex or face: a light reaches one side only, the one its N.L
// is positive on (at N.L = 0 neither: both terms vanish there), so each light's terms are
// computed once, for that side; its ambient term goes to both. The back side's sums are kept
// here, beside the front ones that sk_shade() returns.
#if SK_HAS_TWO_SIDED && (SK_SHADING == SK_SHADING_FLAT || SK_SHADING == SK_SHADING_GOURAUD) && !SK_HAS_PER_FRAGMENT
#define SK_LIGHTS_ONE_SIDE 1
vec3 skBackSum;
#if SK_HAS_TEXTURE
vec3 skBackSecondarySum;
#endif
#else
#define SK_LIGHTS_ONE_SIDE 0
#endif

// Adds the light's diffuse and specular terms to `colour`. L is the unit direction to the light,
// H the half vector of L and V (read by Blinn's model only), `scale` the light's attenuation times
// its spot factor, `shadow` the share a shadow map lets through. `lightSpecular` is the light's
// specular colour times the material's.
void sk_add_light(inout vec3 colour, vec3 N, vec3 L, vec3 V, vec3 H, real scale, real shadow, vec3 lightDiffuse,
  vec3 lightSpecular)
{
  // Lambert's diffuse term: Kd Il max(N.L, 0).
  vec3 diffuse = SK_TIMES_DIFFUSE(lightDiffuse) * sk_lambert(N, L);
#if SK_HAS_SPECULAR && SK_REFLECTION == SK_REFLECTION_PHONG
  // The lecture's specular term: Ks Il (R.V)^n.
  vec3 specular = lightSpecular * sk_phong_specular(N, L, V, skShininess);
#elif SK_HAS_SPECULAR && SK_REFLECTION == SK_REFLECTION_BLINN
  // OpenGL's specular term: Ks Il (N.H)^n.
  vec3 specular = lightSpecular * sk_blinn_specular_half(N, L, H, skShininess);
#elif SK_HAS_SPECULAR && SK_REFLECTION == SK_REFLECTION_COOK_TORRANCE
  // Cook-Torrance: Fresnel at the microfacet (a dielectric's, or a metal's from its colour), GGX,
  // Smith; the energy Fresnel reflects is taken from the diffuse term.
  real cosH = dot(sk_normalize_or(L + V, N), V);
#if SK_FRESNEL == SK_FRESNEL_EXACT
  real dielectric = sk_fresnel_exact(cosH, skIndexOfRefraction);
#else
  real dielectric = sk_fresnel_schlick(cosH, skIndexOfRefraction);
#endif
  vec3 fresnel = mix(vec3(dielectric), sk_fresnel_schlick_f0(cosH, skDiffuse), skMetallic);
  vec3 specular = lightSpecular * fresnel * sk_cook_torrance_specular(N, L, V, skRoughness);
  diffuse = diffuse * (vec3(1.0) - fresnel) * (1.0 - skMetallic);
#else
  vec3 specular = vec3(0.0);
#endif
  // Attenuation and spot factor (and a shadow map's factor) scale diffuse and specular.
#if SK_HAS_TEXTURE
  // OpenGL's separate specular colour: the texture acts on the rest, the specular is added after.
  colour += scale * shadow * diffuse;
  skSecondary += scale * shadow * specular;
#else
  colour += scale * shadow * (diffuse + specular);
#endif
}

// The light's own ambient colour (GL_AMBIENT of the light) times the material's; attenuated and
// limited to the spot's cone with the rest, except by the lecture's convention.
vec3 sk_light_ambient(real scale, vec3 lightAmbient)
{
#if SK_HAS_LIGHT_AMBIENT && SK_HAS_LECTURE_ATTENUATION
  return SK_TIMES_AMBIENT(lightAmbient);
#elif SK_HAS_LIGHT_AMBIENT
  return scale * SK_TIMES_AMBIENT(lightAmbient);
#else
  return vec3(0.0);
#endif
}

// Adds a light's terms: to `colour`, or under SK_LIGHTS_ONE_SIDE to the side it lights.
void sk_light(inout vec3 colour, vec3 N, vec3 L, vec3 V, vec3 H, real scale, real shadow, vec3 lightDiffuse,
  vec3 lightSpecular, vec3 lightAmbient)
{
  vec3 ambient = sk_light_ambient(scale, lightAmbient);
#if SK_LIGHTS_ONE_SIDE
  // Selected, not branched on: neighbouring vertices of a batch are lit together.
  bool front = dot(N, L) >= 0.0;
  vec3 lit = vec3(0.0);
#if SK_HAS_TEXTURE
  vec3 secondary = skSecondary;
  skSecondary = vec3(0.0);
#endif
  sk_add_light(lit, front ? N : -N, L, V, H, scale, shadow, lightDiffuse, lightSpecular);
  colour += ambient + (front ? lit : vec3(0.0));
  skBackSum += ambient + (front ? vec3(0.0) : lit);
#if SK_HAS_TEXTURE
  skBackSecondarySum += front ? vec3(0.0) : skSecondary;
  skSecondary = secondary + (front ? skSecondary : vec3(0.0));
#endif
#else
  colour += ambient;
  sk_add_light(colour, N, L, V, H, scale, shadow, lightDiffuse, lightSpecular);
#endif
}

#endif
