#pragma once
/// @file
/// Ctrl-C and SIGTERM for the long commands (`db build`, `validate`): the first signal asks the
/// work to stop at its next step; the handler then resets itself, so a second one kills the
/// process.

#include <atomic>

namespace grasp::apps {

/// Catches SIGINT and SIGTERM while alive (one at a time in a process) and restores the
/// previous handlers when destroyed.
class InterruptGuard {
 public:
  InterruptGuard();
  ~InterruptGuard();
  InterruptGuard(const InterruptGuard&) = delete;
  InterruptGuard& operator=(const InterruptGuard&) = delete;

  /// True once a signal came: for a request's `cancel`.
  const std::atomic<bool>* cancel() const;
  /// The signal that came (SIGINT or SIGTERM), or 0.
  int signal() const;
  /// "SIGINT" or "SIGTERM" (for the message).
  const char* signal_name() const;
};

}  // namespace grasp::apps
