#include "app/interrupt.h"

#include <csignal>

namespace b747::app {
namespace {

// The one process-wide state: a signal handler can reach nothing else.
std::atomic<bool> g_interrupted{false};
std::atomic<int> g_signal{0};

extern "C" void on_signal(int sig) {
  g_signal.store(sig, std::memory_order_relaxed);
  g_interrupted.store(true, std::memory_order_relaxed);
}

}  // namespace

const std::atomic<bool>& install_interrupt_handlers() {
  static_assert(std::atomic<bool>::is_always_lock_free, "the handler needs a lock-free flag");
  struct sigaction action {};
  action.sa_handler = on_signal;
  sigemptyset(&action.sa_mask);
  sigaction(SIGINT, &action, nullptr);
  sigaction(SIGTERM, &action, nullptr);
  return g_interrupted;
}

int interrupt_signal() { return g_signal.load(std::memory_order_relaxed); }

}  // namespace b747::app
