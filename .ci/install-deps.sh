#!/usr/bin/env bash
# Installs the Debian 12 packages clm needs to build, test and benchmark
# (clang and its runtimes for the sanitizer and libFuzzer build of the tests:
# libclang-rt-14-dev holds AddressSanitizer, UBSan and libFuzzer's runtime,
# which clang only recommends; llvm gives the llvm-symbolizer on PATH that
# the sanitizers' reports need for function names and lines).
# Idempotent: packages already present are skipped, so a second run is quick.
set -euo pipefail

packages=(
  build-essential cmake ccache
  libcgal-dev libgmp-dev libmpfr-dev libmpfi-dev
  libboost-dev libboost-program-options-dev
  nlohmann-json3-dev googletest libgtest-dev libbenchmark-dev
  librsvg2-bin libxml2-utils
  libgeographiclib-dev libpugixml-dev gdal-bin
  libtcmalloc-minimal4
  pybind11-dev python3-dev python3-pytest
  slurm-wlm munge
  clang libclang-rt-14-dev libfuzzer-14-dev llvm
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done

if [ "${#missing[@]}" -gt 0 ]; then
  if [ "$(id -u)" -ne 0 ]; then
    echo "install-deps: missing packages ${missing[*]}; run this script as root" >&2
    exit 1
  fi
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -q
  apt-get install -y -q --no-install-recommends "${missing[@]}"
fi
