#include "control/spc.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

namespace b747::control {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
// An input within this distance (scaled units) of a bound counts as "on the limit".
constexpr double kOnLimitTolerance = 1e-6;

void require(bool ok, const char* what) {
  if (!ok) throw std::invalid_argument(what);
}

Eigen::VectorXd to_vector(const std::vector<double>& v) {
  return Eigen::Map<const Eigen::VectorXd>(v.data(), static_cast<Eigen::Index>(v.size()));
}

// Q per scaled unit: (s·ỹ)ᵀ Q (s·ỹ) = ỹᵀ (s² Q) ỹ.
Eigen::VectorXd scaled_output_weight(int num_outputs, const SpcParams& params, const SpcOperatingPoint& op) {
  const auto l = static_cast<size_t>(num_outputs);
  require(params.output_weight.size() == l && op.y_scale.size() == l,
          "Spc: weights must have l (output) and m (input, input rate) entries");
  return to_vector(params.output_weight).cwiseProduct(to_vector(op.y_scale).cwiseAbs2());
}

}  // namespace

const char* to_string(SpcStatus status) {
  switch (status) {
    case SpcStatus::solved: return "solved";
    case SpcStatus::held_last_input: return "held_last_input";
  }
  return "unknown";
}

Spc::Spc(int num_inputs, int num_outputs, const SpcParams& params, const SpcOperatingPoint& op,
         QpSettings qp_settings)
    : m_(num_inputs),
      l_(num_outputs),
      p_(params.past_horizon),
      np_(params.prediction_horizon),
      nc_(params.control_horizon),
      q_(num_inputs + num_outputs),
      params_(params),
      predictor_(num_inputs, num_outputs, params),
      qp_settings_(qp_settings),
      q_w_(scaled_output_weight(num_outputs, params, op)),
      response_(num_inputs, num_outputs, params.prediction_horizon, params.control_horizon, q_w_),
      dead_test_(num_inputs, num_outputs, params.past_horizon, std::max(params.dead_input_window, 1)) {
  require(nc_ >= 1 && nc_ <= np_, "Spc: need 1 <= control_horizon <= prediction_horizon");
  require(op.u0.size() == static_cast<size_t>(m_) && op.u_scale.size() == static_cast<size_t>(m_) &&
              op.y0.size() == static_cast<size_t>(l_) && op.y_scale.size() == static_cast<size_t>(l_),
          "Spc: operating point sizes must be m (u0, u_scale) and l (y0, y_scale)");
  require(params.output_weight.size() == static_cast<size_t>(l_) &&
              params.input_weight.size() == static_cast<size_t>(m_) &&
              params.input_rate_weight.size() == static_cast<size_t>(m_),
          "Spc: weights must have l (output) and m (input, input rate) entries");
  require(params.slack_linear_weight >= 0.0 && params.slack_quadratic_weight > 0.0,
          "Spc: slack weights: linear >= 0, quadratic > 0");
  u0_ = to_vector(op.u0);
  su_ = to_vector(op.u_scale);
  y0_ = to_vector(op.y0);
  sy_ = to_vector(op.y_scale);
  require((su_.array() > 0.0).all() && (sy_.array() > 0.0).all(), "Spc: scales must be > 0");

  // Weights per scaled unit: (s·x̃)ᵀ W (s·x̃) = x̃ᵀ (s² W) x̃.
  r_w_ = to_vector(params.input_weight).cwiseProduct(su_.cwiseAbs2());
  rd_w_ = to_vector(params.input_rate_weight).cwiseProduct(su_.cwiseAbs2());
  require((q_w_.array() >= 0.0).all() && (r_w_.array() >= 0.0).all() && (rd_w_.array() >= 0.0).all(),
          "Spc: weights must be >= 0");

  const int nu = nc_ * m_;
  u_min_ = Eigen::VectorXd::Constant(m_, -kInf);
  u_max_ = Eigen::VectorXd::Constant(m_, kInf);
  du_min_ = Eigen::VectorXd::Constant(m_, -kInf);
  du_max_ = Eigen::VectorXd::Constant(m_, kInf);
  y_min_ = Eigen::VectorXd::Constant(l_, -kInf);
  y_max_ = Eigen::VectorXd::Constant(l_, kInf);

  hist_.setZero(p_ * q_);
  window_.setZero(p_ * q_);
  y_s_.setZero(l_);
  u_prev_.setZero(m_);
  y_hat_.setZero(l_);
  y_free_.setZero(np_ * l_);
  r_s_.setZero(np_ * l_);
  residual_.setZero(np_ * l_);
  lo_.setZero(nu);
  hi_.setZero(nu);
  u_s_.setZero(m_);
  u_phys_ = u0_;

  health_.innovation.setZero(l_);
  health_.input_effect.setZero(m_);
  health_.limit_fraction.setZero(m_);
  health_.dead_evidence.setZero(m_);
  health_.dead.setZero(m_);
  dead_value_.setZero(m_);
  live_.setZero(m_);
  find_live_inputs();
  allocate_qp();
}

