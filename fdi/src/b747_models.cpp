#include "fdi/b747_models.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "aircraft/atmosphere.h"
#include "aircraft/sensors.h"
#include "fdi/discretize.h"
#include "fdi/kalman_filter.h"

namespace b747::fdi {
namespace {

using aircraft::Control;

// Linearisation state layout (aircraft/linearize.h): 12 rigid states, then the 30 servos.
constexpr Eigen::Index kLinU = 0, kLinP = 3, kLinXNorth = 9, kLinYEast = 10, kLinH = 11;
constexpr Eigen::Index kNumGustVelocities = 3, kNumGust = 6;  // u v w, then p q r

Eigen::MatrixXd rows_cols(const Eigen::MatrixXd& m, const std::vector<Eigen::Index>& rows,
                          const std::vector<Eigen::Index>& cols) {
  Eigen::MatrixXd out(static_cast<Eigen::Index>(rows.size()), static_cast<Eigen::Index>(cols.size()));
  for (std::size_t i = 0; i < rows.size(); ++i) {
    for (std::size_t j = 0; j < cols.size(); ++j) out(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)) = m(rows[i], cols[j]);
  }
  return out;
}

std::vector<Eigen::Index> all(Eigen::Index n) {
  std::vector<Eigen::Index> v(static_cast<std::size_t>(n));
  for (Eigen::Index i = 0; i < n; ++i) v[static_cast<std::size_t>(i)] = i;
  return v;
}

}  // namespace

RigidState rigid_kinematics(const RigidState& z, const aircraft::MassProperties& mass) {
  const double u = z[0], v = z[1], w = z[2], p = z[3], q = z[4], r = z[5];
  const double sphi = std::sin(z[6]), cphi = std::cos(z[6]), sth = std::sin(z[7]), cth = std::cos(z[7]);
  const double g = aircraft::kGravity_mps2;
  const Eigen::Vector3d omega(p, q, r);
  const Eigen::Vector3d gyroscopic = -mass.inverse_inertia_kgm2 * omega.cross(mass.inertia_kgm2 * omega);
  RigidState k;
  k << r * v - q * w - g * sth,
       p * w - r * u + g * sphi * cth,
       q * u - p * v + g * cphi * cth,
       gyroscopic,
       p + (q * sphi + r * cphi) * sth / cth,
       q * cphi - r * sphi,
       (q * sphi + r * cphi) / cth,
       u * sth - (v * sphi + w * cphi) * cth;
  return k;
}

RigidKinematics::RigidKinematics(const RigidState& z0, const aircraft::MassProperties& mass)
    : mass_(mass), z0_(z0), k0_(rigid_kinematics(z0, mass)) {
  for (Eigen::Index j = 0; j < 10; ++j) {
    const double step = 1e-6 * std::max(1.0, std::abs(z0[j]));
    RigidState plus = z0, minus = z0;
    plus[j] += step;
    minus[j] -= step;
    J_.col(j) = (rigid_kinematics(plus, mass) - rigid_kinematics(minus, mass)) / (2 * step);
  }
}

void RigidKinematics::evaluate(const Eigen::Ref<const Eigen::VectorXd>& x, Eigen::Ref<Eigen::VectorXd> r) const {
  const RigidState dx = x.head<10>();
  r = rigid_kinematics(z0_ + dx, mass_) - k0_ - J_ * dx;
}

std::vector<InputFault> b747_faults() {
  const auto n = static_cast<Eigen::Index>(aircraft::kNumControls);
  auto at = [](Eigen::VectorXd& g, Control c, double value) {
    g[static_cast<Eigen::Index>(aircraft::index(c))] = value;
  };
  Eigen::VectorXd elevators = Eigen::VectorXd::Zero(n), stabilizer = elevators, ailerons = elevators;
  for (Control c : {Control::right_inner_elevator, Control::left_inner_elevator,
                    Control::right_outer_elevator, Control::left_outer_elevator}) {
    at(elevators, c, 1);
  }
  at(stabilizer, Control::stabilizer, 1);
  // Trailing edge down positive on each surface: a rolling deflection is right = −left.
  at(ailerons, Control::right_inner_aileron, 1);
  at(ailerons, Control::left_inner_aileron, -1);
  at(ailerons, Control::right_outer_aileron, 1);
  at(ailerons, Control::left_outer_aileron, -1);
  return {{"elevator_lock", elevators, StuckDynamics::lock},
          {"stabilizer_runaway", stabilizer, StuckDynamics::runaway},
          {"aileron_lock", ailerons, StuckDynamics::lock}};
}

