#!/usr/bin/env python3
"""Prints the shading benchmark: median ms per frame of each model, and its ratio to stock VTK's
mapper on the same scene, per image size and triangle count; then each model's specialised
shaders against its all-features variant."""
import json
import re
import sys

names = ["stock VTK", "constant", "flat", "gouraud", "phong"]
medians = {}
variants = {}
for b in json.load(open(sys.argv[1]))["benchmarks"]:
    if b.get("aggregate_name") != "median":
        continue
    m = re.match(r"ShadingModel/(\d+)/(\d+)/(\d+)", b["run_name"])
    if m:
        model, size, resolution = map(int, m.groups())
        medians[(size, resolution, model)] = (b["real_time"], b.get("triangles", 0))
        continue
    m = re.match(r"Specialisation/(\d+)/(\d+)/(\d+)/(\d+)", b["run_name"])
    if m:
        model, specialised, size, resolution = map(int, m.groups())
        variants[(size, resolution, model, specialised)] = (b["real_time"], b.get("triangles", 0))

if medians:
    print("| image | triangles | " + " | ".join(names) + " |")
    print("|---|---|" + "---|" * len(names))
    for size, resolution in sorted({(s, r) for s, r, _ in medians}):
        stock, triangles = medians[(size, resolution, 0)]
        cells = [f"{stock:.1f} ms"] + [
            f"{medians[(size, resolution, m)][0]:.1f} ({medians[(size, resolution, m)][0] / stock:.2f})"
            for m in range(1, len(names))]
        print(f"| {size}x{size} | {triangles:.2g} | " + " | ".join(cells) + " |")

if variants:
    models = sorted({m for _, _, m, _ in variants})
    print()
    print("Specialised shaders against the all-features variant, ms per frame (specialised / all-features):")
    print()
    print("| image | triangles | " + " | ".join(names[m] for m in models) + " |")
    print("|---|---|" + "---|" * len(models))
    for size, resolution in sorted({(s, r) for s, r, _, _ in variants}):
        cells = []
        for m in models:
            special, triangles = variants[(size, resolution, m, 1)]
            general, _ = variants[(size, resolution, m, 0)]
            cells.append(f"{special:.1f} / {general:.1f} ({special / general:.2f})")
        print(f"| {size}x{size} | {triangles:.2g} | " + " | ".join(cells) + " |")
