#!/usr/bin/env python3
"""Prints the window benchmark as a table: median ms per frame (render + read-back) for each
window class, and the EGL / X ratio of those medians, per image size and triangle count."""
import json
import re
import sys

runs = json.load(open(sys.argv[1]))
medians = {}
for b in runs["benchmarks"]:
    if b.get("aggregate_name") != "median":
        continue
    m = re.match(r"RenderAndReadBack<(\w+)>/(\d+)/(\d+)", b["run_name"])
    window, size, resolution = m.group(1), int(m.group(2)), int(m.group(3))
    medians[(size, resolution, window)] = (b["real_time"], b.get("triangles", 0))

print("| image | triangles | EGL ms/frame | X (Xvfb) ms/frame | EGL / X time |")
print("|---|---|---|---|---|")
for (size, resolution, window), (egl, triangles) in sorted(medians.items()):
    if window != "vtkShadeKitEGLRenderWindow":
        continue
    x = medians.get((size, resolution, "vtkXOpenGLRenderWindow"), (None, 0))[0]
    ratio = f"{egl / x:.2f}" if x else "n/a"
    xs = f"{x:.1f}" if x else "n/a"
    print(f"| {size}x{size} | {triangles:.3g} | {egl:.1f} | {xs} | {ratio} |")
ctx = runs["context"]
print(f"\n{ctx.get('num_cpus')} CPUs, {ctx.get('date')}, median of {5} repetitions")
