#!/usr/bin/env python3
"""Writes the hostile-input corpus of Testing/Data/Bad (see README.md there).

Every file of the corpus is written here, binary and text alike, so that none is opaque: each
function below says what is wrong with its file. cases.tsv (the manifest, written by hand) says
what `shadekit` must answer for each. Run it from anywhere; it writes beside itself:

    python3 Testing/Data/Bad/make_bad_inputs.py

The files are committed; the build never runs this script. Python 3 standard library only.
"""
import base64
import json
import math
import os
import struct
import zlib

HERE = os.path.dirname(os.path.abspath(__file__))

# One small valid triangle, used wherever a file needs some geometry.
TRI_V = [(0.0, 0.0, 0.0), (1.0, 0.0, 0.0), (0.0, 1.0, 0.0)]
TRI_F = [(0, 1, 2)]
NAN = float("nan")
INF = float("inf")


def write(name, data):
    path = os.path.join(HERE, name)
    os.makedirs(os.path.dirname(path), exist_ok=True)
    if isinstance(data, str):
        data = data.encode("utf-8")
    with open(path, "wb") as out:
        out.write(data)


# --- STL --------------------------------------------------------------------------------------
def stl_binary(triangles, declared=None, header=b"ShadeKit hostile-input corpus"):
    """80-byte header, uint32 triangle count (`declared`, else the real one), 50 bytes each."""
    body = b""
    for tri in triangles:
        body += struct.pack("<3f", 0.0, 0.0, 1.0)
        for p in tri:
            body += struct.pack("<3f", *p)
        body += struct.pack("<H", 0)
    count = len(triangles) if declared is None else declared
    return header.ljust(80, b" ")[:80] + struct.pack("<I", count) + body


def stl_ascii(vertex_lines, end=True):
    text = "solid bad\n  facet normal 0 0 1\n    outer loop\n"
    text += "".join("      vertex %s\n" % v for v in vertex_lines)
    text += "    endloop\n  endfacet\n"
    if end:
        text += "endsolid bad\n"
    return text


TWO_TRIS = [TRI_V, [(1.0, 0.0, 0.0), (1.0, 1.0, 0.0), (0.0, 1.0, 0.0)]]


def make_stl():
    write("stl_empty.stl", b"")
    write("stl_ascii_nan.stl", stl_ascii(["0 0 0", "1 nan 0", "0 1 0"]))
    write("stl_ascii_1e400.stl", stl_ascii(["0 0 0", "1e400 0 0", "0 1 0"]))  # beyond a double
    write("stl_ascii_1e300.stl", stl_ascii(["0 0 0", "1e300 0 0", "0 1 0"]))  # beyond a float
    write("stl_ascii_no_endsolid.stl", stl_ascii(["0 0 0", "1 0 0", "0 1 0"], end=False))
    # Ends in the middle of a facet (two vertices of three).
    write("stl_ascii_truncated.stl", "solid bad\n  facet normal 0 0 1\n    outer loop\n"
          "      vertex 0 0 0\n      vertex 1 0 0\n")
    # Neither ASCII ('solid') nor binary (shorter than the 84-byte binary header).
    write("stl_not_an_stl.stl", "hello, this is not a mesh\n")
    # Binary: the header declares 1000 triangles, 0xffffffff triangles (50 * 2^32 bytes), 0.
    write("stl_binary_declares_1000.stl", stl_binary(TWO_TRIS, declared=1000))
    write("stl_binary_declares_ffffffff.stl", stl_binary(TWO_TRIS, declared=0xFFFFFFFF))
    write("stl_binary_zero_triangles.stl", stl_binary([], declared=0))
    write("stl_binary_nan.stl", stl_binary([[(0, 0, 0), (NAN, 0, 0), (0, 1, 0)]]))
    # VALID: a binary STL whose 80-byte header starts with "solid" (many exporters write that).
    write("stl_binary_header_says_solid.stl", stl_binary(TWO_TRIS, header=b"solid exported by a CAD tool"))


# --- PLY --------------------------------------------------------------------------------------
def ply_header(fmt, vertices, faces, vertex_props=("x", "y", "z"), list_type="uchar int",
               vertex_type="float", end=True):
    h = "ply\nformat %s 1.0\ncomment ShadeKit hostile-input corpus\nelement vertex %d\n" % (fmt, vertices)
    h += "".join("property %s %s\n" % (vertex_type, p) for p in vertex_props)
    h += "element face %d\nproperty list %s vertex_indices\n" % (faces, list_type)
    if end:
        h += "end_header\n"
    return h


def ply_ascii(vertices, faces, declared_v=None, declared_f=None, **kw):
    text = ply_header("ascii", len(vertices) if declared_v is None else declared_v,
                      len(faces) if declared_f is None else declared_f, **kw)
    text += "".join(" ".join(str(c) for c in v) + "\n" for v in vertices)
    text += "".join("%d %s\n" % (len(f), " ".join(str(i) for i in f)) for f in faces)
    return text


def ply_binary(order, vertices, faces, declared_v=None, declared_f=None, counts=None):
    """order '<' or '>'; faces as uchar count + int32 indices (`counts` overrides the counts)."""
    fmt = "binary_little_endian" if order == "<" else "binary_big_endian"
    data = ply_header(fmt, len(vertices) if declared_v is None else declared_v,
                      len(faces) if declared_f is None else declared_f).encode()
    for v in vertices:
        data += struct.pack(order + "3f", *v)
    for k, f in enumerate(faces):
        n = len(f) if counts is None else counts[k]
        data += struct.pack(order + "B", n) + struct.pack(order + "%di" % len(f), *f)
    return data


def make_ply():
    write("ply_empty.ply", b"")
    write("ply_not_a_ply.ply", "hello, this is not a mesh\n")
    # A vertex count no file of this size can hold (ascii and binary).
    write("ply_huge_vertex_count.ply", ply_ascii(TRI_V, TRI_F, declared_v=4000000000))
    write("ply_huge_vertex_count_binary.ply", ply_binary("<", TRI_V, TRI_F, declared_v=2147483647))
    write("ply_huge_face_count_ascii.ply", ply_ascii(TRI_V, TRI_F, declared_f=2000000000))
    # Binary bodies cut short: little endian after 2.5 vertices, big endian inside the face list.
    full = ply_binary("<", TRI_V, TRI_F)
    header_len = len(ply_header("binary_little_endian", 3, 1).encode())
    write("ply_truncated_binary_le.ply", full[:header_len + 30])
    full = ply_binary(">", TRI_V, TRI_F)
    write("ply_truncated_binary_be.ply", full[:-6])
    # Face indices out of range or negative.
    write("ply_index_out_of_range.ply", ply_ascii(TRI_V, [(0, 1, 7)]))
    write("ply_index_out_of_range_be.ply", ply_binary(">", TRI_V, [(0, 1, 3)]))
    write("ply_index_negative_le.ply", ply_binary("<", TRI_V, [(0, 1, -5)]))
    # A list count of 255, the most a uchar holds: VALID with 255 indices that exist (a 255-gon),
    # and one whose count runs past the end of the file (3 indices follow).
    ring = [(math.cos(2 * math.pi * k / 255), math.sin(2 * math.pi * k / 255), 0.0) for k in range(255)]
    write("ply_list_255_valid.ply", ply_binary("<", ring, [tuple(range(255))]))
    write("ply_list_255_past_end.ply", ply_binary("<", TRI_V, [(0, 1, 2)], counts=[255]))
    # Per-vertex colours: a float red above 1, a ushort alpha above 255 (a scene's
    # material.vertex_colours reads them; the reader refuses them in any case).
    coloured = [v + c for v, c in zip(TRI_V, [(1.5, 0, 0), (0, 1, 0), (0, 0, 1)])]
    write("ply_colour_above_1.ply", ply_ascii(coloured, TRI_F, vertex_props=("x", "y", "z", "red", "green", "blue")))
    alpha = ply_ascii([v + (255, 255, 255, a) for v, a in zip(TRI_V, (300, 0, 0))], TRI_F,
                      vertex_props=("x", "y", "z")).replace(
        "element face", "property uchar red\nproperty uchar green\nproperty uchar blue\nproperty ushort alpha\n"
        "element face")
    write("ply_alpha_above_255.ply", alpha)
    write("ply_list_negative_count.ply", ply_ascii(TRI_V, []) .replace("element face 0", "element face 1")
          + "-3 0 1 2\n")
    write("ply_face_2_corners.ply", ply_ascii(TRI_V, [(0, 1)]))
    write("ply_missing_z.ply", ply_ascii([(0, 0), (1, 0), (0, 1)], TRI_F, vertex_props=("x", "y")))
    write("ply_no_end_header.ply", ply_header("ascii", 3, 1, end=False) + "0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n")
    write("ply_unknown_format.ply", ply_ascii(TRI_V, TRI_F).replace("format ascii", "format binary_middle_endian"))
    write("ply_unknown_property_type.ply", ply_ascii(TRI_V, TRI_F, vertex_type="float128"))
    write("ply_ascii_nan.ply", ply_ascii([(0, 0, 0), (1, "nan", 0), (0, 1, 0)], TRI_F))
    # VALID: big endian, to show the reader reads it (the bad big-endian files above are bad for
    # their content, not their byte order).
    write("ply_valid_be.ply", ply_binary(">", TRI_V, TRI_F))