void Spc::find_live_inputs() {
  m_live_ = 0;
  for (int i = 0; i < m_; ++i)
    if (!health_.dead(i)) live_(m_live_++) = i;
}

// Buffers for the largest QP (every input live) and a solver per number of dead inputs the
// test may declare, so that a declaration changes the QP without allocating.
// Everything is built aside and then moved in, so a failed allocation leaves the QP as it was.
void Spc::allocate_qp() {
  const int nu = nc_ * m_, k = static_cast<int>(bounded_outputs_.size());
  const int ns = params_.slack_per_output && k > 0 ? k : 1;
  // the lower output bounds are the QP's mirrors of the upper ones, not rows of A
  const int nx = nu + ns, rows = 4 * nu + ns + 2 * np_ * k, matrix_rows = rows - np_ * k;
  const int max_dead = params_.dead_input_window > 0 ? std::clamp(params_.dead_input_max, 0, m_) : 0;
  std::vector<DenseQp> qps;
  qps.reserve(static_cast<std::size_t>(max_dead) + 1);
  for (int dead = 0; dead <= max_dead; ++dead) {
    const int live_moves = nc_ * (m_ - dead);
    qps.emplace_back(live_moves + ns, 4 * live_moves + ns + 2 * np_ * k, qp_settings_, QpMirror{np_ * k, live_moves});
  }
  Eigen::MatrixXd H_const = Eigen::MatrixXd::Zero(nx, nx), H = H_const, A = Eigen::MatrixXd::Zero(matrix_rows, nx);
  Eigen::VectorXd g = Eigen::VectorXd::Zero(nx), b = Eigen::VectorXd::Zero(rows);
  qps_.swap(qps);
  H_const_.swap(H_const);
  H_.swap(H);
  A_.swap(A);
  g_.swap(g);
  b_.swap(b);
  ns_ = ns;
  layout_qp();
}

// Constant parts of the QP for the live inputs and the output bounds. x = [ū (N_c·m_live); ε],
// one slack shared by every output bound, or one per bounded output (slack_per_output: a bound
// that cannot be kept then does not relax the others). A dead input has no moves: it is held.
void Spc::layout_qp() {
  const int ml = m_live_, nu = nc_ * ml, k = static_cast<int>(bounded_outputs_.size());
  const int nx = nu + ns_, rows = 4 * nu + ns_ + 2 * np_ * k;

  // Constant part of the Hessian: R on the N_c moves, S_Δᵀ R^Δ S_Δ (block tridiagonal), ρ₂.
  auto H0 = H_const_.topLeftCorner(nx, nx);
  H0.setZero();
  for (int c = 0; c < nc_; ++c) {
    for (int j = 0; j < ml; ++j) {
      const int a = c * ml + j, i = live_(j);
      H0(a, a) = r_w_(i) + (c + 1 < nc_ ? 2.0 : 1.0) * rd_w_(i);
      if (c + 1 < nc_) {
        H0(a + ml, a) = -rd_w_(i);
        H0(a, a + ml) = -rd_w_(i);
      }
    }
  }
  for (int s = 0; s < ns_; ++s) H0(nu + s, nu + s) = params_.slack_quadratic_weight;
  H_.topLeftCorner(nx, nx) = H0;
  g_.head(nu).setZero();
  g_.segment(nu, ns_).setConstant(params_.slack_linear_weight);

  // Rows (eqs. 27-28): u ≤ hi, −u ≤ −lo, S_Δū ≤ Δu_max + E u_prev, −S_Δū ≤ −Δu_min − E u_prev,
  // −ε ≤ 0, then [G −E] ≤ y_max − y_free for the bounded outputs (E picks each row's slack), whose
  // mirrors [−G −E] ≤ −y_min + y_free the QP forms itself. Only G changes from step to step.
  auto A = A_.topLeftCorner(rows - np_ * k, nx);
  A.setZero();
  for (int a = 0; a < nu; ++a) {
    A(a, a) = 1.0;
    A(nu + a, a) = -1.0;
    A(2 * nu + a, a) = 1.0;
    A(3 * nu + a, a) = -1.0;
    if (a >= ml) {
      A(2 * nu + a, a - ml) = -1.0;
      A(3 * nu + a, a - ml) = 1.0;
    }
  }
  for (int s = 0; s < ns_; ++s) A(4 * nu + s, nu + s) = -1.0;
  for (int r = 0; r < np_; ++r)
    for (int c = 0; c < k; ++c) A(4 * nu + ns_ + r * k + c, nu + (ns_ > 1 ? c : 0)) = -1.0;
  b_.head(rows).setConstant(kInf);
  b_.segment(4 * nu, ns_).setZero();
  response_.set_live_inputs(live_.head(ml));
}

