#!/usr/bin/env bash
# Renders every scene file of a folder with `shadekit render` into an output folder, then lists it.
set -uo pipefail
shadekit=$1 scenes=$2 out=$3
mkdir -p "$out"
failed=0
for scene in "$scenes"/*.json; do
  case "$scene" in *.schema.json) continue ;; esac
  name=$(basename "$scene" .json)
  if "$shadekit" render "$scene" -o "$out/$name.png"; then
    :
  else
    echo "gallery: $scene failed" >&2
    failed=1
  fi
done
echo "gallery: wrote to $out/"
for image in "$out"/*.png; do
  printf '  %s\n' "$image"
done
exit $failed
