#include "apps/interrupt.h"

#include <csignal>

namespace grasp::apps {
namespace {

// the first SIGINT or SIGTERM; the handler then resets itself (SA_RESETHAND)
std::atomic<int> g_signal{0};
std::atomic<bool> g_cancel{false};
struct sigaction g_old_int {};
struct sigaction g_old_term {};

extern "C" void OnSignal(int signal) {
  g_signal.store(signal);
  g_cancel.store(true);
}

}  // namespace

InterruptGuard::InterruptGuard() {
  g_signal.store(0);
  g_cancel.store(false);
  struct sigaction action {};
  action.sa_handler = OnSignal;
  sigemptyset(&action.sa_mask);
  action.sa_flags = SA_RESETHAND;
  sigaction(SIGINT, &action, &g_old_int);
  sigaction(SIGTERM, &action, &g_old_term);
}

InterruptGuard::~InterruptGuard() {
  sigaction(SIGINT, &g_old_int, nullptr);
  sigaction(SIGTERM, &g_old_term, nullptr);
}

const std::atomic<bool>* InterruptGuard::cancel() const { return &g_cancel; }

int InterruptGuard::signal() const { return g_signal.load(); }

const char* InterruptGuard::signal_name() const {
  return g_signal.load() == SIGTERM ? "SIGTERM" : "SIGINT";
}

}  // namespace grasp::apps
