#include "io/threads.h"

#include <omp.h>

#include <algorithm>

namespace grasp::io {

int ThreadsToUse(int requested) {
  const int cores = std::max(1, omp_get_num_procs());
  if (requested <= 0) return std::min(cores, std::max(1, omp_get_max_threads()));
  return std::min(requested, cores);
}

}  // namespace grasp::io
