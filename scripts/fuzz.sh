#!/usr/bin/env bash
# Builds the libFuzzer harness test/Foliation_quad_meshing/fuzz/fuzz_mesh_io.cpp with clang++-14
# (-fsanitize=fuzzer,address,undefined) and runs a bounded fuzz pass over the committed seed
# corpus and regressions: arbitrary bytes read as OFF/OBJ by CGAL, then every pipeline stage.
#
#   bash scripts/fuzz.sh [SECONDS] [extra libFuzzer flags...]     (default 180 s)
#
# Environment: FQM_FUZZ_BUILD_DIR (default build-fuzz/), FQM_FUZZ_JOBS (parallel fuzzing
# processes, default 1). The working corpus grows in $FQM_FUZZ_BUILD_DIR/corpus; findings are
# written to $FQM_FUZZ_BUILD_DIR/artifacts/ (crash-*, timeout-*, oom-*, leak-*). To keep one
# as a regression test, copy it to test/Foliation_quad_meshing/fuzz/regressions/ (test_robustness
# replays every file there). To replay one input: $FQM_FUZZ_BUILD_DIR/fuzz_mesh_io FILE.
# Exit status: 0 if the pass found nothing, 1 if it did, 2 on a build or setup error.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
seconds="${1:-180}"
shift || true
build="${FQM_FUZZ_BUILD_DIR:-$root/build-fuzz}"
jobs="${FQM_FUZZ_JOBS:-1}"
src="$root/test/Foliation_quad_meshing/fuzz"
cxx="${FQM_FUZZ_CXX:-clang++-14}"

if ! command -v "$cxx" > /dev/null; then
  echo "fuzz.sh: $cxx not found (apt-get install clang-14 libclang-rt-14-dev)" >&2
  exit 2
fi
mkdir -p "$build/corpus" "$build/artifacts"
bin="$build/fuzz_mesh_io"

# Rebuild when a source the harness depends on is newer than the binary.
stale=1
if [ -x "$bin" ]; then
  stale=0
  while IFS= read -r -d '' f; do
    if [ "$f" -nt "$bin" ]; then stale=1; break; fi
  done < <(find "$root/include" "$src" -name '*.h' -print0 -o -name '*.cpp' -print0)
fi
if [ "$stale" -eq 1 ]; then
  launcher=()
  command -v ccache > /dev/null && launcher=(ccache)
  echo "fuzz.sh: building $bin"
  start=$(date +%s)
  # -DNDEBUG: the configuration a user runs (CGAL's own assertions would otherwise fire on
  # inputs CGAL's readers accept, e.g. a homogeneous coordinate w = 0 in read_OFF).
  "${launcher[@]}" "$cxx" -std=c++17 -O1 -g -DNDEBUG -fno-omit-frame-pointer \
    -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=all \
    -I"$root/include" -I"$root/test/Foliation_quad_meshing/include" -I/usr/include/eigen3 \
    "$src/fuzz_mesh_io.cpp" -o "$bin.tmp" -lgmp -lmpfr || exit 2
  mv "$bin.tmp" "$bin"
  echo "fuzz.sh: built in $(( $(date +%s) - start )) s"
fi

log="$build/fuzz.log"
touch "$log.start"
before=$(find "$build/artifacts" -type f | wc -l)
echo "fuzz.sh: fuzzing for $seconds s ($jobs job(s)); log in $log"
export ASAN_OPTIONS="${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=0:symbolize=1}"
export UBSAN_OPTIONS="${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}"
set +e
cd "$build"  # libFuzzer's -jobs mode writes fuzz-N.log into the working directory
if [ "$jobs" -gt 1 ]; then
  "$bin" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=4096 -max_len=4096 -print_final_stats=1 \
    -artifact_prefix="$build/artifacts/" -jobs="$jobs" -workers="$jobs" "$@" \
    "$build/corpus" "$src/corpus" "$src/regressions" > "$log" 2>&1
  for f in fuzz-*.log; do if [ -f "$f" ]; then cat "$f" >> "$log"; rm -f "$f"; fi; done
else
  "$bin" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=4096 -max_len=4096 -print_final_stats=1 \
    -artifact_prefix="$build/artifacts/" "$@" \
    "$build/corpus" "$src/corpus" "$src/regressions" > "$log" 2>&1
fi
rc=$?
set -e
after=$(find "$build/artifacts" -type f | wc -l)
execs=$( (grep -o 'stat::number_of_executed_units: *[0-9]*' "$log" || true) | awk '{s += $2} END {print s + 0}')
rate=$( (grep -o 'stat::average_exec_per_sec: *[0-9]*' "$log" || true) | awk '{s += $2} END {print s + 0}')
corpus=$(find "$build/corpus" -type f | wc -l)
cov=$( (grep -o 'cov: [0-9]*' "$log" || true) | tail -1 | awk '{print $2}')
echo "fuzz.sh: $execs executions, $rate exec/s, coverage ${cov:-?} edges, working corpus $corpus files," \
     "$(( after - before )) new finding(s) (libFuzzer exit $rc)"
if [ "$rc" -ne 0 ] || [ "$after" -gt "$before" ]; then
  grep -A30 -m1 -E 'ERROR: (AddressSanitizer|libFuzzer|LeakSanitizer)|runtime error|FQM INVARIANT' "$log" | cut -c1-300 ||
    tail -40 "$log"
  echo "fuzz.sh: findings in $build/artifacts/:"
  ls -1t "$build/artifacts" | head
  # The inputs themselves (at most -max_len = 4096 bytes each), so that a finding on a machine
  # that is gone (CI) can be replayed: the pass is not reproducible run to run (below).
  find "$build/artifacts" -type f -newer "$log.start" | head -3 | while IFS= read -r f; do
    echo "fuzz.sh: $(basename "$f") as base64 (replay: base64 -d > FILE; $bin FILE):"
    base64 -w0 "$f"; echo
  done
  exit 1
fi
exit 0
