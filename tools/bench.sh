#!/usr/bin/env bash
# Builds and runs the Google Benchmark micro-benchmarks of the hot paths (not part of the test suite).
set -euo pipefail
cd "$(dirname "$0")/.."
tools/build.sh
# Transparent huge pages for the heap, as the command-line tools ask for them (tools/tool_common.h,
# TuneMemory): without them fresh memory's page faults dominate the benchmarks of large levels (a
# partition of 330k faces: 49 ms with 4 KiB pages, 13 ms with huge pages). GLIBC_TUNABLES set by the
# caller wins.
export GLIBC_TUNABLES="${GLIBC_TUNABLES:-glibc.malloc.hugetlb=1}"
build/iwavelet_bench "$@"
