#include "aircraft/dryden.h"

#include <Eigen/Cholesky>
#include <Eigen/LU>
#include <algorithm>
#include <numbers>

#include "random.h"

namespace b747::aircraft {

namespace {

constexpr double kPi = std::numbers::pi;
// Below this the frozen-field time constants L/V blow up; the airliner never gets there in
// flight, and the field is then effectively frozen anyway.
constexpr double kMinAirspeedMps = 1.0;

// Stationary covariance of (x1, x2, z): the unit second-order cascade of dryden_filters.h and
// the lag z = y / (1 + tau_rate s) of its output y, from the continuous Lyapunov equation
// A P + P A' + B B' = 0 solved through its Kronecker form.
Eigen::Matrix3d rate_channel_covariance(double tau_s, double tau_rate_s) {
  const double c1 = std::numbers::sqrt3 / std::numbers::sqrt2;
  const double c2 = (1.0 - std::numbers::sqrt3) / std::numbers::sqrt2;
  Eigen::Matrix3d A;
  A << -1.0 / tau_s, 0.0, 0.0,                                   //
      1.0 / tau_s, -1.0 / tau_s, 0.0,                            //
      c1 / tau_rate_s, c2 / tau_rate_s, -1.0 / tau_rate_s;
  Eigen::Matrix3d BBt = Eigen::Matrix3d::Zero();
  BBt(0, 0) = 2.0 / tau_s;
  Eigen::Matrix<double, 9, 9> K;
  const Eigen::Matrix3d I = Eigen::Matrix3d::Identity();
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      // vec(A P + P A') = (I (x) A + A (x) I) vec(P), column-major vec
      K.block<3, 3>(3 * j, 3 * i) = I(j, i) * A + A(j, i) * I;
    }
  }
  const Eigen::Matrix<double, 9, 1> vec_q = Eigen::Map<const Eigen::Matrix<double, 9, 1>>(BBt.data());
  const Eigen::Matrix<double, 9, 1> vec_p = K.partialPivLu().solve(-vec_q);
  const Eigen::Matrix3d P = Eigen::Map<const Eigen::Matrix3d>(vec_p.data());
  return 0.5 * (P + P.transpose());
}

}  // namespace

DrydenTurbulence::DrydenTurbulence(const TurbulenceParams& params, double wingspan_m,
                                   double dt_s, std::uint64_t run_seed)
    : params_(params),
      wingspan_m_(wingspan_m),
      dt_s_(dt_s),
      seed_(derive_seed(run_seed, RandomStream::turbulence)),
      engine_(seed_) {}

void DrydenTurbulence::reset() {
  engine_.seed(seed_);
  started_ = false;
  scales_ = {};
  sigma_p_radps_ = 0;
  x_u_ = x_p_ = z_q_ = z_r_ = 0;
  x_v_.setZero();
  x_w_.setZero();
}

void DrydenTurbulence::draw_stationary_state(double tau_v_s, double tau_w_s, double tau_q_s,
                                             double tau_r_s) {
  const auto n0 = normal_pair(engine_);
  const auto n1 = normal_pair(engine_);
  const auto n2 = normal_pair(engine_);
  const auto n3 = normal_pair(engine_);
  x_u_ = n0[0];
  x_p_ = n0[1];
  const Eigen::Matrix3d Lv = rate_channel_covariance(tau_v_s, tau_r_s).llt().matrixL();
  const Eigen::Vector3d sv = Lv * Eigen::Vector3d(n1[0], n1[1], n2[0]);
  const Eigen::Matrix3d Lw = rate_channel_covariance(tau_w_s, tau_q_s).llt().matrixL();
  const Eigen::Vector3d sw = Lw * Eigen::Vector3d(n2[1], n3[0], n3[1]);
  x_v_ = sv.head<2>();
  z_r_ = sv[2];
  x_w_ = sw.head<2>();
  z_q_ = sw[2];
  started_ = true;
}

namespace {

Eigen::Vector2d advance(const SecondOrderStep& s, const Eigen::Vector2d& x, double e1,
                        double e2) {
  return {s.a * x[0] + s.l11 * e1, s.aU * x[0] + s.a * x[1] + s.l21 * e1 + s.l22 * e2};
}

}  // namespace

Gust DrydenTurbulence::step(double V_tas_mps, double h_agl_m) {
  if (params_.intensity == TurbulenceIntensity::off) return {};
  const double V = std::max(V_tas_mps, kMinAirspeedMps);
  const double b = wingspan_m_;
  scales_ = dryden_scales(params_.intensity, h_agl_m);
  sigma_p_radps_ = dryden_sigma_p_radps(scales_.sigma_w_mps, scales_.L_w_m, b);
  const double tau_u = scales_.L_u_m / V, tau_v = scales_.L_v_m / V, tau_w = scales_.L_w_m / V;
  const double tau_pq = 4.0 * b / (kPi * V), tau_r = 3.0 * b / (kPi * V);
  if (!started_) draw_stationary_state(tau_v, tau_w, tau_pq, tau_r);

  // q_g = -(s/V)/(1 + tau_q s) w_g = -(1/(V tau_q)) (w_g - w_g/(1 + tau_q s)), 1/(V tau_q) =
  // pi/(4b); likewise r_g with +pi/(3b).
  const double y_v = second_order_output(x_v_[0], x_v_[1]);
  const double y_w = second_order_output(x_w_[0], x_w_[1]);
  Gust g;
  g.velocity_b_mps = {scales_.sigma_u_mps * x_u_, scales_.sigma_v_mps * y_v,
                      scales_.sigma_w_mps * y_w};
  g.rates_b_radps = {sigma_p_radps_ * x_p_,
                     -scales_.sigma_w_mps * kPi / (4.0 * b) * (y_w - z_q_),
                     scales_.sigma_v_mps * kPi / (3.0 * b) * (y_v - z_r_)};

  const auto n0 = normal_pair(engine_);
  const auto n1 = normal_pair(engine_);
  const auto n2 = normal_pair(engine_);
  const FirstOrderStep fu = first_order_step(dt_s_ / tau_u);
  const FirstOrderStep fp = first_order_step(dt_s_ / tau_pq);
  x_u_ = fu.a * x_u_ + fu.b * n0[0];
  x_p_ = fp.a * x_p_ + fp.b * n0[1];
  x_v_ = advance(second_order_step(dt_s_ / tau_v), x_v_, n1[0], n1[1]);
  x_w_ = advance(second_order_step(dt_s_ / tau_w), x_w_, n2[0], n2[1]);
  const LagHoldStep lq = lag_hold_step(dt_s_ / tau_pq);
  const LagHoldStep lr = lag_hold_step(dt_s_ / tau_r);
  z_q_ = lq.a * z_q_ + lq.b0 * y_w + lq.b1 * second_order_output(x_w_[0], x_w_[1]);
  z_r_ = lr.a * z_r_ + lr.b0 * y_v + lr.b1 * second_order_output(x_v_[0], x_v_[1]);
  return g;
}

}  // namespace b747::aircraft
