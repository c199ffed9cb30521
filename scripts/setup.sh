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
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "setup: all ${#packages[@]} packages already installed"
  exit 0
fi

SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
echo "setup: installing ${missing[*]}"
$SUDO apt-get update -qq
DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
