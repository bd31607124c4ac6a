// The documented exit codes of b747sim (README, "Exit codes").
#pragma once

namespace b747::app {

enum class ExitCode : int {
  completed = 0,      // flown to the end (whatever the flight's outcome: that is in the log)
  internal = 1,       // an unexpected exception: a bug, please report it
  usage = 2,          // bad command line or configuration; nothing ran
  numerical = 3,      // CVODE failure, NaN, state out of envelope; the log says "diverged"
  io = 4,             // a file could not be read or written
  interrupted = 130,  // SIGINT or SIGTERM; the log says "interrupted"
};

constexpr int to_int(ExitCode code) { return static_cast<int>(code); }

}  // namespace b747::app
