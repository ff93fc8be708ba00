#!/usr/bin/env python3
"""Prints the normals benchmark: median ms of VTK's vtkPolyDataNormals and ShadeKit's
vtkShadeKitPolyDataNormals on the same mesh, and their ratio."""
import json
import re
import sys

medians = {}
for b in json.load(open(sys.argv[1]))["benchmarks"]:
    if b.get("aggregate_name") != "median":
        continue
    which, mesh, split = map(int, re.match(r"Normals/(\d+)/(\d+)/(\d+)", b["run_name"]).groups())
    medians[(mesh, split, which)] = (b["real_time"], b.get("triangles", 0))
names = ["bunny", "sphere"]
print("| mesh | triangles | splitting at 30 degrees | vtkPolyDataNormals | ShadeKit | ShadeKit / VTK |")
print("|---|---|---|---|---|---|")
for mesh, split in sorted({(m, s) for m, s, _ in medians}):
    vtk, triangles = medians[(mesh, split, 0)]
    ours, _ = medians[(mesh, split, 1)]
    print(f"| {names[mesh]} | {triangles:.3g} | {'yes' if split else 'no'} | {vtk:.1f} ms | {ours:.1f} ms | {ours / vtk:.2f} |")
