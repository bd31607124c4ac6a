// A progress line on stderr (simulated time, percentage, real-time factor), redrawn at most
// ten times a second, only when stderr is a terminal.
#pragma once

#include <chrono>
#include <cstdio>

namespace b747::app {

class Progress {
 public:
  Progress(double end_s, bool enabled);
  void update(double t_s);
  void finish();  // clears the line

 private:
  double end_s_;
  bool enabled_;
  std::chrono::steady_clock::time_point start_;
  std::chrono::steady_clock::time_point last_draw_;
};

// Whether stderr is a terminal (progress is shown only then).
bool stderr_is_terminal();

}  // namespace b747::app
