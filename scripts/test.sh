#!/usr/bin/env bash
# Builds ScanShade and runs the whole test suite with CTest (tests that open a window run
# themselves under xvfb-run).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh
ctest --test-dir "${BUILD_DIR:-build}" --output-on-failure --parallel "${JOBS:-2}" "$@"
