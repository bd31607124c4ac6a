// The seven measured outputs of the paper's Table 2, in its order, SI units (rad, m/s, m).
// The controllers and the classifier see these, with sensor noise, and never the plant state.
#pragma once

#include <array>
#include <cstddef>

namespace b747::aircraft {

enum class Output : std::size_t { phi, theta, psi, V_tas, alpha, beta, h };
inline constexpr std::size_t kNumOutputs = 7;

constexpr std::size_t index(Output o) { return static_cast<std::size_t>(o); }

// phi_rad, theta_rad, psi_rad (unwrapped: continuous through ±180 deg), V_tas_mps, alpha_rad,
// beta_rad, h_m.
struct Outputs {
  std::array<double, kNumOutputs> values{};
  double& operator[](Output o) { return values[index(o)]; }
  double operator[](Output o) const { return values[index(o)]; }
};

}  // namespace b747::aircraft
