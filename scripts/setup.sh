#!/usr/bin/env bash
# Installs everything arclmi needs on a fresh Debian 12 machine. Run as root (or with sudo).
# Idempotent: packages already present are skipped by apt-get.
set -euo pipefail

packages=(
  build-essential cmake
  libeigen3-dev libsdp-dev liblapack-dev libblas-dev
  libyaml-cpp-dev libcli11-dev nlohmann-json3-dev libboost-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  libmatio-dev gnuplot-nox
  clang libclang-rt-14-dev   # scripts/fuzz.sh: clang++ with libFuzzer, ASan and UBSan
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done

if [ ${#missing[@]} -gt 0 ]; then
  SUDO=""
  [ "$(id -u)" -ne 0 ] && SUDO="sudo"
  echo "setup: installing ${missing[*]}"
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

# report.html inlines Plotly from the npm packages locked in package.json / package-lock.json; the
# build embeds their partial bundles node_modules/plotly.js-{gl3d,cartesian}-dist-min/*.min.js.
# Node.js and npm come from Debian unless some node and npm are already on PATH; npm ci runs only
# when node_modules is not in sync.
if ! command -v node >/dev/null 2>&1 || ! command -v npm >/dev/null 2>&1; then
  SUDO=""
  [ "$(id -u)" -ne 0 ] && SUDO="sudo"
  echo "setup: installing nodejs npm"
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends nodejs npm
fi
repo="$(cd "$(dirname "$0")/.." && pwd)"
if [ ! -f "$repo/node_modules/plotly.js-gl3d-dist-min/plotly-gl3d.min.js" ] ||
   [ ! -f "$repo/node_modules/plotly.js-cartesian-dist-min/plotly-cartesian.min.js" ] ||
   ! (cd "$repo" && npm ls --all >/dev/null 2>&1); then
  echo "setup: installing the npm packages (node_modules/)"
  if [ -f "$repo/package-lock.json" ]; then
    (cd "$repo" && npm ci --no-audit --no-fund --loglevel=error)
  else
    (cd "$repo" && npm install --no-audit --no-fund --loglevel=error)
  fi
fi
