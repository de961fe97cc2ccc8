#!/usr/bin/env bash
# The report in a real browser (headless Chromium; the DOM after the page's script ran is checked by
# tests/report/check_dom.py).
#
# usage: tests/report_browser_test.sh FIXTURE_BINARY FFCONFORM_BINARY [OUT_DIR]
#        tests/report_browser_test.sh --real FFCONFORM_BINARY [OUT_DIR]
#        tests/report_browser_test.sh --main FFCONFORM_BINARY [OUT_DIR]
#   FIXTURE_BINARY  the report_fixture_test executable (every verdict, made-up outputs): counts,
#                   the non-PASS table first and worst first, panels and their rerun commands, every
#                   image decoded, the verdict/backend/search filters and the margin sort from the
#                   URL hash (backend: the last result's); then hostile inputs made from it (a results.json naming an outside
#                   case file and carrying markup, a bench SVG with handlers and a script) rendered
#                   by `ffconform report`: nothing planted runs, no outside text reaches the page
#   --real          a real run instead: `ffconform run` over the seed cases and three more (one a known
#                   deviation by rule), against
#                   OSMesa and a mutant, so the page shows PASS, FAIL and KNOWN-DEVIATION
#   --main          the main job: `ffconform run cases --backend osmesa,egl -j 2` (or the
#                   results.json named by $MAIN_RESULTS), then the report's size (<= 1.5 MB) and its
#                   time to interactive in Chromium (<= 1 s, body[data-interactive-ms]) are measured
#                   and printed, and the non-PASS table must be the page's first table; a 1920x1080
#                   screenshot of the overview is left as OUT_DIR/overview.png
#   OUT_DIR         where the run, the DOM dumps and screenshots go (default: a temporary folder)
# env:  CHROMIUM (default /usr/bin/chromium), PYTHON (default python3)
# Exit 0 pass, 1 fail, 77 skip (Chromium absent: install it with tools/bootstrap.sh --with-browser).
set -euo pipefail

mode=fixture
if [[ ${1:-} == --real ]]; then mode=real; shift; fi
if [[ ${1:-} == --main ]]; then mode=main; shift; fi
fixture=${1:?usage: $0 [--real|--main] FIXTURE_OR_FFCONFORM_BINARY [FFCONFORM_BINARY] [OUT_DIR]}
if [[ $mode == fixture ]]; then
  ffconform=${2:?usage: $0 FIXTURE_BINARY FFCONFORM_BINARY [OUT_DIR]}
  shift
fi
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

# One headless Chromium run with its own profile; its chatter (D-Bus, GPU) goes to
# chromium-<name>.log. The runs go one after another: side by side they starve on a busy 2-core host.
browse() {
  local name=$1
  shift
  timeout 90 "$chromium" --headless --no-sandbox --disable-gpu --disable-background-networking \
    --disable-component-update --disable-sync --no-first-run --user-data-dir="$profiles/$name" \
    --hide-scrollbars "$@" 2>"$out/chromium-$name.log"
}
abs() { echo "$(cd "$(dirname "$1")" && pwd)/$(basename "$1")"; }

if [[ $mode == main ]]; then
  bin=$(abs "$fixture")
  results=${MAIN_RESULTS:-}
  if [[ -z $results ]]; then
    rc=0
    (cd "$here/.." && "$bin" run cases --backend osmesa,egl -j 2 --out "$out/main" --quiet) >"$out/main.log" 2>&1 || rc=$?
    ((rc <= 1)) || { cat "$out/main.log"; echo "FAIL: ffconform run ended with $rc"; exit 1; }
    results=$out/main/results.json
  fi
  # The report as `ffconform report` writes it from the run's results.json.
  (cd "$here/.." && "$bin" report "$results" --out "$out/main-report.html") >>"$out/main.log" 2>&1 ||
    { cat "$out/main.log"; echo "FAIL: ffconform report failed"; exit 1; }
  # No --virtual-time-budget: performance.now() is real time, and --dump-dom waits for the load event.
  browse main --dump-dom "file://$out/main-report.html" >"$out/dom_main.html"
  browse mainshot --window-size=1920,1080 --virtual-time-budget=2000 --screenshot="$out/overview.png" \
    "file://$out/main-report.html" >/dev/null
  "$python" "$here/report/check_dom.py" main "$results" "$out/main-report.html" "$out/dom_main.html" || exit 1
  echo "PASS: the main job's report; screenshot $out/overview.png"
  exit 0
fi

if [[ $mode == real ]]; then
  # Exit 1 is "some verdict is a failure", which this run wants (the mutant fails); 2 and up is not.
  rc=0
  bin=$(cd "$(dirname "$fixture")" && pwd)/$(basename "$fixture")
  (cd "$here/.." && "$bin" run cases/seed cases/raster/line_strip_blend_x_major.case cases/raster/line_loop.case \
    cases/extreme/spot_cutoff0_aligned.case --backend osmesa,mutant:bresenham-x-only \
    --out "$out/run" --quiet -j 2) >"$out/fixture.log" 2>&1 || rc=$?
  ((rc <= 1)) || { cat "$out/fixture.log"; echo "FAIL: ffconform run ended with $rc"; exit 1; }
  grep -q '"verdict": *"FAIL"' "$out/run/results.json" ||
    { echo "FAIL: the real run has no FAIL verdict (the mutant was not killed?)"; exit 1; }
