#!/usr/bin/env bash
# Builds the libFuzzer targets (tests/fuzz/fuzz_targets.hpp) with clang, ASan and UBSan in BUILD_DIR, and runs each
# from its seed corpus (written by write_seed_corpus) and its regression files, with libFuzzer's seed 1, for 10^6
# executions or SECONDS, whichever comes first. Prints one line per target: executions and crashes (a crash, a
# sanitizer report, a leak, a hang past 20 s or 3 GB). A crash's input is copied to tests/fuzz/regressions/NAME/ (commit it, with the fix:
# fuzz_regressions_test runs it from then on) and the script fails.
#   usage: tests/fuzz/run_fuzzers.sh BUILD_DIR SECONDS [SIMBODY_PREFIX]
# FUZZ_TARGETS="mesh scene" runs only those targets; FUZZ_JOBS=N runs N at a time (default: one a core).
# FUZZ_WORKERS=N runs each target as N processes on its one corpus folder (libFuzzer reloads it every second), with
# seeds 1..N and 10^6/N executions each, and counts their sum: for a target too slow for a night on one core.
# FUZZ_RESUME=1 goes on from the corpus a run left in BUILD_DIR, with new seeds, for the executions still short of
# 10^6: BUILD_DIR/fuzz-NAME.count keeps each run's count, and the line gives their sum (a long run over several nights).
# A new BUILD_DIR gets libFuzzer's whole instrumentation (GRIPPERLAB_FUZZ=ON) and -O2, for long runs; a folder configured
# with GRIPPERLAB_FUZZ already keeps its own (./setup.sh test runs the bounded pass in its sanitizer tree, EDGES).
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
build=$1
seconds=$2
prefix=${3:-/opt/gripperlab/simbody}
targets=(mesh design task scene experiment grasp_record gripper results_db)
if [[ -n ${FUZZ_TARGETS:-} ]]; then read -r -a targets <<<"$FUZZ_TARGETS"; fi

generator=() instrument=ON
[[ -f $build/CMakeCache.txt ]] || generator=(-G Ninja -DGRIPPERLAB_SANITIZE_OPT=-O2)
if [[ -f $build/CMakeCache.txt ]] && grep -q -E '^GRIPPERLAB_FUZZ:[A-Z]*=(ON|EDGES)$' "$build/CMakeCache.txt"; then
  instrument=$(sed -n -E 's/^GRIPPERLAB_FUZZ:[A-Z]*=//p' "$build/CMakeCache.txt")
fi
cmake -S "$root" -B "$build" "${generator[@]}" -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_BUILD_TYPE=Sanitize \
  -DGRIPPERLAB_FUZZ="$instrument" -DGRIPPERLAB_SIMBODY_PREFIX="$prefix" >/dev/null
cmake --build "$build" -j "$(nproc 2>/dev/null || echo 2)" --target write_seed_corpus "${targets[@]/#/fuzz_}"
corpus="$build/fuzz-corpus"
resume=${FUZZ_RESUME:-}
for t in "${targets[@]}"; do
  rm -rf "${corpus:?}/$t"
  [[ -n $resume ]] || rm -rf "$build/fuzz-work/$t" "$build/fuzz-artifacts/$t-"* "$build/fuzz-$t.count"
done
mkdir -p "$build/fuzz-artifacts"
"$build/tests/write_seed_corpus" "$corpus"

export ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
export LSAN_OPTIONS="suppressions=$root/tests/sanitizer/lsan.supp"
# One target: its line, and on a crash its inputs copied to regressions/ and the report's first lines. Exit 1 on a
# crash or a failed run.
workers=${FUZZ_WORKERS:-1}
log_of() { if (($2 == 1)); then echo "$build/fuzz-$1.log"; else echo "$build/fuzz-$1-$2.log"; fi; }  # target, worker
run_target() {
  local t=$1 work="$build/fuzz-work/$1" log="$build/fuzz-$1.log" count="$build/fuzz-$1.count" status=0 runs=0 kind f k n
  local pids=() before=0 earlier=0 t0=$EPOCHSECONDS
  mkdir -p "$work"  # libFuzzer adds the inputs it finds to the first corpus folder: a copy, not the seeds
  cp "$corpus/$t"/* "$work/"
  if [[ -d "$root/tests/fuzz/regressions/$t" ]]; then cp "$root/tests/fuzz/regressions/$t"/* "$work/" 2>/dev/null || true; fi
  if [[ -f $count ]]; then  # earlier runs on this corpus: their executions
    while read -r n; do before=$((before + n)) earlier=$((earlier + 1)); done <"$count"
  fi
  local left=$((before < 1000000 ? 1000000 - before : 0))
  if ((left == 0)); then
    echo "fuzz $t: $before executions on this corpus over $earlier runs already, nothing left to run (their crashes are in their own lines)"
    return 0
  fi
  # Seeds before + 1 .. before + N: each process runs at least its corpus once, so an earlier run's seeds are at most
  # `before`, whatever its worker count, and a first run gets libFuzzer's seeds 1 .. N.
  for ((k = 1; k <= workers; ++k)); do
    "$build/tests/fuzz_$t" -seed="$((before + k))" -runs=$(((left + workers - 1) / workers)) -max_total_time="$seconds" \
      -timeout=20 -rss_limit_mb=3072 -max_len=65536 -print_final_stats=1 -artifact_prefix="$build/fuzz-artifacts/$t-" \
      "$work" >"$(log_of "$t" "$k")" 2>&1 &
    pids+=("$!")
  done
  for ((k = 1; k <= workers; ++k)); do
    wait "${pids[k - 1]}" || status=$?
    f=$(log_of "$t" "$k")
    n=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$f" | grep -o '[0-9]*$' || echo 0)
    runs=$((runs + n))
    ((k == 1)) || cat "$f" >>"$log"
  done
  local found=()  # crashes, sanitizer reports, leaks, hangs, memory blow-ups; not libFuzzer's "slow-unit" notes
  for kind in crash leak timeout oom; do
    for f in "$build/fuzz-artifacts/$t-$kind-"*; do [[ -e $f ]] && found+=("$f"); done
  done
  echo "$runs" >>"$count"
  local by="" sum=""
  ((workers == 1)) || by=" by $workers processes"
  ((earlier == 0)) || sum=" ($((before + runs)) on this corpus over $((earlier + 1)) runs)"
  echo "fuzz $t: $runs executions$by in $((EPOCHSECONDS - t0)) s (bound $seconds s)$sum, ${#found[@]} crashes"
  if ((status != 0 || ${#found[@]} > 0)); then
    mkdir -p "$root/tests/fuzz/regressions/$t"
    for f in "${found[@]}"; do cp "$f" "$root/tests/fuzz/regressions/$t/"; done
    grep -m1 -A30 "ERROR\|deadly signal\|runtime error\|Timeout\|out-of-memory" "$log" || tail -30 "$log"
    return 1
  fi
}

# FUZZ_JOBS targets at a time (default: one a core); each prints its lines when it ends.
jobs=${FUZZ_JOBS:-$(nproc 2>/dev/null || echo 2)}
failed=0
pids=()
for t in "${targets[@]}"; do
  while (($(jobs -rp | wc -l) >= jobs)); do wait -n || failed=1; done
  run_target "$t" >"$build/fuzz-$t.out" 2>&1 &
  pids+=("$!")
done
for p in "${pids[@]}"; do wait "$p" || failed=1; done
for t in "${targets[@]}"; do cat "$build/fuzz-$t.out"; done
exit "$failed"
