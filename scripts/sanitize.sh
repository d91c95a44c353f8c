#!/usr/bin/env bash
# Builds ScanShade a second time with AddressSanitizer and UndefinedBehaviorSanitizer (gcc) in
# ${SANITIZE_BUILD_DIR:-build-asan} and runs the unit, extreme and fuzz-seed suites there
# (ctest labels unit, extreme, fuzz). The heavy extreme cases run at reduced sizes
# (SCANSHADE_EXTREME_REDUCED=1); every assertion stays. Any sanitizer report fails the test.
#   bash scripts/sanitize.sh            # configure once, build, test
#   bash scripts/sanitize.sh -R Extreme # extra arguments go to ctest
set -euo pipefail
cd "$(dirname "$0")/.."
build_dir=${SANITIZE_BUILD_DIR:-build-asan}
flags="-fsanitize=address,undefined,float-cast-overflow -fno-sanitize-recover=undefined"
flags="$flags -fno-omit-frame-pointer -g"
if [ ! -f "$build_dir/build.ninja" ]; then
  # The plugin and the Python wrapping are not in the suites run here: leave them out.
  cmake -S . -B "$build_dir" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    -DSCANSHADE_BUILD_PLUGIN=OFF -DSCANSHADE_WRAP_PYTHON=OFF \
    -DCMAKE_C_FLAGS="$flags" -DCMAKE_CXX_FLAGS="$flags" \
    -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=address,undefined" \
    -DCMAKE_SHARED_LINKER_FLAGS="-fsanitize=address,undefined" \
    -DCMAKE_MODULE_LINKER_FLAGS="-fsanitize=address,undefined"
fi
cmake --build "$build_dir" --parallel "${JOBS:-2}"
# VTK and ParaView are not instrumented; their few allocations kept until exit are not leaks of
# ours (Testing/Extreme/lsan.supp). UBSan stops at the first report.
export ASAN_OPTIONS="abort_on_error=1:detect_leaks=1:strict_string_checks=1:detect_stack_use_after_return=1:check_initialization_order=1${ASAN_OPTIONS:+:$ASAN_OPTIONS}"
export LSAN_OPTIONS="suppressions=$PWD/Testing/Extreme/lsan.supp:print_suppressions=0"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
export SCANSHADE_EXTREME_REDUCED=1
ctest --test-dir "$build_dir" --output-on-failure --parallel "${JOBS:-2}" -L 'unit|extreme|fuzz' "$@"
