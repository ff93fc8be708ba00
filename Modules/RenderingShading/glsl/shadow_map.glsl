// Shadow maps (vtkShadeKitShadowMapPass): how much of a light reaches the fragment, 1 lit, 0 in
// shadow. Each map holds, per texel, the depth of the nearest opaque surface along the light's
// axis (a hardware depth, turned back into a distance here).
//
// The light's view: it looks down -z. `projection`: x 1 for a perspective map (spot and point
// lights) or 0 for an orthographic one (directional), y and z the near and far distances, w the
// half extent: tan(half the field of view), or half the box's width. `tile`: the face's part of
// the map (offset xy, size zw; a point light's six faces share one map). `kernel`: x the
// percentage-closer kernel's radius in texels, y the light's size (the diameter of a spot or point
// light's disc, the angular diameter in radians of a directional light; 0 a point source), z the
// face's size in texels.

// The distance along the light's axis that the map stores at `uv`.
float sk_shadow_stored(sampler2D map, vec2 uv, vec4 projection)
{
  float d = texture(map, uv).r;
  return projection.x > 0.5 ? projection.y * projection.z / (projection.z - d * (projection.z - projection.y))
                            : projection.y + d * (projection.z - projection.y);
}

// The fraction of taps lit, over a (2k+1)^2 grid of texel centres `step` texels apart around
// `uv`. Each tap compares the stored depth with the receiver's own depth at that tap, from the
// receiver's plane (`slope`: depth per unit of uv), so that a sloped receiver does not shadow
// itself at a wide kernel: the bias is left only for rounding, a fraction of a texel.
float sk_shadow_pcf(sampler2D map, vec2 uv, float depth, vec2 slope, float bias, float radiusTexels, vec4 tile,
  vec4 projection, float size)
{
  int k = int(min(ceil(radiusTexels), 5.0));
  float step = k > 0 ? radiusTexels / float(k) : 0.0;
  vec2 texel = tile.zw / size;
  vec2 lo = tile.xy + 0.5 * texel;
  vec2 hi = tile.xy + tile.zw - 0.5 * texel;
  float lit = 0.0;
  for (int i = -k; i <= k; ++i)
  {
    for (int j = -k; j <= k; ++j)
    {
      vec2 at = uv + vec2(float(i), float(j)) * step * texel;
      // The texel's centre, where its depth was rasterised.
      vec2 centre = clamp(tile.xy + (floor((at - tile.xy) / texel) + 0.5) * texel, lo, hi);
      float receiver = depth + dot(slope, centre - uv);
      lit += sk_shadow_stored(map, centre, projection) >= receiver - bias ? 1.0 : 0.0;
    }
  }
  return lit / float((2 * k + 1) * (2 * k + 1));
}

// `q`: the fragment in the light's view; `dqdx`, `dqdy`: its screen derivatives (from the view
// position's, which are defined everywhere, so that a point light's face change between pixels
// does not break them).
float sk_shadow_factor(sampler2D map, vec3 q, vec3 dqdx, vec3 dqdy, vec4 projection, vec4 tile, vec4 kernel)
{
  float depth = -q.z;
  if (depth <= projection.y)
  {
    return 1.0; // nearer to the light than anything the map holds
  }
  bool perspective = projection.x > 0.5;
  float scale = perspective ? depth * projection.w : projection.w; // half the map's width, at this depth
  vec2 ndc = q.xy / scale;
  if (any(greaterThan(abs(ndc), vec2(1.0))))
  {
    return 1.0; // outside the map: nothing casts a shadow there (outside a spot's cone, it is dark)
  }
  vec2 uv = tile.xy + (0.5 + 0.5 * ndc) * tile.zw;
  // The receiver's plane: d(uv) and d(depth) along the screen, solved for depth per unit of uv.
  vec2 duvdx = perspective ? 0.5 * tile.zw * (dqdx.xy * depth + q.xy * dqdx.z) / (depth * depth * projection.w)
                           : 0.5 * tile.zw * dqdx.xy / projection.w;
  vec2 duvdy = perspective ? 0.5 * tile.zw * (dqdy.xy * depth + q.xy * dqdy.z) / (depth * depth * projection.w)
                           : 0.5 * tile.zw * dqdy.xy / projection.w;
  float det = duvdx.x * duvdy.y - duvdx.y * duvdy.x;
  vec2 slope = abs(det) > 1e-20
    ? vec2(duvdy.y * -dqdx.z - duvdx.y * -dqdy.z, duvdx.x * -dqdy.z - duvdy.x * -dqdx.z) / det
    : vec2(0.0);
  // A texel's width in the world here; the slope is held to 8 of depth per texel's width, where
  // the surface is nearly edge-on to the light.
  float texelWorld = 2.0 * scale / kernel.z;
  vec2 texel = tile.zw / kernel.z;
  float most = 8.0 * texelWorld / texel.x;
  slope = clamp(slope, vec2(-most), vec2(most));
  float bias = 0.5 * texelWorld + 1e-5 * depth;
  float radius = kernel.x;
  if (kernel.y > 0.0)
  {
    // Percentage-closer soft shadows: the blockers' mean depth over the region that can hide part
    // of the light, then the penumbra that depth gives by similar triangles.
    float reach = perspective ? kernel.y / (depth * 2.0 * projection.w) // the light's width seen from here, in uv
                              : (depth - projection.y) * tan(0.5 * kernel.y) / projection.w;
    float searchTexels = min(0.5 * reach * kernel.z, 32.0);
    int k = int(min(ceil(searchTexels), 4.0));
    float step = k > 0 ? searchTexels / float(k) : 0.0;
    float blockers = 0.0;
    float sum = 0.0;
    for (int i = -k; i <= k; ++i)
    {
      for (int j = -k; j <= k; ++j)
      {
        vec2 at = clamp(uv + vec2(float(i), float(j)) * step * texel, tile.xy, tile.xy + tile.zw);
        float stored = sk_shadow_stored(map, at, projection);
        if (stored < depth + dot(slope, at - uv) - bias)
        {
          blockers += 1.0;
          sum += stored;
        }
      }
    }
    if (blockers == 0.0)
    {
      return 1.0;
    }
    float blocker = sum / blockers;
    float penumbra = perspective ? kernel.y * (depth - blocker) / blocker : 2.0 * (depth - blocker) * tan(0.5 * kernel.y);
    radius = max(radius, 0.5 * penumbra / texelWorld);
  }
  return sk_shadow_pcf(map, uv, depth, slope, bias, radius, tile, projection, kernel.z);
}
