#!/usr/bin/env bash
# Fuzzes the core renderer and vtkBoundaryAwareNormals with libFuzzer (Testing/Fuzz/FuzzRender).
# Needs clang and its runtime: Debian packages clang and libclang-rt-14-dev (installed here when
# missing). Builds only FuzzRender and what it links, with clang, -fsanitize=fuzzer,address,
# undefined, in ${FUZZ_BUILD_DIR:-build-fuzz}. The committed seeds (Testing/Fuzz/corpus) stay
# small: new inputs go to $FUZZ_BUILD_DIR/corpus, crashes to $FUZZ_BUILD_DIR/artifacts/.
#
#   bash scripts/fuzz.sh --ci          # CI: at least 100000 executions, fails on any crash
#   bash scripts/fuzz.sh               # a longer local run: one hour on both cores
#   bash scripts/fuzz.sh -max_total_time=600 -jobs=2   # any libFuzzer options
#   build-fuzz/Testing/Fuzz/FuzzRender build-fuzz/artifacts/crash-...   # replay one crash
set -euo pipefail
cd "$(dirname "$0")/.."
build_dir=${FUZZ_BUILD_DIR:-build-fuzz}
missing=()
for package in clang libclang-rt-14-dev; do
  dpkg-query -W -f='${Status}' "$package" 2>/dev/null | grep -q "install ok installed" ||
    missing+=("$package")
done
if [ ${#missing[@]} -gt 0 ]; then
  sudo=""
  [ "$(id -u)" -eq 0 ] || sudo=sudo
  $sudo apt-get update -q
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -q --no-install-recommends "${missing[@]}"
fi
flags="-fsanitize=address,undefined,fuzzer-no-link -fno-sanitize-recover=undefined"
flags="$flags -fno-omit-frame-pointer -g"
if [ ! -f "$build_dir/build.ninja" ]; then
  CC=clang CXX=clang++ cmake -S . -B "$build_dir" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    -DSCANSHADE_LIBFUZZER=ON -DCMAKE_C_FLAGS="$flags" -DCMAKE_CXX_FLAGS="$flags" \
    -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=address,undefined" \
    -DCMAKE_SHARED_LINKER_FLAGS="-fsanitize=address,undefined"
fi
cmake --build "$build_dir" --parallel "${JOBS:-2}" --target FuzzRender
fuzzer="$build_dir/Testing/Fuzz/FuzzRender"
mkdir -p "$build_dir/corpus" "$build_dir/artifacts"
export ASAN_OPTIONS="abort_on_error=1:detect_leaks=0${ASAN_OPTIONS:+:$ASAN_OPTIONS}"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
common=(-max_len=4096 -timeout=20 -rss_limit_mb=4096 "-artifact_prefix=$build_dir/artifacts/"
  -print_final_stats=1)
if [ "${1:-}" = "--ci" ]; then
  shift
  runs=${FUZZ_RUNS:-100000}
  log="$build_dir/fuzz-ci.log"
  # -seed fixed: a CI run is reproducible; libFuzzer exits non-zero on a crash or an oracle abort.
  "$fuzzer" "${common[@]}" -seed=1 -runs="$runs" "$@" "$build_dir/corpus" Testing/Fuzz/corpus \
    2>&1 | tee "$log" | grep -E "^#[0-9]+ +(INITED|DONE)|Done [0-9]+ runs|ERROR|stat::" || true
  status=${PIPESTATUS[0]}
  if [ "$status" -ne 0 ]; then
    echo "fuzz: FuzzRender failed (status $status); see $log and $build_dir/artifacts/" >&2
    exit 1
  fi
  executed=$(sed -n 's/^stat::number_of_executed_units: *\([0-9]*\).*/\1/p' "$log" | tail -1)
  if [ -z "$executed" ] || [ "$executed" -lt "$runs" ]; then
    echo "fuzz: only ${executed:-0} executions, expected $runs" >&2
    exit 1
  fi
  echo "fuzz: $executed executions, no crash"
else
  "$fuzzer" "${common[@]}" -max_total_time=3600 -jobs=2 -workers=2 "$@" \
    "$build_dir/corpus" Testing/Fuzz/corpus
fi
