// Layout of the plant's continuous state, the vector CVODE integrates: CG position (NED), body
// velocity, attitude quaternion (body to NED, scalar first), body rates, and one servo position
// per Table A1 control (rad for surfaces, EPR for engines, 0..1 for the gear).
#pragma once

#include <array>
#include <cstddef>

#include <Eigen/Core>

#include "aircraft/controls.h"

namespace b747::aircraft {

enum StateIndex : std::size_t {
  kXNorth, kYEast, kZDown,
  kU, kV, kW,
  kQuatW, kQuatX, kQuatY, kQuatZ,
  kP, kQ, kR,
  kFirstServo,
};
inline constexpr std::size_t kNumStates = kFirstServo + kNumControls;

constexpr std::size_t servo_state(Control c) { return kFirstServo + index(c); }

using State = std::array<double, kNumStates>;

struct EulerAngles {
  double phi_rad = 0, theta_rad = 0, psi_rad = 0;
};

// psi in (-pi, pi]: the sensors unwrap it.
EulerAngles euler_from_quaternion(const Eigen::Vector4d& q_wxyz);
Eigen::Vector4d quaternion_from_euler(const EulerAngles& e);
// Body-to-NED rotation of a unit quaternion (scalar first).
Eigen::Matrix3d rotation_body_to_ned(const Eigen::Vector4d& q_wxyz);

inline Eigen::Vector4d quaternion_of(const double* x) {
  return Eigen::Vector4d(x[kQuatW], x[kQuatX], x[kQuatY], x[kQuatZ]);
}

}  // namespace b747::aircraft
