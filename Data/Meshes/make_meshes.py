#!/usr/bin/env python3
"""Writes the small meshes of Data/Meshes: one shape per file format ShadeKit reads.

Each is a closed, outward-oriented polyhedron, small enough to read in a diff. Run it again
only to change them (the files are committed, the build never runs it).
"""
import base64
import json
import math
import struct


def icosphere(subdivisions):
    t = (1 + 5 ** 0.5) / 2
    v = [(-1, t, 0), (1, t, 0), (-1, -t, 0), (1, -t, 0), (0, -1, t), (0, 1, t),
         (0, -1, -t), (0, 1, -t), (t, 0, -1), (t, 0, 1), (-t, 0, -1), (-t, 0, 1)]
    v = [tuple(c / math.sqrt(sum(x * x for x in p)) for c in p) for p in v]
    f = [(0, 11, 5), (0, 5, 1), (0, 1, 7), (0, 7, 10), (0, 10, 11), (1, 5, 9), (5, 11, 4),
         (11, 10, 2), (10, 7, 6), (7, 1, 8), (3, 9, 4), (3, 4, 2), (3, 2, 6), (3, 6, 8),
         (3, 8, 9), (4, 9, 5), (2, 4, 11), (6, 2, 10), (8, 6, 7), (9, 8, 1)]
    for _ in range(subdivisions):
        cache, nf = {}, []

        def mid(a, b):
            key = (min(a, b), max(a, b))
            if key not in cache:
                m = [(v[a][i] + v[b][i]) / 2 for i in range(3)]
                n = math.sqrt(sum(x * x for x in m))
                v.append(tuple(x / n for x in m))
                cache[key] = len(v) - 1
            return cache[key]
        for a, b, c in f:
            ab, bc, ca = mid(a, b), mid(b, c), mid(c, a)
            nf += [(a, ab, ca), (b, bc, ab), (c, ca, bc), (ab, bc, ca)]
        f = nf
    return v, f


def cube():
    v = [(x, y, z) for x in (-0.5, 0.5) for y in (-0.5, 0.5) for z in (-0.5, 0.5)]
    quads = [(0, 1, 3, 2), (4, 6, 7, 5), (0, 4, 5, 1), (2, 3, 7, 6), (0, 2, 6, 4), (1, 5, 7, 3)]
    return v, quads


def fmt(x):
    return ("%.6f" % x).rstrip("0").rstrip(".") if x != 0 else "0"


def write_off(name, v, f):
    with open(name, "w") as out:
        out.write("OFF\n# ShadeKit test mesh (cube with quad faces)\n%d %d 0\n" % (len(v), len(f)))
        for p in v:
            out.write(" ".join(fmt(c) for c in p) + "\n")
        for face in f:
            out.write("%d %s\n" % (len(face), " ".join(map(str, face))))


def write_obj(name, v, f):
    with open(name, "w") as out:
        out.write("# ShadeKit test mesh\nmtllib %s\no sphere\n" % name.replace(".obj", ".mtl"))
        for p in v:
            out.write("v %s\n" % " ".join(fmt(c) for c in p))
        for p in v:
            out.write("vn %s\n" % " ".join(fmt(c) for c in p))
        out.write("usemtl copper\n")
        for face in f:
            out.write("f %s\n" % " ".join("%d//%d" % (i + 1, i + 1) for i in face))
    with open(name.replace(".obj", ".mtl"), "w") as out:
        out.write("# ShadeKit test material\nnewmtl unused\nKd 0 0 1\n\n"
                  "newmtl copper\nKa 0.19 0.07 0.02\nKd 0.70 0.27 0.08\nKs 0.26 0.14 0.09\n"
                  "Ns 12.8\nKe 0 0 0\nd 1\n")


def write_ply(name, v, f):
    with open(name, "w") as out:
        out.write("ply\nformat ascii 1.0\ncomment ShadeKit test mesh\nelement vertex %d\n"
                  "property float x\nproperty float y\nproperty float z\nelement face %d\n"
                  "property list uchar int vertex_indices\nend_header\n" % (len(v), len(f)))
        for p in v:
            out.write(" ".join(fmt(c) for c in p) + "\n")
        for face in f:
            out.write("%d %s\n" % (len(face), " ".join(map(str, face))))


