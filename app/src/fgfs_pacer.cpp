#include "app/fgfs_pacer.h"

#include <stdexcept>
#include <thread>

namespace b747::app::fgfs {

RealtimePacer::RealtimePacer(double factor, double max_lag_s)
    : factor_(factor),
      max_lag_(std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(max_lag_s))) {
  if (!(factor > 0.0)) throw std::invalid_argument("the real-time factor must be > 0");
  if (!(max_lag_s > 0.0)) throw std::invalid_argument("the pacer's maximum lag must be > 0");
}

void RealtimePacer::wait_until(double t_s) {
  const Clock::time_point now = Clock::now();
  if (!anchored_) {
    anchored_ = true;
    origin_ = now;
    origin_t_s_ = t_s;
    return;
  }
  const auto due = origin_ + std::chrono::duration_cast<Clock::duration>(
                                 std::chrono::duration<double>((t_s - origin_t_s_) / factor_));
  if (now - due > max_lag_) {
    ++resyncs_;
    origin_ = now;
    origin_t_s_ = t_s;
    return;
  }
  std::this_thread::sleep_until(due);
}

}  // namespace b747::app::fgfs
