// Point lights: L from the point to the light, attenuated with distance where the variant says.
#if SK_POINT_LIGHTS > 0 || SK_SPOT_LIGHTS > 0
#if SK_HAS_ATTENUATION
#define SK_IF_ATTENUATION(value) value
#else
#define SK_IF_ATTENUATION(value) vec3(1.0, 0.0, 0.0)
#endif

// The unit direction from P to a light at `position` (N where they coincide), and in `scale` the
// light's attenuation there: OpenGL's 1 / (c0 + c1 d + c2 d^2) with k = (c0, c1, c2).
vec3 sk_to_light(vec3 P, vec3 N, vec3 position, vec3 k, out real scale)
{
  vec3 toLight = position - P;
#if SK_HAS_ATTENUATION
  scale = sk_attenuation(k, length(toLight));
#else
  scale = 1.0;
#endif
  return sk_normalize_or(toLight, N);
}
#endif

#if SK_POINT_LIGHTS > 0
void sk_add_point_lights(inout vec3 colour, vec3 P, vec3 N, vec3 V)
{
  for (int i = 0; i < SK_POINT_LIGHTS; ++i)
  {
    real scale;
    vec3 L = sk_to_light(P, N, skPointPosition[i], SK_IF_ATTENUATION(skPointAttenuation[i]), scale);
    sk_light(colour, N, L, V, sk_half_vector(L, V), scale, SK_IF_SHADOWS(skPointShadow[i]), skPointDiffuse[i],
      SK_IF_SPECULAR(skPointSpecular[i]), SK_IF_LIGHT_AMBIENT(skPointAmbient[i]));
  }
}
#endif
