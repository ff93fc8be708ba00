  // Point lights: L from the point to the light.
  for (int i = 0; i < SK_POINT_LIGHTS; ++i)
  {
    vec3 toLight = skPointPosition[i] - P;
    vec3 L = sk_normalize_or(toLight, N);
    real scale = 1.0;
//SK::Attenuation
//SK::LightTerms
  }