ReducedModel reduce(const aircraft::Model& model, const aircraft::LinearModel& lin,
                    const B747ModelParams& params) {
  const Eigen::Index n_full = lin.A.rows();
  if (n_full != static_cast<Eigen::Index>(aircraft::kNumLinearStates) ||
      lin.B.cols() != static_cast<Eigen::Index>(aircraft::kNumControls) ||
      lin.C.rows() != static_cast<Eigen::Index>(aircraft::kNumOutputs)) {
    throw std::invalid_argument("reduce: linearisation sizes differ from aircraft/linearize.h");
  }
  std::vector<bool> held(aircraft::kNumControls, false);
  for (const std::string& name : params.held_controls) {
    const auto c = aircraft::control_from_name(name);
    if (!c) throw std::invalid_argument("held_controls: unknown control '" + name + "'");
    held[aircraft::index(*c)] = true;
  }

  ReducedModel reduced;
  std::vector<Eigen::Index> keep, fast;
  for (Eigen::Index i = 0; i < static_cast<Eigen::Index>(aircraft::kNumRigidStates); ++i) {
    if (i == kLinXNorth || i == kLinYEast) continue;
    keep.push_back(i);
    reduced.state_names.push_back(lin.state_names[static_cast<std::size_t>(i)]);
  }
  for (Control c : aircraft::all_controls()) {
    const auto i = static_cast<Eigen::Index>(aircraft::kNumRigidStates + aircraft::index(c));
    if (held[aircraft::index(c)]) continue;
    if (model.servos[c].time_constant_s < params.static_servo_time_constant_s) {
      fast.push_back(i);
    } else {
      keep.push_back(i);
      reduced.state_names.push_back(lin.state_names[static_cast<std::size_t>(i)]);
    }
  }
  // The horizontal position must not act on what is kept (no position-dependent wind here).
  for (const Eigen::Index dropped : {kLinXNorth, kLinYEast}) {
    double coupling = 0;
    for (const Eigen::Index r : keep) coupling = std::max(coupling, std::abs(lin.A(r, dropped)));
    coupling = std::max(coupling, lin.C.col(dropped).cwiseAbs().maxCoeff());
    if (coupling > 1e-9) throw std::invalid_argument("reduce: the horizontal position acts on the dynamics");
  }

  // Singular perturbation: fast servos at their quasi-static position
  // s_f = −A_ff⁻¹ (A_fk x_k + B_f u).
  const std::vector<Eigen::Index> outputs = all(lin.C.rows()), inputs = all(lin.B.cols());
  const Eigen::MatrixXd A_kk = rows_cols(lin.A, keep, keep), A_kf = rows_cols(lin.A, keep, fast);
  const Eigen::MatrixXd A_fk = rows_cols(lin.A, fast, keep), A_ff = rows_cols(lin.A, fast, fast);
  const Eigen::MatrixXd B_k = rows_cols(lin.B, keep, inputs), B_f = rows_cols(lin.B, fast, inputs);
  const Eigen::MatrixXd C_k = rows_cols(lin.C, outputs, keep), C_f = rows_cols(lin.C, outputs, fast);
  const Eigen::FullPivLU<Eigen::MatrixXd> lu(A_ff);
  if (!fast.empty() && !lu.isInvertible()) throw std::invalid_argument("reduce: fast servo block singular");
  const Eigen::MatrixXd Xk = fast.empty() ? Eigen::MatrixXd(0, keep.size()) : Eigen::MatrixXd(lu.solve(A_fk));
  const Eigen::MatrixXd Xu = fast.empty() ? Eigen::MatrixXd(0, inputs.size()) : Eigen::MatrixXd(lu.solve(B_f));
  reduced.A = A_kk - A_kf * Xk;
  reduced.B = B_k - A_kf * Xu;
  reduced.C = C_k - C_f * Xk;
  const Eigen::MatrixXd D = lin.D - C_f * Xu;
  if (D.cwiseAbs().maxCoeff() > 1e-9 * std::max(1.0, reduced.C.cwiseAbs().maxCoeff())) {
    throw std::invalid_argument("reduce: the outputs read the commands directly (D != 0)");
  }
  // A gust changes the air-relative velocity: it acts on the aerodynamic rows as −∂f/∂v_body.
  // The altitude rate is kinematic (inertial velocity): no gust term. A rotary gust changes the
  // air-relative rates of the aerodynamic damping: −∂f/∂ω_body on the moment rows only (at a
  // wings-level trim the inertial coupling terms vanish there; the small rate derivatives of
  // the forces are left to the model error).
  reduced.G = Eigen::MatrixXd::Zero(reduced.A.rows(), kNumGust);
  reduced.G.leftCols(kNumGustVelocities) = -reduced.A.middleCols(kLinU, kNumGustVelocities);
  for (std::size_t r = 0; r < reduced.state_names.size(); ++r) {
    const std::string& name = reduced.state_names[r];
    const auto row = static_cast<Eigen::Index>(r);
    if (name == "h_m") reduced.G.row(row).setZero();
    if (name == "p_radps" || name == "q_radps" || name == "r_radps")
      reduced.G.block(row, kNumGustVelocities, 1, 3) = -reduced.A.block(row, kLinP, 1, 3);
  }
  return reduced;
}