# --- OBJ --------------------------------------------------------------------------------------
def obj(faces, vertices=("0 0 0", "1 0 0", "0 1 0"), extra=""):
    return ("# ShadeKit hostile-input corpus\n" + extra + "".join("v %s\n" % v for v in vertices)
            + "".join("f %s\n" % f for f in faces))


def make_obj():
    write("obj_empty.obj", b"")
    write("obj_face_index_out_of_range.obj", obj(["1 2 9"]))
    write("obj_face_index_zero.obj", obj(["0 1 2"]))
    write("obj_face_negative_beyond_start.obj", obj(["-1 -2 -9"]))
    write("obj_face_index_huge.obj", obj(["1 2 99999999999999999999999"]))
    write("obj_face_2_corners.obj", obj(["1 2"]))
    write("obj_normal_index_huge.obj", obj(["1//99999999999999999999 2//1 3//1"], extra="vn 0 0 1\n"))
    write("obj_normal_index_out_of_range.obj", obj(["1//1 2//5 3//1"], extra="vn 0 0 1\n"))
    write("obj_texcoord_index_out_of_range.obj", obj(["1/4 2/1 3/1"], extra="vt 0 0\n"))
    write("obj_nan.obj", obj(["1 2 3"], vertices=("0 0 0", "nan 0 0", "0 1 0")))
    write("obj_1e400.obj", obj(["1 2 3"], vertices=("0 0 0", "1e400 0 0", "0 1 0")))
    write("obj_1e300.obj", obj(["1 2 3"], vertices=("0 0 0", "1e300 0 0", "0 1 0")))
    write("obj_vertex_two_coordinates.obj", obj(["1 2 3"], vertices=("0 0 0", "1 0", "0 1 0")))
    # The material library: a folder, missing, leaving the folder, absolute, or without the
    # material the file uses; and one whose content is bad.
    write("obj_mtllib_is_a_directory.mtl/README.md",
          "A folder with an .mtl name: obj_mtllib_is_a_directory.obj names it as its material library.\n")
    write("obj_mtllib_is_a_directory.obj", obj(["1 2 3"], extra="mtllib obj_mtllib_is_a_directory.mtl\n"))
    write("obj_mtllib_missing.obj", obj(["1 2 3"], extra="mtllib obj_no_such_library.mtl\n"))
    # ../../../ from Testing/Data/Bad is the source tree's root: a real .mtl outside the folder.
    write("obj_mtllib_escape.obj", obj(["1 2 3"], extra="mtllib ../../../Data/Meshes/icosphere.mtl\nusemtl copper\n"))
    write("obj_mtllib_absolute.obj", obj(["1 2 3"], extra="mtllib /etc/passwd\n"))
    write("obj_library.mtl", "# ShadeKit hostile-input corpus: a valid library\nnewmtl red\nKd 0.8 0.1 0.1\n")
    write("obj_material_not_in_library.obj", obj(["1 2 3"], extra="mtllib obj_library.mtl\nusemtl blue\n"))
    write("obj_mtl_nan.mtl", "newmtl bad\nKd 0.5 nan 0.5\n")
    # map_Kd: a texture that does not exist, one outside the folder, one with no file.
    write("obj_map_missing.mtl", "newmtl m\nmap_Kd -s 1 1 1 no_such_texture.png\n")
    write("obj_map_missing.obj", obj(["1 2 3"], extra="mtllib obj_map_missing.mtl\nusemtl m\n"))
    write("obj_map_escape.mtl", "newmtl m\nmap_Kd ../../../Data/Textures/uv_grid.png\n")
    write("obj_map_escape.obj", obj(["1 2 3"], extra="mtllib obj_map_escape.mtl\nusemtl m\n"))
    write("obj_map_no_file.mtl", "newmtl m\nmap_Kd\n")
    write("obj_map_no_file.obj", obj(["1 2 3"], extra="mtllib obj_map_no_file.mtl\nusemtl m\n"))
    write("obj_mtl_nan.obj", obj(["1 2 3"], extra="mtllib obj_mtl_nan.mtl\nusemtl bad\n"))
    # VALID: an OBJ with its library beside it.
    write("obj_valid_with_material.obj", obj(["1 2 3"], extra="mtllib obj_library.mtl\nusemtl red\n"))


# --- OFF --------------------------------------------------------------------------------------
def off(counts, vertices=("0 0 0", "1 0 0", "0 1 0"), faces=("3 0 1 2",), header="OFF"):
    return header + "\n" + counts + "\n" + "".join(v + "\n" for v in vertices) + "".join(f + "\n" for f in faces)


def make_off():
    write("off_empty.off", b"")
    write("off_not_an_off.off", off("3 1 0", header="PLY"))
    write("off_huge_vertex_count.off", off("4000000000 1 0"))
    write("off_huge_face_count.off", off("3 2000000000 0"))
    write("off_negative_counts.off", off("-3 1 0"))
    write("off_truncated.off", "OFF\n3 1 0\n0 0 0\n1 0\n")
    write("off_index_out_of_range.off", off("3 1 0", faces=("3 0 1 3",)))
    write("off_index_negative.off", off("3 1 0", faces=("3 0 -1 2",)))
    write("off_face_2_corners.off", off("3 1 0", faces=("2 0 1",)))
    write("off_face_huge_corner_count.off", off("3 1 0", faces=("1000000000 0 1 2",)))
    write("off_nan.off", off("3 1 0", vertices=("0 0 0", "1 0 nan", "0 1 0")))
    # Binary OFF (Geomview's "OFF BINARY"): big-endian int32 counts, float32 coordinates.
    body = struct.pack(">3i", 3, 1, 0) + b"".join(struct.pack(">3f", *v) for v in TRI_V)
    body += struct.pack(">5i", 3, 0, 1, 2, 0)
    write("off_binary.off", b"OFF BINARY\n" + body)


# --- legacy VTK -------------------------------------------------------------------------------
def vtk(points_line, points, polys, dataset="POLYDATA", kind="ASCII"):
    text = "# vtk DataFile Version 3.0\nShadeKit hostile-input corpus\n%s\nDATASET %s\n" % (kind, dataset)
    text += points_line + "\n" + "".join(p + "\n" for p in points)
    if polys:
        text += "POLYGONS %d %d\n" % (len(polys), sum(len(p.split()) for p in polys))
        text += "".join(p + "\n" for p in polys)
    return text


def make_vtk():
    pts = ("0 0 0", "1 0 0", "0 1 0")
    write("vtk_empty.vtk", b"")
    write("vtk_not_a_vtk_file.vtk", "hello, this is not a mesh\n")
    write("vtk_connectivity_out_of_range.vtk", vtk("POINTS 3 float", pts, ["3 0 1 5"]))
    write("vtk_connectivity_negative.vtk", vtk("POINTS 3 float", pts, ["3 0 -1 2"]))
    write("vtk_declares_1000_holds_3.vtk", vtk("POINTS 1000 float", pts, ["3 0 1 2"]))
    write("vtk_huge_points_count.vtk", vtk("POINTS 4000000000 float", pts, ["3 0 1 2"]))
    write("vtk_unknown_dataset.vtk", vtk("POINTS 3 float", pts, ["3 0 1 2"], dataset="BANANA"))
    write("vtk_nan_points.vtk", vtk("POINTS 3 float", ("0 0 0", "nan 0 0", "0 1 0"), ["3 0 1 2"]))
    # POLYGONS says 1 cell of 4 numbers, the cell says it has 5 points.
    write("vtk_polygon_size_mismatch.vtk",
          vtk("POINTS 3 float", pts, []) + "POLYGONS 1 4\n5 0 1 2 0 1\n")
    # Binary: three float32 points declared, 20 bytes of the 36 present.
    head = ("# vtk DataFile Version 3.0\nShadeKit hostile-input corpus\nBINARY\nDATASET POLYDATA\n"
            "POINTS 3 float\n").encode()
    write("vtk_binary_truncated.vtk", head + b"".join(struct.pack(">3f", *v) for v in TRI_V)[:20])
    # A structured grid of 2e6^3 points, held in a few bytes.


