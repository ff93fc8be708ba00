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

// Adds the light's ambient, diffuse and specular terms to `colour`. L is the unit direction to the
// light, `scale` its attenuation times its spot factor, `shadow` the share a shadow map lets through.
void sk_add_light(inout vec3 colour, vec3 N, vec3 L, vec3 V, real scale, real shadow, vec3 lightDiffuse,
  vec3 lightSpecular, vec3 lightAmbient)
{
  // Lambert's diffuse term: Kd Il max(N.L, 0).
  vec3 diffuse = skDiffuse * lightDiffuse * sk_lambert(N, L);
#if SK_HAS_SPECULAR && SK_REFLECTION == SK_REFLECTION_PHONG
  // The lecture's specular term: Ks Il (R.V)^n.
  vec3 specular = skSpecular * lightSpecular * sk_phong_specular(N, L, V, skShininess);
#elif SK_HAS_SPECULAR && SK_REFLECTION == SK_REFLECTION_BLINN
  // OpenGL's specular term: Ks Il (N.H)^n.
  vec3 specular = skSpecular * lightSpecular * sk_blinn_specular(N, L, V, skShininess);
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
  vec3 specular = skSpecular * lightSpecular * fresnel * sk_cook_torrance_specular(N, L, V, skRoughness);
  diffuse = diffuse * (vec3(1.0) - fresnel) * (1.0 - skMetallic);
#else
  vec3 specular = vec3(0.0);
#endif
#if SK_HAS_LIGHT_AMBIENT && SK_HAS_LECTURE_ATTENUATION
  // The light's own ambient colour (GL_AMBIENT of the light) times the material's; the lecture's
  // convention leaves it unattenuated.
  colour += skAmbient * lightAmbient;
#elif SK_HAS_LIGHT_AMBIENT
  colour += scale * skAmbient * lightAmbient;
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

#endif
