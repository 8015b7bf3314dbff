#!/usr/bin/env bash
# The whole test suite: build, then every test through ctest. The corpus tests read ../shared/corpus
# when it exists (IWAVELET_CORPUS_DIR overrides) and are skipped otherwise.
set -euo pipefail
cd "$(dirname "$0")/.."
tools/build.sh
cd build
ctest --output-on-failure -j "$(nproc)"
