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

build() {  # $1 = preset
  cmake --preset "$1" -DLIGHTLAB_WERROR=$werror >/dev/null
  cmake --build --preset "$1" -j "$jobs"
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
    ctest --preset release -j "$jobs"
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
    ctest --preset asan-ubsan -j "$jobs"
    ;;
  *)
    echo "usage: ./build.sh [run|test|asan|studio]" >&2
    exit 2
    ;;
esac
