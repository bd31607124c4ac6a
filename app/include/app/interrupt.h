// SIGINT/SIGTERM end a run between ticks: the handler only raises a flag that the tick loop
// polls, so the log is closed normally and says "interrupted".
#pragma once

#include <atomic>

namespace b747::app {

// Installs the handlers (idempotent) and returns the flag they raise.
const std::atomic<bool>& install_interrupt_handlers();

// The signal that raised the flag, or 0.
int interrupt_signal();

}  // namespace b747::app
