#!/usr/bin/env bash
# Every case `ffconform explore` reduces reproduces its signature when judged again as `ffconform run`
# judges a case file (`explore --classify` runs each file through run_one, the golden included): a small
# deterministic search (seed and scene count fixed), then each DIR/found/<signature>.case must come
# back with the signature its name says. The search must find something, or the test proves nothing.
#
# usage: tests/explore_reproduce_test.sh FFCONFORM_BINARY [OUT_DIR] [SEED] [SCENES]   (from the repository root)
set -euo pipefail
bin=$(cd "$(dirname "$1")" && pwd)/$(basename "$1")
out=${2:-$(mktemp -d)}
seed=${3:-17}
scenes=${4:-150}
rm -rf "$out" && mkdir -p "$out"
rc=0
"$bin" explore --backend osmesa --scenes "$scenes" --seed "$seed" --out "$out/x" -j 2 --quiet \
  --reduce-runs 150 --reduce-seconds 40 >"$out/explore.log" 2>&1 || rc=$?
((rc == 0)) || { cat "$out/explore.log"; echo "FAIL: explore ended with $rc"; exit 1; }
shopt -s nullglob
found=("$out"/x/found/*.case)
((${#found[@]} > 0)) || { echo "FAIL: seed $seed, $scenes scenes found nothing to reduce"; exit 1; }
bad=0
for f in "${found[@]}"; do
  want=$(basename "$f" .case)
  got=$("$bin" explore --backend osmesa --classify "$f" --out "$out/classify" | awk '{print $3}')
  if [[ "$got" == "$want" ]]; then
    echo "ok   $want"
  else
    echo "FAIL $want: rerun gives $got"
    bad=1
  fi
done
exit $bad