def normal(a, b, c):
    u = [b[i] - a[i] for i in range(3)]
    w = [c[i] - a[i] for i in range(3)]
    n = [u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2], u[0] * w[1] - u[1] * w[0]]
    length = math.sqrt(sum(x * x for x in n))
    return [x / length for x in n]


def write_stl(name, v, f):
    with open(name, "w") as out:
        out.write("solid shadekit\n")
        for a, b, c in f:
            n = normal(v[a], v[b], v[c])
            out.write("  facet normal %s\n    outer loop\n" % " ".join(fmt(x) for x in n))
            for i in (a, b, c):
                out.write("      vertex %s\n" % " ".join(fmt(x) for x in v[i]))
            out.write("    endloop\n  endfacet\n")
        out.write("endsolid shadekit\n")


def write_vtk(name, v, f):
    with open(name, "w") as out:
        out.write("# vtk DataFile Version 3.0\nShadeKit test mesh\nASCII\nDATASET POLYDATA\n")
        out.write("POINTS %d float\n" % len(v))
        for p in v:
            out.write(" ".join(fmt(c) for c in p) + "\n")
        out.write("POLYGONS %d %d\n" % (len(f), sum(len(x) + 1 for x in f)))
        for face in f:
            out.write("%d %s\n" % (len(face), " ".join(map(str, face))))


def write_vtp(name, v, f):
    with open(name, "w") as out:
        out.write('<?xml version="1.0"?>\n<VTKFile type="PolyData" version="0.1" byte_order="LittleEndian">\n'
                  '  <PolyData>\n    <Piece NumberOfPoints="%d" NumberOfPolys="%d">\n' % (len(v), len(f)))
        out.write('      <PointData Normals="Normals">\n'
                  '        <DataArray type="Float32" Name="Normals" NumberOfComponents="3" format="ascii">\n')
        out.write("".join("          %s\n" % " ".join(fmt(c) for c in p) for p in v))
        out.write('        </DataArray>\n      </PointData>\n      <Points>\n'
                  '        <DataArray type="Float32" NumberOfComponents="3" format="ascii">\n')
        out.write("".join("          %s\n" % " ".join(fmt(c) for c in p) for p in v))
        out.write('        </DataArray>\n      </Points>\n      <Polys>\n'
                  '        <DataArray type="Int32" Name="connectivity" format="ascii">\n')
        out.write("".join("          %s\n" % " ".join(map(str, face)) for face in f))
        out.write('        </DataArray>\n        <DataArray type="Int32" Name="offsets" format="ascii">\n')
        offsets, total = [], 0
        for face in f:
            total += len(face)
            offsets.append(total)
        out.write("          %s\n" % " ".join(map(str, offsets)))
        out.write('        </DataArray>\n      </Polys>\n    </Piece>\n  </PolyData>\n</VTKFile>\n')


def write_gltf(name, v, f):
    positions = b"".join(struct.pack("<3f", *p) for p in v)
    indices = b"".join(struct.pack("<3H", *face) for face in f)
    buffer = positions + indices
    lo = [min(p[i] for p in v) for i in range(3)]
    hi = [max(p[i] for p in v) for i in range(3)]
    doc = {
        "asset": {"version": "2.0", "generator": "ShadeKit make_meshes.py"},
        "scene": 0, "scenes": [{"nodes": [0]}], "nodes": [{"mesh": 0}],
        "meshes": [{"primitives": [{"attributes": {"POSITION": 0}, "indices": 1}]}],
        "buffers": [{"byteLength": len(buffer),
                     "uri": "data:application/octet-stream;base64," + base64.b64encode(buffer).decode()}],
        "bufferViews": [{"buffer": 0, "byteOffset": 0, "byteLength": len(positions), "target": 34962},
                        {"buffer": 0, "byteOffset": len(positions), "byteLength": len(indices), "target": 34963}],
        "accessors": [{"bufferView": 0, "componentType": 5126, "count": len(v), "type": "VEC3",
                       "min": lo, "max": hi},
                      {"bufferView": 1, "componentType": 5123, "count": 3 * len(f), "type": "SCALAR"}],
    }
    with open(name, "w") as out:
        json.dump(doc, out, indent=1)
        out.write("\n")


