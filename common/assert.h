#pragma once
/// @file
/// Debug-only checks of documented preconditions (`@pre`) and invariants.
///
/// GRASP_ASSERT(condition) aborts with the condition, file and line on stderr when it is false.
/// It is active in Debug builds (NDEBUG undefined) and wherever the CMake option
/// GRASP_ENABLE_ASSERTS is on; otherwise it compiles to nothing and its condition is not
/// evaluated. User input is never checked this way: public entry points validate it and throw.

namespace grasp::internal {

/// Prints "grasp: assertion failed: CONDITION (FILE:LINE)" to stderr and aborts.
[[noreturn]] void AssertionFailed(const char* condition, const char* file, int line);

}  // namespace grasp::internal

#if !defined(NDEBUG) || defined(GRASP_ENABLE_ASSERTS)
#define GRASP_ASSERTS_ACTIVE 1
#define GRASP_ASSERT(condition)       \
  ((condition) ? static_cast<void>(0) \
               : ::grasp::internal::AssertionFailed(#condition, __FILE__, __LINE__))
#else
#define GRASP_ASSERTS_ACTIVE 0
#define GRASP_ASSERT(condition) static_cast<void>(0)
#endif
