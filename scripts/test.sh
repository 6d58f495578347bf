#!/usr/bin/env bash
# Sets everything up on a fresh Debian 12 machine, builds with warnings as errors, and runs the
# whole test suite. Usage: bash scripts/test.sh [PRESET]   (PRESET: ci (default) or asan)
set -euo pipefail
cd "$(dirname "$0")/.."
preset=${1:-ci}
bash scripts/setup.sh
cmake --preset "$preset"
cmake --build --preset "$preset" -j "$(nproc)"
ctest --preset "$preset" -j "$(nproc)"