def write_textured_quad():
    """The square [-1, 1]^2 with texture coordinates from 0 to 1, as an OBJ whose .mtl names its
    texture (map_Kd) and a glTF whose material does (baseColorTexture): textured_quad.png, its
    quadrants red (lower left), green (lower right), blue (upper left) and white, is written by
    scripts/make-textures.py."""
    v = [(-1, -1, 0), (1, -1, 0), (1, 1, 0), (-1, 1, 0)]
    uv = [(0, 0), (1, 0), (1, 1), (0, 1)]
    with open("textured_quad.mtl", "w") as out:
        out.write("# The quad's material: its texture, with an option before the file name.\n")
        out.write("newmtl quadrants\nKd 1 1 1\nmap_Kd -s 1 1 1 textured_quad.png\n")
    with open("textured_quad.obj", "w") as out:
        out.write("mtllib textured_quad.mtl\n")
        for p in v:
            out.write("v %s\n" % " ".join(fmt(x) for x in p))
        for t in uv:
            out.write("vt %s\n" % " ".join(fmt(x) for x in t))
        out.write("usemtl quadrants\nf 1/1 2/2 3/3\nf 1/1 3/3 4/4\n")
    positions = b"".join(struct.pack("<3f", *p) for p in v)
    coordinates = b"".join(struct.pack("<2f", *t) for t in uv)
    indices = struct.pack("<6H", 0, 1, 2, 0, 2, 3)
    buffer = positions + coordinates + indices
    doc = {
        "asset": {"version": "2.0", "generator": "ShadeKit make_meshes.py"},
        "scene": 0, "scenes": [{"nodes": [0]}], "nodes": [{"mesh": 0}],
        "meshes": [{"primitives": [{"attributes": {"POSITION": 0, "TEXCOORD_0": 1}, "indices": 2, "material": 0}]}],
        "materials": [{"name": "quadrants", "pbrMetallicRoughness": {"baseColorTexture": {"index": 0}}}],
        "textures": [{"source": 0}],
        "images": [{"uri": "textured_quad.png"}],
        "buffers": [{"byteLength": len(buffer),
                     "uri": "data:application/octet-stream;base64," + base64.b64encode(buffer).decode()}],
        "bufferViews": [{"buffer": 0, "byteOffset": 0, "byteLength": len(positions), "target": 34962},
                        {"buffer": 0, "byteOffset": len(positions), "byteLength": len(coordinates), "target": 34962},
                        {"buffer": 0, "byteOffset": len(positions) + len(coordinates), "byteLength": len(indices),
                         "target": 34963}],
        "accessors": [{"bufferView": 0, "componentType": 5126, "count": 4, "type": "VEC3",
                       "min": [-1, -1, 0], "max": [1, 1, 0]},
                      {"bufferView": 1, "componentType": 5126, "count": 4, "type": "VEC2"},
                      {"bufferView": 2, "componentType": 5123, "count": 6, "type": "SCALAR"}],
    }
    with open("textured_quad.gltf", "w") as out:
        json.dump(doc, out, indent=1)
        out.write("\n")


if __name__ == "__main__":
    write_textured_quad()
    sphere_v, sphere_f = icosphere(2)
    cube_v, cube_f = cube()
    write_off("cube.off", cube_v, cube_f)
    write_obj("icosphere.obj", sphere_v, sphere_f)
    write_ply("icosphere.ply", *icosphere(1))
    write_stl("icosahedron.stl", *icosphere(0))
    write_vtk("icosphere.vtk", *icosphere(1))
    write_vtp("icosphere.vtp", sphere_v, sphere_f)
    write_gltf("icosphere.gltf", *icosphere(1))
