#!/usr/bin/env bash
# Fuzzes the project's input readers with libFuzzer (fuzz/*_fuzz.cpp):
#   tools/fuzz.sh [TARGET] [SECONDS] [MAX_RUNS]
#     TARGET   parser (case text -> parser -> reference), deviations (golden/deviations/*.txt),
#              results (results.json -> report), or all (each in turn, SECONDS each); default parser
#     SECONDS  default 600; MAX_RUNS per process, default 0 (no limit)
# Configures build/fuzz with Clang (FFCONFORM_FUZZ=ON: every library instrumented, ASan+UBSan), seeds
# build/fuzz/corpus-TARGET (parser: cases/**/*.case; deviations: golden/deviations/*.txt; results:
# fuzz/seeds/results/*.json) plus fuzz/regressions/TARGET/*, and runs the fuzzer. A crashing input is
# written to fuzz/regressions/TARGET/ (keep it, fix the bug; tests/hostile_test.cpp replays them).
# FUZZ_JOBS=N runs N independent processes on the shared corpus, each logging to
# out/fuzz/TARGET-job<i>.log, and prints the executions of all of them added up (the figure
# docs/hardening.md reports) and the coverage (edges) each reached.
set -euo pipefail
cd "$(dirname "$0")/.."
target=parser
if [[ $# -gt 0 && ! $1 =~ ^[0-9]+$ ]]; then target=$1; shift; fi
seconds=${1:-600}
runs=${2:-0}
jobs=${FUZZ_JOBS:-1}
case $target in
  parser | deviations | results) ;;
  all)
    status=0
    for t in parser deviations results; do "$0" "$t" "$seconds" "$runs" || status=$?; done
    exit "$status"
    ;;
  *) echo "tools/fuzz.sh: unknown target '$target' (parser, deviations, results, all)" >&2; exit 2 ;;
esac
build=build/fuzz
if [[ ! -f $build/build.ninja ]]; then
  CC=clang CXX=clang++ cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    -DFFCONFORM_FUZZ=ON -DFFCONFORM_WITH_GL=OFF >/dev/null
fi
ninja -C "$build" "${target}_fuzz"
corpus=$build/corpus-$target
regressions=fuzz/regressions/$target
mkdir -p "$corpus" "$regressions"
seed() { # copies files into the corpus under names that keep their origin
  for f in "$@"; do [[ -f $f ]] && cp -f "$f" "$corpus/seed_$(echo "$f" | tr '/' '_')"; done
  return 0
}
case $target in
  parser) while IFS= read -r -d '' f; do seed "$f"; done < <(find cases -name '*.case' -print0) ;;
  deviations) seed golden/deviations/*.txt ;;
  results) seed fuzz/seeds/results/*.json ;;
esac
cp -f "$regressions"/* "$corpus/" 2>/dev/null || true
maxlen=8192
[[ $target == results ]] && maxlen=32768  # a results.json of a few cases with their rows
args=(-max_total_time="$seconds" -max_len="$maxlen" -timeout=10 -rss_limit_mb=4096
      -artifact_prefix="$regressions/" -print_final_stats=1)
[[ $runs -gt 0 ]] && args+=(-runs="$runs")
# Short allocation stacks and a small quarantine: ~15% more executions per second; a crash found
# is replayed by the Hostile tests with full ASan reports.
export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1:malloc_context_size=4:quarantine_size_mb=8}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
mkdir -p out/fuzz
pids=()
for ((i = 1; i <= jobs; ++i)); do
  "$build/fuzz/${target}_fuzz" "${args[@]}" "$corpus" >"out/fuzz/$target-job$i.log" 2>&1 &
  pids+=($!)
done
trap 'kill -INT "${pids[@]}" 2>/dev/null || true' INT TERM
status=0
for p in "${pids[@]}"; do wait "$p" || status=$?; done
total=0
for ((i = 1; i <= jobs; ++i)); do
  log=out/fuzz/$target-job$i.log
  n=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -n 1)
  cov=$({ grep -o 'cov: [0-9]*' "$log" || true; } | tail -n 1 | cut -d' ' -f2)
  reports=$(grep -c '^==.*ERROR' "$log" || true)
  echo "$target job $i: ${n:-?} executions, coverage ${cov:-?} edges (${reports:-0} sanitizer reports)"
  total=$((total + ${n:-0}))
done
echo "$target total: $total executions in $jobs processes (logs: out/fuzz/$target-job*.log); exit $status"
exit "$status"