void Spc::initialise(const Eigen::Ref<const Eigen::MatrixXd>& u, const Eigen::Ref<const Eigen::MatrixXd>& y) {
  require(u.rows() == m_ && y.rows() == l_ && u.cols() == y.cols(), "Spc::initialise: u is m × N, y is l × N");
  const Eigen::MatrixXd u_scaled = (u.colwise() - u0_).array().colwise() / su_.array();
  const Eigen::MatrixXd y_scaled = (y.colwise() - y0_).array().colwise() / sy_.array();
  predictor_.initialise(u_scaled, y_scaled);
  reset();
}

void Spc::initialise_from_factor(const Eigen::Ref<const Eigen::MatrixXd>& R, double effective_samples) {
  predictor_.initialise_from_factor(R, effective_samples);
  reset();
}

void Spc::reset() {
  hist_.setZero();
  u_prev_.setZero();
  u_s_.setZero();
  u_phys_ = u0_;
  real_samples_ = 0;
  gate_closed_for_ = 0;
  dead_test_armed_ = false;
  health_.dead.setZero();
  dead_test_.clear();
  find_live_inputs();
  layout_qp();
  for (DenseQp& qp : qps_) qp.clear_warm_start();
}

void Spc::reset(const Eigen::Ref<const Eigen::MatrixXd>& u_past, const Eigen::Ref<const Eigen::MatrixXd>& y_past) {
  require(u_past.rows() == m_ && y_past.rows() == l_ && u_past.cols() == p_ && y_past.cols() == p_,
          "Spc::reset: u_past is m × p, y_past is l × p");
  reset();
  for (int s = 0; s < p_; ++s) {
    hist_.segment(s * q_, m_) = (u_past.col(s) - u0_).cwiseQuotient(su_);
    hist_.segment(s * q_ + m_, l_) = (y_past.col(s) - y0_).cwiseQuotient(sy_);
  }
  u_prev_ = hist_.segment((p_ - 1) * q_, m_);
  u_s_ = u_prev_;
  u_phys_ = u_past.col(p_ - 1);
  real_samples_ = p_;
  gate_closed_for_ = params_.learning_delay;
  dead_test_armed_ = params_.dead_input_window > 0;
}

void Spc::set_input_limits(const Eigen::Ref<const Eigen::VectorXd>& u_min,
                           const Eigen::Ref<const Eigen::VectorXd>& u_max,
                           const Eigen::Ref<const Eigen::VectorXd>& rate_min,
                           const Eigen::Ref<const Eigen::VectorXd>& rate_max) {
  require(u_min.size() == m_ && u_max.size() == m_ && rate_min.size() == m_ && rate_max.size() == m_,
          "Spc::set_input_limits: sizes m");
  require((u_min.array() <= u_max.array()).all(), "Spc::set_input_limits: u_min <= u_max");
  require((rate_min.array() <= 0.0).all() && (rate_max.array() >= 0.0).all(),
          "Spc::set_input_limits: rate_min <= 0 <= rate_max (holding must be allowed)");
  u_min_ = (u_min - u0_).cwiseQuotient(su_);
  u_max_ = (u_max - u0_).cwiseQuotient(su_);
  du_min_ = rate_min.cwiseQuotient(su_);
  du_max_ = rate_max.cwiseQuotient(su_);
  dead_test_.set_travel(u_min_, u_max_);
}