# --- VTK XML (.vtp) ---------------------------------------------------------------------------
def vtp(n_points, points, connectivity, offsets, normals=None, point_type="Float32"):
    text = ('<?xml version="1.0"?>\n<VTKFile type="PolyData" version="0.1" byte_order="LittleEndian">\n'
            '  <PolyData>\n    <Piece NumberOfPoints="%s" NumberOfPolys="%d">\n' % (n_points, len(offsets)))
    if normals is not None:
        text += ('      <PointData Normals="Normals">\n        <DataArray type="Float32" Name="Normals" '
                 'NumberOfComponents="3" format="ascii">%s</DataArray>\n      </PointData>\n' % normals)
    text += ('      <Points>\n        <DataArray type="%s" NumberOfComponents="3" format="ascii">%s'
             '</DataArray>\n      </Points>\n' % (point_type, points))
    text += ('      <Polys>\n        <DataArray type="Int32" Name="connectivity" format="ascii">%s</DataArray>\n'
             '        <DataArray type="Int32" Name="offsets" format="ascii">%s</DataArray>\n      </Polys>\n'
             % (connectivity, offsets and " ".join(map(str, offsets))))
    return text + "    </Piece>\n  </PolyData>\n</VTKFile>\n"


def make_vtp():
    pts = "0 0 0 1 0 0 0 1 0"
    write("vtp_empty.vtp", b"")
    write("vtp_not_xml.vtp", "hello, this is not a mesh\n")
    write("vtp_connectivity_out_of_range.vtp", vtp(3, pts, "0 1 7", [3]))
    good = vtp(3, pts, "0 1 2", [3])
    write("vtp_truncated_xml.vtp", good[:good.index("<Polys>") + 20])
    write("vtp_normals_shorter_than_points.vtp", vtp(3, pts, "0 1 2", [3], normals="0 0 1 0 0 1"))
    write("vtp_nan_points.vtp", vtp(3, "0 0 0 nan 0 0 0 1 0", "0 1 2", [3]))
    write("vtp_offsets_past_end.vtp", vtp(3, pts, "0 1 2", [3, 9]))
    write("vtp_offsets_decreasing.vtp", vtp(3, pts, "0 1 2 0 1 2", [3, 2, 6]))
    write("vtp_declares_1000_points.vtp", vtp(1000, pts, "0 1 2", [3]))
    write("vtp_huge_number_of_points.vtp", vtp(4000000000, pts, "0 1 2", [3]))
    # Binary (base64) points whose text is not base64.
    write("vtp_bad_base64.vtp", vtp(3, pts, "0 1 2", [3]).replace(
        '<DataArray type="Float32" NumberOfComponents="3" format="ascii">' + pts,
        '<DataArray type="Float32" NumberOfComponents="3" format="binary">!!!!not*base64@@@@'))
    # Appended raw data, cut after 10 of its bytes (and no closing tags).
    head = ('<?xml version="1.0"?>\n<VTKFile type="PolyData" version="0.1" byte_order="LittleEndian" '
            'header_type="UInt32">\n  <PolyData>\n    <Piece NumberOfPoints="3" NumberOfPolys="1">\n'
            '      <Points>\n        <DataArray type="Float32" NumberOfComponents="3" format="appended" '
            'offset="0"/>\n      </Points>\n      <Polys>\n'
            '        <DataArray type="Int32" Name="connectivity" format="appended" offset="40"/>\n'
            '        <DataArray type="Int32" Name="offsets" format="appended" offset="56"/>\n'
            '      </Polys>\n    </Piece>\n  </PolyData>\n  <AppendedData encoding="raw">\n   _').encode()
    raw = struct.pack("<I", 36) + b"".join(struct.pack("<3f", *v) for v in TRI_V)
    write("vtp_appended_truncated.vtp", head + raw[:10])


# --- glTF and GLB -----------------------------------------------------------------------------
def gltf_parts(positions=TRI_V, indices=(0, 1, 2)):
    pos = b"".join(struct.pack("<3f", *p) for p in positions)
    idx = b"".join(struct.pack("<H", i) for i in indices)
    idx += b"\0" * (-len(idx) % 4)
    return pos, idx


def gltf_doc(uri="inline", positions=TRI_V, indices=(0, 1, 2), **changes):
    """A one-triangle glTF; `changes` replace top-level entries (a callable edits the dict)."""
    pos, idx = gltf_parts(positions, indices)
    data = pos + idx
    buffer = {"byteLength": len(data)}
    if uri == "inline":
        buffer["uri"] = "data:application/octet-stream;base64," + base64.b64encode(data).decode()
    elif uri is not None:
        buffer["uri"] = uri
    doc = {
        "asset": {"version": "2.0", "generator": "ShadeKit hostile-input corpus"},
        "scene": 0, "scenes": [{"nodes": [0]}], "nodes": [{"mesh": 0}],
        "meshes": [{"primitives": [{"attributes": {"POSITION": 0}, "indices": 1}]}],
        "buffers": [buffer],
        "bufferViews": [{"buffer": 0, "byteOffset": 0, "byteLength": len(pos)},
                        {"buffer": 0, "byteOffset": len(pos), "byteLength": 2 * len(indices)}],
        "accessors": [{"bufferView": 0, "componentType": 5126, "count": len(positions), "type": "VEC3",
                       "min": [0, 0, 0], "max": [1, 1, 0]},
                      {"bufferView": 1, "componentType": 5123, "count": len(indices), "type": "SCALAR"}],
    }
    for key, value in changes.items():
        if callable(value):
            value(doc)
        else:
            doc[key] = value
    return doc, data


def gltf_text(doc):
    return json.dumps(doc, indent=1) + "\n"


def glb(doc, bin_data=None, magic=b"glTF", version=2, length=None, json_length=None, json_bytes=None):
    js = json_bytes if json_bytes is not None else json.dumps(doc).encode()
    js += b" " * (-len(js) % 4)
    chunks = struct.pack("<I", len(js) if json_length is None else json_length) + b"JSON" + js
    if bin_data is not None:
        b = bin_data + b"\0" * (-len(bin_data) % 4)
        chunks += struct.pack("<I", len(b)) + b"BIN\0" + b
    total = 12 + len(chunks)
    return magic + struct.pack("<II", version, total if length is None else length) + chunks


