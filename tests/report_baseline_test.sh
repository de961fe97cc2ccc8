#!/usr/bin/env bash
# `ffconform report --baseline` on two real runs that differ by one planted regression: the second
# run uses a copy of golden/ without osmesa-llvmpipe's deviation rule spot-edge-strict, so
# extreme/spot_cutoff0_aligned goes from KNOWN-DEVIATION to FAIL and nothing else changes. The
# comparison must name exactly that one regression and exit 1; the other way round it is one fix
# and exit 0. Then both runs' junit.xml is read as GitLab reads it (tests/report/gitlab_junit.py).
#
# usage: tests/report_baseline_test.sh FFCONFORM_BINARY [OUT_DIR]     (run from the repository root)
set -euo pipefail
bin=$(cd "$(dirname "$1")" && pwd)/$(basename "$1")
out=${2:-$(mktemp -d)}
rm -rf "$out" && mkdir -p "$out"
cases=(cases/seed cases/extreme/spot_cutoff0_aligned.case)
victim='extreme/spot_cutoff0_aligned'
rule='spot-edge-strict'

run() {  # run NAME [ARGS...]: exit 1 (some failure) is expected of the planted run
  local name=$1 rc=0
  shift
  "$bin" run "${cases[@]}" --backend osmesa -j 2 --quiet --no-report --out "$out/$name" "$@" >"$out/$name.log" 2>&1 ||
    rc=$?
  ((rc <= 1)) || { cat "$out/$name.log"; echo "FAIL: ffconform run ($name) ended with $rc"; exit 1; }
}

run old
mkdir -p "$out/root"
cp -r golden "$out/root/golden"
grep -v "^$rule |" golden/deviations/osmesa-llvmpipe.txt >"$out/root/golden/deviations/osmesa-llvmpipe.txt"
run new --root "$out/root"

rc=0
"$bin" report --baseline "$out/old/results.json" "$out/new/results.json" --out "$out/new/report.html" \
  >"$out/compare.txt" 2>"$out/compare.err" || rc=$?
cat "$out/compare.txt"
((rc == 1)) || { cat "$out/compare.err"; echo "FAIL: exit status $rc with a regression, want 1"; exit 1; }
want="regression: $victim [osmesa-llvmpipe] KNOWN-DEVIATION -> FAIL"
[[ $(grep -c '^regression: ' "$out/compare.txt") == 1 ]] || { echo "FAIL: not exactly one regression"; exit 1; }
grep -qxF "$want" "$out/compare.txt" || { echo "FAIL: the regression is not '$want'"; exit 1; }
grep -q '^1 regression(s), 0 fix(es), 0 changed, 0 margin(s) moved, 0 new, 0 removed, ' "$out/compare.txt" ||
  { echo "FAIL: other changes reported"; exit 1; }
grep -q '<tr class="change c-regression"><td>regression</td>' "$out/new/report.html" ||
  { echo "FAIL: the page has no regression row"; exit 1; }

rc=0
"$bin" report --baseline "$out/new/results.json" "$out/old/results.json" --out "$out/old/report.html" \
  >"$out/reverse.txt" 2>&1 || rc=$?
((rc == 0)) || { cat "$out/reverse.txt"; echo "FAIL: exit status $rc for a fix, want 0"; exit 1; }
grep -q '^0 regression(s), 1 fix(es), 0 changed' "$out/reverse.txt" || { cat "$out/reverse.txt"; echo "FAIL: reverse"; exit 1; }
# The same two runs' junit.xml as GitLab reads it: the FAIL's first attachment is its difference
# image (a file relative to the JUnit folder, no ':'); the KNOWN-DEVIATION is skipped with its reason.
reason=$(grep "^$rule |" golden/deviations/osmesa-llvmpipe.txt | cut -d'|' -f4- | sed 's/^ *//; s/ *$//')
python3 "$(dirname "$0")/report/gitlab_junit.py" "$out/new/junit.xml" --failed spot_cutoff0_aligned osmesa-llvmpipe
python3 "$(dirname "$0")/report/gitlab_junit.py" "$out/old/junit.xml" \
  --skipped spot_cutoff0_aligned osmesa-llvmpipe "$reason"
echo "PASS: one planted regression found, exit 1; reversed, one fix, exit 0; JUnit read as GitLab does"
