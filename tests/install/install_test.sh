#!/usr/bin/env bash
# install_test: what a user of an installed lightlab does, against this build tree.
#   install_test.sh BUILD_DIR WORK_DIR CMAKE GENERATOR C_COMPILER CXX_COMPILER
# 1. cmake --install BUILD_DIR into WORK_DIR/prefix (a fresh, temporary prefix);
#    its headers are the public ones (none that says "Private to <module>/" in its leading
#    comment) and include only headers that were installed too;
# 2. the installed lightlab renders a picture and lightlab-studio answers --help-script, both
#    finding every library they need (ldd);
# 3. consumer/ (find_package(lightlab)) is configured against the prefix, built, and its three
#    programs run: the lighting core at one point, a scene drawn by the CPU renderer, and
#    gl_pixel.c through lightlab::gl, each checking its numbers;
# 4. gl_pixel.c is built again with `cc $(pkg-config --cflags --libs lightlab-gl)` and run.
# Any failed step fails the test (exit 1) with what went wrong.
set -euo pipefail
if [ $# -ne 6 ]; then
  echo "usage: $0 BUILD_DIR WORK_DIR CMAKE GENERATOR C_COMPILER CXX_COMPILER" >&2
  exit 2
fi
build=$1 work=$2 cmake=$3 generator=$4 cc=$5 cxx=$6
here=$(cd "$(dirname "$0")" && pwd)
prefix=$work/prefix

fail() { echo "install_test: $*" >&2; exit 1; }
step() { echo "install_test: $*"; }

rm -rf "$work"
mkdir -p "$work"

step "cmake --install $build --prefix $prefix"
"$cmake" --install "$build" --prefix "$prefix" >"$work/install.log" ||
  { cat "$work/install.log" >&2; fail "cmake --install failed"; }

libdir=
for d in "$prefix"/lib "$prefix"/lib64 "$prefix"/lib/*-linux-gnu; do
  [ -e "$d/liblightlab-gl.so" ] && libdir=$d
done
[ -n "$libdir" ] || fail "no liblightlab-gl.so under $prefix/lib*"
for f in bin/lightlab bin/lightlab-studio include/lightlab/lighting/shade.h \
         include/lightlab/gl/glext_lightlab.h; do
  [ -e "$prefix/$f" ] || fail "$prefix/$f was not installed"
done
for f in liblightlab_lighting.a cmake/lightlab/lightlabConfig.cmake \
         cmake/lightlab/lightlabConfigVersion.cmake pkgconfig/lightlab-gl.pc; do
  [ -e "$libdir/$f" ] || fail "$libdir/$f was not installed"
done
if [ -e "$prefix/include/lightlab/gl/context.h" ]; then
  fail "liblightlab-gl's internal headers were installed"
fi

step "the installed headers are the public ones, and include only installed headers"
# A header not meant for users says so in its leading comment: "Private to raster/" (and so on).
for f in raster/frame.h codegen/writer.h scene/scene_json_internal.h image/posix_file.h; do
  [ ! -e "$prefix/include/lightlab/$f" ] || fail "the private header lightlab/$f was installed"
done
headers=$(cd "$prefix/include" && find lightlab -name '*.h' | sort)
[ -n "$headers" ] || fail "no headers under $prefix/include/lightlab"
for h in $headers; do
  if sed -n '/^\/\//!q;p' "$prefix/include/$h" | grep -qiE 'private to [a-z_]+/'; then
    fail "$h says it is private to its module, but was installed"
  fi
  # Its includes of lightlab's headers: "lightlab/..." from the include root, others beside it.
  for inc in $(sed -n 's/^[[:space:]]*#[[:space:]]*include[[:space:]]*"\([^"]*\)".*/\1/p' \
                 "$prefix/include/$h"); do
    case $inc in
      lightlab/*) target=$prefix/include/$inc ;;
      *) target=$prefix/include/$(dirname "$h")/$inc ;;
    esac
    [ -e "$target" ] || fail "$h includes \"$inc\", which was not installed"
  done
done

step "the installed programs run"
for program in lightlab lightlab-studio; do
  if ldd "$prefix/bin/$program" | grep -q "not found"; then
    ldd "$prefix/bin/$program" >&2
    fail "$program: a library is not found"
  fi
done
(cd "$work" && "$prefix/bin/lightlab" render --size 32x24 -o installed.png) ||
  fail "the installed lightlab render failed"
[ "$(head -c 4 "$work/installed.png" | od -An -tx1 | tr -d ' \n')" = "89504e47" ] ||
  fail "the installed lightlab did not write a PNG"
"$prefix/bin/lightlab-studio" --help-script >"$work/help-script.txt" ||
  fail "the installed lightlab-studio --help-script failed"
grep -q "screenshot" "$work/help-script.txt" || fail "lightlab-studio --help-script printed no commands"

step "find_package(lightlab): configure, build and run tests/install/consumer"
"$cmake" -S "$here/consumer" -B "$work/consumer" -G "$generator" \
  -DCMAKE_PREFIX_PATH="$prefix" -DCMAKE_C_COMPILER="$cc" -DCMAKE_CXX_COMPILER="$cxx" \
  >"$work/consumer-configure.log" 2>&1 ||
  { cat "$work/consumer-configure.log" >&2; fail "the consumer's configure failed"; }
"$cmake" --build "$work/consumer" >"$work/consumer-build.log" 2>&1 ||
  { cat "$work/consumer-build.log" >&2; fail "the consumer's build failed"; }
for program in shade_point render_cube gl_pixel; do
  "$work/consumer/$program" || fail "consumer/$program failed"
done

step "pkg-config lightlab-gl: build and run gl_pixel.c"
export PKG_CONFIG_PATH=$libdir/pkgconfig
flags=$(pkg-config --cflags --libs lightlab-gl) || fail "pkg-config --cflags --libs lightlab-gl failed"
# shellcheck disable=SC2086 # the flags are words
"$cc" -std=c99 -Wall -Wextra -pedantic -Werror "$here/gl_pixel.c" -o "$work/gl_pixel_pc" $flags \
  -Wl,-rpath,"$(pkg-config --variable=libdir lightlab-gl)" ||
  fail "cc gl_pixel.c \$(pkg-config --cflags --libs lightlab-gl) failed"
"$work/gl_pixel_pc" || fail "gl_pixel (pkg-config build) failed"
step "ok"