def make_gltf():
    def edit(path, value):
        """A change at doc[path[0]][path[1]]...; returns a callable for gltf_doc."""
        def apply(doc):
            node = doc
            for key in path[:-1]:
                node = node[key]
            node[path[-1]] = value
        return apply

    write("gltf_empty.gltf", b"")
    write("gltf_not_json.gltf", "hello, this is not a mesh\n")
    doc, data = gltf_doc(uri="gltf_no_such_buffer.bin")
    write("gltf_missing_buffer.gltf", gltf_text(doc))
    # A base colour texture: its image missing, or an index past the textures.
    def with_texture(d, texture_index, uri):
        d["meshes"][0]["primitives"][0]["material"] = 0
        d["materials"] = [{"pbrMetallicRoughness": {"baseColorTexture": {"index": texture_index}}}]
        d["textures"] = [{"source": 0}]
        d["images"] = [{"uri": uri}]
    doc, _ = gltf_doc()
    with_texture(doc, 0, "no_such_texture.png")
    write("gltf_texture_missing.gltf", gltf_text(doc))
    doc, _ = gltf_doc()
    with_texture(doc, 5, "image_valid_4x4.png")
    write("gltf_texture_index_out_of_range.gltf", gltf_text(doc))
    # The buffer leaves the folder: ../ to a real file of the source tree, or an absolute path.
    doc, _ = gltf_doc(uri="../../../Data/Meshes/icosphere.gltf")
    write("gltf_buffer_uri_dotdot.gltf", gltf_text(doc))
    doc, _ = gltf_doc(uri="/etc/passwd")
    write("gltf_buffer_uri_absolute.gltf", gltf_text(doc))
    write("gltf_accessor_count_huge.gltf", gltf_text(gltf_doc(x=edit(["accessors", 0, "count"], 4000000000))[0]))
    write("gltf_accessor_count_negative.gltf", gltf_text(gltf_doc(x=edit(["accessors", 0, "count"], -3))[0]))
    write("gltf_index_out_of_range.gltf", gltf_text(gltf_doc(indices=(0, 1, 7))[0]))
    # Nodes: 0 -> 1 -> 0 (a cycle), and node 2 the child of both 0 and 1.
    write("gltf_node_cycle.gltf", gltf_text(gltf_doc(nodes=[{"children": [1]}, {"children": [0], "mesh": 0}])[0]))
    write("gltf_node_own_child.gltf", gltf_text(gltf_doc(nodes=[{"children": [0], "mesh": 0}])[0]))
    write("gltf_node_two_parents.gltf", gltf_text(gltf_doc(
        scenes=[{"nodes": [0, 1]}], nodes=[{"children": [2]}, {"children": [2]}, {"mesh": 0}])[0]))
    write("gltf_node_bad_child_index.gltf", gltf_text(gltf_doc(nodes=[{"children": [5], "mesh": 0}])[0]))
    write("gltf_node_bad_mesh_index.gltf", gltf_text(gltf_doc(nodes=[{"mesh": 4}])[0]))
    write("gltf_buffer_view_past_buffer.gltf",
          gltf_text(gltf_doc(x=edit(["bufferViews", 0, "byteOffset"], 1000))[0]))
    # The buffer says it has 4000 bytes; its data URI holds 44.
    write("gltf_byte_length_past_data.gltf", gltf_text(gltf_doc(x=edit(["buffers", 0, "byteLength"], 4000))[0]))
    write("gltf_bad_base64.gltf", gltf_text(gltf_doc(
        x=edit(["buffers", 0, "uri"], "data:application/octet-stream;base64,!!!not*base64@@@"))[0]))
    write("gltf_bad_buffer_view_index.gltf", gltf_text(gltf_doc(x=edit(["accessors", 0, "bufferView"], 7))[0]))
    write("gltf_bad_accessor_index.gltf",
          gltf_text(gltf_doc(x=edit(["meshes", 0, "primitives", 0, "attributes", "POSITION"], 9))[0]))
    # POSITION as unsigned bytes (glTF requires float).
    write("gltf_position_not_float.gltf",
          gltf_text(gltf_doc(x=edit(["accessors", 0, "componentType"], 5121))[0]))
    write("gltf_no_position.gltf",
          gltf_text(gltf_doc(x=edit(["meshes", 0, "primitives", 0, "attributes"], {}))[0]))
    write("gltf_byte_stride_too_small.gltf", gltf_text(gltf_doc(x=edit(["bufferViews", 0, "byteStride"], 4))[0]))
    write("gltf_nan_position.gltf", gltf_text(gltf_doc(positions=[(0, 0, 0), (NAN, 0, 0), (0, 1, 0)])[0]))
    # VALID: an external buffer beside the file.
    doc, data = gltf_doc(uri="gltf_valid_external.bin")
    write("gltf_valid_external.gltf", gltf_text(doc))
    write("gltf_valid_external.bin", data)

    # GLB
    write("glb_empty.glb", b"")
    doc, data = gltf_doc(uri=None)
    write("glb_bad_magic.glb", glb(doc, data, magic=b"gLTF"))
    write("glb_bad_version.glb", glb(doc, data, version=1))
    write("glb_length_past_end.glb", glb(doc, data, length=100000))
    write("glb_truncated.glb", glb(doc, data)[:-20])
    write("glb_json_chunk_length_huge.glb", glb(doc, data, json_length=0xFFFFFFF0))
    write("glb_json_chunk_not_json.glb", glb(doc, data, json_bytes=b"hello, this is not JSON"))
    # The buffer declares more bytes than the BIN chunk holds.
    doc2, data2 = gltf_doc(uri=None, x=edit(["buffers", 0, "byteLength"], 4000))
    write("glb_bin_chunk_short.glb", glb(doc2, data2))
    doc3, data3 = gltf_doc(uri=None, indices=(0, 1, 9))
    write("glb_index_out_of_range.glb", glb(doc3, data3))
    # VALID: a GLB whose buffer is a data: URI and which has no BIN chunk at all.
    doc4, _ = gltf_doc(uri="inline")
    write("glb_valid_data_uri_no_bin_chunk.glb", glb(doc4, None))
    # VALID: an ordinary GLB with its BIN chunk.
    write("glb_valid.glb", glb(doc, data))


# --- scene files ------------------------------------------------------------------------------
def scene(**top):
    doc = {"image": {"width": 64, "height": 48}}
    doc.update(top)
    if "objects" not in doc:
        doc["objects"] = [{"source": {"type": "sphere"}}]
    return json.dumps(doc, indent=1) + "\n"


