// Flat shading, in the geometry shader: a triangle's front and back colours, computed once.
#if SK_SHADING == SK_SHADING_FLAT && !SK_HAS_PER_FRAGMENT && !SK_HAS_LINES_OR_POINTS && !SK_HAS_PER_VERTEX
// p0, p1, p2 the corners in eye coordinates; `lastNormal` the provoking (last) vertex's normal, zero
// when the mesh has none; c0, c1, c2 the corners' point scalars, where the mesh has them.
void sk_face_colours(vec3 p0, vec3 p1, vec3 p2, vec3 lastNormal, vec3 c0, vec3 c1, vec3 c2, out vec3 front,
  out vec3 back)
{
  vec3 skFaceN = cross(p1 - p0, p2 - p0);
  // A zero-area triangle draws no pixel; its normal is only kept finite.
  skFaceN = length(skFaceN) > 0.0 ? normalize(skFaceN) : vec3(0.0, 0.0, 1.0);
#if SK_HAS_PROVOKING_VERTEX
  // OpenGL's GL_FLAT: the last vertex, with its own normal where the mesh has one.
  vec3 skFaceP = p2;
  skFaceN = length(lastNormal) > 0.0 ? normalize(lastNormal) : skFaceN;
  vec3 skFaceColour = c2;
#else
  // The centroid, with the geometric normal.
  vec3 skFaceP = (p0 + p1 + p2) / 3.0;
  vec3 skFaceColour = (c0 + c1 + c2) / 3.0;
#endif
  sk_front_and_back(skFaceP, skFaceN, sk_view_direction(skFaceP), skFaceColour, front, back);
}
#endif
