#!/usr/bin/env bash
# Regenerates docs/gallery: the lecture's figures (examples/lecture/*.json) and the teaching
# sheets, all rendered by lightlab itself. Run after ./build.sh run (or set LIGHTLAB=path).
#   scripts/gallery.sh
set -euo pipefail
cd "$(dirname "$0")/.."
lightlab=${LIGHTLAB:-build/release/apps/lightlab/lightlab}
[ -x "$lightlab" ] || { echo "gallery: $lightlab not built (run ./build.sh run first)" >&2; exit 2; }
out=docs/gallery
mkdir -p "$out/lecture"

for scene in examples/lecture/*.json; do
  name=$(basename "$scene" .json)
  "$lightlab" render "$scene" -o "$out/lecture/$name.png"
done
# The slide's specular term (R·V)^s beside OpenGL's (N·H)^s (the scene's own, above).
"$lightlab" render examples/lecture/06_shininess_1_8_32_128.json --variant textbook \
  -o "$out/lecture/06_shininess_1_8_32_128_textbook.png"
# Flat, interpolated, Gouraud and Phong on a fine and a coarse sphere: facets, Mach bands, the
# highlight Gouraud smears, and the silhouette that stays polygonal whatever the shading.
"$lightlab" compare examples/lecture/08_shading_models.json --size 240x180 \
  --coarse-set 'objects[0].params.slices=10' --coarse-set 'objects[0].params.stacks=5' \
  -o "$out/lecture/08_shading_models_compare.png"
# A highlight inside one large polygon: Gouraud (vertex lighting) misses it, Phong catches it.
"$lightlab" compare examples/lecture/10_highlight_inside_a_polygon.json --size 240x180 \
  -o "$out/lecture/10_highlight_inside_a_polygon_compare.png"
# Mach bands: the intensity along a scan line across the flat-shaded facets (one normal per
# facet) is a staircase; Gouraud over the smooth vertex normals of the same tube, a polyline.
"$lightlab" profile examples/lecture/09_mach_bands.json --row 120 \
  -o "$out/lecture/09_mach_bands_profile.png"
"$lightlab" profile examples/lecture/09_mach_bands_gouraud.json --row 120 \
  -o "$out/lecture/09_mach_bands_profile_gouraud.png"
# Beyond the local model (docs/global.md): the lecture's last slide, the light from the left,
# drawn local (OpenGL: no object shadows another; the loop above drew it with shadow maps) and
# ray traced; a mirror and a glass ball, ray traced.
"$lightlab" render examples/lecture/16_light_from_the_left.json --set shadows.mode=off \
  -o "$out/lecture/16_light_from_the_left_local.png"
"$lightlab" render examples/lecture/16_light_from_the_left.json --renderer raytrace \
  --set shadows.mode=ray -o "$out/lecture/16_light_from_the_left_ray_traced.png"
"$lightlab" render examples/scenes/mirror_and_glass.json --renderer raytrace \
  -o "$out/mirror_and_glass.png"
# The Cornell box as published (scripts/cornell-box.py): local, ray traced with soft shadows, and
# by radiosity and by the path tracer (its emissive quad the area light).
"$lightlab" render examples/scenes/cornell_box.json --set shadows.mode=off \
  -o "$out/cornell_box_local.png"
"$lightlab" render examples/scenes/cornell_box.json --renderer raytrace --set shadows.mode=ray \
  -o "$out/cornell_box_ray_traced.png"
"$lightlab" render examples/scenes/cornell_box.json --renderer radiosity \
  --set 'lights[0].enabled=false' -o "$out/cornell_box_radiosity.png"
# The box with the glass sphere by photon mapping: its caustic (docs/photon-mapping.md).
"$lightlab" render examples/scenes/cornell_box_glass.json --renderer photon \
  --set 'lights[0].enabled=false' -o "$out/cornell_box_glass_photon.png"
# The box by the path tracer, the reference (docs/pathtrace.md).
"$lightlab" render examples/scenes/cornell_box.json --renderer pathtrace \
  --set 'lights[0].enabled=false' --set pathtrace.samples=256 -o "$out/cornell_box_pathtrace.png"
# The peer beside them: POV-Ray 3.7 on the same boxes, exported by `lightlab code --pov`
# (docs/pov.md), with its radiosity (and photons for the glass box), rendered with the options
# the export's "Render:" line gives. Skipped, with a note, where povray is not installed.
pov() {  # pov SCENE OUT FLAG: POV-Ray's picture of SCENE (FLAG --radiosity or --photons)
  local dir
  dir=$(mktemp -d)
  "$lightlab" code "$1" --pov "$3" --set 'lights[0].enabled=false' -o "$dir/scene.pov"
  local options
  options=$(sed -n 's|^// Render: povray +Iscene.pov +Oscene.png ||p' "$dir/scene.pov")
  (cd "$dir" && povray +Iscene.pov +Oscene.png $options +WT"$(nproc)" >povray.log 2>&1) ||
    { tail -5 "$dir/povray.log" >&2; rm -rf "$dir"; return 1; }
  mv "$dir/scene.png" "$2"
  rm -rf "$dir"
}
if command -v povray >/dev/null; then
  pov examples/scenes/cornell_box.json "$out/cornell_box_povray_radiosity.png" --radiosity
  pov examples/scenes/cornell_box_glass.json "$out/cornell_box_glass_povray_photons.png" --photons
else
  echo "gallery: no povray (Debian povray): POV-Ray's Cornell boxes not rendered" >&2
fi
"$lightlab" materials --cell 96 --columns 8 -o "$out/materials.png"
"$lightlab" render -o "$out/default.png"
echo "gallery: wrote $(find "$out" -name '*.png' | wc -l) images under $out"
