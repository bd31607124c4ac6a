// The 6-DOF equations against analytic truth: torque-free rotation conserves energy and the
// inertial angular momentum; gravity-only flight is a parabola; a constant rate turns the
// quaternion by omega t; RK4 on them converges at fourth order.
#include "aircraft/rigid_body.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>

#include "aircraft/atmosphere.h"
#include "aircraft/state.h"

namespace b747::aircraft {
namespace {

using Rigid = std::array<double, kFirstServo>;

MassProperties b747_body() {
  MassParams p;
  p.mass_kg = 255841;
  p.Ixx_kgm2 = 1.9253e7;
  p.Iyy_kgm2 = 4.3793e7;
  p.Izz_kgm2 = 6.1554e7;
  p.Ixz_kgm2 = 1.1796e6;
  return mass_properties(p);
}

Rigid initial(const EulerAngles& e, const Eigen::Vector3d& v_b, const Eigen::Vector3d& w_b) {
  Rigid x{};
  const Eigen::Vector4d q = quaternion_from_euler(e);
  for (std::size_t i = 0; i < 4; ++i) x[kQuatW + i] = q(static_cast<Eigen::Index>(i));
  x[kU] = v_b.x(); x[kV] = v_b.y(); x[kW] = v_b.z();
  x[kP] = w_b.x(); x[kQ] = w_b.y(); x[kR] = w_b.z();
  x[kZDown] = -1000.0;
  return x;
}

// Fixed-step RK4 under constant body force and moment.
Rigid integrate(const MassProperties& mp, Rigid x, const Eigen::Vector3d& F, const Eigen::Vector3d& M,
                double t_end, double dt) {
  const auto f = [&](const Rigid& s) {
    Rigid k{};
    rigid_body_derivatives(mp, s.data(), F, M, k.data());
    return k;
  };
  const auto add = [](const Rigid& a, double h, const Rigid& k) {
    Rigid r;
    for (std::size_t i = 0; i < r.size(); ++i) r[i] = a[i] + h * k[i];
    return r;
  };
  const long n = std::lround(t_end / dt);
  for (long i = 0; i < n; ++i) {
    const Rigid k1 = f(x), k2 = f(add(x, dt / 2, k1)), k3 = f(add(x, dt / 2, k2)), k4 = f(add(x, dt, k3));
    for (std::size_t j = 0; j < x.size(); ++j) x[j] += dt / 6 * (k1[j] + 2 * k2[j] + 2 * k3[j] + k4[j]);
  }
  return x;
}

Eigen::Vector3d omega(const Rigid& x) { return {x[kP], x[kQ], x[kR]}; }
Eigen::Matrix3d attitude(const Rigid& x) { return rotation_body_to_ned(quaternion_of(x.data()).normalized()); }

TEST(RigidBody, TorqueFreeRotationConservesEnergyAndAngularMomentum) {
  const MassProperties mp = b747_body();
  // Uniform gravity exerts no moment about the CG, so the rotation is torque-free.
  const Rigid x0 = initial({0.3, 0.2, 1.0}, {90, 0, 5}, {0.3, -0.2, 0.4});
  const Rigid x1 = integrate(mp, x0, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), 60.0, 0.002);
  const auto energy = [&](const Rigid& x) { return 0.5 * omega(x).dot(mp.inertia_kgm2 * omega(x)); };
  const auto momentum_n = [&](const Rigid& x) { return Eigen::Vector3d(attitude(x) * (mp.inertia_kgm2 * omega(x))); };
  EXPECT_NEAR(energy(x1) / energy(x0), 1.0, 1e-9);
  EXPECT_LT((momentum_n(x1) - momentum_n(x0)).norm() / momentum_n(x0).norm(), 1e-9);
  EXPECT_NEAR(quaternion_of(x1.data()).norm(), 1.0, 1e-9);
  // The motion is not trivial: the rates have moved (the body tumbles about an off-principal axis).
  EXPECT_GT((omega(x1) - omega(x0)).norm(), 0.05);
}

TEST(RigidBody, GravityOnlyFlightIsAParabola) {
  const MassProperties mp = b747_body();
  const Eigen::Vector3d v_b(80.0, 3.0, -4.0);
  const Rigid x0 = initial({0.1, 0.05, 2.0}, v_b, Eigen::Vector3d::Zero());
  const double t = 12.0;
  const Rigid x1 = integrate(mp, x0, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), t, 0.01);
  const Eigen::Matrix3d R = attitude(x0);
  const Eigen::Vector3d v0_n = R * v_b;
  const Eigen::Vector3d g_n(0, 0, kGravity_mps2);
  const Eigen::Vector3d p_exact = Eigen::Vector3d(0, 0, -1000.0) + v0_n * t + 0.5 * g_n * t * t;
  const Eigen::Vector3d v_exact_b = R.transpose() * (v0_n + g_n * t);
  EXPECT_LT((Eigen::Vector3d(x1[kXNorth], x1[kYEast], x1[kZDown]) - p_exact).norm(), 1e-9);
  EXPECT_LT((Eigen::Vector3d(x1[kU], x1[kV], x1[kW]) - v_exact_b).norm(), 1e-10);
  EXPECT_LT((attitude(x1) - R).norm(), 1e-12);  // no rotation
}

TEST(RigidBody, ConstantRateTurnsTheQuaternionByOmegaT) {
  MassProperties sphere;  // isotropic: a constant rate stays constant without moment
  sphere.mass_kg = 1000;
  sphere.inertia_kgm2 = 5000 * Eigen::Matrix3d::Identity();
  sphere.inverse_inertia_kgm2 = sphere.inertia_kgm2.inverse();
  const Eigen::Vector3d w(0.2, -0.1, 0.3);
  const Rigid x0 = initial({0.0, 0.0, 0.0}, Eigen::Vector3d::Zero(), w);
  const double t = 7.0;
  const Rigid x1 = integrate(sphere, x0, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), t, 0.001);
  const Eigen::Matrix3d exact = Eigen::AngleAxisd(w.norm() * t, w.normalized()).toRotationMatrix();
  EXPECT_LT((attitude(x1) - exact).norm(), 1e-10);
}

TEST(RigidBody, Rk4ConvergesAtFourthOrder) {
  const MassProperties mp = b747_body();
  const Rigid x0 = initial({0.3, 0.2, 1.0}, {90, 0, 5}, {0.3, -0.2, 0.4});
  const Eigen::Vector3d F(1e5, -2e4, -3e6), M(2e6, -1e6, 5e5);
  const Rigid ref = integrate(mp, x0, F, M, 10.0, 0.0005);
  const auto error = [&](double dt) {
    const Rigid x = integrate(mp, x0, F, M, 10.0, dt);
    double e = 0;
    for (std::size_t i = 0; i < x.size(); ++i) e = std::max(e, std::fabs(x[i] - ref[i]));
    return e;
  };
  const double ratio = error(0.04) / error(0.02);
  EXPECT_GT(ratio, 12.0);  // 2^4 = 16 for a fourth-order method
  EXPECT_LT(ratio, 20.0);
}

}  // namespace
}  // namespace b747::aircraft
