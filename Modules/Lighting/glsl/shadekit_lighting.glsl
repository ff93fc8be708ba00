// ShadeKit's lighting formulas, written once.
//
// This file is both GLSL and C++: it uses only what the two languages share (vec3, dot, cross,
// max, min, pow, sqrt, inversesqrt, normalize, clamp, length, reflect, mix, ?:, if). C++
// includes it from vtkShadeKitLightingFormulas.h with `real` = double and a small vec3 of
// doubles; the shader builder embeds it with `real` = float. So the CPU reference and the GPU cannot disagree on a
// formula, only on precision.
//
// Conventions: every vector is unit length unless its name says otherwise; L points from the
// surface to the light, V from the surface to the viewer, N is the normal. Every function is
// defined on its whole domain: no pow(0, 0), no pow of a negative number, no normalize(0), no
// 0/0 (docs/lighting.md, section 7).

const real SK_PI = 3.14159265358979323846;
// Attenuation at distance 0 with c0 = 0 is infinite: cap it, so that 0 * attenuation stays 0.
const real SK_MAX_ATTENUATION = 1.0e30;
// Below this length a vector has no direction (a zero-area normal, L = -V in a half vector).
const real SK_TINY_LENGTH = 1.0e-12;

// x^e for x in [0, 1] (clamped), e >= 0, with 0^0 = 1: OpenGL's (N.H)^s with s = 0 is 1 where
// the surface faces the light (Mesa evaluates it on a separate path, never as pow(0, 0)).
SK_INLINE real sk_power(real x, real e)
{
  if (e == 0.0)
  {
    return 1.0;
  }
  if (x <= 0.0)
  {
    return 0.0;
  }
  return pow(min(x, 1.0), e);
}

// normalize(v), or `fallback` when v has no direction. (One reciprocal square root, not a
// square root and a division.)
SK_INLINE vec3 sk_normalize_or(vec3 v, vec3 fallback)
{
  real squared = dot(v, v);
  return squared > SK_TINY_LENGTH * SK_TINY_LENGTH ? v * inversesqrt(squared) : fallback;
}

// OpenGL's 1 / (c0 + c1 d + c2 d^2), k = (c0, c1, c2); capped when the denominator vanishes.
SK_INLINE real sk_attenuation(vec3 k, real d)
{
  real denominator = k.x + k.y * d + k.z * d * d;
  return denominator > 1.0 / SK_MAX_ATTENUATION ? 1.0 / denominator : SK_MAX_ATTENUATION;
}

// OpenGL's spot factor: max(-L.axis, 0)^exponent inside the cone (-L.axis >= cos(cutoff)),
// 0 outside. The boundary belongs to the cone (Mesa tests with a strict >). A cutoff of 180
// degrees (cosCutoff <= -1) is no cone at all: factor 1, the exponent unused.
SK_INLINE real sk_spot(vec3 L, vec3 axis, real cosCutoff, real exponent)
{
  if (cosCutoff <= -1.0)
  {
    return 1.0;
  }
  real c = -dot(L, axis);
  return c >= cosCutoff ? sk_power(c, exponent) : 0.0;
}

// Lambert: max(N.L, 0).
SK_INLINE real sk_lambert(vec3 N, vec3 L)
{
  return max(dot(N, L), 0.0);
}

// The lecture's Phong specular, (R.V)^n with R the mirror direction of L; 0 where the surface
// faces away from the light (OpenGL's f_i).
SK_INLINE real sk_phong_specular(vec3 N, vec3 L, vec3 V, real n)
{
  if (dot(N, L) <= 0.0)
  {
    return 0.0;
  }
  vec3 R = reflect(-L, N);
  return sk_power(dot(R, V), n);
}

// Blinn's half vector, normalize(L + V). When L = -V it is undefined: it is taken as 0.
SK_INLINE vec3 sk_half_vector(vec3 L, vec3 V)
{
  return sk_normalize_or(L + V, vec3(0.0, 0.0, 0.0));
}

// OpenGL's Blinn-Phong specular, (N.H)^n with H the half vector of L and V
// (sk_half_vector(L, V), which a directional light seen from infinity has the same at every
// point); 0 where the surface faces away from the light. A zero H (L = -V) gives no highlight,
// except that n = 0 still gives 1 as everywhere else the surface faces the light.
SK_INLINE real sk_blinn_specular_half(vec3 N, vec3 L, vec3 H, real n)
{
  if (dot(N, L) <= 0.0)
  {
    return 0.0;
  }
  return sk_power(dot(N, H), n);
}

// The same with H made from L and V here.
SK_INLINE real sk_blinn_specular(vec3 N, vec3 L, vec3 V, real n)
{
  return sk_blinn_specular_half(N, L, sk_half_vector(L, V), n);
}

// F0 of a dielectric of relative index of refraction eta: ((eta - 1) / (eta + 1))^2.
SK_INLINE real sk_fresnel_f0(real eta)
{
  real r = (eta - 1.0) / (eta + 1.0);
  return r * r;
}

