#!/usr/bin/env python3
"""Writes the gallery's and the tests' texture images into Data/Textures (plain Python, no
imaging library): run it again to remake them.

- checkerboard.png: 256 x 256, 8 x 8 checks of black and white, 8-bit grey. The analytic
  checkerboard the filtering study measures against has the same checks.
- uv_grid.png: 256 x 256 RGB, hue by u and brightness by v, with a dark line every 32 texels
  and the four quadrants told apart, to show orientation, seams and stretching.
- decal.png: 128 x 128 RGBA, a disc of colour with alpha 1 inside, 0 outside, for GL_DECAL.
- ripples_normal.png: 256 x 256 RGB, the tangent-space normals of a rippled height field, a
  normal map.
- ../Meshes/textured_quad.png: 8 x 8 RGB quadrants, the texture Data/Meshes/textured_quad.obj's
  .mtl and textured_quad.gltf name.
"""
import math
import os
import struct
import sys
import zlib


def write_png(path, width, height, channels, rows, srgb=True):
    colour_type = {1: 0, 2: 4, 3: 2, 4: 6}[channels]
    raw = b"".join(b"\x00" + bytes(row) for row in rows)

    def chunk(kind, data):
        return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data) & 0xFFFFFFFF)

    header = struct.pack(">IIBBBBB", width, height, 8, colour_type, 0, 0, 0)
    with open(path, "wb") as f:
        f.write(b"\x89PNG\r\n\x1a\n")
        f.write(chunk(b"IHDR", header))
        if srgb:
            # Declared sRGB (rendering intent: perceptual), as a painted texture is; data (a
            # normal map) is not.
            f.write(chunk(b"sRGB", b"\x00"))
        f.write(chunk(b"IDAT", zlib.compress(raw, 9)))
        f.write(chunk(b"IEND", b""))


def checkerboard():
    n, checks = 256, 8
    side = n // checks
    # PNG rows are top-down; the checks are symmetric, so the order does not matter.
    return [[255 if ((x // side) + (y // side)) % 2 == 0 else 0 for x in range(n)] for y in range(n)]


def uv_grid():
    n = 256
    rows = []
    for y in range(n):
        v = 1.0 - (y + 0.5) / n  # PNG's first row is the top, v = 1
        row = []
        for x in range(n):
            u = (x + 0.5) / n
            h = u * 6.0
            i = int(h) % 6
            f = h - int(h)
            rgb = [(1, f, 0), (1 - f, 1, 0), (0, 1, f), (0, 1 - f, 1), (f, 0, 1), (1, 0, 1 - f)][i]
            brightness = 0.35 + 0.65 * v
            line = x % 32 == 0 or y % 32 == 0
            quadrant = (0.15 if (u < 0.5) == (v < 0.5) else 0.0)
            for c in rgb:
                value = 0.08 if line else min(1.0, c * brightness + quadrant)
                row.append(int(round(255 * value)))
        rows.append(row)
    return rows


def decal():
    n = 128
    rows = []
    for y in range(n):
        row = []
        for x in range(n):
            dx, dy = (x + 0.5) / n - 0.5, (y + 0.5) / n - 0.5
            r = math.hypot(dx, dy)
            inside = r < 0.35
            ring = 0.5 + 0.5 * math.cos(r * 40)
            row += [230, int(60 + 150 * ring), 40, 255 if inside else 0]
        rows.append(row)
    return rows


def quadrants():
    # Red lower left, green lower right, blue upper left, white upper right (PNG rows top-down).
    n = 8
    rows = []
    for y in range(n):
        row = []
        for x in range(n):
            top, right = y < n // 2, x >= n // 2
            row += [(0, 0, 255), (255, 255, 255), (255, 0, 0), (0, 255, 0)][(0 if top else 2) + (1 if right else 0)]
        rows.append(row)
    return rows


def ripples_normal():
    # The normals of the height h(u, v) = 0.02 sin(16 pi u) sin(12 pi v) on a unit square:
    # n = (-dh/du, -dh/dv, 1), encoded as (n + 1) / 2 in RGB.
    n = 256
    rows = []
    for y in range(n):
        v = 1.0 - (y + 0.5) / n
        row = []
        for x in range(n):
            u = (x + 0.5) / n
            du = 0.02 * 16 * math.pi * math.cos(16 * math.pi * u) * math.sin(12 * math.pi * v)
            dv = 0.02 * 12 * math.pi * math.sin(16 * math.pi * u) * math.cos(12 * math.pi * v)
            length = math.sqrt(du * du + dv * dv + 1)
            row += [int(round(255 * (0.5 + 0.5 * c / length))) for c in (-du, -dv, 1.0)]
        rows.append(row)
    return rows


def main():
    out = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "Data", "Textures")
    os.makedirs(out, exist_ok=True)
    write_png(os.path.join(out, "checkerboard.png"), 256, 256, 1, checkerboard())
    write_png(os.path.join(out, "uv_grid.png"), 256, 256, 3, uv_grid())
    write_png(os.path.join(out, "decal.png"), 128, 128, 4, decal())
    write_png(os.path.join(out, "ripples_normal.png"), 256, 256, 3, ripples_normal(), srgb=False)
    # The texture of Data/Meshes/textured_quad.obj and .gltf (written by make_meshes.py).
    meshes = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "Data", "Meshes")
    write_png(os.path.join(meshes, "textured_quad.png"), 8, 8, 3, quadrants())
    return 0


if __name__ == "__main__":
    sys.exit(main())