def make_scenes():
    write("scene_empty.json", b"")
    write("scene_invalid_json.json", '{\n  "objects": [\n    { "source": { "type": "sphere" } ,, }\n  ]\n}\n')
    write("scene_not_utf8.json", b'{ "objects": [ { "name": "caf\xe9\xff", "source": { "type": "sphere" } } ] }\n')
    write("scene_nan_literal.json", '{ "objects": [ { "source": { "type": "sphere", "radius": NaN } } ] }\n')
    write("scene_number_1e400.json", '{ "objects": [ { "source": { "type": "sphere", "radius": 1e400 } } ] }\n')
    # Finite doubles beyond a float.
    write("scene_background_1e300.json", scene(image={"width": 64, "height": 48, "background": [1e300, 0, 0]}))
    write("scene_background_3_5e38.json", scene(image={"width": 64, "height": 48, "background": 3.5e38}))
    write("scene_light_specular_1e300.json", scene(lights=[{"type": "directional", "direction": [0, 0, -1],
                                                            "specular": 1e300}]))
    write("scene_index_of_refraction_1e300.json", scene(objects=[{
        "source": {"type": "sphere"}, "reflection": "cook-torrance",
        "material": {"specular": 1, "index_of_refraction": 1e300}}]))
    write("scene_unknown_key.json", scene(objects=[{"source": {"type": "sphere"}, "materiel": {}}]))
    write("scene_wrong_type.json", scene(camera={"position": "far away"}))
    write("scene_top_level_array.json", "[ { \"objects\": [] } ]\n")
    write("scene_empty_object.json", "{}\n")
    write("scene_empty_objects_entry.json", scene(objects=[{}]))
    write("scene_image_12000x12000.json", scene(image={"width": 12000, "height": 12000}))
    write("scene_negative_width.json", scene(image={"width": -64, "height": 48}))
    write("scene_multisamples_huge.json", scene(image={"width": 64, "height": 48, "multisamples": 100000}))
    write("scene_sphere_resolution_huge.json",
          scene(objects=[{"source": {"type": "sphere", "theta_resolution": 1000000000}}]))
    # Mesh paths: outside the folder (absolute, ../, through a data root), an unknown data root,
    # empty, with a NUL, a folder, a bad mesh.
    write("scene_mesh_absolute_outside.json", scene(objects=[{"mesh": "/etc/passwd"}]))
    write("scene_mesh_dotdot_escape.json", scene(objects=[{"mesh": "../Invalid/truncated.off"}]))
    write("scene_mesh_data_root_escape.json",
          scene(objects=[{"mesh": "@cgal/" + "../" * 24 + "etc/passwd"}]))
    write("scene_mesh_unknown_data_root.json", scene(objects=[{"mesh": "@nosuchroot/fandisk.off"}]))
    write("scene_mesh_unknown_format.json", scene(objects=[{"mesh": "cases.tsv"}]))
    write("scene_mesh_empty_name.json", scene(objects=[{"mesh": ""}]))
    write("scene_mesh_nul_in_name.json", scene(objects=[{"mesh": "off_nan.off\u0000.json"}]))
    write("mesh_is_a_directory.off/README.md",
          "A folder with a mesh's name: scene_mesh_is_a_directory.json names it as its mesh.\n")
    write("scene_mesh_is_a_directory.json", scene(objects=[{"mesh": "mesh_is_a_directory.off"}]))
    write("scene_mesh_is_bad.json", scene(objects=[{"name": "part", "mesh": "stl_ascii_nan.stl"}]))
    # Textures: a missing file, a folder, the mesh's coordinates where the source has none, a
    # zero scale, a texture on a volume, an unknown mode. (Every bad image is also tried as a
    # texture: Testing/Bad/CMakeLists.txt.)
    plane = {"type": "plane"}
    write("scene_texture_missing.json", scene(objects=[{"source": plane,
                                                        "material": {"texture": "no_such_texture.png"}}]))
    write("scene_texture_is_a_directory.json", scene(objects=[{"source": plane,
                                                               "material": {"texture": "mesh_is_a_directory.off"}}]))
    write("scene_texture_no_coordinates.json", scene(objects=[{"name": "ball", "source": {"type": "sphere"},
                                                               "material": {"texture": "image_valid_4x4.png"}}]))
    write("scene_texture_scale_zero.json", scene(objects=[{"source": plane, "material": {
        "texture": {"file": "image_valid_4x4.png", "scale": [0, 1]}}}]))
    write("scene_texture_scale_nan.json", '{ "objects": [ { "source": { "type": "plane" }, "material": '
          '{ "texture": { "file": "image_valid_4x4.png", "scale": NaN } } } ] }\n')
    write("scene_texture_unknown_mode.json", scene(objects=[{"source": plane, "material": {
        "texture": {"file": "image_valid_4x4.png", "mode": "blend"}}}]))
    # 70 translucent layers over a pixel: more than the exact method holds (64), an error.
    write("scene_transparency_70_layers.json", scene(objects=[
        {"source": plane, "material": {"opacity": 0.5}, "transform": {"translate": [0, 0, 0.01 * i]}}
        for i in range(70)]))
    write("scene_transparency_peels_for_exact.json", scene(transparency={"method": "exact", "peels": 3}))
    # Shadows: a map of 0 texels, one larger than any driver's textures (the parser allows up to
    # 65536; the renderer asks the driver), a point light's 3x2 faces over the limit, a headlight's,
    # a negative filter, a directional light 90 degrees wide, an unknown key.
    sun = {"type": "directional", "direction": [0, 0, -1]}
    write("scene_shadow_map_size_0.json", scene(lights=[dict(sun, shadows={"map_size": 0})]))
    write("scene_shadow_map_size_65536.json", scene(lights=[dict(sun, shadows={"map_size": 65536})]))
    write("scene_shadow_point_faces_too_large.json", scene(lights=[
        {"type": "point", "position": [0, 0, 3], "shadows": {"map_size": 12000}}]))
    write("scene_shadow_headlight.json", scene(lights=[{"type": "headlight", "shadows": True}]))
    # Closed-surface culling's key: a value it does not have.
    write("scene_culling_unknown.json", scene(objects=[{"source": {"type": "sphere"}, "culling": "back"}]))
    write("scene_shadow_filter_negative.json", scene(lights=[dict(sun, shadows={"filter": -1})]))
    write("scene_shadow_sun_90_degrees.json", scene(lights=[dict(sun, shadows={"light_size": 90})]))
    write("scene_shadow_unknown_key.json", scene(lights=[dict(sun, shadows={"bias": 0.1})]))
    # Per-vertex colours asked of a mesh without them, and of a source.
    write("scene_vertex_colours_without_colours.json", scene(objects=[{"mesh": "ply_list_255_valid.ply",
                                                                       "material": {"vertex_colours": True}}]))
    write("scene_vertex_colours_on_source.json", scene(objects=[{"source": {"type": "sphere"},
                                                                 "material": {"vertex_colours": True}}]))
    write("scene_texture_on_volume.json", scene(objects=[{"volume": {"phantom": {}, "opacity": [[0, 0.5]]},
                                                          "material": {"texture": "image_valid_4x4.png"}}]))
    # Finite numbers whose products overflow a float in the shader: every pixel of the object
    # would be Inf or NaN. Must be refused, naming the object.
    write("scene_overflow_phong.json", scene(
        lights=[{"type": "directional", "direction": [0, 0, -1], "specular": 3e38}],
        objects=[{"name": "hot", "source": {"type": "sphere"}, "reflection": "phong", "shading": "phong",
                  "material": {"specular": 3e38, "shininess": 1}}]))
    write("scene_overflow_cook_torrance.json", scene(
        lights=[{"type": "point", "position": [0, 0, 5], "specular": 3e38}],
        objects=[{"name": "glass", "source": {"type": "sphere"}, "reflection": "cook-torrance",
                  "shading": "phong", "material": {"specular": 3e38, "index_of_refraction": 3e38}}]))
    write("scene_overflow_phong_diffuse.json", scene(
        lights=[{"type": "directional", "direction": [0, 0, -1], "diffuse": 3e38}],
        objects=[{"name": "chalk", "source": {"type": "sphere"}, "shading": "phong", "reflection": "lambert",
                  "material": {"diffuse": 3e38}}]))
    # The overflowing object is the second of two: the message must name objects[1].
    write("scene_overflow_second_object.json", scene(
        lights=[{"type": "directional", "direction": [0, 0, -1], "specular": 3e38}],
        objects=[{"name": "fine", "source": {"type": "cube", "center": [-1, 0, 0]}},
                 {"name": "hot", "source": {"type": "sphere", "center": [1, 0, 0]}, "shading": "phong",
                  "material": {"specular": 3e38, "shininess": 1}}]))
    # VALID: the same overflow under Gouraud and flat shading, which clamp each lit colour to
    # [0, 1] as OpenGL does: a white object, a finite image, exit 0.
    for shading in ("gouraud", "flat"):
        write("scene_%s_overflow_clamped.json" % shading, scene(
            lights=[{"type": "directional", "direction": [0, 0, -1], "diffuse": 3e38, "specular": 3e38}],
            objects=[{"name": "lamp", "source": {"type": "sphere"}, "shading": shading,
                      "material": {"diffuse": 3e38, "specular": 3e38, "emission": 3e38}}]))
    # VALID: an index of refraction of 3e38 alone stays finite (F -> 1 without overflowing), and
    # must give a finite image.
    write("scene_index_of_refraction_3e38.json", scene(
        objects=[{"name": "glass", "source": {"type": "sphere"}, "reflection": "cook-torrance",
                  "material": {"specular": 1, "index_of_refraction": 3e38}}]))
    # The CPU renderers' keys: the renderer, its samples and depth, the radiosity solver, area
    # lights, and the materials' global keys (all refused by the parser, before any rendering).
    glass = {"type": "sphere"}
    write("scene_index_of_refraction_0.json", scene(objects=[{"source": glass,
                                                              "material": {"index_of_refraction": 0}}]))
    write("scene_index_of_refraction_negative.json", scene(objects=[{"source": glass,
                                                                     "material": {"index_of_refraction": -1.5}}]))
    # JSON has no NaN: the literal is a syntax error, the string a wrong type.
    write("scene_index_of_refraction_nan.json", '{ "objects": [ { "source": { "type": "sphere" }, "material": '
          '{ "transmission": 0.9, "index_of_refraction": NaN } } ] }\n')
    write("scene_index_of_refraction_nan_string.json", scene(objects=[{
        "source": glass, "material": {"transmission": 0.9, "index_of_refraction": "nan"}}]))
    write("scene_renderer_foo.json", scene(renderer="foo"))
    write("scene_error_budget_without_auto.json", scene(renderer="raytrace", error_budget=0.01))
    write("scene_renderer_auto_budget_0.json", scene(renderer="auto", error_budget=0))
    write("scene_samples_per_pixel_0.json", scene(renderer="pathtrace", samples_per_pixel=0))
    write("scene_samples_per_pixel_1e9.json", scene(renderer="pathtrace", samples_per_pixel=1000000000))
    write("scene_max_depth_0.json", scene(renderer="raytrace", max_depth=0))
    write("scene_max_depth_1000.json", scene(renderer="raytrace", max_depth=1000))
    write("scene_radiosity_unknown_key.json", scene(renderer="radiosity", radiosity={"patches": 100}))
    write("scene_radiosity_hemicube_odd.json", scene(renderer="radiosity", radiosity={"hemicube_resolution": 127}))
    panel = {"type": "area", "position": [0, 2, 0], "direction": [0, -1, 0], "diffuse": 4}
    write("scene_area_light_size_0.json", scene(lights=[dict(panel, size=0)]))
    write("scene_area_light_size_1_0.json", scene(lights=[dict(panel, size=[1, 0])]))
    write("scene_area_disc_size_array.json", scene(lights=[dict(panel, shape="disc", size=[1, 1])]))
    write("scene_area_light_attenuation.json", scene(lights=[dict(panel, attenuation=[1, 0, 1])]))
    write("scene_reflectivity_1_5.json", scene(objects=[{"source": glass, "material": {"reflectivity": 1.5}}]))
    write("scene_reflectivity_plus_transmission_above_1.json", scene(objects=[{
        "source": glass, "material": {"reflectivity": [0.2, 0.5, 0.2], "transmission": [0.8, 0.6, 0.8]}}]))
    write("scene_absorption_negative.json", scene(objects=[{
        "source": glass, "material": {"transmission": 1, "absorption": [0.1, -0.2, 0.1]}}]))
    # VALID, and hostile to a ray tracer: a closed box of perfect mirrors with a light inside (no
    # ray escapes: the depth limit must end every path), a light shut inside a sphere, and the
    # transparency with refraction of a glass cube whose light is inside it; each a finite image.
    mirror_box = [{"source": {"type": "cube", "x_length": 4, "y_length": 4, "z_length": 4}, "normals":
                   {"method": "triangle"}, "material": {"diffuse": 0, "ambient": 0, "reflectivity": 1}}]
    bulb = {"type": "area", "shape": "sphere", "size": 0.2, "position": [0.3, 0.2, 0.1], "diffuse": 5}
    inside = {"position": [0, 0, 1.5], "focal_point": [0, 0, 0]}
    for renderer in ("raytrace", "pathtrace"):
        write("scene_%s_closed_mirror_box.json" % renderer, scene(
            renderer=renderer, max_depth=32, samples_per_pixel=4, lights=[bulb], objects=mirror_box, camera=inside))
        write("scene_%s_light_inside_a_sphere.json" % renderer, scene(
            renderer=renderer, samples_per_pixel=4,
            lights=[dict(bulb, position=[0, 0, 0]), {"type": "point", "position": [0, 0, 0.1], "shadows": True}],
            objects=[{"source": {"type": "sphere", "radius": 1}},
                     {"source": {"type": "plane", "width": 9, "height": 9}, "transform": {"translate": [0, 0, -1]}}]))
        write("scene_%s_light_inside_glass.json" % renderer, scene(
            renderer=renderer, samples_per_pixel=4, lights=[dict(bulb, position=[0, 0, 0])],
            objects=[{"source": {"type": "cube"}, "material": {"diffuse": 0, "transmission": 1,
                                                               "index_of_refraction": 1.5, "absorption": 0.5}}]))
    # 100000 nested arrays, and 100000 nested objects: must be refused, not crash the parser.
    write("scene_deeply_nested_arrays.json", "[" * 100000 + "]" * 100000 + "\n")
    write("scene_deeply_nested_objects.json", '{"a":' * 30000 + "1" + "}" * 30000 + "\n")


