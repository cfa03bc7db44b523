#!/usr/bin/env bash
# Runs, in the build of scripts/build-sanitized.sh, the tests that need neither the
# Python module nor an install: the C++ suites, the CLI end to end, the real-world
# files, and every fuzz target for MESHQA_FUZZ_SECONDS (20 s unless configured).
set -eu
cd "$(dirname "$0")/.."
ctest --test-dir build-sanitized --output-on-failure -j "$(nproc)" -E '^(python_|cluster_|sdk_|bench_)'
