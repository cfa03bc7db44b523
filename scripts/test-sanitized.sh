#!/usr/bin/env bash
# Runs the tests of the build of scripts/build-sanitized.sh: those that need neither
# the Python module nor an install (the C++ suites, the CLI end to end, the
# real-world files) and every fuzz target for MESHQA_FUZZ_SECONDS. With --checks,
# the host's suites and the fuzz targets only (what CI runs; see --checks there).
set -eu
cd "$(dirname "$0")/.."
# No leak check: LeakSanitizer's tracer itself now and then crashes at exit
# ("Tracer caught signal 11") while TBB's worker threads wind down, which fails a
# test that passed. Memory errors and undefined behaviour are still fatal.
export ASAN_OPTIONS="${ASAN_OPTIONS:-detect_leaks=0}"
if [ "${1:-}" = "--checks" ]; then
  ctest --test-dir build-sanitized --output-on-failure -j "$(nproc)" -L 'host|fuzz'
else
  ctest --test-dir build-sanitized --output-on-failure -j "$(nproc)" -E '^(python_|cluster_|sdk_|bench_)'
fi
