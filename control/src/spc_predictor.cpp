#include "control/spc_predictor.h"

#include <Eigen/Householder>
#include <Eigen/QR>
#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "spc_kernels.h"

namespace b747::control {

namespace {

void require(bool ok, const char* what) {
  if (!ok) throw std::invalid_argument(what);
}

// √(a² + b²) without the overflow or underflow of the squares (a forgotten direction of R11 can
// reach 1e-200); the plain form is the common case.
double plane_norm(double a, double b) {
  const double r = std::sqrt(a * a + b * b);
  return r > 1e-150 && r < 1e150 ? r : std::hypot(a, b);
}

}  // namespace

SpcPredictor::SpcPredictor(int num_inputs, int num_outputs, const SpcParams& params)
    : m_(num_inputs),
      l_(num_outputs),
      p_(params.past_horizon),
      np_(params.prediction_horizon),
      q_(num_inputs + num_outputs),
      nr_(params.past_horizon * (num_inputs + num_outputs) + (params.estimate_offset ? 1 : 0)),
      n_(nr_ + num_outputs),
      params_(params) {
  require(m_ >= 1 && l_ >= 1, "SpcPredictor: need at least one input and one output");
  require(p_ >= 1 && np_ >= 1, "SpcPredictor: past and prediction horizons must be >= 1");
  require(params.forgetting > 0.0 && params.forgetting <= 1.0, "SpcPredictor: forgetting in (0, 1]");
  require(params.prior_floor >= 0.0 && params.ridge >= 0.0, "SpcPredictor: floors must be >= 0");
  require(params.growth_ratio_max >= 1.0, "SpcPredictor: growth_ratio_max must be >= 1");
  gain_rows_ = 1 + (params.prior_floor > 0.0 ? 1 : 0) + (params.ridge > 0.0 ? 1 : 0);
  W_.setZero(n_ + gain_rows_, n_ + 1);
  gain_.setZero(nr_, gain_rows_);
  innovations_.setZero(l_, gain_rows_);
  R0_.setZero(n_, n_);
  xiT_.setZero(nr_, l_);
  xi_.setZero(detail::padded_rows(l_), nr_);
  theta_y_.setZero(detail::padded_rows(l_), p_ * l_);
  theta_y_accepted_.setZero(detail::padded_rows(l_), p_ * l_);
  h_work_.setZero(np_ * l_, m_);
  markov_candidate_.setZero(np_ * l_, m_);
  markov_.setZero(np_ * l_, m_);
  y_future_.setZero((np_ + 1) * l_);
  solve_work_.setZero(l_);
  padded_work_.setZero(detail::padded_rows(l_));
}

void SpcPredictor::initialise(const Eigen::Ref<const Eigen::MatrixXd>& u,
                              const Eigen::Ref<const Eigen::MatrixXd>& y) {
  require(u.rows() == m_ && y.rows() == l_ && u.cols() == y.cols(),
          "SpcPredictor::initialise: u is m × N and y is l × N");
  const Eigen::Index j = u.cols() - p_;
  require(j >= n_, "SpcPredictor::initialise: need j = N − p >= factor_size() columns");
  // Rows of Mᵀ are the data columns φ_k, k = p … p+j−1 (eqs. 6-7); M = R Q ⇔ Mᵀ = Qᵀ Rᵀ.
  Eigen::MatrixXd Mt(j, n_);
  for (Eigen::Index k = 0; k < j; ++k) {
    for (int s = 0; s < p_; ++s) {
      Mt.row(k).segment(s * q_, m_) = u.col(k + s).transpose();
      Mt.row(k).segment(s * q_ + m_, l_) = y.col(k + s).transpose();
    }
    if (params_.estimate_offset) Mt(k, nr_ - 1) = 1.0;
    Mt.row(k).tail(l_) = y.col(k + p_).transpose();
  }
  Eigen::HouseholderQR<Eigen::MatrixXd> qr(Mt);
  Eigen::MatrixXd R = qr.matrixQR().topRows(n_).triangularView<Eigen::Upper>().transpose();
  initialise_from_factor(R, static_cast<double>(j));
}

void SpcPredictor::initialise_from_factor(const Eigen::Ref<const Eigen::MatrixXd>& R,
                                          double effective_samples) {
  require(R.rows() == n_ && R.cols() == n_, "SpcPredictor: factor must be factor_size() square");
  require(effective_samples > 0.0, "SpcPredictor: effective_samples must be > 0");
  W_.setZero();
  W_.topLeftCorner(n_, n_) = R.triangularView<Eigen::Lower>();
  open_gains_ = 0;
  // Column signs are free (R Q = (R S)(S Q) for a diagonal S = ±1); keep the diagonal ≥ 0.
  for (int c = 0; c < n_; ++c)
    if (W_(c, c) < 0.0) W_.col(c) *= -1.0;
  R0_ = factor();
  n_eff_ = effective_samples;
  prior_index_ = 0;
  ridge_index_ = 0;
  initialised_ = true;
  fit(true);
}

void SpcPredictor::set_prior_factor(const Eigen::Ref<const Eigen::MatrixXd>& R0) {
  require(R0.rows() == n_ && R0.cols() == n_, "SpcPredictor: prior factor must be n × n");
  R0_ = R0.triangularView<Eigen::Lower>();
}

void SpcPredictor::build_column(const Eigen::Ref<const Eigen::VectorXd>& past_window,
                                const Eigen::Ref<const Eigen::VectorXd>& y) {
  auto phi = W_.col(n_).head(n_);
  phi.head(p_ * q_) = past_window;
  if (params_.estimate_offset) phi(nr_ - 1) = 1.0;
  phi.tail(l_) = y;
}

void SpcPredictor::open_gain_row() {
  const auto phi = W_.col(n_).head(n_);
  auto e = innovations_.col(open_gains_);
  e = phi.tail(l_);
  e.noalias() -= xiT_.transpose() * phi.head(nr_);
  auto last = W_.col(n_).tail(gain_rows_);
  last.setZero();  // the rows opened before keep only their first n entries
  last(open_gains_++) = 1.0;
}

// [scale·R | x] Ω = [R⁺ | 0]: rotation j mixes column j with x to zero x_j. R is lower
// triangular and x_i = 0 for i < first, so rotation j only touches rows j … n−1 (and the gain
// rows: an open row [aᵀ 0] becomes [aᵀ 0] Ω, whose first n entries are R⁺⁻¹ R a, and e_nᵀ
// becomes the last row of Ω, R⁺⁻¹ x, since [scale·R | x] = [R⁺ | 0] Ωᵀ).
void SpcPredictor::sweep(int first, double scale) {
  const Eigen::Index rows = W_.rows();
  for (int j = first; j < n_; ++j) {
    double* u = &W_(j, j);
    double* v = &W_(j, n_);
    const Eigen::Index below = rows - j - 1;
    if (v[0] == 0.0) {
      if (scale != 1.0) W_.col(j).tail(below + 1) *= scale;
      continue;
    }
    // c = a/r, s = b/r with [a b] = [scale·R_jj x_j] gives [a b]·[c −s; s c] = [r 0], r ≥ 0.
    const double a = scale * u[0], b = v[0];
    const double r = plane_norm(a, b);
    detail::rotate_pair(u + 1, v + 1, below, a / r, b / r, scale);
    u[0] = r;
    v[0] = 0.0;
  }
}

void SpcPredictor::fold_prior() {
  const int i = prior_index_;
  prior_index_ = (prior_index_ + 1) % n_;
  const double w = std::sqrt(params_.prior_floor * (1.0 - params_.forgetting) * n_);
  if (w == 0.0) return;
  auto x = W_.col(n_).head(n_);
  x.head(i).setZero();
  x.tail(n_ - i) = w * R0_.col(i).tail(n_ - i);
  open_gain_row();
  sweep(i, 1.0);
  ++floor_folds_;
}

void SpcPredictor::fold_ridge() {
  const int i = ridge_index_;
  ridge_index_ = (ridge_index_ + 1) % nr_;
  const double w = std::sqrt(params_.ridge * (1.0 - params_.forgetting) * nr_);
  if (w == 0.0) return;
  W_.col(n_).head(n_).setZero();
  W_(i, n_) = w;
  open_gain_row();
  sweep(i, 1.0);
  ++ridge_folds_;
}

void SpcPredictor::absorb(const Eigen::Ref<const Eigen::VectorXd>& past_window,
                          const Eigen::Ref<const Eigen::VectorXd>& y) {
  if (!initialised_) throw std::logic_error("SpcPredictor::absorb before initialise");
  require(past_window.size() == p_ * q_ && y.size() == l_, "SpcPredictor::absorb: sizes");
  W_.bottomRows(gain_rows_).setZero();
  build_column(past_window, y);
  open_gain_row();
  sweep(0, std::sqrt(params_.forgetting));
  n_eff_ = params_.forgetting * n_eff_ + 1.0;
  if (params_.prior_floor > 0.0) fold_prior();
  if (params_.ridge > 0.0) fold_ridge();
  update_xi();
}

// With S = R11R11ᵀ and the columns φ_c, y_c of one update, S⁺ = λS + Σ φ_cφ_cᵀ and
// Ξ₀⁺S⁺ = λΞ₀S + Σ y_cφ_cᵀ, so Ξ₀⁺ = Ξ₀ + Σ e_c k_cᵀ with k_c = S⁺⁻¹φ_c = R11⁺⁻ᵀ (R11⁺⁻¹φ_c): the
// first n_r entries of gain row c after the last sweep. An error δ in Ξ₀ propagates as
// δ⁺ = λ δ S S⁺⁻¹, so round-off is forgotten like the data rather than accumulated.
void SpcPredictor::update_xi() {
  auto gains = gain_.leftCols(open_gains_);
  gains = W_.block(n_, 0, open_gains_, nr_).transpose();
  solve_r11_transposed(gains);
  for (int c = 0; c < open_gains_; ++c) xiT_.noalias() += gains.col(c) * innovations_.col(c).transpose();
  open_gains_ = 0;
}

// Back substitution on the upper-triangular R11ᵀ, whose rows are the (contiguous) columns of
// R11, two right-hand sides at a time. No inverse is formed.
void SpcPredictor::solve_r11_transposed(Eigen::Ref<Eigen::MatrixXd> x) const {
  Eigen::Index c = 0;
  for (; c + 2 <= x.cols(); c += 2) detail::solve_lower_transposed(W_.data(), W_.outerStride(), &x(0, c), x.outerStride(), nr_, 2);
  if (c < x.cols()) detail::solve_lower_transposed(W_.data(), W_.outerStride(), &x(0, c), x.outerStride(), nr_, 1);
}

// Ξ₀ R11 = R21 ⇔ R11ᵀ Ξ₀ᵀ = R21ᵀ.
void SpcPredictor::solve_xi() {
  xiT_ = W_.block(nr_, 0, l_, nr_).transpose();
  solve_r11_transposed(xiT_);
}

// h_d = Θᵘ_d + Σ_{τ=1..min(d−1,p)} Θʸ_τ h_{d−τ} (Θᵘ_d = 0 for d > p). Storing h_d at block
// N_p − d makes [h_{d−1}; …; h_{d−τmax}] one contiguous block, so each h_d is one product, over
// the lags that are not zero (d ≤ p has only d − 1 of them).
void SpcPredictor::markov_from(const Eigen::MatrixXd& xiT) {
  // Lag τ multiplies block p − τ of w_p (oldest first); Θʸ_τ are its last l columns.
  for (int tau = 1; tau <= p_; ++tau)
    theta_y_.block(0, (tau - 1) * l_, l_, l_) = xiT.middleRows((p_ - tau) * q_ + m_, l_).transpose();
  for (int d = 1; d <= np_; ++d) {
    auto h = h_work_.middleRows((np_ - d) * l_, l_);
    const int lags = std::min(d - 1, p_);
    if (lags > 0) {
      detail::panel_product(theta_y_.data(), theta_y_.outerStride(), &h_work_((np_ - d + 1) * l_, 0),
                            h_work_.outerStride(), lags * l_, h, false);
    } else {
      h.setZero();
    }
    if (d <= p_) h += xiT.middleRows((p_ - d) * q_, m_).transpose();
    markov_candidate_.middleRows((d - 1) * l_, l_) = h;
  }
}

void SpcPredictor::refresh_diag_health() {
  const auto d = W_.topLeftCorner(nr_, nr_).diagonal().cwiseAbs();
  min_diag_ = d.minCoeff();
  const double max_diag = d.maxCoeff();
  cond_estimate_ = min_diag_ > 0.0 ? max_diag / min_diag_ : std::numeric_limits<double>::infinity();
}

bool SpcPredictor::refit() { return fit(false); }

bool SpcPredictor::fit(bool initial) {
  if (!initialised_) throw std::logic_error("SpcPredictor::refit before initialise");
  refresh_diag_health();
  // The recursive Ξ₀ cannot recover from a non-finite value (a singular R11 on the way); the
  // direct solve can, once R11 is regular again.
  if (initial || !detail::all_finite(xiT_)) solve_xi();
  bool finite = detail::all_finite(xiT_);
  if (finite) {
    markov_from(xiT_);
    finite = detail::all_finite(markov_candidate_);
  }
  constexpr double inf = std::numeric_limits<double>::infinity();
  growth_ratio_ = inf;
  if (finite) {
    double early = 0.0, late = 0.0;
    for (int d = 1; d <= np_; ++d) {
      const double norm = markov_candidate_.middleRows((d - 1) * l_, l_).norm();
      double& half = 2 * d <= np_ ? early : late;
      half = std::max(half, norm);
    }
    growth_ratio_ = late == 0.0 ? 0.0 : early == 0.0 ? inf : late / early;
  }
  if (initial && !finite) throw SpcDataError("SpcPredictor: initial factor gives a non-finite Ξ₀");
  // The initial fit has no predecessor to fall back on, so only finiteness is required of it.
  const bool grows = params_.growth_guard && growth_ratio_ > params_.growth_ratio_max;
  if (!finite || (grows && !initial)) {
    ++rejected_;
    return false;
  }
  xi_.topRows(l_) = xiT_.transpose();
  // The candidate buffers are rewritten whole by the next markov_from: swap rather than copy.
  theta_y_accepted_.swap(theta_y_);
  markov_.swap(markov_candidate_);
  return true;
}

void SpcPredictor::predict_one(const Eigen::Ref<const Eigen::VectorXd>& past_window,
                               Eigen::Ref<Eigen::VectorXd> y_hat) const {
  y_hat.noalias() = xi_.topLeftCorner(l_, p_ * q_) * past_window;
  if (params_.estimate_offset) y_hat += xi_.col(nr_ - 1);
}

// ŷ_{t+r} = Σ_τ Θ_τ z_{t+r−τ}: the lags that reach back before t read the known window with the
// whole of Ξ₀; the lags onto t … t+r−1 see u = 0 and y = y_t or an earlier prediction, so only
// Θʸ multiplies them. Predictions are stored newest first (ŷ_{t+s} at block N_p − s), which makes
// [ŷ_{t+r−1}; …; ŷ_{t+r−τmax}] one contiguous block.
void SpcPredictor::free_response(const Eigen::Ref<const Eigen::VectorXd>& window,
                                 Eigen::Ref<Eigen::VectorXd> y_free) {
  require(window.size() == p_ * q_ && y_free.size() == np_ * l_, "SpcPredictor::free_response: sizes");
  y_future_.tail(l_) = window.tail(l_);  // y_t
  double* y_next = padded_work_.data();
  for (int r = 1; r <= np_; ++r) {
    const int recent = std::min(r, p_);
    detail::matvec(theta_y_accepted_.data(), theta_y_accepted_.outerStride(), &y_future_((np_ - r + 1) * l_),
                   recent * l_, y_next, l_, false);
    if (r < p_)
      detail::matvec(xi_.data(), xi_.outerStride(), window.data() + (r - 1) * q_, (p_ - r) * q_, y_next, l_, true);
    auto y_next_r = padded_work_.head(l_);
    if (params_.estimate_offset) y_next_r += xi_.col(nr_ - 1).head(l_);
    y_future_.segment((np_ - r) * l_, l_) = y_next_r;
    y_free.segment((r - 1) * l_, l_) = y_next_r;
  }
}

// Σ̂⁻¹ = N_eff (R22 R22ᵀ)⁻¹, so eᵀ Σ̂⁻¹ e = ‖√N_eff R22⁻¹ e‖².
void SpcPredictor::whiten(Eigen::Ref<Eigen::VectorXd> v) const {
  W_.block(nr_, nr_, l_, l_).triangularView<Eigen::Lower>().solveInPlace(v);
  v *= std::sqrt(n_eff_);
}

double SpcPredictor::normalised_innovation(const Eigen::Ref<const Eigen::VectorXd>& e) {
  solve_work_ = e;
  whiten(solve_work_);
  return solve_work_.squaredNorm() / l_;
}

void SpcPredictor::input_effect(Eigen::Ref<Eigen::VectorXd> effect) const {
  require(effect.size() == m_, "SpcPredictor::input_effect: size m");
  effect = markov_.colwise().norm().transpose();
}

}  // namespace b747::control