# --- images (shadekit compare) ----------------------------------------------------------------
def png(width, height, rgba_rows, ihdr_size=None, corrupt_crc=False):
    def chunk(kind, body):
        crc = zlib.crc32(kind + body) & 0xFFFFFFFF
        if corrupt_crc:
            crc ^= 0xDEADBEEF
        return struct.pack(">I", len(body)) + kind + body + struct.pack(">I", crc)
    w, h = ihdr_size or (width, height)
    raw = b"".join(b"\0" + bytes(row) for row in rgba_rows)
    return (b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", w, h, 8, 6, 0, 0, 0))
            + chunk(b"IDAT", zlib.compress(raw)) + chunk(b"IEND", b""))


def exr(width, height, pixel):
    """A scanline, uncompressed OpenEXR file, channels A B G R as 32-bit floats; pixel(x, y) -> rgba."""
    def attr(name, kind, body):
        return name.encode() + b"\0" + kind.encode() + b"\0" + struct.pack("<i", len(body)) + body
    chlist = b"".join(c + b"\0" + struct.pack("<iB3xii", 2, 0, 1, 1) for c in (b"A", b"B", b"G", b"R")) + b"\0"
    box = struct.pack("<4i", 0, 0, width - 1, height - 1)
    header = (struct.pack("<ii", 20000630, 2) + attr("channels", "chlist", chlist)
              + attr("compression", "compression", b"\0") + attr("dataWindow", "box2i", box)
              + attr("displayWindow", "box2i", box) + attr("lineOrder", "lineOrder", b"\0")
              + attr("pixelAspectRatio", "float", struct.pack("<f", 1))
              + attr("screenWindowCenter", "v2f", struct.pack("<2f", 0, 0))
              + attr("screenWindowWidth", "float", struct.pack("<f", 1)) + b"\0")
    line_bytes = 4 * 4 * width
    start = len(header) + 8 * height
    offsets = b"".join(struct.pack("<Q", start + y * (8 + line_bytes)) for y in range(height))
    lines = b""
    for y in range(height):
        data = b""
        for channel in (3, 2, 1, 0):  # A, B, G, R
            data += b"".join(struct.pack("<f", pixel(x, y)[channel]) for x in range(width))
        lines += struct.pack("<ii", y, len(data)) + data
    return header + offsets + lines


def make_images():
    rows = [[(40 * x) % 256 if c < 3 else 255 for x in range(4) for c in range(4)] for _ in range(4)]
    good = png(4, 4, rows)
    write("image_valid_4x4.png", good)
    write("image_empty.png", b"")
    write("image_text.png", "hello, this is not an image\n")
    write("image_truncated.png", good[:45])
    write("image_bad_crc.png", png(4, 4, rows, corrupt_crc=True))
    # IHDR says 100000 x 100000 (40 GB of RGBA), the data holds 4 x 4.
    write("image_huge_dimensions.png", png(4, 4, rows, ihdr_size=(100000, 100000)))
    # A texture with 0 width: the header says so.
    write("image_zero_width.png", png(4, 4, rows, ihdr_size=(0, 4)))
    write("image_nan.exr", exr(4, 4, lambda x, y: (NAN if (x, y) == (1, 2) else 0.5, 0.5, 0.5, 1.0)))
    write("image_inf.exr", exr(4, 4, lambda x, y: (0.5, INF if (x, y) == (3, 0) else 0.5, 0.5, 1.0)))
    write("image_valid_4x4.exr", exr(4, 4, lambda x, y: (0.25, 0.5, 0.75, 1.0)))
    write("image_truncated.exr", exr(4, 4, lambda x, y: (0.25, 0.5, 0.75, 1.0))[:200])
    # Formats VTK's readers do not have, through the same reader: a PPM header declaring 10^10
    # pixels over 64 bytes, a PPM cut short, a Radiance HDR cut after its header, a TGA of noise.
    write("image_huge_dimensions.ppm", b"P6\n100000 100000\n255\n" + bytes(64))
    write("image_truncated.ppm", b"P6\n4 4\n255\n" + bytes(10))
    write("image_truncated.hdr", b"#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n\n-Y 4 +X 4\n" + bytes(5))
    write("image_noise.tga", bytes((i * 37 + 11) % 256 for i in range(40)))


# --- Volumes ----------------------------------------------------------------------------------
def mha(dims, spacing, data, element="MET_FLOAT"):
    header = ("ObjectType = Image\nNDims = 3\nBinaryData = True\nBinaryDataByteOrderMSB = False\n"
              "DimSize = %s\nElementSpacing = %s\nElementType = %s\nElementDataFile = LOCAL\n"
              % (" ".join(str(d) for d in dims), " ".join(str(s) for s in spacing), element))
    return header.encode("ascii") + data


def floats(values):
    return struct.pack("<%df" % len(values), *values)


def nifti(dims, spacing, values):
    """A NIfTI-1 single file (n+1) of float32 voxels, no orientation (qform and sform codes 0)."""
    header = bytearray(348)
    struct.pack_into("<i", header, 0, 348)
    struct.pack_into("<8h", header, 40, 3, dims[0], dims[1], dims[2], 1, 1, 1, 1)
    struct.pack_into("<hh", header, 70, 16, 32)  # datatype float32, 32 bits
    struct.pack_into("<8f", header, 76, 1.0, spacing[0], spacing[1], spacing[2], 1, 1, 1, 1)
    struct.pack_into("<f", header, 108, 352.0)  # vox_offset
    struct.pack_into("<f", header, 112, 1.0)  # scl_slope
    header[344:348] = b"n+1\0"
    return bytes(header) + b"\0" * 4 + floats(values)


