#!/usr/bin/env bash
# Quick start, command 2: builds and runs the whole test suite with ctest: the Boost.Test
# suites, the example programs, and the documentation build (Doxygen, warnings are errors).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
bash "$root/scripts/install_dependencies.sh"
build="${FQM_BUILD_DIR:-$root/build-tests}"
jobs="$(nproc)"
cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release -DFQM_BUILD_TESTS=ON -DFQM_BUILD_EXAMPLES=ON \
      -DFQM_BUILD_DOC=ON
cmake --build "$build" -j "$jobs"
cd "$build"
ctest --output-on-failure -j "$jobs"
