#include "aircraft/wind.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace b747::aircraft {

namespace {
constexpr double kFt = 0.3048;
constexpr double kShearLowM = 3.0 * kFt;
constexpr double kShearHighM = 1000.0 * kFt;
}  // namespace

SteadyWind::SteadyWind(const WindParams& params) : params_(params) {
  const double from_rad = params.from_deg * std::numbers::pi / 180.0;
  unit_to_n_ = {-std::cos(from_rad), -std::sin(from_rad), 0.0};
}

Eigen::Vector3d SteadyWind::velocity_n_mps(double h_agl_m) const {
  double speed = params_.speed_mps;
  if (params_.profile == WindProfile::logarithmic) {
    const double h = std::clamp(h_agl_m, kShearLowM, kShearHighM);
    const double z0 = params_.roughness_length_m;
    speed *= std::log(h / z0) / std::log(params_.reference_altitude_m / z0);
  }
  return speed * unit_to_n_;
}

Eigen::Vector3d SteadyWind::velocity_b_mps(const Eigen::Quaterniond& q_b_to_n,
                                           double h_agl_m) const {
  return q_b_to_n.conjugate() * velocity_n_mps(h_agl_m);
}

Eigen::Vector3d SteadyWind::velocity_b_mps(const Eigen::Matrix3d& C_b_to_n, double h_agl_m) const {
  return C_b_to_n.transpose() * velocity_n_mps(h_agl_m);
}

}  // namespace b747::aircraft
