#!/usr/bin/env bash
# The main job: installs what is missing, builds, runs the whole case catalogue against Mesa
# (OSMesa and EGL surfaceless, llvmpipe) and writes out/latest/{results.json,junit.xml,report.html}.
# Extra arguments go to `ffconform run` (e.g. --backend egl:softpipe, -j 1, cases/lighting).
set -euo pipefail
cd "$(dirname "$0")/.."
bash tools/bootstrap.sh
preset=${FFCONFORM_PRESET:-default}
[[ -f build/$preset/build.ninja ]] || cmake --preset "$preset" >/dev/null
cmake --build --preset "$preset" --target ffconform
out=${FFCONFORM_OUT:-out/latest}
set +e
./build/"$preset"/tools/ffconform run --backend osmesa,egl --require-agreement -j "$(nproc)" --out "$out" "$@"
status=$?
set -e
echo "report: $out/report.html"
exit $status
