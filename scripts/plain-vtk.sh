#!/usr/bin/env bash
# Builds ScanShade against a plain VTK (Debian 12's VTK 9.1) with the plugin off, in
# ${PLAIN_VTK_BUILD_DIR:-build-vtk91}, and runs the whole suite there: the module must build and
# pass against VTK >= 9.1 as well as against ParaView's VTK 9.2.
#   bash scripts/plain-vtk.sh            # set up once, configure once, build, test
#   bash scripts/plain-vtk.sh -R Image   # extra arguments go to ctest
# libvtk9-dev cannot be installed beside ParaView: it pulls python3-vtk9, which removes
# python3-paraview. So only VTK 9.1's libraries (libvtk9.1, which conflicts with nothing) are
# installed; its headers and CMake files (libvtk9-dev), the Python module files its CMake
# targets name (python3-vtk9) and vtkWrapHierarchy (vtk9) are unpacked into a prefix of their
# own, which links to the installed libraries and hierarchy files.
set -euo pipefail
cd "$(dirname "$0")/.."
build_dir=${PLAIN_VTK_BUILD_DIR:-build-vtk91}
prefix="$PWD/$build_dir/vtk-9.1-prefix"
multiarch=$(gcc -print-multiarch)
# VTK 9.1's CMake files look for these third-party libraries' headers.
bash scripts/install-dependencies.sh libvtk9.1 \
  libjsoncpp-dev libdouble-conversion-dev liblz4-dev libtiff-dev libtbb-dev
version=$(dpkg-query -W -f='${Version}' libvtk9.1)
vtk_dir="$prefix/usr/lib/$multiarch/cmake/vtk-9.1"
if [ ! -f "$vtk_dir/vtk-config.cmake" ]; then
  mkdir -p "$prefix/debs"
  # The same version as the installed libraries. apt-get runs the download as _apt where it
  # can, and as root (with a warning) where the directory is not _apt's.
  (cd "$prefix/debs" &&
    apt-get download -q "libvtk9-dev=$version" "python3-vtk9=$version" "vtk9=$version" 2>&1 |
    grep -v "^W: Download is performed unsandboxed" || true)
  for deb in "$prefix"/debs/*.deb; do
    dpkg-deb -x "$deb" "$prefix"
  done
  libs="$prefix/usr/lib/$multiarch"
  for library in /usr/lib/"$multiarch"/libvtk*-9.1.so.*; do
    [ -e "$libs/$(basename "$library")" ] || ln -s "$library" "$libs/$(basename "$library")"
  done
  ln -sfn "/usr/lib/$multiarch/vtk" "$libs/vtk" # the modules' hierarchy files
  [ -f "$vtk_dir/vtk-config.cmake" ] || { echo "plain-vtk: no VTK 9.1 in $prefix" >&2; exit 1; }
fi
if [ ! -f "$build_dir/build.ninja" ]; then
  cmake -S . -B "$build_dir" -G Ninja -DCMAKE_BUILD_TYPE=Release \
    -DCMAKE_DISABLE_FIND_PACKAGE_ParaView=ON -DVTK_DIR="$vtk_dir"
fi
cmake --build "$build_dir" --parallel "${JOBS:-2}"
ctest --test-dir "$build_dir" --output-on-failure --parallel "${JOBS:-2}" "$@"