// Exact unpolarised Fresnel reflectance for light arriving at cos(theta) = cosI (>= 0) on an
// interface of relative index eta = n_transmitted / n_incident. 1 under total internal
// reflection (eta < 1 beyond the critical angle).
SK_INLINE real sk_fresnel_exact(real cosI, real eta)
{
  real c = clamp(cosI, 0.0, 1.0);
  real sinT2 = (1.0 - c * c) / (eta * eta);
  if (sinT2 >= 1.0)
  {
    return 1.0;
  }
  real cosT = sqrt(1.0 - sinT2);
  real rs = (c - eta * cosT) / (c + eta * cosT);
  real rp = (cosT - eta * c) / (cosT + eta * c);
  return 0.5 * (rs * rs + rp * rp);
}

// Schlick's approximation F0 + (1 - F0) (1 - cos)^5. Leaving a denser medium (eta < 1) it uses
// the transmitted angle, and is 1 under total internal reflection, like the exact form.
SK_INLINE real sk_fresnel_schlick(real cosI, real eta)
{
  real c = clamp(cosI, 0.0, 1.0);
  if (eta < 1.0)
  {
    real sinT2 = (1.0 - c * c) / (eta * eta);
    if (sinT2 >= 1.0)
    {
      return 1.0;
    }
    c = sqrt(1.0 - sinT2);
  }
  real f0 = sk_fresnel_f0(eta);
  real m = 1.0 - c;
  return f0 + (1.0 - f0) * m * m * m * m * m;
}

// Schlick's form for a given F0 (metals: F0 is the specular colour), per channel.
SK_INLINE vec3 sk_fresnel_schlick_f0(real cosI, vec3 f0)
{
  real m = 1.0 - clamp(cosI, 0.0, 1.0);
  real m5 = m * m * m * m * m;
  return f0 + (vec3(1.0, 1.0, 1.0) - f0) * m5;
}

// GGX (Trowbridge-Reitz) normal distribution, alpha = roughness^2:
//   alpha^2 / (pi ((N.H)^2 (alpha^2 - 1) + 1)^2) = (alpha / (sin^2 + (N.H)^2 alpha^2))^2 / pi,
// with sin^2 = |N x H|^2. The first form cancels catastrophically in float near the mirror
// direction when alpha is small (3% off at roughness 0.05, found by the GPU test); the second
// does not. 0 for a half vector below the surface.
SK_INLINE real sk_ggx_distribution(vec3 N, vec3 H, real alpha)
{
  real c = dot(N, H);
  if (c <= 0.0)
  {
    return 0.0;
  }
  vec3 NxH = cross(N, H);
  real a = c * alpha;
  real k = alpha / max(dot(NxH, NxH) + a * a, 1.0e-30);
  return k * k / SK_PI;
}

// Smith's masking-shadowing for GGX, separable form with Schlick's k = alpha / 2.
SK_INLINE real sk_smith_ggx(real NdotV, real NdotL, real alpha)
{
  real k = 0.5 * alpha;
  real v = max(NdotV, 0.0);
  real l = max(NdotL, 0.0);
  real gv = v / (v * (1.0 - k) + k);
  real gl = l / (l * (1.0 - k) + k);
  return gv * gl;
}

// Cook-Torrance specular factor D G / (4 (N.V)), times pi: multiplied by F, the light's specular
// colour and the material's, it is the highlight in the same units as OpenGL's terms (a light
// that gives a white Lambertian surface radiance 1 head-on). N.L has cancelled against the
// BRDF's denominator. 0 where the surface faces away from the light or the viewer.
SK_INLINE real sk_cook_torrance_specular(vec3 N, vec3 L, vec3 V, real roughness)
{
  real NdotL = dot(N, L);
  real NdotV = dot(N, V);
  if (NdotL <= 0.0 || NdotV <= 0.0)
  {
    return 0.0;
  }
  vec3 H = sk_normalize_or(L + V, N);
  real alpha = max(roughness * roughness, 1.0e-4);
  return SK_PI * sk_ggx_distribution(N, H, alpha) * sk_smith_ggx(NdotV, NdotL, alpha) /
    (4.0 * NdotV);
}

// Thin shells (Kay and Greenberg, 1979): a curved translucent shell is seen through more of its
// thickness at grazing angles, so it transmits less there. Its transmission goes from
// 1 - faceOpacity where it faces the viewer (|cosView| = 1) to 1 - edgeOpacity at its silhouette
// (cosView = 0): t = t_edge + (t_face - t_edge) (1 - (1 - |cosView|)^exponent). The opacity, 1 - t.
SK_INLINE real sk_thin_shell_opacity(real faceOpacity, real edgeOpacity, real cosView, real exponent)
{
  real through = 1.0 - sk_power(1.0 - min(abs(cosView), 1.0), exponent);
  return mix(edgeOpacity, faceOpacity, through);
}
