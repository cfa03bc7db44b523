#!/usr/bin/env bash
# Configures and builds the core, the plugins, the CLI, their tests and the fuzz
# targets into ./build-sanitized with clang, AddressSanitizer, UndefinedBehavior-
# Sanitizer and libFuzzer, at -O1 with assertions on (no viewer, no Python module:
# see docs/input.md). With --checks, only what the tests labelled host and fuzz
# need (what CI runs). Other arguments go to CMake (-DMESHQA_FUZZ_SECONDS=60).
set -eu
cd "$(dirname "$0")/.."
target=all
if [ "${1:-}" = "--checks" ]; then
  target=meshqa_host_checks
  shift
fi
# RelWithDebInfo with its flags replaced: Debug would also switch on TBB's own
# debug checks, which make the parallel loops several times slower.
CXX=clang++-14 cmake -S . -B build-sanitized -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -gline-tables-only" -DCGAL_DO_NOT_WARN_ABOUT_CMAKE_BUILD_TYPE=TRUE \
  -DMESHQA_SANITIZE=ON -DMESHQA_FUZZ=ON -DMESHQA_BUILD_VIEWER=OFF -DMESHQA_BUILD_PYTHON=OFF "$@"
cmake --build build-sanitized -j "$(nproc)" --target "$target"
