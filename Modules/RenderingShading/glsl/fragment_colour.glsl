// Lighting per fragment: Phong shading, and flat or Gouraud where the draw's colours exist only
// per fragment (cell scalars, textures, a backface property, shadow maps).
#if SK_SHADING == SK_SHADING_PHONG || (SK_SHADING != SK_SHADING_CONSTANT && SK_HAS_PER_FRAGMENT)
// P in eye coordinates; `normal` VTK's interpolated, normalised normal, which VTK has turned
// towards the viewer on back faces; `diffuse` and `ambient` VTK's colours for this fragment.
vec3 sk_fragment_colour(vec3 P, vec3 normal, bool parallelProjection, vec3 diffuse, vec3 ambient)
{
#if SK_SHADING == SK_SHADING_FLAT
  // The face's normal from the surface itself (VTK's interpolated normal would be smooth),
  // facing the viewer as VTK's normal does.
  vec3 N = normalize(cross(dFdx(P), dFdy(P)));
  N = dot(N, parallelProjection ? vec3(0.0, 0.0, 1.0) : -P) < 0.0 ? -N : N;
#else
  vec3 N = normal;
#endif
#if !SK_HAS_TWO_SIDED
  // One-sided lighting: a back face is lit with its own, averted normal.
  N = gl_FrontFacing ? N : -N;
#endif
  vec3 V = sk_view_direction(P);
  // VTK normalised the interpolated normal: a zero one (a degenerate mesh's) is now NaN or zero,
  // and is lit as if it faced the viewer (NaN fails the comparison too).
  N = dot(N, N) > 0.25 ? N : V;
#if SK_HAS_VTK_COLOURS
  skDiffuse = diffuse;
  skAmbient = ambient;
#endif
#if SK_SHADING == SK_SHADING_FLAT
  // A face's colour, clamped as OpenGL clamps a lit colour (and as the per-face path does).
  return clamp(sk_shade(P, N, V), 0.0, 1.0);
#else
  return sk_shade(P, N, V);
#endif
}
#endif
