// Copyright (c) 2026 The Delaunay_mesh developers.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// libFuzzer target: arbitrary bytes -> mesh readers (the command-line tool's and CGAL's) ->
// validate_input_mesh() -> refine_to_delaunay_mesh() (split cap) -> is_delaunay_mesh() ->
// simplify_delaunay_mesh(), with the invariants of fuzz_pipeline.h. Build and run: fuzz/README.md.

#include "fuzz_pipeline.h"

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <new>
#include <string>

#include "allocation_cap.h" // operator new that refuses allocations above 256 MB

// libFuzzer's own code frees with the sanitizer's operator delete what it may have allocated
// with ours (or the reverse): both are malloc/free underneath, so the mismatch check is off.
extern "C" const char* __asan_default_options() { return "alloc_dealloc_mismatch=0"; }
// Any UBSan report stops the run, except those of fuzz/ubsan.supp (CGAL's OFF scanner).
extern "C" const char* __ubsan_default_options()
{
  return "halt_on_error=1:print_stacktrace=1:suppressions=" DELAUNAY_MESH_FUZZ_DIR "/ubsan.supp";
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  static dm_fuzz::Outcome outcome;
  try {
    dm_fuzz::run_one_input(std::string(reinterpret_cast<const char*>(data), size), outcome);
  } catch(const dm_fuzz::Invariant_violation& e) {
    std::fprintf(stderr, "%s\n", e.what());
    std::abort();
  } catch(const std::exception& e) {
    std::fprintf(stderr, "unexpected exception: %s\n", e.what());
    std::abort();
  } catch(...) {
    std::fprintf(stderr, "unexpected non-standard exception\n");
    std::abort();
  }
  return 0;
}
