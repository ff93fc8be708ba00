  // Spot lights: point lights limited to a cone about their axis.
  for (int i = 0; i < SK_SPOT_LIGHTS; ++i)
  {
    vec3 toLight = skSpotPosition[i] - P;
    vec3 L = sk_normalize_or(toLight, N);
    real scale = sk_spot(L, skSpotAxis[i], skSpotCosCutoff[i], skSpotExponent[i]);
//SK::Attenuation
//SK::LightTerms
  }
