#!/usr/bin/env bash
# The report in a real browser: writes a fixture run (PASS, FAIL, KNOWN-DEVIATION, CRASH, TIMEOUT;
# tests/report_fixture_test.cpp), opens report.html in headless Chromium and checks the DOM after
# the page's script ran (tests/report/check_dom.py): summary counts against results.json, every
# image of a non-PASS case decoded, the URL-hash filter and sort. Then takes a 1400x1000 screenshot
# (the docs' docs/images/report.png is one of these).
#
# usage: tests/report_browser_test.sh FIXTURE_BINARY [OUT_DIR]
#        tests/report_browser_test.sh --real FFCONFORM_BINARY [OUT_DIR]
#   FIXTURE_BINARY  the report_fixture_test executable (every verdict, made-up outputs)
#   --real          a real run instead: `ffconform run` over the seed cases and three more, against
#                   OSMesa and a mutant, so the page shows PASS, FAIL and KNOWN-DEVIATION with the
#                   images a real comparison wrote
#   OUT_DIR         where the run, the DOM dumps and report.png go (default: a temporary folder)
# env:  CHROMIUM (default /usr/bin/chromium), PYTHON (default python3)
# Exit 0 pass, 1 fail, 77 skip (Chromium absent: install it with tools/bootstrap.sh --with-browser).
set -euo pipefail

real=0
if [[ ${1:-} == --real ]]; then real=1; shift; fi
fixture=${1:?usage: $0 [--real] FIXTURE_OR_FFCONFORM_BINARY [OUT_DIR]}
here=$(cd "$(dirname "$0")" && pwd)
chromium=${CHROMIUM:-/usr/bin/chromium}
python=${PYTHON:-python3}

if ! command -v "$chromium" >/dev/null 2>&1; then
  echo "SKIP: no Chromium at '$chromium' (tools/bootstrap.sh --with-browser installs it; or set CHROMIUM)"
  exit 77
fi
command -v "$python" >/dev/null 2>&1 || { echo "FAIL: $python is needed to check the DOM"; exit 1; }

out=${2:-$(mktemp -d)}
mkdir -p "$out"
profiles=$(mktemp -d)
trap 'rm -rf "$profiles"' EXIT

if ((real)); then
  # Exit 1 is "some verdict is a failure", which this run wants (the mutant fails); 2 and up is not.
  rc=0
  bin=$(cd "$(dirname "$fixture")" && pwd)/$(basename "$fixture")
  (cd "$here/.." && "$bin" run cases/seed cases/raster/line_strip_blend_x_major.case cases/raster/line_loop.case \
    cases/clip/line_far_endpoint_1e6.case --backend osmesa,mutant:bresenham-x-only \
    --out "$out/run" --quiet -j 2) >"$out/fixture.log" 2>&1 || rc=$?
  ((rc <= 1)) || { cat "$out/fixture.log"; echo "FAIL: ffconform run ended with $rc"; exit 1; }
  grep -q '"verdict": *"FAIL"' "$out/run/results.json" ||
    { echo "FAIL: the real run has no FAIL verdict (the mutant was not killed?)"; exit 1; }
else
  FF_REPORT_FIXTURE_DIR="$out/run" "$fixture" --gtest_filter='ReportFixture.*' >"$out/fixture.log" 2>&1 ||
    { cat "$out/fixture.log"; echo "FAIL: the fixture generator failed"; exit 1; }
fi
page="file://$out/run/report.html"

# One headless Chromium run with its own profile (so runs can go side by side); its chatter
# (D-Bus, GPU) goes to chromium-<name>.log.
browse() {
  local name=$1
  shift
  timeout 25 "$chromium" --headless --no-sandbox --disable-gpu --disable-background-networking \
    --disable-component-update --disable-sync --no-first-run --user-data-dir="$profiles/$name" \
    --hide-scrollbars --virtual-time-budget=2000 "$@" 2>"$out/chromium-$name.log"
}

browse all --dump-dom "$page" >"$out/dom_all.html" &
browse fail --dump-dom "$page#verdict=FAIL" >"$out/dom_fail.html" &
browse sorted --dump-dom "$page#verdict=failures&sort=margin" >"$out/dom_sorted.html" &
browse shot --window-size=1400,1000 --screenshot="$out/report.png" "$page" >/dev/null &
browse shotcase --window-size=1400,1000 --screenshot="$out/report-case.png" "$page#focus=case-3" >/dev/null &
status=0
for job in $(jobs -p); do wait "$job" || status=$?; done
((status == 0)) || { echo "FAIL: a Chromium run failed (exit $status; logs in $out)"; exit 1; }

"$python" "$here/report/check_dom.py" "$out/run/results.json" "$out/run" \
  "$out/dom_all.html" "$out/dom_fail.html" "$out/dom_sorted.html"
for shot in report.png report-case.png; do
  [[ $(head -c 8 "$out/$shot" | od -An -tx1 | tr -d ' \n') == 89504e470d0a1a0a ]] ||
    { echo "FAIL: no PNG screenshot $out/$shot"; exit 1; }
done
echo "PASS: report renders in Chromium; screenshots in $out"
