#!/usr/bin/env bash
# Sanitizer lane: builds the `asan` preset (GCC, -fsanitize=address,undefined, no recovery), runs the
# unit tests, then the whole catalogue against the reference at two tiers:
#   ffconform run cases --backend ref:double,ref:float --no-report
# Exits non-zero on any sanitizer report (or a failing unit test). FFCONFORM_ASAN_UNIT_ONLY=1 stops
# after the unit tests (the CI lane). Extra arguments go to ctest (e.g. -R hostile).
set -euo pipefail
cd "$(dirname "$0")/.."
preset=asan
build=build/$preset
log=$build/sanitizer-logs
[[ -f $build/build.ninja ]] || cmake --preset "$preset" >/dev/null
cmake --build --preset "$preset"
rm -rf "$log" "$log.contained" && mkdir -p "$log"
# log_path: every report lands in a file, so a report inside a forked worker is not lost either.
export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1:log_path=$PWD/$log/asan}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1:log_path=$PWD/$log/ubsan}
status=0
start=$(date +%s)
ctest --preset "$preset" -L unit "$@" || status=1
echo "asan.sh: unit tests took $(( $(date +%s) - start )) s"
if [[ ${FFCONFORM_ASAN_UNIT_ONLY:-0} != 1 ]]; then
  start=$(date +%s)
  # The verdicts are not this lane's business (the reference against itself at another tier may
  # FAIL); only a sanitizer report or a crash of ffconform is.
  set +e
  "./$build/tools/ffconform" run cases --backend ref:double,ref:float --no-report --quiet \
    --out "$build/asan-catalogue" -j "$(nproc)"
  rc=$?
  set -e
  echo "asan.sh: catalogue took $(( $(date +%s) - start )) s (ffconform exit $rc)"
  (( rc > 1 )) && { echo "asan.sh: ffconform ended abnormally ($rc)"; status=1; }
fi
# A SEGV inside Mesa/LLVM in a forked GL worker (child_main) is a driver crash the worker exists to
# contain (its case's verdict is CRASH; gl_context_test provokes a known one): listed, not a finding.
# Every other report is.
for f in "$log"/*; do
  [[ -e $f ]] || continue
  if grep -q 'AddressSanitizer: SEGV' "$f" && grep -qE 'in (child_main|ff::run_in_worker|ff::WorkerPool)' "$f" &&
     grep -m1 -E '^ *#0 ' "$f" | grep -qE 'libLLVM|libgallium|dri|mesa'; then
    echo "asan.sh: contained driver crash in a GL worker (not a finding): $f"; grep -m1 SUMMARY "$f"
    mkdir -p "$log.contained" && mv "$f" "$log.contained/"
  fi
done
if compgen -G "$log/*" >/dev/null; then
  echo "asan.sh: sanitizer reports:"; cat "$log"/* | head -200
  status=1
fi
((status == 0)) && echo "asan.sh: clean (no sanitizer report, no failing test)" || echo "asan.sh: FAILED"
exit $status
