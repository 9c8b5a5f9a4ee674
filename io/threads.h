#pragma once
/// @file
/// The number of OpenMP threads a request gets.

namespace grasp::io {

/// Most threads a request may ask for (the `threads` options' range).
constexpr int kMaxThreads = 1024;

/// The OpenMP threads to run for a request of `requested` (0: every core): at most the number
/// of cores. More would only cost memory, and libgomp prints "Thread creation failed" and ends
/// the process when it cannot create one (under an address-space limit), so the commands and
/// the Python module pass every thread count through this. Results do not depend on it.
/// @pre 0 <= requested <= kMaxThreads
int ThreadsToUse(int requested);

}  // namespace grasp::io
