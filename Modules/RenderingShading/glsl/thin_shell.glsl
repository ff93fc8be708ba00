// Thin-shell transparency (Kay and Greenberg), in the fragment shader of every lit model: the
// fragment's opacity from the angle between its normal and the direction to the eye (the real
// one: this is geometry, not the light model's viewer). `normal` is VTK's interpolated normal.
#if SK_HAS_THIN_SHELL
float sk_fragment_opacity(float faceOpacity, vec3 normal, vec3 P, bool parallelProjection)
{
  vec3 V = parallelProjection ? vec3(0.0, 0.0, 1.0) : normalize(-P);
  float cosView = dot(normal, normal) > 0.0 ? dot(normalize(normal), V) : 1.0;
  return sk_thin_shell_opacity(faceOpacity, skEdgeOpacity, cosView, skShellExponent);
}
#endif