else
  FF_REPORT_FIXTURE_DIR="$out/run" "$fixture" --gtest_filter='ReportFixture.*' >"$out/fixture.log" 2>&1 ||
    { cat "$out/fixture.log"; echo "FAIL: the fixture generator failed"; exit 1; }
fi
page="file://$out/run/report.html"

# A word of the first known deviation's reason that its name, title and message lack (the search test).
word=$("$python" - "$out/run/results.json" <<'PY'
import json, sys
for c in json.load(open(sys.argv[1]))["cases"]:
    if c.get("deviation"):
        other = (c["case"] + c["title"] + c["message"]).lower()
        for w in c["deviation"]["reason"].lower().split():
            if len(w) > 4 and w.isalpha() and w not in other:
                print(w)
                sys.exit(0)
PY
)
backend=$("$python" -c 'import json,sys; print(json.load(open(sys.argv[1]))["cases"][-1]["backend"])' \
  "$out/run/results.json")
vt=--virtual-time-budget=2000
status=0
browse all $vt --dump-dom "$page" >"$out/dom_all.html" || status=$?
browse fail $vt --dump-dom "$page#verdict=FAIL" >"$out/dom_fail.html" || status=$?
browse sorted $vt --dump-dom "$page#verdict=failures&sort=margin" >"$out/dom_sorted.html" || status=$?
browse search $vt --dump-dom "$page#text=$word" >"$out/dom_search.html" || status=$?
browse backend $vt --dump-dom "$page#backend=$backend" >"$out/dom_backend.html" || status=$?
browse shot $vt --window-size=1400,1000 --screenshot="$out/report.png" "$page" >/dev/null || status=$?
browse shotcase $vt --window-size=1400,1000 --screenshot="$out/report-case.png" "$page#focus=case-3" >/dev/null ||
  status=$?
((status == 0)) || { echo "FAIL: a Chromium run failed (exit $status; logs in $out)"; exit 1; }

"$python" "$here/report/check_dom.py" fixture "$out/run/results.json" "$out/run" \
  "$out/dom_all.html" "$out/dom_fail.html" "$out/dom_sorted.html" "$out/dom_search.html" "$out/dom_backend.html" \
  "$backend"
for shot in report.png report-case.png; do
  [[ $(head -c 8 "$out/$shot" | od -An -tx1 | tr -d ' \n') == 89504e470d0a1a0a ]] ||
    { echo "FAIL: no PNG screenshot $out/$shot"; exit 1; }
done

if [[ $mode == fixture ]]; then
  # Hostile inputs (issue 15 #3, #4): markup in the results, an outside case file, a scripted bench SVG.
  h=$out/hostile
  mkdir -p "$h/run" "$h/outside"
  echo "OUTSIDE-SECRET-4471" >"$h/outside/secret.case"
  "$python" - "$out/run/results.json" "$h/run/results.json" "$h/outside/secret.case" "$h/run/bench.json" <<'PY'
import json, sys
src, dst, secret, bench = sys.argv[1:5]
r = json.load(open(src))
c = r["cases"][0]
c["file"] = secret
c["title"] = "<script>document.body.dataset.pwned='title'</script>"
c["message"] = "<img src=x onerror=\"document.body.dataset.pwned='message'\">"
c["verdict"] = "FAIL"
json.dump(r, open(dst, "w"))
svg = ("<svg xmlns='http://www.w3.org/2000/svg' onload=\"top.document.body.dataset.pwned='svg'\">"
       "<script>top.document.body.dataset.pwned='svgscript'</script></svg>")
json.dump({"rows": [{"x": "<img src=x onerror=\"document.body.dataset.pwned='cell'\">"}], "svg": svg},
          open(bench, "w"))
PY
  # Exit 1: the hostile results hold FAILs (report exits 1 on failures); anything else is an error.
  rc=0
  "$ffconform" report "$h/run/results.json" --bench-json "$h/run/bench.json" --out "$h/run/report.html" \
    >"$h/report.log" 2>&1 || rc=$?
  ((rc <= 1)) || { cat "$h/report.log"; echo "FAIL: ffconform report on the hostile inputs (exit $rc)"; exit 1; }
  browse hostile $vt --dump-dom "file://$h/run/report.html#focus=case-0" >"$out/dom_hostile.html" ||
    { echo "FAIL: Chromium on the hostile report"; exit 1; }
  "$python" "$here/report/check_dom.py" hostile "$out/dom_hostile.html" OUTSIDE-SECRET-4471
fi
echo "PASS: report renders in Chromium; screenshots in $out"
