// Copyright (c) 2026 The Foliation_quad_meshing authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// libFuzzer harness: arbitrary bytes -> (selector byte, OFF/OBJ text) -> CGAL's readers ->
// every pipeline stage that exists, with the invariants of fqm_pipeline_check.h.
// A violated invariant aborts (a finding); so do sanitizer reports, crashes and timeouts.
// Built and run by scripts/fuzz.sh (clang++-14 -fsanitize=fuzzer,address,undefined).

#include "fqm_fuzz_input.h"

#include <cstdio>
#include <cstdlib>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  const fqm_check::Fuzz_outcome out = fqm_check::run_fuzz_input(data, size);
  if(out.loaded && !out.result.ok()) {
    std::fprintf(stderr, "FQM INVARIANT VIOLATED (%s):\n%s", out.how.c_str(), out.result.violation_text().c_str());
    std::abort();
  }
  return 0;
}
