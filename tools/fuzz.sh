#!/usr/bin/env bash
# Fuzzes the case parser + reference machine with libFuzzer (harness/parser_fuzz.cpp).
#   tools/fuzz.sh [SECONDS] [MAX_RUNS]   default 600 s, no run limit (MAX_RUNS=0)
# Configures build/fuzz with clang (FFCONFORM_FUZZ=ON, ASan+UBSan), seeds build/fuzz/corpus from
# cases/**/*.case and fuzz/regressions/*, and runs the fuzzer. A crashing input is written to
# fuzz/regressions/ (keep it, fix the bug, and harness/hostile_test.cpp replays it). Extra
# environment: FUZZ_JOBS (parallel fuzzer processes, default 1).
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
  cp "$f" "$corpus/seed_$(echo "$f" | tr '/' '_')"
done
cp fuzz/regressions/* "$corpus/" 2>/dev/null || true
args=(-max_total_time="$seconds" -max_len=8192 -timeout=10 -rss_limit_mb=4096
      -artifact_prefix=fuzz/regressions/ -print_final_stats=1)
[[ $runs -gt 0 ]] && args+=(-runs="$runs")
[[ $jobs -gt 1 ]] && args+=(-fork="$jobs")
export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
exec "$build/parser_fuzz" "${args[@]}" "$corpus"
