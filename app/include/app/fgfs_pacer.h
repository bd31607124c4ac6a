// Holds a run to the wall clock: simulated time t_s is due at start + t_s / factor. A run that
// falls behind by more than max_lag_s (a slow step, the debugger) restarts its schedule from
// now instead of racing to catch up, so a live view never fast-forwards.
#pragma once

#include <chrono>
#include <cstdint>

namespace b747::app::fgfs {

class RealtimePacer {
 public:
  using Clock = std::chrono::steady_clock;

  // factor 1 = real time, 2 = twice as fast, 0.5 = half speed; must be > 0.
  explicit RealtimePacer(double factor, double max_lag_s = 0.25);

  // Sleeps until t_s is due. The first call anchors the schedule (t_s is due now).
  void wait_until(double t_s);

  double factor() const { return factor_; }
  std::uint64_t resyncs() const { return resyncs_; }  // times the schedule was restarted

 private:
  double factor_;
  Clock::duration max_lag_;
  bool anchored_ = false;
  Clock::time_point origin_{};
  double origin_t_s_ = 0.0;
  std::uint64_t resyncs_ = 0;
};

}  // namespace b747::app::fgfs
