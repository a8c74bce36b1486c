#!/usr/bin/env bash
# Quick start, command 2: builds and runs the whole test suite with ctest: the Boost.Test
# suites, the example programs, the command-line tool, and the documentation build (Doxygen,
# warnings are errors).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
bash "$root/scripts/install_dependencies.sh"
build="${FQM_BUILD_DIR:-$root/build-tests}"
jobs="$(nproc)"
cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release -DFQM_BUILD_TESTS=ON -DFQM_BUILD_EXAMPLES=ON \
      -DFQM_BUILD_TOOLS=ON -DFQM_BUILD_DOC=ON
cmake --build "$build" -j "$jobs"
cd "$build"
ctest --output-on-failure -j "$jobs"

# Reliability (issue 6), after the main run: the input-handling suites again under AddressSanitizer
# and UndefinedBehaviorSanitizer (FQM_SANITIZED_TESTS in test/Foliation_quad_meshing/CMakeLists.txt),
# in their own build directory (tests only: no examples, no command-line tool, no doc, no Python
# module: an instrumented extension cannot be loaded by an uninstrumented interpreter).
sanitize="${FQM_SANITIZE_BUILD_DIR:-$root/build-sanitize}"
# -O1 (not RelWithDebInfo's -O2): the instrumented CGAL translation units compile about twice as fast.
cmake -S "$root" -B "$sanitize" -DCMAKE_BUILD_TYPE=RelWithDebInfo "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O1 -g -DNDEBUG" \
      -DFQM_SANITIZE=ON -DFQM_BUILD_TESTS=ON -DFQM_BUILD_EXAMPLES=OFF -DFQM_BUILD_TOOLS=OFF -DFQM_BUILD_DOC=OFF \
      -DFQM_BUILD_BENCHMARKS=OFF -DFQM_BUILD_PYTHON=OFF
cmake --build "$sanitize" -j "$jobs"
(cd "$sanitize" && ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
   ctest -L fast --output-on-failure -j "$jobs")

# A short fuzz pass (clang-14 and libclang-rt-14-dev come from install_dependencies.sh), bounded by
# a run count. The fixed seed does not make it reproducible: two seed-1 passes on one machine added
# 671 and 616 corpus units, so fuzz.sh prints a finding's bytes. Exploratory: bash scripts/fuzz.sh SECONDS.
if command -v clang++-14 > /dev/null &&
   dpkg-query -W -f='${Status}' libclang-rt-14-dev 2>/dev/null | grep -q "install ok installed"; then
  FQM_FUZZ_BUILD_DIR="${FQM_FUZZ_BUILD_DIR:-$root/build-fuzz}" bash "$root/scripts/fuzz.sh" "${FQM_FUZZ_SECONDS:-300}" \
    -seed=1 -runs="${FQM_FUZZ_RUNS:-20000}"
fi
