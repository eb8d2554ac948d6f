#!/usr/bin/env bash
# The one place lightlab's Debian 12 dependencies are listed and installed.
# Installs only what is missing (apt-get, as root); prints nothing when all is present.
set -euo pipefail

packages=(
  build-essential cmake ninja-build pkg-config git
  libglm-dev             # math (GLSL-spelled vectors and matrices)
  nlohmann-json3-dev     # scene / lighting-state JSON
  libcli11-dev           # command line
  libfmt-dev             # formatting (g++ 12 has no <format>)
  libgtest-dev libgmock-dev  # unit tests
  libosmesa6-dev         # the reference: Mesa's OSMesa (llvmpipe) for differential tests
  libgl-dev              # GL/gl.h
  fonts-dejavu-core      # labels on contact sheets and figures (DejaVu Sans)
  libstb-dev             # PNG read/write (stb_image, stb_image_write)
  libassimp-dev          # model import (OBJ, PLY, STL, glTF, COLLADA, ...)
  clang libclang-rt-14-dev  # fuzzing: libFuzzer and the sanitizer runtimes (tests/fuzz)
  libepoxy-dev libegl-dev libgles-dev  # the GPU renderer: GL/EGL function loading, GLES headers
  libegl-mesa0 libgl1-mesa-dri libglx-mesa0  # Mesa's EGL, llvmpipe and GLX (headless GPU tests)
  libglu1-mesa-dev       # gluPerspective / gluLookAt in the generated C programs (lightlab code)
  libimgui-dev libglfw3-dev  # the studio: Dear ImGui (with its GLFW/OpenGL3 backends), windows
  xvfb xauth xdotool     # the studio's tests: their own X server (xvfb-run), mouse and keys
  freeglut3-dev          # the GLUT solids on the Mesa side of tests/gl (liblightlab-gl's proof)
  libbenchmark-dev       # bench/: Google Benchmark microbenchmarks (lightlab-microbench)
  libhwy-dev             # Highway: the SIMD lighting and raster kernels, chosen at run time per CPU
  libnanoflann-dev       # photon mapping's kd-trees (src/lightlab/global/photon.cpp; header-only)
  libembree-dev libtbb-dev  # the ray tracer (src/lightlab/trace): Embree 3's BVH and ray queries
  povray                 # the ray tracer's peer in lightlab-bench (and lightlab code --pov's tests)
  libopenexr-dev         # linear pictures: .exr output of the global renderers (image/hdr.h)
  python3                # scripts/cornell-box.py (the Cornell box scene from the published data) and its test
)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done
[ ${#missing[@]} -eq 0 ] && exit 0

echo "install-deps: installing ${missing[*]}" >&2
if [ "$(id -u)" -ne 0 ]; then
  echo "install-deps: these Debian packages are missing and installing them needs root:" >&2
  echo "  apt-get install ${missing[*]}" >&2
  exit 1
fi
export DEBIAN_FRONTEND=noninteractive
apt-get update -qq
apt-get install -y -qq --no-install-recommends "${missing[@]}"
