#!/bin/bash
# g++ vs clang++: are ScanShade's images of the baseline scenes bit-identical?
#
#   bash Testing/CrossCompiler/compare-compilers.sh [GXX_BUILD] [CLANG_BUILD]
#
# Configures and builds the `scanshade` command line with clang++ (same flags as the project
# sets: -O3 -ffp-contract=off -fno-fast-math, Release), reuses (or builds) a g++ build, renders
# every scene of Testing/Cxx/ImageTests.cmake with both to .vti (float Intensity, Depth, Mask)
# and compares them with `scanshade compare --exact` (every array, bit for bit), and the PNGs
# with the committed baselines. Exit status 0 when every scene is bit-identical.
set -u
here=$(cd "$(dirname "$0")" && pwd)
src=$(cd "$here/../.." && pwd)
gxx=${1:-$src/../build-gxx-compare}
clang=${2:-$src/../build-clang-compare}
out=${OUT:-$clang/compare}
jobs=${JOBS:-2}

configure_build() { # dir cc cxx
  if [ ! -x "$1/Apps/scanshade" ]; then
    CC=$2 CXX=$3 cmake -S "$src" -B "$1" -G Ninja -DCMAKE_BUILD_TYPE=Release -DBUILD_TESTING=OFF \
      -DSCANSHADE_BUILD_PLUGIN=OFF -DSCANSHADE_WRAP_PYTHON=OFF > "$1.configure.log" 2>&1 ||
      { echo "configure with $3 failed: see $1.configure.log"; exit 2; }
    ninja -C "$1" -j "$jobs" scanshade > "$1.build.log" 2>&1 ||
      { echo "build with $3 failed: see $1.build.log"; exit 2; }
  fi
}
configure_build "$gxx" gcc g++
configure_build "$clang" clang clang++
echo "g++:     $(grep -m1 CMAKE_CXX_COMPILER: "$gxx/CMakeCache.txt" | cut -d= -f2) ($(g++ -dumpfullversion))"
echo "clang++: $(grep -m1 CMAKE_CXX_COMPILER: "$clang/CMakeCache.txt" | cut -d= -f2) ($(clang++ -dumpversion))"

# The scenes of Testing/Cxx/ImageTests.cmake (keep in step with it).
view="--size 256x256 --camera-position 1.2,-2.2,1.0 --focal-point 0,0,0 --view-up 0,0,1"
key="--light -1.5,-2,3"
scenes=()
for mode in flat gouraud phong; do
  scenes+=("SphereSmooth-$mode|--source sphere --resolution 64 --mode $mode $view $key")
  scenes+=("SphereLowPoly-$mode|--source sphere --resolution 10 --mode $mode $view $key")
done
scenes+=("SphereTwoLights-phong|--source sphere --resolution 64 --mode phong $view $key --light 2.5,-0.5,-1,0.6")
scenes+=("SphereTwoLights-gouraud|--source sphere --resolution 16 --mode gouraud $view $key --light 2.5,-0.5,-1,0.6")
scenes+=("AttenuationLecture|--source sphere --resolution 64 --mode phong $view --light 0.3,-0.9,0.7,1.5 --attenuation lecture --attenuation-k 0.5")
scenes+=("AttenuationInverseSquare|--source sphere --resolution 64 --mode phong $view --light 0.3,-0.9,0.7,1.5 --attenuation inverse-square")
scenes+=("SphereLowPoly-phong-screen|--source sphere --resolution 10 --mode phong --interpolation screen $view $key")
scenes+=("Torus-phong|--source torus --resolution 48 --mode phong --size 320x240 --camera-position 0,-3.5,3 --view-up 0,0,1 --light -2,-2,4")
scenes+=("Cube-flat|--source cube --mode flat --size 200x200 --camera-position 2,1.5,2.5 --light 3,4,5")
scenes+=("CubeAveragedNormals-gouraud|--source cube --mode gouraud --normals averaged --size 200x200 --camera-position 2,1.5,2.5 --light 3,4,5")

mkdir -p "$out"
differ=0
for scene in "${scenes[@]}"; do
  name=${scene%%|*}; args=${scene#*|}
  for t in 1 2; do
    # shellcheck disable=SC2086
    "$gxx/Apps/scanshade" render $args --threads $t -o "$out/$name-gxx-t$t.vti" || exit 2
    # shellcheck disable=SC2086
    "$clang/Apps/scanshade" render $args --threads $t -o "$out/$name-clang-t$t.vti" || exit 2
  done
  # shellcheck disable=SC2086
  "$clang/Apps/scanshade" render $args -o "$out/$name-clang.png" || exit 2
  a=$("$gxx/Apps/scanshade" compare --exact "$out/$name-clang-t1.vti" "$out/$name-gxx-t1.vti")
  ra=$?
  b=$("$gxx/Apps/scanshade" compare --exact "$out/$name-clang-t2.vti" "$out/$name-gxx-t1.vti")
  rb=$?
  c=$("$gxx/Apps/scanshade" compare "$out/$name-clang.png" "$src/Data/Baseline/$name.png" --no-shift)
  rc=$?
  printf '%-30s clang vs g++ (1 thread): %s | clang 2 threads vs g++ 1: %s | clang PNG vs baseline: %s\n' \
    "$name" "$([ $ra = 0 ] && echo identical || echo DIFFERENT)" \
    "$([ $rb = 0 ] && echo identical || echo DIFFERENT)" "$([ $rc = 0 ] && echo pass || echo FAIL)"
  [ $ra = 0 ] && [ $rb = 0 ] || { differ=1; echo "    $a"; echo "    $b"; }
  [ $rc = 0 ] || { differ=1; echo "    $c"; }
done
[ $differ = 0 ] && echo "all ${#scenes[@]} baseline scenes bit-identical between g++ and clang++" 
exit $differ
