#include "common/assert.h"

#include <cstdio>
#include <cstdlib>

namespace grasp::internal {

void AssertionFailed(const char* condition, const char* file, int line) {
  std::fprintf(stderr, "grasp: assertion failed: %s (%s:%d)\n", condition, file, line);
  std::fflush(stderr);
  std::abort();
}

}  // namespace grasp::internal
