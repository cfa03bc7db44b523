#!/usr/bin/env bash
# Installs what meshqa needs to build and test on Debian 12 (run as root, or it
# uses sudo).
set -eu
packages=(
  g++ cmake ninja-build
  libcgal-dev libeigen3-dev libtbb-dev
  qt6-base-dev libqt6opengl6-dev   # libqt6opengl6-dev is only a Recommends of qt6-base-dev
  nlohmann-json3-dev nettle-dev pkg-config   # nettle: SHA-256 for the caches
  libgtest-dev libgmock-dev
  xvfb xauth libgl1-mesa-dri
  time                                         # peak memory in scripts/bench-huge.py
  python3 python3-dev pybind11-dev            # the Python module
  python3-numpy python3-pandas python3-scipy python3-matplotlib python3-pytest
  python3-distributed slurm-wlm munge          # sweeps on Dask and Slurm (and their tests)
  clang-format-14 clang-tidy-14 doxygen   # the format check, the linter, the API reference
  clang-14 libclang-rt-14-dev             # the sanitized build and the fuzz targets
)
sudo=""
[ "$(id -u)" -eq 0 ] || sudo="sudo"
export DEBIAN_FRONTEND=noninteractive
$sudo apt-get update -q
$sudo apt-get install -y -q --no-install-recommends "${packages[@]}"
