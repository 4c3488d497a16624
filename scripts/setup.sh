#!/usr/bin/env bash
# Installs the Debian packages hebbsim needs, only when some are missing.
set -euo pipefail
packages=(
  build-essential cmake ninja-build pkg-config git
  libsimbody-dev libeigen3-dev libopencv-dev libosmesa6-dev libyaml-cpp-dev
  libboost-dev libboost-filesystem-dev libgtest-dev libgmock-dev libbenchmark-dev
  libcli11-dev libspdlog-dev libfmt-dev nlohmann-json3-dev libplplot-dev plplot-driver-cairo
  ffmpeg graphviz libopenmpi-dev openmpi-bin
  libsdl2-dev libspnav-dev libhdf5-dev python3-h5py xvfb xdotool libxxhash-dev
  pybind11-dev python3-dev python3-numpy  # the Python module (import hebbsim)
  python3-torch libopenblas0-serial  # behaviour cloning (hebbsim.bc); OpenBLAS: torch's BLAS is 6x faster
  clang libclang-rt-14-dev  # the fuzzing harnesses (libFuzzer)
)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  exit 0
fi
echo "setup: installing ${missing[*]}"
SUDO=""
[ "$(id -u)" -eq 0 ] || SUDO="sudo"
$SUDO apt-get update -qq
DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
