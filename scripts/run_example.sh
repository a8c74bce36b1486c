#!/usr/bin/env bash
# Quick start, command 1: builds the command-line tool foliation_quad_mesher
# (tools/Foliation_quad_meshing/foliation_quad_mesher.cpp) and runs it on the bundled default mesh
# (examples/Foliation_quad_meshing/data/plate_with_hole.off). Extra arguments go to the tool.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
bash "$root/scripts/install_dependencies.sh"
build="${FQM_BUILD_DIR:-$root/build}"
cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release -DFQM_BUILD_TESTS=OFF -DFQM_BUILD_DOC=OFF > /dev/null
cmake --build "$build" --target foliation_quad_mesher -j "$(nproc)"
"$build/tools/Foliation_quad_meshing/foliation_quad_mesher" "$@"
