#!/usr/bin/env bash
# Installs, from Debian's archive, whatever tailsim needs that this machine lacks.
# Idempotent: when everything is there it asks dpkg only and returns in well under a second.
set -euo pipefail

packages=(
  cmake ninja-build g++ pkg-config git
  libeigen3-dev libceres-dev libsuitesparse-dev libhdf5-dev hdf5-tools
  catch2 nlohmann-json3-dev libcli11-dev libfmt-dev libtomlplusplus-dev libmatio-dev
  libtbb-dev libbenchmark-dev libssl-dev libxml2-dev gnuplot-nox zlib1g-dev
  clang libclang-rt-14-dev
  chromium
  libopenmpi-dev openmpi-bin
)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done
[ ${#missing[@]} -eq 0 ] && exit 0

echo "install-deps: installing ${missing[*]}" >&2
sudo=""
[ "$(id -u)" -ne 0 ] && sudo="sudo"
$sudo apt-get update -qq
DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
