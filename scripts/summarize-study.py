#!/usr/bin/env python3
"""The study's table in short: for each method, over the scenes of results.csv, the median frame
time relative to VTK's stock mapper and the median RMSE, and how often it is within the budget
(0.01 unless given as the second argument)."""
import csv
import statistics
import sys

rows = list(csv.DictReader(open(sys.argv[1])))
budget = float(sys.argv[2]) if len(sys.argv) > 2 else 0.01
methods = []
for r in rows:
    if r["method"] not in methods:
        methods.append(r["method"])
print(f"study ({len({r['scene'] for r in rows})} scenes, {sys.argv[1]}):")
print("| method | time / stock VTK (median) | RMSE (median) | highlight error (median) | scenes within RMSE %g |" % budget)
print("|---|---|---|---|---|")
for m in methods:
    mine = [r for r in rows if r["method"] == m]
    ratio = statistics.median(float(r["ms_median"]) / float(r["baseline"]) for r in mine)
    rmse = statistics.median(float(r["rmse"]) for r in mine)
    highlight = statistics.median(float(r["highlight_error"]) for r in mine)
    within = sum(float(r["rmse"]) <= budget for r in mine)
    print(f"| {m} | {ratio:.2f} | {rmse:.4f} | {highlight:.4f} | {within} of {len(mine)} |")