def inr(dims, values):
    lines = "#INRIMAGE-4#{\nXDIM=%d\nYDIM=%d\nZDIM=%d\nVDIM=1\nTYPE=float\nPIXSIZE=32 bits\nCPU=decm\n" \
            "VX=1\nVY=1\nVZ=1\n" % dims
    end = "##}\n"
    header = lines + "\n" * (256 - len(lines) - len(end)) + end
    return header.encode("ascii") + floats(values)


def gzip_bytes(data):
    compressor = zlib.compressobj(9, zlib.DEFLATED, 31)  # a gzip stream
    return compressor.compress(data) + compressor.flush()


# What a fuzzer found: 285 bytes with "DICM" at byte 128, so read as DICOM, with an
# undefined-length value that holds no items (vtk-dicom allocated 4 GB for it before failing).
FUZZED_DICOM = base64.b64decode(
    "XAEAAAAAAAAAswAAAAAAAAAAAAAAAAAAAAABAAAAAAAAAAAAAAAAAAMAAwACdnSOQ29tcG9zaXRl"
    "AAAAAAAAAAAAAAAAAAIACAAAAAAAgD8AAMA/AAAAQAAAIEAAAAAAAAAAAAAAAAAAAAAAAACwQwAA"
    "gD8AAAAAAAAAAAAAAABESUNNAAAAAAAALQAAAAAAAAAAAAAAAAAAAAAAAAAA+f////////8AAAAA"
    "AAAAAAAAAAAAAAAAAAMAAwACdnSOQ29tcG9zaXRlAAAAAAAAAAAAAAAAAAIACAAAAAAAgD8AAMA/"
    "AAAAQAAAIEAAAAAAAAAAAAAAAAAAAAAAAACwAAAAAAAAAAAAAG4rMAAAAAAAAAECAwQFBgcICQoL"
)


# What the DICOM fuzz target found: no preamble, implicit VR, an undefined-length value whose
# content nests undefined lengths without items (Debian's vtk-dicom asserted and aborted on it).
FUZZED_DICOM_NESTED = base64.b64decode(
    "AIsAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAACgAAAAAAAAAAAAAAAAA"
    "AAAAAAAA///////////////////////////////////////////////////////v////////////"
    "//////////////////////////////////////////////////////////////////////////9l"
    "IE5lc3RlZCBTUf7/DeAAAAAA/v/d4Dg5MC4xOTk4LjMxMAABAAEA//////7/AOD/////AQABAP//"
    "///+/wDg/////wEAAQAQAAAARG91YmxlIE5lc3RlZCBTUf7/DeAAAAAA/v/d4AAAAAABAAIACQAA"
    "AE5lc3RlZCBTUf7/DeB1AAAAAP7/3eAAAAAA4H8QAAIAAAAAAA=="
)


