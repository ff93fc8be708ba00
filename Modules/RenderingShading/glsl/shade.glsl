// The colour of a surface point: P in eye coordinates, N its unit normal, V the unit direction
// to the viewer. The lighting equation of docs/lighting.md with exactly the variant's terms.
vec3 sk_shade(vec3 P, vec3 N, vec3 V)
{
#if SK_SHADING == SK_SHADING_CONSTANT
  // Constant shading: ambient plus diffuse colour, unlit (VTK's colour with lighting off).
  return skAmbient + skDiffuse;
#else
  vec3 colour = vec3(0.0);
#if SK_HAS_EMISSION
  // Emission: light the surface gives off itself (GL_EMISSION).
  colour += skEmission;
#endif
#if SK_HAS_GLOBAL_AMBIENT
  // The light model's ambient (GL_LIGHT_MODEL_AMBIENT) times the material's ambient colour.
  colour += skAmbient * skGlobalAmbient;
#endif
#if SK_DIRECTIONAL_LIGHTS > 0
  sk_add_directional_lights(colour, P, N, V);
#endif
#if SK_POINT_LIGHTS > 0
  sk_add_point_lights(colour, P, N, V);
#endif
#if SK_SPOT_LIGHTS > 0
  sk_add_spot_lights(colour, P, N, V);
#endif
  return colour;
#endif
}
