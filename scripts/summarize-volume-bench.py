#!/usr/bin/env python3
"""Prints the volume benchmark: median ms a frame of VTK's fixed-point mapper and of ShadeKit's
ray caster (plain and pre-integrated) on the same volume, view and sample distance, and the
ratios to VTK. The repetitions run interleaved, so that a noisy machine slows all alike."""
import json
import re
import sys

medians = {}
for b in json.load(open(sys.argv[1]))["benchmarks"]:
    if b.get("aggregate_name") != "median":
        continue
    volume, method = map(int, re.match(r"Volume/volume:(\d+)/shadekit:(\d+)", b["run_name"]).groups())
    medians[(volume, method)] = b["real_time"]
names = ["skull, shaded", "liver labels"]
print("| volume (512x512, one voxel) | VTK fixed-point | ShadeKit | ShadeKit / VTK | pre-integrated | / VTK |")
print("|---|---|---|---|---|---|")
for volume in sorted({v for v, _ in medians}):
    vtk, ours, pre = (medians.get((volume, m)) for m in (0, 1, 2))
    if not vtk or not ours or not pre:
        continue
    print(f"| {names[volume]} | {vtk:.1f} ms | {ours:.1f} ms | {ours / vtk:.2f} | {pre:.1f} ms | {pre / vtk:.2f} |")
