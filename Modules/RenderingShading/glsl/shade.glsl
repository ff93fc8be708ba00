// The unit direction to the viewer from P (eye coordinates): to the eye for a local viewer, else
// +z, the viewer at infinity (OpenGL's default).
vec3 sk_view_direction(vec3 P)
{
#if SK_HAS_LOCAL_VIEWER
  return normalize(-P);
#else
  return vec3(0.0, 0.0, 1.0);
#endif
}

// The colour of a surface point: P in eye coordinates, N its unit normal, V the unit direction
// to the viewer. The lighting equation of docs/lighting.md with exactly the variant's terms.
vec3 sk_shade(vec3 P, vec3 N, vec3 V)
{
#if SK_SHADING == SK_SHADING_CONSTANT
  // Constant shading: ambient plus diffuse colour, unlit (VTK's colour with lighting off).
#if SK_HAS_VTK_COLOURS
  return skAmbient + skDiffuse;
#else
  return skUnlitColour;
#endif
#else
  vec3 colour = vec3(0.0);
#if SK_HAS_TEXTURE
  skSecondary = vec3(0.0);
#endif
#if SK_HAS_EMISSION
  // Emission: light the surface gives off itself (GL_EMISSION).
  colour += skEmission;
#endif
#if SK_HAS_GLOBAL_AMBIENT
  // The light model's ambient (GL_LIGHT_MODEL_AMBIENT) times the material's ambient colour.
  colour += SK_TIMES_AMBIENT(skGlobalAmbient);
#endif
#if SK_LIGHTS_ONE_SIDE
  // The back side's sums start from the terms that do not depend on the normal.
  skBackSum = colour;
#if SK_HAS_TEXTURE
  skBackSecondarySum = vec3(0.0);
#endif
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

#if (SK_SHADING == SK_SHADING_FLAT || SK_SHADING == SK_SHADING_GOURAUD) && !SK_HAS_PER_FRAGMENT
#if SK_HAS_TEXTURE
// The front and back specular sums of the last sk_front_and_back(), clamped as the colours are.
vec3 skFrontSecondary, skBackSecondary;
#endif
// A vertex's or a face's front and back colours (Gouraud, flat), clamped to [0, 1] as OpenGL does
// before it interpolates them (2.14.1). `scalar` is the point scalars' colour where the mesh has
// them: its ambient and diffuse colour (OpenGL's GL_COLOR_MATERIAL, VTK's default scalar mode)
// times the property's coefficients.
void sk_front_and_back(vec3 P, vec3 N, vec3 V, vec3 scalar, out vec3 front, out vec3 back)
{
#if SK_HAS_VTK_COLOURS
  skAmbient = skAmbientCoefficient * scalar;
  skDiffuse = skDiffuseCoefficient * scalar;
#endif
  front = clamp(sk_shade(P, N, V), 0.0, 1.0);
#if SK_HAS_TEXTURE
  // OpenGL clamps the primary and the secondary colour apart (2.14.1).
  skFrontSecondary = clamp(skSecondary, 0.0, 1.0);
#endif
#if SK_HAS_TWO_SIDED
  // sk_shade() lit both sides at once (SK_LIGHTS_ONE_SIDE): the back side's sums, with -N.
  back = clamp(skBackSum, 0.0, 1.0);
#if SK_HAS_TEXTURE
  skBackSecondary = clamp(skBackSecondarySum, 0.0, 1.0);
#endif
#else
  back = front;
#if SK_HAS_TEXTURE
  skBackSecondary = skFrontSecondary;
#endif
#endif
}
#endif
