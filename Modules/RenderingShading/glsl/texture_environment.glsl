// The actor's texture on a lit fragment: OpenGL's texture environment, then the colour sum
// (vtkShadeKitTextureEnvironment is the same in C++, the reference of the tests).
#if SK_HAS_TEXTURE
// A texel as sampled, as OpenGL's texture environment sees it. VTK uploads images of one and two
// components as RGBA texels, (L, L, L, 1) and (L, L, L, A), which need nothing; a texture object
// of one or two components samples as (L, 0, 0, 1) or (L, A, 0, 1).
vec4 sk_texel(vec4 sampled)
{
#if SK_HAS_TEXTURE_LUMINANCE && SK_HAS_TEXTURE_ALPHA
  return vec4(sampled.rrr, sampled.g);
#elif SK_HAS_TEXTURE_LUMINANCE
  return vec4(sampled.rrr, 1.0);
#else
  return sampled;
#endif
}

// `fragment` is the primary colour and alpha (emission, ambient, diffuse), `secondary` the
// specular sum, added after the texture as GL_SEPARATE_SPECULAR_COLOR does. Not clamped.
vec4 sk_texture_environment(vec4 fragment, vec4 texel, vec3 secondary)
{
#if SK_TEXTURE_MODE == SK_TEXTURE_MODE_MODULATE
  // GL_MODULATE: the texel scales the colour (and the alpha, where it has one: else it is 1).
  vec4 c = fragment * texel;
#elif SK_TEXTURE_MODE == SK_TEXTURE_MODE_REPLACE && SK_HAS_TEXTURE_ALPHA
  vec4 c = texel;
#elif SK_TEXTURE_MODE == SK_TEXTURE_MODE_REPLACE
  // GL_REPLACE of a texture without alpha keeps the fragment's.
  vec4 c = vec4(texel.rgb, fragment.a);
#else
  // GL_DECAL: the texel over the colour by its alpha; the fragment's alpha stays.
  vec4 c = vec4(mix(fragment.rgb, texel.rgb, texel.a), fragment.a);
#endif
  c.rgb += secondary;
  return c;
}
#endif
