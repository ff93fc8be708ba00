// Spot lights: point lights limited to a cone about their axis.
#if SK_SPOT_LIGHTS > 0
void sk_add_spot_lights(inout vec3 colour, vec3 P, vec3 N, vec3 V)
{
  for (int i = 0; i < SK_SPOT_LIGHTS; ++i)
  {
    real attenuation;
    vec3 L = sk_to_light(P, N, skSpotPosition[i], SK_IF_ATTENUATION(skSpotAttenuation[i]), attenuation);
    real scale = sk_spot(L, skSpotAxis[i], skSpotCosCutoff[i], skSpotExponent[i]) * attenuation;
    sk_light(colour, N, L, V, sk_half_vector(L, V), scale, SK_IF_SHADOWS(skSpotShadow[i]), skSpotDiffuse[i],
      SK_IF_SPECULAR(skSpotSpecular[i]), SK_IF_LIGHT_AMBIENT(skSpotAmbient[i]));
  }
}
#endif
