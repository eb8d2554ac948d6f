#!/usr/bin/env bash
# lightlab's one entry point for people and CI.
#   ./build.sh run    install missing packages, build (release), render the default scene to
#                     lightlab.png
#   ./build.sh test   install missing packages, build (release) from scratch, run every test (ctest)
#   ./build.sh asan   the same tests in the AddressSanitizer + UndefinedBehaviorSanitizer build
#   ./build.sh studio install missing packages, build (release), start lightlab-studio (the demos)
set -euo pipefail
cd "$(dirname "$0")"

cmd=${1:-run}
jobs=$(nproc)
werror=OFF
[ "${CI:-}" = "true" ] && werror=ON

# timed NAME COMMAND...: runs it, then prints its wall and CPU time (user + sys of what it ran).
# CPU seconds (user + sys) of this shell's finished children: /proc's cutime and cstime.
cpu() { awk -v hz="$(getconf CLK_TCK)" '{ printf "%.0f", ($16 + $17) / hz }' "/proc/$$/stat"; }
timed() {
  local name=$1 t0=$SECONDS c0
  shift
  c0=$(cpu)
  "$@"
  printf 'build.sh: %s: %d s wall, %d s CPU\n' "$name" $((SECONDS - t0)) $(($(cpu) - c0))
}

build() {  # $1 = preset
  cmake --preset "$1" -DLIGHTLAB_WERROR=$werror >/dev/null
  timed "build $1" cmake --build --preset "$1" -j "$jobs"
}

case "$cmd" in
  run)
    scripts/install-deps.sh
    build release
    build/release/apps/lightlab/lightlab render -o lightlab.png
    echo "wrote lightlab.png (the built-in default scene; see README.md for more)"
    ;;
  test)
    scripts/install-deps.sh
    [ "${CI:-}" = "true" ] && rm -rf build/release
    build release
    timed "ctest release" ctest --preset release -j "$jobs"
    ;;
  studio)
    scripts/install-deps.sh
    build release
    shift
    exec build/release/apps/studio/lightlab-studio "$@"
    ;;
  asan)
    scripts/install-deps.sh
    [ "${CI:-}" = "true" ] && rm -rf build/asan-ubsan
    build asan-ubsan
    timed "ctest asan-ubsan" ctest --preset asan-ubsan -j "$jobs"
    ;;
  *)
    echo "usage: ./build.sh [run|test|asan|studio]" >&2
    exit 2
    ;;
esac