void Spc::set_output_limits(const Eigen::Ref<const Eigen::VectorXd>& y_min,
                            const Eigen::Ref<const Eigen::VectorXd>& y_max) {
  require(y_min.size() == l_ && y_max.size() == l_, "Spc::set_output_limits: sizes l");
  require((y_min.array() <= y_max.array()).all(), "Spc::set_output_limits: y_min <= y_max");
  y_min_ = (y_min - y0_).cwiseQuotient(sy_);
  y_max_ = (y_max - y0_).cwiseQuotient(sy_);
  // An output without bounds would give rows that can never bind but cost every QP iteration a
  // product; one bounded on one side only gets b = +∞ on the other, which the QP skips.
  std::vector<int> bounded;
  for (int o = 0; o < l_; ++o)
    if (std::isfinite(y_min_(o)) || std::isfinite(y_max_(o))) bounded.push_back(o);
  bounded_outputs_ = Eigen::Map<const Eigen::VectorXi>(bounded.data(), static_cast<Eigen::Index>(bounded.size()));
  response_.set_bounded_outputs(bounded_outputs_);
  allocate_qp();
}

void Spc::set_applied_input(const Eigen::Ref<const Eigen::VectorXd>& u_applied) {
  require(u_applied.size() == m_, "Spc::set_applied_input: size m");
  u_prev_ = (u_applied - u0_).cwiseQuotient(su_);
  hist_.segment((p_ - 1) * q_, m_) = u_prev_;
}

void Spc::learn(const Eigen::Ref<const Eigen::VectorXd>& y_scaled) {
  report_.input_declared_dead = -1;
  report_.predictor_updated = false;
  report_.predictor_rejected = false;
  if (real_samples_ >= p_) {
    predictor_.predict_one(hist_, y_hat_);
    health_.innovation = y_scaled - y_hat_;
    health_.innovation_normalised = predictor_.normalised_innovation(health_.innovation);
    if (dead_test_armed_) test_dead_inputs(health_.innovation);
    if (params_.learning_gate_innovation > 0.0 && health_.innovation_normalised > params_.learning_gate_innovation)
      gate_closed_for_ = params_.learning_gate_hold;
    const bool gate_open = gate_closed_for_ == 0;
    if (gate_closed_for_ > 0) --gate_closed_for_;
    if (learning_ && gate_open) {
      report_.predictor_updated = true;
      report_.predictor_rejected = !predictor_.update(hist_, y_scaled);
      ++health_.updates;
    }
  }
  health_.min_diag_r11 = predictor_.min_diag_r11();
  health_.cond_estimate_r11 = predictor_.cond_estimate_r11();
  health_.growth_ratio = predictor_.growth_ratio();
  health_.effective_samples = predictor_.effective_samples();
  health_.rejected_predictors = predictor_.rejected_count();
  health_.floor_folds = predictor_.floor_folds();
  health_.ridge_folds = predictor_.ridge_folds();
  predictor_.input_effect(health_.input_effect);
}

// The strongest evidence decides. For an input still acting it declares it dead; for one
// already held it moves the held value to where the data now put it (a surface blown back as
// the speed grows). Either way the window restarts: its terms were computed with the old
// regressor.
void Spc::test_dead_inputs(const Eigen::Ref<const Eigen::VectorXd>& innovation) {
  dead_test_.add(predictor_, hist_, innovation);
  health_.dead_evidence = dead_test_.evidence();
  if (!dead_test_.full()) return;
  const bool may_declare = health_.dead.sum() < params_.dead_input_max;
  int i = -1;
  for (int k = 0; k < m_; ++k)
    if ((may_declare || health_.dead(k)) && (i < 0 || dead_test_.evidence()(k) > dead_test_.evidence()(i))) i = k;
  if (i < 0) return;
  const double evidence = dead_test_.evidence()(i);
  // a new declaration must also explain a share of the window's innovation energy
  if (evidence < params_.dead_input_evidence ||
      (!health_.dead(i) && evidence < params_.dead_input_share * dead_test_.innovation_energy()))
    return;
  if (!health_.dead(i)) report_.input_declared_dead = i;
  hold_dead_input(i, dead_test_.estimate()(i));
  dead_test_.clear();
}

// From now on input i is c in the regressor (where the data say it sits) and over the horizon:
// it leaves the QP's variables.
void Spc::hold_dead_input(int i, double value) {
  if (!health_.dead(i)) {
    health_.dead(i) = 1;
    find_live_inputs();
    layout_qp();
    qp().clear_warm_start();
  }
  dead_value_(i) = value;
  for (int s = 0; s < p_; ++s) hist_(s * q_ + i) = value;
  u_prev_(i) = value;
}

