#!/usr/bin/env bash
# One command for "a refactor keeps bits": builds the working tree (build/release) and BASE (a
# git revision, default HEAD) side by side, writes both manifests (scripts/bits-manifest.sh:
# every example and lecture scene rendered by `lightlab render` with default options, one
# thread and each shading model, the same scenes through the ray tracer (with and without
# ray-traced shadows, each shading model, a mirror floor), `lightlab code`/`info`/`shade` outputs, the gallery's sheets,
# the GPU renderer where EGL works, every bench scene's colour and depth at 1-3 threads and
# without SIMD, and every GL program's picture and log) and compares them.
#   scripts/same-bits.sh [BASE]     exit 0: identical; 1: a difference (listed); 2: usage
# BASE is built once per commit in build/same-bits/ (ccache is used when installed).
set -euo pipefail
cd "$(dirname "$0")/.."
root=$(pwd)
base=${1:-HEAD}
sha=$(git rev-parse --verify "$base^{commit}" 2>/dev/null) ||
  { echo "same-bits: '$base' is not a revision" >&2; exit 2; }
jobs=$(nproc)
launcher=()
command -v ccache >/dev/null && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache -DCMAKE_C_COMPILER_LAUNCHER=ccache)
dir=$root/build/same-bits
mkdir -p "$dir"

# The working tree.
[ -f build/release/build.ninja ] || cmake --preset release "${launcher[@]}" >/dev/null
cmake --build build/release -j "$jobs" >/dev/null
scripts/bits-manifest.sh build/release . "$dir/manifest-worktree.txt"

# BASE, in a worktree of its own; bench/bits.cpp comes from the working tree when BASE lacks it.
if [ ! -f "$dir/manifest-$sha.txt" ]; then
  rm -rf "$dir/src" "$dir/build"
  git worktree prune
  git worktree add --detach "$dir/src" "$sha" >/dev/null 2>&1
  if [ ! -f "$dir/src/bench/bits.cpp" ]; then
    cp bench/bits.cpp "$dir/src/bench/bits.cpp"
    sed -n '/^# lightlab-bits:/,$p' bench/CMakeLists.txt >>"$dir/src/bench/CMakeLists.txt"
  fi
  cmake -S "$dir/src" -B "$dir/build" -G Ninja -DCMAKE_BUILD_TYPE=Release "${launcher[@]}" >/dev/null
  cmake --build "$dir/build" -j "$jobs" >/dev/null
  scripts/bits-manifest.sh "$dir/build" "$dir/src" "$dir/manifest-$sha.txt.tmp"
  mv "$dir/manifest-$sha.txt.tmp" "$dir/manifest-$sha.txt"
  git worktree remove --force "$dir/src"
  rm -rf "$dir/build"
fi

if diff -u "$dir/manifest-$sha.txt" "$dir/manifest-worktree.txt" >"$dir/diff.txt"; then
  echo "same-bits: identical to $base ($(wc -l <"$dir/manifest-worktree.txt") outputs)"
  exit 0
fi
echo "same-bits: differences against $base ($(grep -c '^[-+][^-+]' "$dir/diff.txt") lines):" >&2
grep '^[-+][^-+]' "$dir/diff.txt" >&2
exit 1
