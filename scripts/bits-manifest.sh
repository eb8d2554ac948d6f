#!/usr/bin/env bash
# Writes the manifest of every picture lightlab makes from the example and lecture scenes, the
# bench scenes and the GL programs: one line "<what> <sha256 or hash>", sorted. Two builds whose
# manifests are equal draw the same bits (scripts/same-bits.sh compares two revisions).
#   scripts/bits-manifest.sh BUILD_DIR SOURCE_DIR OUT_FILE
# BUILD_DIR: a release build of SOURCE_DIR (lightlab, lightlab-bits, the GL programs).
set -euo pipefail
[ $# -eq 3 ] || { echo "usage: scripts/bits-manifest.sh BUILD_DIR SOURCE_DIR OUT_FILE" >&2; exit 2; }
build=$(cd "$1" && pwd)
src=$(cd "$2" && pwd)
out=$(realpath -m "$3")
lightlab=$build/apps/lightlab/lightlab
for exe in "$lightlab" "$build/bench/lightlab-bits"; do
  [ -x "$exe" ] || { echo "bits-manifest: $exe is not built" >&2; exit 2; }
done
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
lines=$work/lines
: >"$lines"

# hash NAME FILE: one manifest line for a file that a command wrote.
hash() { [ -f "$2" ] && echo "$1 $(sha256sum <"$2" | cut -d' ' -f1)" >>"$lines" || echo "$1 MISSING" >>"$lines"; }

cd "$src"
scenes=(examples/scenes/*.json examples/lecture/*.json)
for scene in "" "${scenes[@]}"; do
  name=${scene:-builtin-default}
  for opts in "" "--threads 1" "--shading phong" "--shading flat" "--shading interpolated"; do
    key="render:$name${opts:+:${opts// /=}}"
    "$lightlab" render $scene $opts -o "$work/r.png" 2>/dev/null || true
    hash "$key" "$work/r.png"
    rm -f "$work/r.png"
  done
  "$lightlab" code $scene -o "$work/c.c" 2>/dev/null || true
  hash "code:$name" "$work/c.c"
  "$lightlab" code $scene --calls-only -o "$work/c.c" 2>/dev/null || true
  hash "code-calls:$name" "$work/c.c"
  "$lightlab" info $scene --json >"$work/i.json" 2>/dev/null || true
  hash "info:$name" "$work/i.json"
  rm -f "$work/c.c" "$work/i.json"
done
# The ray tracer: every scene as it is, then with ray-traced shadows under each shading model,
# at one thread, with a soft (sampled) light, and the default scene with a mirror floor.
for scene in "" "${scenes[@]}"; do
  name=${scene:-builtin-default}
  for opts in "" "--set shadows.mode=ray" "--set shadows.mode=ray --shading flat" \
    "--set shadows.mode=ray --shading interpolated" "--set shadows.mode=ray --shading gouraud" \
    "--set shadows.mode=ray --threads 1" "--set shadows.mode=ray --set lights[0].shadow.radius=0.2"; do
    key="raytrace:$name${opts:+:${opts// /=}}"
    "$lightlab" render $scene --renderer raytrace $opts -o "$work/r.png" 2>/dev/null || true
    hash "$key" "$work/r.png"
    rm -f "$work/r.png"
  done
done
for opts in "" "--shading gouraud" "--shading flat" "--set trace.max_depth=1"; do
  "$lightlab" render --renderer raytrace --set shadows.mode=ray \
    --set 'objects[1].optics.reflectance=[0.25,0.25,0.25]' $opts -o "$work/r.png" 2>/dev/null || true
  hash "raytrace-mirror${opts:+:${opts// /=}}" "$work/r.png"
  rm -f "$work/r.png"
done
# The gallery's sheets: compare, profile, materials.
"$lightlab" compare examples/lecture/08_shading_models.json --size 240x180 \
  --coarse-set 'objects[0].params.slices=10' -o "$work/s.png" && hash "compare:08" "$work/s.png"
"$lightlab" profile examples/lecture/09_mach_bands.json --row 120 -o "$work/s.png" &&
  hash "profile:09" "$work/s.png"
"$lightlab" materials --cell 64 --columns 8 -o "$work/s.png" && hash "materials" "$work/s.png"
"$lightlab" materials --cell 64 --shape teapot -o "$work/s.png" && hash "materials:teapot" "$work/s.png"
for state in examples/lighting/*.json; do
  "$lightlab" shade "$state" --json >"$work/s.json" && hash "shade:$state" "$work/s.json"
  "$lightlab" shade "$state" --variant textbook >"$work/s.txt" && hash "shade-textbook:$state" "$work/s.txt"
done
# The GPU renderer, where a context can be had (Mesa llvmpipe through EGL).
if "$lightlab" render --renderer gpu -o "$work/g.png" 2>/dev/null; then
  hash "render-gpu:builtin-default" "$work/g.png"
  for scene in examples/lecture/*.json; do
    "$lightlab" render "$scene" --renderer gpu -o "$work/g.png" 2>/dev/null || true
    hash "render-gpu:$scene" "$work/g.png"
    rm -f "$work/g.png"
  done
fi

# The bench scenes' colour and depth buffers, at 1, 2 and 3 threads and without SIMD.
"$build/bench/lightlab-bits" >>"$lines"

# The GL programs built against liblightlab-gl (tests/gl/programs and examples/gl).
if [ -d "$build/tests/gl" ]; then
  for exe in "$build"/tests/gl/*_lightlab; do
    name=$(basename "$exe" _lightlab)
    mkdir -p "$work/gl/$name"
    if [ -f "examples/gl/$name.c" ]; then
      (cd "$work/gl/$name" && "$exe" "$work/gl/$name" >/dev/null 2>&1) || true
      hash "gl:$name" "$work/gl/$name/$name.png"
    else
      (cd "$work/gl/$name" && "$exe" "$work/gl/$name/out" >"$work/gl/$name/log" 2>&1) || true
      hash "gl:$name" "$work/gl/$name/out.png"
      # What the program logged (glGet values, glGetError codes) and printed.
      cat "$work/gl/$name/out.txt" "$work/gl/$name/log" >"$work/gl/$name/all" 2>/dev/null || true
      hash "gl-log:$name" "$work/gl/$name/all"
    fi
  done
fi
sort "$lines" >"$out"
echo "bits-manifest: $(wc -l <"$out") pictures and outputs in $out" >&2
