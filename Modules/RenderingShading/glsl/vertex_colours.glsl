// Gouraud shading, in the vertex shader: the vertex's front and back colours. (Flat shading of
// lines and points too, and of triangles lit per vertex: each vertex lit, the primitive coloured
// by its provoking vertex.)
#if (SK_SHADING == SK_SHADING_GOURAUD || (SK_SHADING == SK_SHADING_FLAT && (SK_HAS_LINES_OR_POINTS || SK_HAS_PER_VERTEX))) && !SK_HAS_PER_FRAGMENT
// P and `normal` in eye coordinates; `scalar` the vertex's point scalar colour, if any.
void sk_vertex_colours(vec3 P, vec3 normal, vec3 scalar, out vec3 front, out vec3 back)
{
  vec3 V = sk_view_direction(P);
  // A zero-length normal (a degenerate mesh's) is lit as if it faced the viewer. (normalize() by
  // hand: one square root, not two.)
  real squared = dot(normal, normal);
  vec3 N = squared > 0.0 ? normal * inversesqrt(squared) : V;
  sk_front_and_back(P, N, V, scalar, front, back);
}
#endif
