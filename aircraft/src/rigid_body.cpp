#include "aircraft/rigid_body.h"

#include <Eigen/Geometry>

#include "aircraft/atmosphere.h"
#include "aircraft/state.h"

namespace b747::aircraft {
namespace {

// Pulls the quaternion norm back to 1 without touching the attitude it represents.
constexpr double kQuaternionNormGain_per_s = 1.0;

}  // namespace

Eigen::Vector3d body_acceleration(const MassProperties& mass, const Eigen::Matrix3d& R,
                                  const Eigen::Vector3d& v_b, const Eigen::Vector3d& omega_b,
                                  const Eigen::Vector3d& force_b_N) noexcept {
  const Eigen::Vector3d gravity_b = R.transpose() * Eigen::Vector3d(0.0, 0.0, kGravity_mps2);
  return force_b_N / mass.mass_kg + gravity_b - omega_b.cross(v_b);
}

void rigid_body_derivatives(const MassProperties& mass, const double* x, const Eigen::Vector3d& force_b_N,
                            const Eigen::Vector3d& moment_cg_b_Nm, double* xdot) noexcept {
  const Eigen::Vector4d q = quaternion_of(x);
  const Eigen::Matrix3d R = rotation_body_to_ned(q / q.norm());
  const Eigen::Vector3d v_b(x[kU], x[kV], x[kW]);
  const Eigen::Vector3d omega(x[kP], x[kQ], x[kR]);

  const Eigen::Vector3d pos_dot = R * v_b;
  const Eigen::Vector3d accel = body_acceleration(mass, R, v_b, omega, force_b_N);
  const Eigen::Vector3d omega_dot =
      mass.inverse_inertia_kgm2 * (moment_cg_b_Nm - omega.cross(mass.inertia_kgm2 * omega));
  xdot[kXNorth] = pos_dot.x();
  xdot[kYEast] = pos_dot.y();
  xdot[kZDown] = pos_dot.z();
  xdot[kU] = accel.x();
  xdot[kV] = accel.y();
  xdot[kW] = accel.z();
  const double p = omega.x(), qr = omega.y(), r = omega.z();
  const double norm_fix = kQuaternionNormGain_per_s * (1.0 - q.squaredNorm());
  xdot[kQuatW] = 0.5 * (-p * q(1) - qr * q(2) - r * q(3)) + norm_fix * q(0);
  xdot[kQuatX] = 0.5 * (p * q(0) + r * q(2) - qr * q(3)) + norm_fix * q(1);
  xdot[kQuatY] = 0.5 * (qr * q(0) - r * q(1) + p * q(3)) + norm_fix * q(2);
  xdot[kQuatZ] = 0.5 * (r * q(0) + qr * q(1) - p * q(2)) + norm_fix * q(3);
  xdot[kP] = omega_dot.x();
  xdot[kQ] = omega_dot.y();
  xdot[kR] = omega_dot.z();
}

}  // namespace b747::aircraft
