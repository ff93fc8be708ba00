// Surface with edges, in the fragment shader (only where edges are drawn, beside VTK's edge
// declarations, so not under a feature macro: the Gouraud and flat fragment shaders carry no
// lighting preamble). VTK's edge geometry shader gives each fragment its triangle's three edges
// as screen-space line equations: xy the unit normal pointing into the triangle, w the offset,
// z added to the distance (a line width for an edge that is not drawn, the inner edges of a
// polygon). Returns how much of the fragment the nearest drawn edge covers: 1 within half the
// line width, falling to 0 over one pixel. (The geometry shader widens each triangle by half a
// line width, for the outer half of its edges' lines; beyond an edge that is not drawn, that
// margin overlaps the polygon's next triangle and is discarded.)
float sk_edge_coverage(vec4 edges[3], float lineWidth, vec2 pixel)
{
  float nearest = 1.0e30;
  for (int i = 0; i < 3; ++i)
  {
    float distance = dot(edges[i].xy, pixel) + edges[i].w;
    if (distance < -0.5 && edges[i].z > 0.0)
    {
      discard;
    }
    nearest = min(nearest, distance + edges[i].z);
  }
  return clamp(0.5 + 0.5 * lineWidth - nearest, 0.0, 1.0);
}
