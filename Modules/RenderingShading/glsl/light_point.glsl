// Point lights: L from the point to the light, attenuated with distance where the variant says.
#if SK_POINT_LIGHTS > 0
void sk_add_point_lights(inout vec3 colour, vec3 P, vec3 N, vec3 V)
{
  for (int i = 0; i < SK_POINT_LIGHTS; ++i)
  {
    vec3 toLight = skPointPosition[i] - P;
    vec3 L = sk_normalize_or(toLight, N);
    real scale = 1.0;
#if SK_HAS_ATTENUATION
    // OpenGL's distance attenuation 1 / (c0 + c1 d + c2 d^2).
    scale *= sk_attenuation(skPointAttenuation[i], length(toLight));
#endif
    sk_add_light(colour, N, L, V, scale, SK_IF_SHADOWS(skPointShadow[i]), skPointDiffuse[i],
      SK_IF_SPECULAR(skPointSpecular[i]), SK_IF_LIGHT_AMBIENT(skPointAmbient[i]));
  }
}
#endif
