#!/usr/bin/env bash
# Configures and builds the core, the plugins, the CLI, their tests and the fuzz
# targets into ./build-sanitized with clang, AddressSanitizer, UndefinedBehavior-
# Sanitizer and libFuzzer (no viewer, no Python module: see docs/input.md). Extra
# arguments go to CMake (-DMESHQA_FUZZ_SECONDS=3600 for long fuzz runs).
set -eu
cd "$(dirname "$0")/.."
CXX=clang++-14 cmake -S . -B build-sanitized -G Ninja -DCMAKE_BUILD_TYPE=Debug -DCGAL_DO_NOT_WARN_ABOUT_CMAKE_BUILD_TYPE=TRUE \
  -DCMAKE_CXX_FLAGS_DEBUG="-O1 -gline-tables-only" \
  -DMESHQA_SANITIZE=ON -DMESHQA_FUZZ=ON -DMESHQA_BUILD_VIEWER=OFF -DMESHQA_BUILD_PYTHON=OFF "$@"
cmake --build build-sanitized -j "$(nproc)"
