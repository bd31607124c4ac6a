// Measurement model of the seven outputs of the paper's Table 2: the true value plus zero-mean
// Gaussian white noise per sample, with psi made continuous through +-180 deg first.
// Called once per plant tick, before the FDI and the controllers see the outputs.
#pragma once

#include <array>
#include <cstdint>
#include <random>

#include "aircraft/outputs.h"

namespace b747::aircraft {

// Table 2 noise standard deviations, converted from the paper's units column (deg for the
// angles, m/s, m) to SI; in Output order phi, theta, psi, V_tas, alpha, beta, h.
inline constexpr double kDegToRad = 0.017453292519943295;
inline constexpr std::array<double, kNumOutputs> kTable2NoiseSigma = {
    1.73e-4 * kDegToRad, 1.73e-4 * kDegToRad, 1.73e-4 * kDegToRad, 1.00e-1,
    1.73e-3 * kDegToRad, 1.73e-3 * kDegToRad, 1.00e-1};

struct SensorParams {
  bool noise_enabled = false;
  double noise_scale = 1.0;  // optional; multiplies every Table 2 sigma (1 = the paper)
  template <class V>
  void visit(V& v) {
    v.field("noise_enabled", noise_enabled);
    v.optional("noise_scale", noise_scale, 0.0, 100.0);
  }
};

class SensorModel {
 public:
  // The noise engine seed is derived from run_seed (stream "sensor_noise").
  SensorModel(const SensorParams& params, std::uint64_t run_seed);

  // Measured outputs for the true outputs of this tick. truth[psi] may be wrapped to
  // (-pi, pi] or continuous; the measured psi is truth[psi] + 2 pi k, continuous from the
  // first call's value on, as long as the true heading changes by less than pi per tick.
  // With the noise disabled the outputs equal the truth (psi unwrapped) exactly and no random
  // numbers are drawn.
  Outputs measure(const Outputs& truth);

  // Back to the state right after construction (same noise sequence, unwrapping restarts).
  void reset();

 private:
  SensorParams params_;
  std::uint64_t seed_;
  std::mt19937_64 engine_;
  bool has_psi_ = false;
  double last_psi_rad_ = 0;  // last true psi as given
  double turns_ = 0;         // whole turns added to it
};

}  // namespace b747::aircraft
