# tests of ShadeKit::RenderingEGL
