#!/usr/bin/env bash
# The README's second command: set up, build, and run the whole test suite
# through ctest. Its exit status is the suite's.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
cd build
ctest --output-on-failure -j "$(nproc)" --timeout 900
