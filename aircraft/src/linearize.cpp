#include "aircraft/linearize.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace b747::aircraft {
namespace {

enum LinearIndex : std::size_t { lU, lV, lW, lP, lQ, lR, lPhi, lTheta, lPsi, lXNorth, lYEast, lH };
const char* const kRigidNames[kNumRigidStates] = {"u_mps",     "v_mps",    "w_mps",     "p_radps",
                                                  "q_radps",   "r_radps",  "phi_rad",   "theta_rad",
                                                  "psi_rad",   "x_north_m", "y_east_m", "h_m"};
const char* const kOutputNames[kNumOutputs] = {"phi_rad",   "theta_rad", "psi_rad", "V_tas_mps",
                                               "alpha_rad", "beta_rad",  "h_m"};

using LinVec = Eigen::Matrix<double, kNumLinearStates, 1>;
using InVec = Eigen::Matrix<double, kNumControls, 1>;
using OutVec = Eigen::Matrix<double, kNumOutputs, 1>;

LinVec to_linear(const State& x) {
  LinVec z;
  const EulerAngles e = euler_from_quaternion(quaternion_of(x.data()));
  z << x[kU], x[kV], x[kW], x[kP], x[kQ], x[kR], e.phi_rad, e.theta_rad, e.psi_rad, x[kXNorth],
      x[kYEast], -x[kZDown], Eigen::Matrix<double, kNumControls, 1>::Zero();
  for (std::size_t i = 0; i < kNumControls; ++i) z(static_cast<Eigen::Index>(kNumRigidStates + i)) = x[kFirstServo + i];
  return z;
}

State to_state(const LinVec& z) {
  State x{};
  x[kU] = z(lU); x[kV] = z(lV); x[kW] = z(lW);
  x[kP] = z(lP); x[kQ] = z(lQ); x[kR] = z(lR);
  const Eigen::Vector4d q = quaternion_from_euler({z(lPhi), z(lTheta), z(lPsi)});
  for (std::size_t i = 0; i < 4; ++i) x[kQuatW + i] = q(static_cast<Eigen::Index>(i));
  x[kXNorth] = z(lXNorth); x[kYEast] = z(lYEast); x[kZDown] = -z(lH);
  for (std::size_t i = 0; i < kNumControls; ++i) x[kFirstServo + i] = z(static_cast<Eigen::Index>(kNumRigidStates + i));
  return x;
}

Commands to_commands(const InVec& v) {
  Commands u;
  for (std::size_t i = 0; i < kNumControls; ++i) u.values[i] = v(static_cast<Eigen::Index>(i));
  return u;
}

// Time derivative of the linearisation state; Euler rates from the body rates.
LinVec f(const Model& m, const Data& d, const LinVec& z, const InVec& u) {
  const State x = to_state(z);
  State xdot{};
  derivatives(m, d, 0.0, x.data(), to_commands(u), Gust{}, xdot.data());
  const double phi = z(lPhi), theta = z(lTheta);
  const double p = z(lP), q = z(lQ), r = z(lR);
  LinVec zd;
  zd(lU) = xdot[kU]; zd(lV) = xdot[kV]; zd(lW) = xdot[kW];
  zd(lP) = xdot[kP]; zd(lQ) = xdot[kQ]; zd(lR) = xdot[kR];
  const double qs_rc = q * std::sin(phi) + r * std::cos(phi);
  zd(lPhi) = p + qs_rc * std::tan(theta);
  zd(lTheta) = q * std::cos(phi) - r * std::sin(phi);
  zd(lPsi) = qs_rc / std::cos(theta);
  zd(lXNorth) = xdot[kXNorth]; zd(lYEast) = xdot[kYEast]; zd(lH) = -xdot[kZDown];
  for (std::size_t i = 0; i < kNumControls; ++i)
    zd(static_cast<Eigen::Index>(kNumRigidStates + i)) = xdot[kFirstServo + i];
  return zd;
}

OutVec g(const Model& m, const Data& d, const LinVec& z) {
  const State x = to_state(z);
  const Outputs y = true_outputs(observe(m, d, x.data()));
  OutVec out;
  for (std::size_t i = 0; i < kNumOutputs; ++i) out(static_cast<Eigen::Index>(i)) = y.values[i];
  return out;
}

// Differences of outputs with psi taken the short way round, so a heading of 180 deg is safe.
OutVec output_difference(OutVec a, const OutVec& b) {
  a -= b;
  const Eigen::Index psi = static_cast<Eigen::Index>(index(Output::psi));
  a(psi) = std::remainder(a(psi), 2.0 * std::numbers::pi);
  return a;
}

double step_for(double v) { return 1e-5 * std::max(1.0, std::fabs(v)); }

// Central-difference column at step h and at h/2; returns the h/2 one and records the mismatch.
template <class Fn>
Eigen::VectorXd checked_column(Fn&& diff, double h, double& worst) {
  const Eigen::VectorXd full = diff(h), half = diff(0.5 * h);
  const double scale = std::max(half.norm(), 1e-9);
  worst = std::max(worst, (full - half).norm() / scale);
  return half;
}

}  // namespace

