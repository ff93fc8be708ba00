// Directional lights: at infinity, L is the same at every point.
#if SK_DIRECTIONAL_LIGHTS > 0
// Seen from infinity, a directional light's half vector is the same everywhere: a uniform.
#if SK_HAS_SPECULAR && SK_REFLECTION == SK_REFLECTION_BLINN && !SK_HAS_LOCAL_VIEWER
#define SK_DIRECTIONAL_HALF(i) skDirectionalHalf[i]
#else
#define SK_DIRECTIONAL_HALF(i) sk_half_vector(skDirectionalToLight[i], V)
#endif
void sk_add_directional_lights(inout vec3 colour, vec3 P, vec3 N, vec3 V)
{
  for (int i = 0; i < SK_DIRECTIONAL_LIGHTS; ++i)
  {
    sk_light(colour, N, skDirectionalToLight[i], V, SK_DIRECTIONAL_HALF(i), 1.0,
      SK_IF_SHADOWS(skDirectionalShadow[i]), skDirectionalDiffuse[i], SK_IF_SPECULAR(skDirectionalSpecular[i]), SK_IF_LIGHT_AMBIENT(skDirectionalAmbient[i]));
  }
}
#endif
