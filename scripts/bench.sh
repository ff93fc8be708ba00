#!/usr/bin/env bash
# The benchmarks: EGL window against VTK's X window (under Xvfb), ShadeKit's shading models against
# VTK's stock mapper, ShadeKit's normals against vtkPolyDataNormals, ShadeKit's volume ray caster
# against VTK's fixed-point mapper.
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

# ShadeKit's shading models against VTK's stock mapper (headless EGL, no display needed).
"$build/bin/shadekit-shading-bench" --benchmark_repetitions=3 --benchmark_report_aggregates_only=true \
  --benchmark_out="$out/shading.json" --benchmark_out_format=json > /dev/null
python3 scripts/summarize-shading-bench.py "$out/shading.json"

# ShadeKit's normals against vtkPolyDataNormals on the same meshes.
"$build/bin/shadekit-normals-bench" --benchmark_repetitions=5 --benchmark_report_aggregates_only=true \
  --benchmark_out="$out/normals.json" --benchmark_out_format=json > /dev/null
python3 scripts/summarize-normals-bench.py "$out/normals.json"

# ShadeKit's volume ray caster against VTK's fixed-point mapper, repetitions interleaved.
"$build/bin/shadekit-volume-bench" --benchmark_repetitions=5 --benchmark_enable_random_interleaving=true \
  --benchmark_report_aggregates_only=true --benchmark_out="$out/volume.json" --benchmark_out_format=json > /dev/null
python3 scripts/summarize-volume-bench.py "$out/volume.json"
