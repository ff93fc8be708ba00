// Directional lights: at infinity, L is the same at every point.
#if SK_DIRECTIONAL_LIGHTS > 0
void sk_add_directional_lights(inout vec3 colour, vec3 P, vec3 N, vec3 V)
{
  for (int i = 0; i < SK_DIRECTIONAL_LIGHTS; ++i)
  {
    sk_add_light(colour, N, skDirectionalToLight[i], V, 1.0, SK_IF_SHADOWS(skDirectionalShadow[i]),
      skDirectionalDiffuse[i], SK_IF_SPECULAR(skDirectionalSpecular[i]), SK_IF_LIGHT_AMBIENT(skDirectionalAmbient[i]));
  }
}
#endif
