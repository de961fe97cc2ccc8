#!/usr/bin/env bash
# The tests: installs what is missing (Chromium too, for the report's browser test), builds with
# warnings as errors and runs ctest: the unit tests beside the code and one test per case file.
# Extra arguments go to ctest (e.g. -L unit, -R lighting).
set -euo pipefail
cd "$(dirname "$0")/.."
bash tools/bootstrap.sh --with-browser
preset=${FFCONFORM_PRESET:-ci}
cmake --preset "$preset" >/dev/null
cmake --build --preset "$preset"
ctest --preset "$preset" "$@"