void Spc::push_sample(const Eigen::Ref<const Eigen::VectorXd>& u_scaled,
                      const Eigen::Ref<const Eigen::VectorXd>& y_scaled) {
  double* data = hist_.data();
  std::copy(data + q_, data + p_ * q_, data);  // shift left by one sample (forward copy)
  hist_.segment((p_ - 1) * q_, m_) = u_scaled;
  hist_.segment((p_ - 1) * q_ + m_, l_) = y_scaled;
  u_prev_ = u_scaled;
  real_samples_ = std::min(real_samples_ + 1, p_);
}

// The u box for each move, widened where the rate limits cannot reach it from u_{t−1} (a fault
// may shrink the box around an input that is outside it): the move then goes toward the box as
// fast as the rate allows. This keeps the hard part of the QP feasible at O(N_c·m) cost.
void Spc::bound_moves() {
  report_.limits_relaxed = false;
  for (int k = 0; k < nc_; ++k)
    for (int j = 0; j < m_live_; ++j) {
      const int i = live_(j);
      const double reach_lo = u_prev_(i) + (k + 1) * du_min_(i);
      const double reach_hi = u_prev_(i) + (k + 1) * du_max_(i);
      const double lo = std::min(u_min_(i), reach_hi);
      const double hi = std::max(u_max_(i), reach_lo);
      if (lo < u_min_(i) || hi > u_max_(i)) report_.limits_relaxed = true;
      lo_(k * m_live_ + j) = lo;
      hi_(k * m_live_ + j) = hi;
    }
  if (report_.limits_relaxed) ++health_.relaxed_limits;
}

void Spc::build_qp() {
  const int ml = m_live_, nu = nc_ * ml;
  response_.set_markov(predictor_.markov());
  // A dead input is held at its value over the horizon: its response is part of the free one.
  for (int i = 0; i < m_; ++i)
    if (health_.dead(i)) y_free_ += dead_value_(i) * response_.step_response().col(i);
  residual_ = y_free_ - r_s_;
  // eq. 23 in ½xᵀHx + gᵀx form; DenseQp reads the lower triangle of H.
  response_.add_gram(H_const_.topLeftCorner(nu, nu), H_.topLeftCorner(nu, nu));
  response_.weighted_gradient(residual_, g_.head(nu));
  for (int j = 0; j < ml; ++j) g_(j) -= rd_w_(live_(j)) * u_prev_(live_(j));

  bound_moves();
  b_.segment(0, nu) = hi_.head(nu);
  b_.segment(nu, nu) = -lo_.head(nu);
  for (int k = 0; k < nc_; ++k)
    for (int j = 0; j < ml; ++j) {
      const int i = live_(j);
      b_(2 * nu + k * ml + j) = du_max_(i) + (k == 0 ? u_prev_(i) : 0.0);
      b_(3 * nu + k * ml + j) = -du_min_(i) - (k == 0 ? u_prev_(i) : 0.0);
    }

  // [G −E] ≤ y_max − y_free and its mirror [−G −E] ≤ y_free − y_min on the bounded outputs; an
  // unbounded side gets b = +∞ and the QP skips its row. G is written by columns (contiguous copies).
  const int k = static_cast<int>(bounded_outputs_.size());
  if (k == 0) return;
  const int hi0 = 4 * nu + ns_, lo0 = hi0 + np_ * k;
  response_.write_band(A_.block(hi0, 0, np_ * k, nu));
  for (int r = 0; r < np_; ++r)
    for (int c = 0; c < k; ++c) {
      const int o = bounded_outputs_(c);
      b_(hi0 + r * k + c) = y_max_(o) - y_free_(r * l_ + o);
      b_(lo0 + r * k + c) = y_free_(r * l_ + o) - y_min_(o);
    }
}

void Spc::plan() {
  window_.head((p_ - 1) * q_) = hist_.tail((p_ - 1) * q_);
  window_.segment((p_ - 1) * q_ + m_, l_) = y_s_;
  predictor_.free_response(window_, y_free_);
  build_qp();
  DenseQp& qp = this->qp();
  const int nx = qp.num_variables();
  const QpStatus status = qp.solve(H_.topLeftCorner(nx, nx), g_.head(nx), A_.topLeftCorner(qp.num_matrix_rows(), nx),
                                   b_.head(qp.num_constraints()));
  report_.qp_status = status;
  report_.qp_iterations = qp.iterations();
  // the dead inputs sit where they are held (observe() may have put the applied value here)
  for (int i = 0; i < m_; ++i)
    if (health_.dead(i)) u_s_(i) = dead_value_(i);
  if (status == QpStatus::solved) {
    report_.status = SpcStatus::solved;
    const auto& x = qp.solution();
    for (int j = 0; j < m_live_; ++j) u_s_(live_(j)) = x(j);
    report_.slack = x.tail(ns_).maxCoeff();
  } else {
    report_.status = SpcStatus::held_last_input;
    report_.slack = 0.0;
    ++health_.qp_failures;
    for (int j = 0; j < m_live_; ++j) u_s_(live_(j)) = std::clamp(u_prev_(live_(j)), lo_(j), hi_(j));
  }
}

