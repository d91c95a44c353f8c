#!/usr/bin/env bash
# Runs BenchRender with 1 and 2 threads under a virtual X server (llvmpipe needs a display).
# Usage: Testing/Benchmarks/run-render-benchmark.sh [BUILD_DIR] [extra BenchRender options]
set -euo pipefail
build=${1:-build}
shift || true
for threads in 1 2; do
  xvfb-run -a -s "-screen 0 1920x1080x24 -noreset" "$build/Testing/Benchmarks/BenchRender" --threads "$threads" "$@"
done
