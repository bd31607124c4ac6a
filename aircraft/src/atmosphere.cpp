#include "aircraft/atmosphere.h"

#include <cmath>

namespace b747::aircraft {
namespace {

constexpr double kT0_K = 288.15;
constexpr double kP0_Pa = 101325.0;
constexpr double kLapse_Kpm = 0.0065;
constexpr double kR_JpkgK = 287.05287;
constexpr double kGamma = 1.4;
constexpr double kTropopause_m = 11000.0;

}  // namespace

AirState isa(double h_m) noexcept {
  AirState air;
  const double exponent = kGravity_mps2 / (kLapse_Kpm * kR_JpkgK);
  if (h_m <= kTropopause_m) {
    air.temperature_K = kT0_K - kLapse_Kpm * h_m;
    air.pressure_Pa = kP0_Pa * std::pow(air.temperature_K / kT0_K, exponent);
  } else {
    const double t11 = kT0_K - kLapse_Kpm * kTropopause_m;
    const double p11 = kP0_Pa * std::pow(t11 / kT0_K, exponent);
    air.temperature_K = t11;
    air.pressure_Pa = p11 * std::exp(-kGravity_mps2 * (h_m - kTropopause_m) / (kR_JpkgK * t11));
  }
  air.density_kgpm3 = air.pressure_Pa / (kR_JpkgK * air.temperature_K);
  air.speed_of_sound_mps = std::sqrt(kGamma * kR_JpkgK * air.temperature_K);
  return air;
}

}  // namespace b747::aircraft
