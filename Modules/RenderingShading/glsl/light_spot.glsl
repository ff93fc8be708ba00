// Spot lights: point lights limited to a cone about their axis.
#if SK_SPOT_LIGHTS > 0
void sk_add_spot_lights(inout vec3 colour, vec3 P, vec3 N, vec3 V)
{
  for (int i = 0; i < SK_SPOT_LIGHTS; ++i)
  {
    vec3 toLight = skSpotPosition[i] - P;
    vec3 L = sk_normalize_or(toLight, N);
    real scale = sk_spot(L, skSpotAxis[i], skSpotCosCutoff[i], skSpotExponent[i]);
#if SK_HAS_ATTENUATION
    scale *= sk_attenuation(skSpotAttenuation[i], length(toLight));
#endif
    sk_add_light(colour, N, L, V, scale, SK_IF_SHADOWS(skSpotShadow[i]), skSpotDiffuse[i],
      SK_IF_SPECULAR(skSpotSpecular[i]), SK_IF_LIGHT_AMBIENT(skSpotAmbient[i]));
  }
}
#endif