LinearModel linearize(const Model& m, const Data& d, const State& x0, const Commands& u0) {
  State xdot{};
  const Status st = derivatives(m, d, 0.0, x0.data(), u0, Gust{}, xdot.data());
  if (st != Status::ok) throw std::invalid_argument(std::string("linearize: ") + describe(st));

  const LinVec z0 = to_linear(x0);
  InVec v0;
  for (std::size_t i = 0; i < kNumControls; ++i) v0(static_cast<Eigen::Index>(i)) = u0.values[i];
  const Eigen::Index n = kNumLinearStates, nu = kNumControls, ny = kNumOutputs;

  LinearModel lin;
  lin.A.resize(n, n);
  lin.B.resize(n, nu);
  lin.C.resize(ny, n);
  lin.D.resize(ny, nu);
  double worst = 0.0;
  for (Eigen::Index j = 0; j < n; ++j) {
    const double h = step_for(z0(j));
    const auto dz = [&](double s) {
      LinVec zp = z0, zm = z0;
      zp(j) += s;
      zm(j) -= s;
      Eigen::VectorXd col(n + ny);
      col << (f(m, d, zp, v0) - f(m, d, zm, v0)) / (2 * s), output_difference(g(m, d, zp), g(m, d, zm)) / (2 * s);
      return col;
    };
    const Eigen::VectorXd col = checked_column(dz, h, worst);
    lin.A.col(j) = col.head(n);
    lin.C.col(j) = col.tail(ny);
  }
  for (Eigen::Index j = 0; j < nu; ++j) {
    const double h = step_for(v0(j));
    const auto du = [&](double s) {
      InVec vp = v0, vm = v0;
      vp(j) += s;
      vm(j) -= s;
      Eigen::VectorXd col(n + ny);
      col << (f(m, d, z0, vp) - f(m, d, z0, vm)) / (2 * s), OutVec::Zero();
      return col;
    };
    const Eigen::VectorXd col = checked_column(du, h, worst);
    lin.B.col(j) = col.head(n);
    lin.D.col(j) = col.tail(ny);  // the outputs do not read the commands
  }
  lin.max_step_disagreement = worst;
  lin.operating_point = z0;
  lin.V_tas_mps = std::sqrt(x0[kU] * x0[kU] + x0[kV] * x0[kV] + x0[kW] * x0[kW]);
  for (const char* s : kRigidNames) lin.state_names.emplace_back(s);
  for (Control c : all_controls()) {
    lin.state_names.emplace_back(std::string(name(c)) + "_position");
    lin.input_names.emplace_back(std::string(name(c)) + "_command");
  }
  for (const char* s : kOutputNames) lin.output_names.emplace_back(s);
  return lin;
}

}  // namespace b747::aircraft
