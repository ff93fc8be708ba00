  // The light model's ambient (GL_LIGHT_MODEL_AMBIENT) times the material's ambient colour.
  colour += skAmbient * skGlobalAmbient;
