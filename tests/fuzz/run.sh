#!/usr/bin/env bash
# Builds the libFuzzer targets with Clang in build/fuzz (ASan + UBSan) and runs each for
# LIGHTLAB_FUZZ_SECONDS (default 60) on a scratch copy of its seed corpus in tests/fuzz/corpus,
# both at once. Exits non-zero when either finds a crash, leak, timeout or sanitizer report; the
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
  # LIGHTLAB_FUZZ_IMPORT=corpus (CI): run the model importer on its seed corpus only. Debian's
  # libassimp is not instrumented and has hangs of its own (a PLY input read forever was found
  # on 2026-12-13), which would make a time-bounded CI run flaky; fuzz it locally instead.
  if [ "$t" = fuzz_model_import ] && [ "${LIGHTLAB_FUZZ_IMPORT:-fuzz}" = corpus ]; then
    budget=(-runs=0)
  fi
  budgets+=("${budget[*]}")
  "$build/tests/fuzz/$t" "${budget[@]}" -timeout=10 -print_final_stats=1 \
    -artifact_prefix="$build/artifacts/$t-" "$work/$t" >"$work/$t.log" 2>&1 &
  pids+=($!)
done
status=0
for i in "${!targets[@]}"; do
  t=${targets[$i]}
  if wait "${pids[$i]}"; then
    echo "fuzz: $t: no crash (${budgets[$i]}, $(grep -o 'stat::number_of_executed_units: *[0-9]*' \
      "$work/$t.log" | grep -o '[0-9]*$') runs)"
  else
    echo "fuzz: $t FAILED; its log ends:" >&2
    tail -n 40 "$work/$t.log" >&2
    status=1
  fi
done
exit $status
