#!/usr/bin/env python3
"""Prints the shading benchmark: for each image size and triangle count, stock VTK's median ms per
frame and each ShadeKit model's, with its ratio to stock VTK measured frame for frame in the same
rounds; then flat shading lit per face, per vertex and per fragment (and per face and per vertex
under a point light), closed-surface culling against drawing every face, and each model's specialised
shaders against its all-features variant, the same way; and the first frame of a new window with
a context of its own and sharing another window's programs.
Where the file holds repetitions, their medians."""
import json
import re
import sys

models = ["constant", "flat", "gouraud", "phong"]
names = {2: "flat", 3: "gouraud", 4: "phong"}
flat_places = ["gouraud", "per_face", "per_vertex", "per_fragment"]
rows = {}
flat_rows = {}
point_rows = {}
culling_rows = {}
variants = {}
new_window = None
for b in json.load(open(sys.argv[1]))["benchmarks"]:
    if b.get("run_type") == "aggregate" and b.get("aggregate_name") != "median":
        continue
    m = re.match(r"ShadingModels/(\d+)/(\d+)", b["run_name"])
    if m:
        rows[tuple(map(int, m.groups()))] = b
        continue
    m = re.match(r"FlatLighting/(\d+)/(\d+)", b["run_name"])
    if m:
        flat_rows[tuple(map(int, m.groups()))] = b
        continue
    m = re.match(r"ClosedSurfaceCulling/(\d+)/(\d+)", b["run_name"])
    if m:
        culling_rows[tuple(map(int, m.groups()))] = b
        continue
    m = re.match(r"FlatPointLight/(\d+)/(\d+)", b["run_name"])
    if m:
        point_rows[tuple(map(int, m.groups()))] = b
        continue
    m = re.match(r"Specialisation/(\d+)/(\d+)/(\d+)", b["run_name"])
    if m:
        model, size, resolution = map(int, m.groups())
        variants[(size, resolution, model)] = b
        continue
    if b["run_name"].startswith("NewWindow"):
        new_window = b

def against_stock(table, contenders):
    """A table of median ms per frame with the ratio to stock VTK, one column per contender."""
    print("| image | triangles | stock VTK | " + " | ".join(c.replace("_", " ") for c in contenders) + " |")
    print("|---|---|---|" + "---|" * len(contenders))
    for (size, resolution), b in sorted(table.items()):
        cells = [f"{b['stock_ms']:.1f} ms"] + [f"{b[c + '_ms']:.1f} ({b[c + '_ratio']:.2f})" for c in contenders]
        print(f"| {size}x{size} | {b['triangles']:.2g} | " + " | ".join(cells) + " |")


if rows:
    against_stock(rows, models)
    print()
    print("First frames (shaders and buffers), ms: "
          + "; ".join(f"{size}x{size} {b['triangles']:.2g}: stock {b['stock_first_ms']:.0f}, "
                      + ", ".join(f"{m} {b[m + '_first_ms']:.0f}" for m in models)
                      for (size, resolution), b in sorted(rows.items())))

if flat_rows:
    print()
    print("Flat shading by where it is lit, ms per frame (ratio to stock VTK):")
    print()
    against_stock(flat_rows, flat_places)

if point_rows:
    print()
    print("Flat shading under a point light, ms per frame (ratio to stock VTK under the same light):")
    print()
    against_stock(point_rows, ["gouraud", "per_face", "per_vertex"])

if culling_rows:
    print()
    print("Closed-surface culling, ms per frame (ratio to stock VTK drawing every face):")
    print()
    against_stock(culling_rows, ["stock_culled", "phong_all_faces", "phong"])
    print()
    print("Judging the sphere closed, once per mesh, ms: "
          + "; ".join(f"{b['triangles']:.2g} triangles {b['classify_ms']:.1f}"
                      for (size, resolution), b in sorted(culling_rows.items()) if size == 512))

if variants:
    present = sorted({m for _, _, m in variants})
    print()
    print("Specialised shaders against the all-features variant, ms per frame (specialised / all-features):")
    print()
    print("| image | triangles | " + " | ".join(names[m] for m in present) + " |")
    print("|---|---|" + "---|" * len(present))
    for size, resolution in sorted({(s, r) for s, r, _ in variants}):
        cells = []
        for m in present:
            b = variants[(size, resolution, m)]
            cells.append(f"{b['specialised_ms']:.1f} / {b['general_ms']:.1f} ({b['specialised_ratio']:.2f})")
        triangles = variants[(size, resolution, present[0])]["triangles"]
        print(f"| {size}x{size} | {triangles:.2g} | " + " | ".join(cells) + " |")

if new_window:
    b = new_window
    print()
    print(f"First frame of a new 256x256 window drawing a Phong sphere drawn before: its own context "
          f"{b['own_first_ms']:.1f} ms, sharing the first window's programs {b['shared_first_ms']:.1f} ms "
          f"(ratio {b['shared_ratio']:.2f})")
