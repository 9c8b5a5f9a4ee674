/// @file
/// A libFuzzer entry point: the target is chosen at build time (GRASP_FUZZ_TARGET, e.g.
/// "mesh_obj" or "contacts"; tests/fuzz/CMakeLists.txt builds one binary per target).

#include <cstddef>
#include <cstdint>
#include <cstdlib>

#include "fuzz/fuzz_targets.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (!grasp::fuzz::RunTarget(GRASP_FUZZ_TARGET, data, size)) std::abort();
  return 0;
}
