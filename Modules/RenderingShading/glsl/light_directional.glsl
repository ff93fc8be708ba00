  // Directional lights: at infinity, L is the same at every point.
  for (int i = 0; i < SK_DIRECTIONAL_LIGHTS; ++i)
  {
    vec3 L = skDirectionalToLight[i];
    real scale = 1.0;
//SK::LightTerms
  }
