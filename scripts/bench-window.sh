#!/usr/bin/env bash
# Frames per second with read-back, headless EGL window against VTK's X window under Xvfb.
# Writes out/bench/window.json (Google Benchmark) and prints the table of the README.
set -euo pipefail
build=${1:-build}
out=out/bench
mkdir -p "$out"
# Both windows run in the same process, frame for frame: the X one needs a display, so Xvfb.
xvfb-run -a -s "-screen 0 2560x2560x24" \
  "$build/bin/shadekit-window-bench" --benchmark_repetitions=5 \
  --benchmark_report_aggregates_only=true --benchmark_out="$out/window.json" --benchmark_out_format=json
python3 scripts/summarize-window-bench.py "$out/window.json"
