    // The light's own ambient colour (GL_AMBIENT of the light) times the material's.
    colour += @SCALE@skAmbient * @LIGHT@Ambient[i];