Eigen::VectorXd Spc::predicted_outputs() const {
  Eigen::VectorXd y = y_free_;  // with the dead inputs' response
  if (report_.status == SpcStatus::solved) {
    response_.add_response(qp().solution().head(qp().num_variables() - ns_), y);
  } else {
    // u_s held from t on: ŷ_{t+r} = y_free + S_r u_s.
    for (int j = 0; j < m_live_; ++j) y += u_s_(live_(j)) * response_.step_response().col(live_(j));
  }
  for (int r = 0; r < np_; ++r) y.segment(r * l_, l_) = y0_ + sy_.cwiseProduct(y.segment(r * l_, l_));
  return y;
}

Eigen::MatrixXd Spc::planned_moves() const {
  Eigen::MatrixXd moves = u_s_.replicate(1, nc_);  // the held input, or the dead inputs' values
  if (report_.status == SpcStatus::solved) {
    const Eigen::VectorXd& x = qp().solution();
    for (int k = 0; k < nc_; ++k)
      for (int j = 0; j < m_live_; ++j) moves(live_(j), k) = x(k * m_live_ + j);
  }
  return (moves.array().colwise() * su_.array()).colwise() + u0_.array();
}

void Spc::note_limit_usage() {
  const double keep = 1.0 - 1.0 / params_.limit_usage_memory;
  for (int i = 0; i < m_; ++i) {
    const bool on_limit = u_s_(i) >= u_max_(i) - kOnLimitTolerance || u_s_(i) <= u_min_(i) + kOnLimitTolerance;
    health_.limit_fraction(i) = keep * health_.limit_fraction(i) + (1.0 - keep) * (on_limit ? 1.0 : 0.0);
  }
}

const Eigen::VectorXd& Spc::step(const Eigen::Ref<const Eigen::VectorXd>& y_meas,
                                 const Eigen::Ref<const Eigen::VectorXd>& r) {
  require(r.size() == l_, "Spc::step: reference of size l");
  r_s_.head(l_) = (r - y0_).cwiseQuotient(sy_);  // scaled once, copied to the other N_p − 1 steps
  for (int k = 1; k < np_; ++k) r_s_.segment(k * l_, l_) = r_s_.head(l_);
  return run_step(y_meas);
}

const Eigen::VectorXd& Spc::step_preview(const Eigen::Ref<const Eigen::VectorXd>& y_meas,
                                         const Eigen::Ref<const Eigen::MatrixXd>& r_future) {
  require(r_future.rows() == l_ && r_future.cols() == np_, "Spc::step_preview: reference is l × N_p");
  for (int k = 0; k < np_; ++k) r_s_.segment(k * l_, l_) = (r_future.col(k) - y0_).cwiseQuotient(sy_);
  return run_step(y_meas);
}

const Eigen::VectorXd& Spc::run_step(const Eigen::Ref<const Eigen::VectorXd>& y_meas) {
  if (!predictor_.initialised()) throw std::logic_error("Spc::step before initialise");
  require(y_meas.size() == l_, "Spc::step: measurement of size l");
  y_s_ = (y_meas - y0_).cwiseQuotient(sy_);
  learn(y_s_);
  plan();
  push_sample(u_s_, y_s_);
  note_limit_usage();
  ++health_.steps;
  u_phys_ = u0_ + su_.cwiseProduct(u_s_);
  return u_phys_;
}

void Spc::observe(const Eigen::Ref<const Eigen::VectorXd>& y_meas, const Eigen::Ref<const Eigen::VectorXd>& u_applied) {
  if (!predictor_.initialised()) throw std::logic_error("Spc::observe before initialise");
  require(y_meas.size() == l_ && u_applied.size() == m_, "Spc::observe: sizes l and m");
  y_s_ = (y_meas - y0_).cwiseQuotient(sy_);
  learn(y_s_);
  u_s_ = (u_applied - u0_).cwiseQuotient(su_);
  push_sample(u_s_, y_s_);
  u_phys_ = u_applied;
}

}  // namespace b747::control
