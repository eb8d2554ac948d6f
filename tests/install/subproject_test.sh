#!/usr/bin/env bash
# subproject_test: add_subdirectory(lightlab) must configure without the dependencies of what
# only the top-level project builds: GoogleTest, CLI11, Google Benchmark (find_package disabled)
# and Dear ImGui, GLFW, OSMesa, GLU (a pkg-config that answers "not found" for them).
#   subproject_test.sh SOURCE_DIR WORK_DIR CMAKE GENERATOR C_COMPILER CXX_COMPILER [--build]
# Configures tests/install/subproject (which checks which targets exist); --build also builds
# and runs its programs (minutes: the whole library again; not run by ctest).
set -euo pipefail
if [ $# -lt 6 ]; then
  echo "usage: $0 SOURCE_DIR WORK_DIR CMAKE GENERATOR C_COMPILER CXX_COMPILER [--build]" >&2
  exit 2
fi
source=$1 work=$2 cmake=$3 generator=$4 cc=$5 cxx=$6 build=${7:-}
here=$(cd "$(dirname "$0")" && pwd)
real_pkg_config=$(command -v pkg-config) || { echo "subproject_test: no pkg-config" >&2; exit 1; }

rm -rf "$work"
mkdir -p "$work"
cat >"$work/pkg-config" <<WRAPPER
#!/usr/bin/env bash
for a in "\$@"; do
  case "\$a" in
    glfw3|imgui|osmesa|glu|glut|benchmark) echo "\$a: hidden by subproject_test" >>"$work/hidden.log"; exit 1 ;;
  esac
done
exec "$real_pkg_config" "\$@"
WRAPPER
chmod +x "$work/pkg-config"

"$cmake" -S "$here/subproject" -B "$work/build" -G "$generator" \
  -DLIGHTLAB_SOURCE_DIR="$source" -DPKG_CONFIG_EXECUTABLE="$work/pkg-config" \
  -DCMAKE_DISABLE_FIND_PACKAGE_GTest=ON -DCMAKE_DISABLE_FIND_PACKAGE_CLI11=ON \
  -DCMAKE_DISABLE_FIND_PACKAGE_benchmark=ON \
  -DCMAKE_C_COMPILER="$cc" -DCMAKE_CXX_COMPILER="$cxx" >"$work/configure.log" 2>&1 ||
  { cat "$work/configure.log" >&2; echo "subproject_test: configure failed" >&2; exit 1; }
[ -e "$work/hidden.log" ] && sed 's/^/subproject_test: asked for (optional): /' "$work/hidden.log"
echo "subproject_test: configured without GoogleTest, CLI11, benchmark, imgui, glfw3, osmesa, glu"
if [ "$build" = "--build" ]; then
  "$cmake" --build "$work/build"
  for program in shade_point render_cube gl_pixel; do
    "$work/build/$program"
  done
fi
