#include "aircraft/sensors.h"

#include <cmath>
#include <numbers>

#include "random.h"

namespace b747::aircraft {

SensorModel::SensorModel(const SensorParams& params, std::uint64_t run_seed)
    : params_(params), seed_(derive_seed(run_seed, RandomStream::sensor_noise)), engine_(seed_) {}

void SensorModel::reset() {
  engine_.seed(seed_);
  has_psi_ = false;
  last_psi_rad_ = 0;
  turns_ = 0;
}

Outputs SensorModel::measure(const Outputs& truth) {
  // Count whole turns from the jumps of the input, so the output is psi + 2 pi k: exactly
  // the input while k = 0, and continuous when the input wraps.
  const double psi = truth[Output::psi];
  if (has_psi_) turns_ += std::round((last_psi_rad_ - psi) / (2.0 * std::numbers::pi));
  last_psi_rad_ = psi;
  has_psi_ = true;
  Outputs measured = truth;
  measured[Output::psi] = psi + 2.0 * std::numbers::pi * turns_;
  if (!params_.noise_enabled) return measured;
  for (std::size_t i = 0; i < kNumOutputs; i += 2) {
    const auto n = normal_pair(engine_);
    measured.values[i] += params_.noise_scale * kTable2NoiseSigma[i] * n[0];
    if (i + 1 < kNumOutputs) {
      measured.values[i + 1] += params_.noise_scale * kTable2NoiseSigma[i + 1] * n[1];
    }
  }
  return measured;
}

}  // namespace b747::aircraft
