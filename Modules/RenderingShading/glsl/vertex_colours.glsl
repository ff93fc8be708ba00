// Gouraud shading, in the vertex shader: the vertex's front and back colours.
#if SK_SHADING == SK_SHADING_GOURAUD && !SK_HAS_PER_FRAGMENT
// P and `normal` in eye coordinates; `scalar` the vertex's colour where the mesh has point
// scalars, its ambient and diffuse colour (OpenGL's GL_COLOR_MATERIAL, VTK's default scalar
// mode) times the property's coefficients.
void sk_vertex_colours(vec3 P, vec3 normal, vec3 scalar, out vec3 front, out vec3 back)
{
#if SK_HAS_LOCAL_VIEWER
  vec3 V = normalize(-P);
#else
  vec3 V = vec3(0.0, 0.0, 1.0);
#endif
  // A zero-length normal (a degenerate mesh's) is lit as if it faced the viewer.
  vec3 N = length(normal) > 0.0 ? normalize(normal) : V;
#if SK_HAS_VTK_COLOURS
  skAmbient = skAmbientCoefficient * scalar;
  skDiffuse = skDiffuseCoefficient * scalar;
#endif
  // OpenGL clamps each vertex's colour to [0, 1] before interpolating it (2.14.1).
  front = clamp(sk_shade(P, N, V), 0.0, 1.0);
#if SK_HAS_TWO_SIDED
  back = clamp(sk_shade(P, -N, V), 0.0, 1.0);
#else
  back = front;
#endif
}
#endif