# What it found next: a JPEG 2000 file, well formed to its last element length, on which GDCM
# (vtk-dicom's decoder of compressed data) asserts and aborts the process.
FUZZED_DICOM_GDCM = base64.b64decode(
    "AAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAA"
    "AAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAA"
    "AAAAAAAAAAAAAAAAAABESUNNAgAAAFVMBADAAAAAAgABAE9CAAACAAAAAAECAAIAVUkaADEuMi44"
    "BjAuMTAwMDguNS4xLjQuMS4xLjcAAgADAFVJLgAxLjMuNi4xLjQuMS41OTYyLjEuMS44LjEuMy4y"
    "MDA0MDgyNjE4NTA1OS41NDU3AgAQAFVJFgAxLjIuODQwLjEwMDA4LjEuMi40LjkxAgASAFVJEgAx"
    "LjMuNi4xLjQuMS41OTYyLjICABMAU0gKAERDVE9PTDEwMCACABYAQUUIAENMVU5JRTEgCAAIAENT"
    "JABERVJJVkVEXFBSSU1BUllcV0hPTEUgQk9EWVxFTUlTU0lPTiAIABIAREEIADE5OTcwOTExCAAT"
    "AFRNBgAxMjUyMDYIABQAVUkSADEuMy42LjEuNC4xLjU5NjIuMwgAFgBVSRoAMS4yLjhbMC4xMDAw"
    "OC41LjEuNC4xLjEuNwAIABgAVUkuADEuMy42LjEuNC4xLjU5NjIuMS4xLjguMS4zLjIwMDQwODI2"
    "MTg1MDU5LjU0NTcIACAAREEIADIwMDQwODI2CAAhAERBCAAxOTk3MDgwNggAIgBEQQgAMTk5NzA4"
    "MDYIACMAREEIADE5OTcwODA2CAAwAFRNBgAxODUwNTkIADEAVE0GADEyMjkzMQgAMgBUTQYAMTIy"
    "OTMxCAAzAFRNBgAxMjI5MzEIAFAAU0gAAAgAYABDUwIATk0IAGQAQ1MEAFdTRCAIAHAATE8SAEdF"
    "IE1lZGljYWwgU3lzdGVtcwgAgABMTxQASG9zcGl0YWwgTmFtZSAxMjM0NSAIAJAAUE4AAAgAAQJT"
    "SAYALTA0MDAgCAAQEFNICABnZW5pZWFjcQgAMBBMTxAAV2hvbGUgQm9keSBCb25lIAgAYBBQTgAA"
    "CABwEFBOAAAIAJAQTE8OAE1JTExFTk5JVU0gTUcgCAARIVNUJgBKUEVHIDIwMDAgaXJyZXZlcnNp"
    "YmxlIChsb3NzeSkgMjA5NzoxIAgAEiFTUQAA//////7/AOD/////CABQEVVJGgAxLjIuODQwLjEw"
    "MDA4LjUuMS40LjEuMS43AAgAVRFVSS4AMS4zLjYuMS40LjEuNTk2Mi4xLjEuOC4xLjEuMjAwNDA4"
    "MjYxODUwNTkuNTQ1N0AAcKFTUQAA//////7/AOD/////CAAAAVNIBgAxMjEzMjAIAAIBU0gEAERD"
    "TSAIAAQBTE8YAFVuY29tcHJlc3NlZCBwcmVkZWNlc3Nvcv7/DeAAAAAA/v/d4AAAAAD+/w3gAAAA"
    "AP7/3eAAAAAACAAVklNRAAD//////v8A4P////8IAAABU0gGADExMzA0MAgAAgFTSAQARENNIAgA"
    "BAFMTxIATG9zc3kgQ29tcHJlc3Npb24g/v8N4AAAAAD+/93gAAAAAAkAEABMTwwAR0VNU19HRU5J"
    "RV8xCQAQEExPCABXQiBCT05FIAkAERBTTAQAAQAAAAkAEhBTTAQAAQAAAAkAHhBVSTQAMS4yLjg0"
    "MC4xMTM2MTkuMi40My4xNjExMi4yMTQxOTY0LjQxLjYxLjg3MDg4ODUyNC4xOQkAIBBMTwoAV0hP"
    "TEUgQk9EWQkAIRBTTAQAAQAAAAkAIhBTSAAACQAjEFNMBAACAAAACQAkEFNMBABg6gAACQAlEFNM"
    "BAAgTgAACQAmEFNMBAABAAAACQAnEFNMBAACAAAACQAqEFNMBAAAAAAACQAsEExPAAAJAC4QRkQI"
    "AAAAAGBmZv4/CQAwEExPCgBXSE9MRSBCT0RZCQBAEExPDABQYXRpZW50LFRoZSAJAEEQU0wEAAEA"
    "AAAJAEIQREEIADE5OTcwODA2CQBDEFRNBgAxMjI1MzgQABAAUE4WAENvbXByZXNzZWRTYW1wbGVz"
    "Xk5NMSAQACAATE8EADhOTTEQADAAREEAABAAQABDUwIATSAQAAAQTE8AABAAARBQTgAAEAAQEEFT"
    "AAAQACAQRFMIADAuMDAwMDAwEAAwEERTCAAwLjAwMDAwMBAAYCFTSAAAEACwIUxUAAAQAABATFQA"
    "ABEAEABMTwwAR0VNU19HRU5JRV8xEQAKEFNMBAABAAAAEQALEFNMBAAIeRIAEQANEExPBgBUYzk5"
    "bSARABAQTE8MAFdIT0xFIEJPRFlfRREAEhBMTwwAV0hPTEUgQk9EWV9FEQATEFNMBAACAAAAEQAV"
    "EFNMBAABAAAAEQAWEFNMBAABAAAAEQAZEEZECAAAAMDwpatrQBEAGhBTTAQAAQAAABEAGxBTTAQA"
    "AQAAABEAHBBTTBAAAAAAAAAAAAAAAAAAAAAAABEAHxBTTAQABAAAABEAIxBTTAQAAQAAABEAJxBT"
    "TAgAAAAAAAAAAAARACgQU0wIAAAAAAAAAAAAEQAwEExPDABXSE9MRSBCT0RZX0URADMQTE8EAEVD"
    "T1IRADQQTE8GAFRjOTltIBEANRBMTwQAUE1UIBEAOBBTTAQAQgAAABEAOhBTTAQABQAAABEAOxBG"
    "RAgAAAAAAAAA8D8RADwQRkQIAAAAAAAAAAAAEQA+EFNMBAAKAAAAEQA/EFNMBAABAAAAEQBEEEZE"
    "CAAAAAAAAACgQBEARRBGRAgAAAAAAAAAsEARAEYQU0wEAAIAAAARAFUQRkQIAAAAAAAAAPA/EQBW"
    "EEZECAAAAAAAAADwPxMAEABMTwwAR0VNU19HRU5JRV8xEwAQEEZEEAAAAADgehSCQAAAAOB6FKJA"
    "EwAREFNMBAAFAAAAEwASEFNMBAAAAAAAEwAWEFNMBACMAAAAEwAXEFNMBAAFAAAAEwAYEEZECAAA"
    "AAAAAAAAABMAGRBGRAgAAAAAAACAUUATABoQRkQIAAAAAAAAAAAAEwAcEEZECAAAAAAAAAAAAAAT"
    "HRBGRAgAAAAAAAAAAAATACYQTFQAABgAFQBDUwoAV0hPTEUgQk9EWRgAcABJUwgAMzU5NjQ1MiAY"
    "AHEAQ1MEAE1BTlUYAAAQTE8MADE3Mi4xNi4xOTMuMhgAIBBMTwQAMi4wIBgAMBBMTxAAV2hvbGUg"
    "Qm9keSBCb25lIBgAMBFEUwoANjU0LjgyMDAyNRgAMRFEUwwAMTU3Mi4yNjAwMjIgGABCEklTCAAx"
    "MjEwNDM0IBgAQxJJUwQAOTUwIBgAABNEUwgAMS42NzE1OTgYAAETQ1MEADFQUyAYAAITSVMEADE4"
    "OTkYAABRQ1MEAEhGUyAgAA0AVUkqADEuMy42LjEuNC4xLjU5NjIuMS4yLjguMjAwNDA4MjYxODUw"
    "NTkuNTQ1NyAADgBVSSwAMS4zLjYuMS40LjEuNTk2Mi4xLjMuOC4xLjIwMDQwODI2MTg1MDU5LjU0"
    "NTcgABAAU0gEADhOTTEgABEASVMCADEgIAATAElTAgAzICAAIABDUwAAIABSAFVJLAAxLjMuNi4x"
    "LjQuMS41OTYyLjEuNC44LjEuMjAwNDA4MjYxODUwNTkuNTQ1NyAAQBBMTwAAIAAAQExUHgBKUEVH"
    "IDIwMDAgaXJyZXZlcnNpYmxlIChsb3NzeSkoAAIAVVMCAAEAKAAEAENTDABNT05PQ0hST01FMiAo"
    "AAgASVMCADEgKAAJAEFUCABUABAAVAAgACgAEABVUwIAAAQoABEAVVMCAAABKAAwAERTEgAyLjI2"
    "MDAwMFwyLjI2MDAwMCAoAFEAQ1MIAE5SR1lcTElOKAAAAVVTAgAQACgAAQFVUwIAEAAoAAIBVVMC"
    "AA8AKAADAVVTAgABACgABgFTUwIAAAAoAAcBU1MCABYBKAAQIUNTAgAwMSgAEiFEUwQAMjA5N1QA"
    "EABVUwIAAQBUABEAVVMCAAEAVAAgAFVTAgABAFQAIQBVUwIAAQBUAAAEU0gMAFdIT0xFIEJPRFlf"
    "ReB/EABPQgAA//////7/AOAAAAAA/v8A4PoAAAD/T/9RACkAAAAAAQAAAAQAAAAAAAAAAAAAAAEA"
    "AAAEAAAAAAAAAAAAAAGPAQH/UgAMAAAAAQAFBAQAAP9cACMidx53AHcAduJvAG8AbuJnTGdMZ2RQ"
    "A1ADUEVX0lfSV2H/ZAAOAAFLYWthZHUtMi4y/5AACgAAAAAAiAAB/5PAD424TurR5S020jjVAp+B"
    "liJaGtJg25FwteD6kCNHFQX6TRTs341Vbj8U8DAzf/ocDnAWs2ALIhLsAcADrEADpMADgntKaZmq"
    "BdMvB0ZcRSzuhkx/MC5FJD33v4gRLO1oLOoInIgawAJoAOEAlKsDVNnTxqg5X4CAgP/Z/v/d4AAA"
    "AABwdXQuZGNt"
)


def dicom_explicit_le(elements):
    uid = b"1.2.840.10008.1.2.1\0"
    meta = struct.pack("<HH2sH", 2, 0x10, b"UI", len(uid)) + uid
    return b"\0" * 128 + b"DICM" + meta + elements


def make_volumes():
    ramp = [float(i) for i in range(64)]
    write("volume_zero_spacing.mha", mha((4, 4, 4), (1, 0, 1), floats(ramp)))
    write("volume_negative_spacing.mha", mha((4, 4, 4), (1, 1, -2), floats(ramp)))
    write("volume_nan_spacing.mha", mha((4, 4, 4), ("nan", 1, 1), floats(ramp)))
    write("volume_nan_voxels.mha", mha((4, 4, 4), (1, 1, 1), floats(ramp[:10] + [NAN] + ramp[11:])))
    write("volume_truncated.mha", mha((4, 4, 4), (1, 1, 1), floats(ramp)[:100]))  # 100 of 256 bytes
    write("volume_absurd_size.mha", mha((100000, 100000, 100000), (1, 1, 1), b""))
    write("volume_constant.mha", mha((4, 4, 4), (1, 1, 1), floats([7.0] * 64)))  # legal: no gradient
    write("volume_one_voxel_thick.mha", mha((4, 4, 1), (1, 1, 1), floats(ramp[:16])))  # legal
    write("volume_truncated.nii.gz", gzip_bytes(nifti((4, 4, 4), (1, 1, 1), ramp))[:120])
    write("volume_truncated.inr.gz", gzip_bytes(inr((4, 4, 4), ramp))[:150])
    write("volume_sizes_disagree.nii", nifti((8, 8, 8), (1, 1, 1), ramp))  # declares 512 voxels, has 64
    write("volume_dicom_fuzzed.nii", FUZZED_DICOM)
    write("volume_dicom_nested_undefined.dcm", FUZZED_DICOM_NESTED)
    write("volume_dicom_gdcm_abort.dcm", FUZZED_DICOM_GDCM)
    # An OB value declaring 4 GB in a 170-byte file, and a sequence item longer than its file.
    write("volume_dicom_value_past_end.dcm", dicom_explicit_le(struct.pack("<HH2sHI", 9, 0x10, b"OB", 0, 0xFFFFFFF0) + b"xy"))
    item = struct.pack("<HHI", 0xFFFE, 0xE000, 1000) + b"\0" * 8
    write("volume_dicom_item_past_end.dcm",
          dicom_explicit_le(struct.pack("<HH2sHI", 8, 0x1140, b"SQ", 0, 0xFFFFFFFF) + item))


if __name__ == "__main__":
    make_stl()
    make_ply()
    make_obj()
    make_off()
    make_vtk()
    make_vtp()
    make_gltf()
    make_scenes()
    make_images()
    make_volumes()
