#!/usr/bin/env bash
# Installs what ScanShade needs to build and test on Debian 12: ParaView 5.11's SDK with its
# bundled VTK, OpenMesh, GLM, libpng, CMake and Ninja, and Xvfb with Mesa for the tests that open a
# window. Never libvtk9-dev: it pulls python3-vtk9, which removes python3-paraview.
# With arguments, installs those packages instead (scripts/plain-vtk.sh's).
set -euo pipefail
packages=(
  cmake ninja-build g++
  paraview-dev python3-paraview libopenmpi-dev openmpi-bin libglew-dev libgl1-mesa-dev
  python3-numpy python3-pil
  libopenmesh-dev libglm-dev libpng-dev
  xvfb xauth libgl1-mesa-dri
  clang libclang-rt-14-dev gnuplot-nox
)
[ $# -eq 0 ] || packages=("$@")
missing=()
for package in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$package" 2>/dev/null | grep -q "install ok installed" ||
    missing+=("$package")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "install-dependencies: all ${#packages[@]} packages are installed"
  exit 0
fi
sudo=""
[ "$(id -u)" -eq 0 ] || sudo=sudo
echo "install-dependencies: installing ${missing[*]}"
$sudo apt-get update -q
DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -q --no-install-recommends "${missing[@]}"
