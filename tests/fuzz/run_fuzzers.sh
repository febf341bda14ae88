#!/usr/bin/env bash
# Runs each libFuzzer target of the sanitized build for SECONDS on its committed seeds plus
# what earlier runs here found (BUILD/fuzz/corpus/TARGET/, not committed), JOBS targets at a
# time: a fuzzer is one process on one core, so two cores run two. A crash, a failed
# invariant, a leak or a timeout fails; the input that did it is written to
# BUILD/fuzz/findings/. Usage: run_fuzzers.sh BUILD SECONDS JOBS TARGET...
set -euo pipefail
if [ $# -lt 4 ]; then
  echo "usage: $0 BUILD SECONDS JOBS TARGET..." >&2
  exit 2
fi
export build=$1 seconds=$2
jobs=$3
shift 3
export out=$build/fuzz
mkdir -p "$out/findings" "$out/logs"

# fuzz_labs reads state files and starts from fuzz_state's seeds; fuzz_lessons from the
# shipped lesson files.
fuzz_one() {
  local target=$1 seeds log
  seeds=tests/fuzz/corpus/$target
  [ "$target" = labs ] && seeds=tests/fuzz/corpus/state
  [ "$target" = lessons ] && seeds=assets/lessons
  log=$out/logs/$target.log
  mkdir -p "$out/corpus/$target"
  if UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1 "$build/tests/fuzz/fuzz_$target" \
    -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -print_final_stats=1 \
    -artifact_prefix="$out/findings/$target-" "$out/corpus/$target" "$seeds" >"$log" 2>&1; then
    echo "make fuzz: fuzz_$target: $(grep -o 'number_of_executed_units: [0-9]*' "$log") in $seconds s, no finding"
  else
    tail -n 40 "$log"
    echo "make fuzz: fuzz_$target found something: $out/findings/, $log"
    return 1
  fi
}
export -f fuzz_one

# xargs runs them JOBS at a time and exits non-zero when any of them failed.
printf '%s\n' "$@" | xargs -P "$jobs" -I{} bash -c 'fuzz_one "$1"' _ {} || {
  echo "make fuzz: a fuzz target failed (above)" >&2
  exit 1
}
