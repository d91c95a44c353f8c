#!/usr/bin/env bash
# A fresh Debian 12 machine to a first result: installs the dependencies, builds, and runs the
# main job on the built-in scene -- the lecture's comparison of flat, Gouraud and Phong shading
# on a coarse and a fine sphere, written as PNGs under demo/.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-dependencies.sh
bash scripts/build.sh
"${BUILD_DIR:-build}/Apps/scanshade" demo --output-dir demo
