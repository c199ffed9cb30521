#!/usr/bin/env bash
# Installs everything dcquad needs to build and test, from Debian 12 packages only.
# Idempotent: packages already present are skipped by apt-get. Run as root (or via sudo).
set -euo pipefail

packages=(
  g++ make cmake ninja-build pkg-config ccache
  libopenmesh-dev libeigen3-dev libtbb-dev
  libgrpc++-dev protobuf-compiler-grpc libprotobuf-dev protobuf-compiler
  libgtest-dev libgmock-dev libbenchmark-dev
  libcgal-dev liblemon-dev libcli11-dev libspdlog-dev nlohmann-json3-dev
  openssl libssl-dev
  coinor-libcbc-dev coinor-libbonmin-dev
  libmetis-dev                          # segmentation/balance.cpp (METIS_PartGraphKway)
  zlib1g-dev python3 chromium
  clang-14 libclang-rt-14-dev llvm-14   # fuzz/ (libFuzzer, scripts/fuzz.sh)
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "setup: all ${#packages[@]} packages already installed"
else
  SUDO=""
  if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
  echo "setup: installing ${missing[*]}"
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

# The HTML report's viewer (viewer/): npm ci + esbuild rebuild viewer/dist/viewer.bundle.js, which
# CMake embeds. Without npm or the network the committed bundle is used as is.
viewer="$(cd "$(dirname "$0")/.." && pwd)/viewer"
if command -v npm >/dev/null 2>&1 && [ -f "$viewer/package-lock.json" ]; then
  if (cd "$viewer" && timeout 300 npm ci --no-audit --no-fund --loglevel=error && npm run --silent build); then
    echo "setup: viewer bundle rebuilt"
  else
    echo "setup: npm ci failed (offline?); using the committed viewer/dist/viewer.bundle.js"
  fi
else
  echo "setup: npm not found; using the committed viewer/dist/viewer.bundle.js"
fi
