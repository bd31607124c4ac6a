#include "aircraft/dryden_scales.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

namespace b747::aircraft {

namespace {

constexpr double kFt = 0.3048;               // m per ft
constexpr double kKt = 1852.0 / 3600.0;      // m/s per kt
constexpr double kLowTopFt = 1000.0;
constexpr double kHighBottomFt = 2000.0;
constexpr double kHighScaleLengthFt = 1750.0;

// MIL-F-8785C Fig. 7, as tabulated in JSBSim FGWinds.cpp (ft/s), for the three exceedance
// probabilities used here; linear in altitude between the breakpoints.
constexpr std::array<double, 12> kTableAltitudeFt = {500,   1750,  3750,  7500,  15000, 25000,
                                                     35000, 45000, 55000, 65000, 75000, 80000};
constexpr std::array<double, 12> kSigmaLightFps = {6.6, 6.9, 7.4, 6.7, 4.6, 2.7,
                                                   0.4, 0,   0,   0,   0,   0};
constexpr std::array<double, 12> kSigmaModerateFps = {8.6, 9.6, 10.6, 10.1, 8.0, 6.6,
                                                      5.0, 4.2, 2.7,  0,    0,   0};
constexpr std::array<double, 12> kSigmaSevereFps = {15.6, 17.6, 23.0, 23.6, 22.1, 20.0,
                                                    16.0, 15.1, 12.1, 7.9,  6.2,  5.1};

const std::array<double, 12>& sigma_table(TurbulenceIntensity intensity) {
  switch (intensity) {
    case TurbulenceIntensity::light: return kSigmaLightFps;
    case TurbulenceIntensity::moderate: return kSigmaModerateFps;
    default: return kSigmaSevereFps;
  }
}

double high_altitude_sigma_mps(TurbulenceIntensity intensity, double h_ft) {
  const auto& sigma = sigma_table(intensity);
  const double h = std::clamp(h_ft, kTableAltitudeFt.front(), kTableAltitudeFt.back());
  std::size_t i = 1;
  while (i + 1 < kTableAltitudeFt.size() && kTableAltitudeFt[i] < h) ++i;
  const double f = (h - kTableAltitudeFt[i - 1]) / (kTableAltitudeFt[i] - kTableAltitudeFt[i - 1]);
  return (sigma[i - 1] + f * (sigma[i] - sigma[i - 1])) * kFt;
}

double w20_mps(TurbulenceIntensity intensity) {
  switch (intensity) {
    case TurbulenceIntensity::light: return 15.0 * kKt;
    case TurbulenceIntensity::moderate: return 30.0 * kKt;
    default: return 45.0 * kKt;
  }
}

DrydenScales low_altitude(TurbulenceIntensity intensity, double h_ft) {
  const double k = 0.177 + 0.000823 * h_ft;
  DrydenScales s;
  s.L_w_m = h_ft * kFt;
  s.L_u_m = s.L_v_m = h_ft / std::pow(k, 1.2) * kFt;
  s.sigma_w_mps = 0.1 * w20_mps(intensity);
  s.sigma_u_mps = s.sigma_v_mps = s.sigma_w_mps / std::pow(k, 0.4);
  return s;
}

DrydenScales high_altitude(TurbulenceIntensity intensity, double h_ft) {
  DrydenScales s;
  s.L_u_m = s.L_v_m = s.L_w_m = kHighScaleLengthFt * kFt;
  s.sigma_u_mps = s.sigma_v_mps = s.sigma_w_mps = high_altitude_sigma_mps(intensity, h_ft);
  return s;
}

}  // namespace

DrydenScales dryden_scales(TurbulenceIntensity intensity, double h_agl_m) {
  if (intensity == TurbulenceIntensity::off) return {};
  const double h_ft = std::clamp(h_agl_m / kFt, 10.0, kTableAltitudeFt.back());
  if (h_ft <= kLowTopFt) return low_altitude(intensity, h_ft);
  if (h_ft >= kHighBottomFt) return high_altitude(intensity, h_ft);
  const DrydenScales lo = low_altitude(intensity, kLowTopFt);
  const DrydenScales hi = high_altitude(intensity, kHighBottomFt);
  const double f = (h_ft - kLowTopFt) / (kHighBottomFt - kLowTopFt);
  const auto mix = [f](double a, double b) { return a + f * (b - a); };
  return {mix(lo.L_u_m, hi.L_u_m),         mix(lo.L_v_m, hi.L_v_m),
          mix(lo.L_w_m, hi.L_w_m),         mix(lo.sigma_u_mps, hi.sigma_u_mps),
          mix(lo.sigma_v_mps, hi.sigma_v_mps), mix(lo.sigma_w_mps, hi.sigma_w_mps)};
}

double dryden_sigma_p_radps(double sigma_w_mps, double L_w_m, double wingspan_m) {
  // integral_0^inf dOmega / (1 + (4 b Omega / pi)^2) = pi^2 / (8 b)
  constexpr double pi = std::numbers::pi;
  const double variance = sigma_w_mps * sigma_w_mps / L_w_m * 0.8 *
                          std::cbrt(pi * L_w_m / (4.0 * wingspan_m)) * pi * pi /
                          (8.0 * wingspan_m);
  return std::sqrt(variance);
}

}  // namespace b747::aircraft
