#!/usr/bin/env bash
# Installs every Debian package ffconform needs. Idempotent; quick when all is present.
# Usage: tools/bootstrap.sh [--with-browser]   (--with-browser adds Chromium for the report test)
set -euo pipefail
pkgs=(build-essential cmake ninja-build pkg-config git
      libglm-dev libgtest-dev libgmock-dev libbenchmark-dev
      libmpfr-dev libgmp-dev libboost-dev nlohmann-json3-dev libcli11-dev libsleef-dev
      libosmesa6-dev libegl-dev libegl-mesa0 libgl1-mesa-dri libgl-dev
      libopenimageio-dev openimageio-tools
      clang libclang-rt-14-dev
      python3)  # the layer check, the doc-example check
[[ " $* " == *" --with-browser "* ]] && pkgs+=(chromium)
missing=()
for p in "${pkgs[@]}"; do
  dpkg-query -W -f='${Status}\n' "$p" 2>/dev/null | grep -q '^install ok installed' || missing+=("$p")
done
if ((${#missing[@]})); then
  echo "bootstrap: installing ${missing[*]}" >&2
  SUDO=; [[ $(id -u) -ne 0 ]] && SUDO=sudo
  export DEBIAN_FRONTEND=noninteractive
  $SUDO apt-get update -qq
  $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
fi
