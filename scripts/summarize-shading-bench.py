#!/usr/bin/env python3
"""Prints the shading benchmark: median ms per frame of each model, and its ratio to stock VTK's
mapper on the same scene, per image size and triangle count."""
import json
import re
import sys

names = ["stock VTK", "constant", "flat", "gouraud", "phong"]
medians = {}
for b in json.load(open(sys.argv[1]))["benchmarks"]:
    if b.get("aggregate_name") != "median":
        continue
    model, size, resolution = map(int, re.match(r"ShadingModel/(\d+)/(\d+)/(\d+)", b["run_name"]).groups())
    medians[(size, resolution, model)] = (b["real_time"], b.get("triangles", 0))
print("| image | triangles | " + " | ".join(names) + " |")
print("|---|---|" + "---|" * len(names))
for size, resolution in sorted({(s, r) for s, r, _ in medians}):
    stock, triangles = medians[(size, resolution, 0)]
    cells = [f"{stock:.1f} ms"] + [
        f"{medians[(size, resolution, m)][0]:.1f} ({medians[(size, resolution, m)][0] / stock:.2f})"
        for m in range(1, len(names))]
    print(f"| {size}x{size} | {triangles:.2g} | " + " | ".join(cells) + " |")
