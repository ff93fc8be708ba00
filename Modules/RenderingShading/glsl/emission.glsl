  // Emission: light the surface gives off itself (GL_EMISSION).
  colour += skEmission;