ModelSet build_b747_model_set(const aircraft::Model& model, const aircraft::Data& data,
                              const aircraft::TrimResult& trim, const B747ModelParams& params) {
  if (!(params.sample_time_s > 0) || !(params.turbulence_correlation_time_s > 0) ||
      !(params.turbulence_rate_correlation_time_s > 0) ||
      (params.turbulence_slow_std_mps > 0 && !(params.turbulence_slow_correlation_time_s > 0))) {
    throw std::invalid_argument("B747ModelParams: sample time and correlation times must be > 0");
  }
  const aircraft::LinearModel lin = aircraft::linearize(model, data, trim.x, trim.u);
  const ReducedModel r = reduce(model, lin, params);
  const Eigen::Index slow = params.turbulence_slow_std_mps > 0 ? 1 : 0;
  const Eigen::Index n = r.A.rows(), na = n + kNumGust + slow, m = r.B.cols(), p = r.C.rows();

  // Turbulence as six first-order Gauss–Markov states (stationary σ, time constant τ): three
  // velocities that act through the air-relative velocity on the dynamics and on V, α, β, and
  // three rotary gusts that act on the moments; optionally a seventh, a slow u gust.
  const double tau = params.turbulence_correlation_time_s;
  const double tau_rate = params.turbulence_rate_correlation_time_s;
  Eigen::MatrixXd Ac = Eigen::MatrixXd::Zero(na, na), Bc = Eigen::MatrixXd::Zero(na, m);
  Eigen::MatrixXd Cc(p, na), Qc = Eigen::MatrixXd::Zero(na, na);
  Ac.topLeftCorner(n, n) = r.A;
  Ac.block(0, n, n, kNumGust) = r.G;
  for (Eigen::Index g = 0; g < kNumGust; ++g) Ac(n + g, n + g) = -1.0 / (g < kNumGustVelocities ? tau : tau_rate);
  Bc.topRows(n) = r.B;
  Cc.leftCols(n + kNumGust) << r.C, -r.C.middleCols(kLinU, kNumGustVelocities),
      Eigen::MatrixXd::Zero(p, kNumGust - kNumGustVelocities);
  for (Eigen::Index g = 0; g < kNumGust; ++g) {
    const bool velocity = g < kNumGustVelocities;
    const double sigma = velocity ? params.turbulence_std_mps : params.turbulence_rate_std_radps;
    Qc(n + g, n + g) = 2 * sigma * sigma / (velocity ? tau : tau_rate);
  }
  if (slow) {
    const Eigen::Index g = n + kNumGust;
    const double tau_slow = params.turbulence_slow_correlation_time_s, sigma = params.turbulence_slow_std_mps;
    Ac.block(0, g, n, 1) = r.G.col(kLinU);
    Ac(g, g) = -1.0 / tau_slow;
    Cc.col(g) = -r.C.col(kLinU);
    Qc(g, g) = 2 * sigma * sigma / tau_slow;
  }

  NominalModel nominal;
  const DiscreteSystem d = discretize_zoh(Ac, Bc, params.sample_time_s);
  nominal.A = d.A;
  nominal.B = d.B;
  nominal.C = Cc;
  nominal.Q = discretize_noise(Ac, Qc, params.sample_time_s);
  nominal.R = Eigen::MatrixXd::Zero(p, p);
  for (Eigen::Index i = 0; i < p; ++i) {
    const double sensor = params.sensor_noise_scale * aircraft::kTable2NoiseSigma[static_cast<std::size_t>(i)];
    const double model_error = params.output_model_error_std[static_cast<std::size_t>(i)];
    nominal.R(i, i) = sensor * sensor + model_error * model_error;
  }
  nominal.u_op = Eigen::Map<const Eigen::VectorXd>(trim.u.values.data(), m);
  const aircraft::Outputs y_trim = aircraft::true_outputs(aircraft::observe(model, data, trim.x.data()));
  nominal.y_op = Eigen::Map<const Eigen::VectorXd>(y_trim.values.data(), p);
  // Up to a minute of filtering from the process noise alone (2^9 samples at 10 Hz). The
  // classifier is sensitive to this horizon: 2^10 samples delayed the elevator lock of seed 1
  // from 25.6 to 95.5 s (docs/fdi.md).
  const int doublings = static_cast<int>(std::floor(std::log2(60 / params.sample_time_s)));
  nominal.P0 = filtered_covariance(nominal.A, nominal.C, nominal.Q, nominal.R, doublings);

  ModelSet set = build_fault_model_set(nominal, b747_faults(), params.faults, params.sample_time_s);
  if (params.exact_kinematics) {
    // The remainder acts on the rigid rows as an acceleration (a rate) held over the sample.
    constexpr Eigen::Index kRigid = 10;
    Eigen::MatrixXd injection = Eigen::MatrixXd::Zero(na, kRigid);
    injection.topRows(kRigid).setIdentity();
    set.remainder_input = Eigen::MatrixXd::Zero(set.num_states(), kRigid);
    set.remainder_input.topRows(na) = discretize_zoh(Ac, injection, params.sample_time_s).B;
    RigidState z0;
    for (Eigen::Index i = 0; i < kRigid; ++i) z0[i] = lin.operating_point[i < 9 ? i : kLinH];
    set.remainder = std::make_shared<RigidKinematics>(z0, data.mass);
  }
  set.wrapped_outputs = {static_cast<Eigen::Index>(aircraft::index(aircraft::Output::psi))};
  set.validate();
  return set;
}

}  // namespace b747::fdi
