#!/usr/bin/env bash
# Which OpenGL entry points each Red Book program (../shared/redbook, the 1.1 edition's 63
# programs, never copied or edited) calls that liblightlab-gl does not export: issue 28's
# inventory. Compiles each program (no link), lists its undefined gl* symbols (and glu*/glut*
# ones with --all: those come from Mesa's GLU and a GLUT of the tests' own) and prints, per
# program, what is missing, then each missing entry point with how many programs call it.
#   scripts/redbook-gaps.sh [--all] [LIB]   LIB: liblightlab-gl.so (default: build/release's)
set -euo pipefail
cd "$(dirname "$0")/.."
pattern='^gl[A-Z]'
if [ "${1:-}" = "--all" ]; then pattern='^(gl|glu|glut|OSMesa)[A-Z]'; shift; fi
lib=${1:-build/release/src/lightlab/gl/liblightlab-gl.so}
redbook=${LIGHTLAB_REDBOOK_DIR:-../shared/redbook}
[ -f "$lib" ] || { echo "redbook-gaps: no $lib (build first: ./build.sh, or pass LIB)" >&2; exit 2; }
[ -d "$redbook" ] || { echo "redbook-gaps: no Red Book programs in $redbook" >&2; exit 2; }
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
nm -D --defined-only "$lib" | awk '{print $3}' | sort -u > "$tmp/have"
complete=0 total=0
for src in "$redbook"/*.c; do
  name=$(basename "$src" .c)
  total=$((total + 1))
  if ! cc -c -w -o "$tmp/$name.o" "$src" 2> "$tmp/err"; then
    echo "$name: does not compile: $(head -1 "$tmp/err")"
    continue
  fi
  missing=$(nm -u "$tmp/$name.o" | awk '{print $2}' | grep -E "$pattern" | sort -u |
    comm -23 - "$tmp/have" | tr '\n' ' ')
  [ -z "$missing" ] && complete=$((complete + 1))
  echo "$name: ${missing:-(nothing missing)}"
  [ -n "$missing" ] && printf '%s\n' $missing >> "$tmp/all"
done
echo
echo "$complete of $total programs call no missing entry point; missing, by programs calling it:"
[ -s "$tmp/all" ] && sort "$tmp/all" | uniq -c | sort -k1,1nr -k2 | awk '{printf "  %s %d\n", $2, $1}'
exit 0
