#!/usr/bin/env bash
# Builds and runs the Google Benchmark micro-benchmarks of the hot paths (not part of the test suite).
set -euo pipefail
cd "$(dirname "$0")/.."
tools/build.sh
build/iwavelet_bench "$@"
