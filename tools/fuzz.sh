#!/usr/bin/env bash
# Fuzzes the case parser + reference machine with libFuzzer (fuzz/parser_fuzz.cpp).
#   tools/fuzz.sh [SECONDS] [MAX_RUNS]   default 600 s, no run limit (MAX_RUNS=0)
# Configures build/fuzz with clang (FFCONFORM_FUZZ=ON, ASan+UBSan), seeds build/fuzz/corpus from
# cases/**/*.case and fuzz/regressions/*, and runs the fuzzer. A crashing input is written to
# fuzz/regressions/ (keep it, fix the bug, and tests/hostile_test.cpp replays it).
# FUZZ_JOBS=N runs N independent fuzzer processes on the shared corpus, each logging to
# out/fuzz/job<i>.log, and prints the executions of all of them added up (the figure
# docs/hardening.md reports). MAX_RUNS applies to each process.
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-600}
runs=${2:-0}
jobs=${FUZZ_JOBS:-1}
build=build/fuzz
if [[ ! -f $build/build.ninja ]]; then
  # parser_fuzz is built on its own with FF_NO_EXTENDED_TIERS (CMakeLists.txt "fuzzing"): no __float128
  # or MPFR tier, so neither quadmath.h nor Boost.Multiprecision meets Clang.
  CC=clang CXX=clang++ cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    -DFFCONFORM_FUZZ=ON -DFFCONFORM_WITH_GL=OFF >/dev/null
fi
ninja -C "$build" parser_fuzz
corpus=$build/corpus
mkdir -p "$corpus" fuzz/regressions
find cases -name '*.case' -print0 | while IFS= read -r -d '' f; do
  cp -f "$f" "$corpus/seed_$(echo "$f" | tr '/' '_')"
done
cp -f fuzz/regressions/* "$corpus/" 2>/dev/null || true
args=(-max_total_time="$seconds" -max_len=8192 -timeout=10 -rss_limit_mb=4096
      -artifact_prefix=fuzz/regressions/ -print_final_stats=1)
[[ $runs -gt 0 ]] && args+=(-runs="$runs")
# Short allocation stacks and a small quarantine: ~15% more executions per second; a crash found
# is replayed by Hostile.FuzzRegressionsReplay with full ASan reports.
export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1:malloc_context_size=4:quarantine_size_mb=8}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
if [[ $jobs -le 1 ]]; then
  exec "$build/parser_fuzz" "${args[@]}" "$corpus"
fi

mkdir -p out/fuzz
pids=()
for ((i = 1; i <= jobs; ++i)); do
  "$build/parser_fuzz" "${args[@]}" "$corpus" >"out/fuzz/job$i.log" 2>&1 &
  pids+=($!)
done
trap 'kill -INT "${pids[@]}" 2>/dev/null || true' INT TERM
status=0
for p in "${pids[@]}"; do wait "$p" || status=$?; done
total=0
for ((i = 1; i <= jobs; ++i)); do
  n=$(sed -n 's/^stat::number_of_executed_units: *//p' "out/fuzz/job$i.log" | tail -n 1)
  echo "job $i: ${n:-?} executions ($(grep -c '^==.*ERROR' "out/fuzz/job$i.log" || true) sanitizer reports)"
  total=$((total + ${n:-0}))
done
echo "total: $total executions in $jobs processes (logs: out/fuzz/job*.log); exit $status"
exit "$status"
