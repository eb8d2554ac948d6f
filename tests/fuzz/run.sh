#!/usr/bin/env bash
# Builds the libFuzzer targets with Clang in build/fuzz (ASan + UBSan) and runs each for
# LIGHTLAB_FUZZ_SECONDS (default 60) on a scratch copy of its seed corpus in tests/fuzz/corpus,
# all at once. Exits non-zero when either finds a crash, leak, timeout or sanitizer report; the
# input that did it is kept as build/fuzz/artifacts/<target>-crash-… (replay: <target> <file>).
set -euo pipefail
cd "$(dirname "$0")/../.."

seconds=${LIGHTLAB_FUZZ_SECONDS:-60}
build=build/fuzz
targets=(fuzz_model_import fuzz_lighting_json fuzz_scene_json)

# Warnings are enforced by the g++ builds; this one only looks for crashes.
cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release -DCMAKE_C_COMPILER=clang \
  -DCMAKE_CXX_COMPILER=clang++ -DLIGHTLAB_FUZZ=ON -DLIGHTLAB_MESA_TESTS=OFF >/dev/null
cmake --build "$build" --target "${targets[@]}" -j "$(nproc)"

work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
mkdir -p "$build/artifacts"
# Leaks inside Debian's libassimp itself are not ours to fix (lsan.supp says which).
export LSAN_OPTIONS="suppressions=$PWD/tests/fuzz/lsan.supp${LSAN_OPTIONS:+:$LSAN_OPTIONS}"
pids=()
budgets=()
for t in "${targets[@]}"; do
  cp -r "tests/fuzz/corpus/$t" "$work/$t"
  # -timeout: an input that takes longer than 10 s counts as a hang (a bug).
  budget=(-max_total_time="$seconds")
  # Debian's libassimp (not instrumented) has crashes and hangs of its own (a COLLADA null
  # dereference turns up within seconds); lightlab contains them by importing in a child process
  # with a time limit. So the model importer is fuzzed in fork mode, going on past crashes,
  # timeouts and OOMs, and each input found is replayed below.
  if [ "$t" = fuzz_model_import ]; then
    budget+=(-fork=1 -ignore_crashes=1 -ignore_timeouts=1 -ignore_ooms=1)
  fi
  budgets+=("${budget[*]}")
  "$build/tests/fuzz/$t" "${budget[@]}" -timeout=10 -print_final_stats=1 \
    -artifact_prefix="$build/artifacts/$t-" "$work/$t" >"$work/$t.log" 2>&1 &
  pids+=($!)
done
# Each input the model importer's fork-mode run kept: it must crash inside libassimp (the first
# frame of the sanitizer's stack that is lightlab's or libassimp's is libassimp's), or time out
# or run out of memory, and lightlab's import in a child process must turn it into an InputError.
replay_imports() {
  local bin=$build/tests/fuzz/fuzz_model_import found=0 a frame
  for a in "$build/artifacts/fuzz_model_import-"{crash,leak,timeout,oom,slow-unit}-*; do
    [ -e "$a" ] || continue
    case "$a" in *.log) continue ;; esac
    found=$((found + 1))
    case "$a" in
      *-crash-* | *-leak-*)
        if "$bin" "$a" >"$a.log" 2>&1; then
          echo "fuzz: fuzz_model_import: $a did not crash again (not reproducible)"
        # The first frame that names lightlab or Assimp, found by one awk that reads to the end (a
        # grep -m1 in a pipe could SIGPIPE its writer, which pipefail would count as a failure).
        elif frame=$(awk '/^ +#[0-9]+ / && /lightlab::|libassimp|Assimp::/ && f == "" { f = $0 }
                          END { print f }' "$a.log") && [[ -z $frame || $frame == *lightlab::* ]]; then
          echo "fuzz: fuzz_model_import: $a fails in lightlab's code; its log ends:" >&2
          tail -n 40 "$a.log" >&2
          return 1
        fi ;;
    esac
    if ! LIGHTLAB_FUZZ_CHILD=1 "$bin" "$a" >"$a.child.log" 2>&1; then
      echo "fuzz: fuzz_model_import: lightlab's import does not contain $a; its log ends:" >&2
      tail -n 40 "$a.child.log" >&2
      return 1
    fi
  done
  echo "fuzz: fuzz_model_import: $found input(s) that crash or hang libassimp, each contained by lightlab's import"
}

status=0
for i in "${!targets[@]}"; do
  t=${targets[$i]}
  rc=0
  wait "${pids[$i]}" || rc=$?
  # In fork mode libFuzzer's parent exits with the exit code of the last job it merged, ignored
  # or not: 77 when that job crashed, 70 when it timed out (a job busy in a slow libassimp input
  # when the time is up), 71 when it ran out of memory. The parent then prints "INFO: exiting: <rc>"
  # as its last word; with that line the model importer's inputs are judged by the replay below
  # instead. Any other code, or one without that line, is the parent's own failure.
  if [ "$t" = fuzz_model_import ] && [[ $rc =~ ^(70|71|77)$ ]] &&
    grep -q "^INFO: exiting: $rc time: " "$work/$t.log"; then
    echo "fuzz: $t: the last fork-mode job ended with $rc (ignored crash, timeout or OOM; replayed below)"
    rc=0
  fi
  if [ "$rc" = 0 ]; then
    runs=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$work/$t.log" | grep -o '[0-9]*$' ||
      grep -o '^#[0-9]*' "$work/$t.log" | tail -n 1 | tr -d '#')
    echo "fuzz: $t: no crash (${budgets[$i]}, $runs runs)"
    if [ "$t" = fuzz_model_import ] && ! replay_imports; then status=1; fi
  else
    echo "fuzz: $t FAILED; its log ends:" >&2
    tail -n 40 "$work/$t.log" >&2
    status=1
  fi
done
exit $status
