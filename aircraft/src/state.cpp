#include "aircraft/state.h"

#include <algorithm>
#include <cmath>

namespace b747::aircraft {

EulerAngles euler_from_quaternion(const Eigen::Vector4d& q) {
  const double w = q(0), x = q(1), y = q(2), z = q(3);
  EulerAngles e;
  e.phi_rad = std::atan2(2.0 * (w * x + y * z), 1.0 - 2.0 * (x * x + y * y));
  e.theta_rad = std::asin(std::clamp(2.0 * (w * y - z * x), -1.0, 1.0));
  e.psi_rad = std::atan2(2.0 * (w * z + x * y), 1.0 - 2.0 * (y * y + z * z));
  return e;
}

Eigen::Vector4d quaternion_from_euler(const EulerAngles& e) {
  const double cr = std::cos(0.5 * e.phi_rad), sr = std::sin(0.5 * e.phi_rad);
  const double cp = std::cos(0.5 * e.theta_rad), sp = std::sin(0.5 * e.theta_rad);
  const double cy = std::cos(0.5 * e.psi_rad), sy = std::sin(0.5 * e.psi_rad);
  return Eigen::Vector4d(cr * cp * cy + sr * sp * sy, sr * cp * cy - cr * sp * sy,
                         cr * sp * cy + sr * cp * sy, cr * cp * sy - sr * sp * cy);
}

Eigen::Matrix3d rotation_body_to_ned(const Eigen::Vector4d& q) {
  const double w = q(0), x = q(1), y = q(2), z = q(3);
  Eigen::Matrix3d R;
  R << 1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y),  //
      2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x),    //
      2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y);
  return R;
}

}  // namespace b747::aircraft
