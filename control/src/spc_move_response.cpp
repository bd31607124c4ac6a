#include "control/spc_move_response.h"

#include <cmath>
#include <stdexcept>

#include "spc_kernels.h"

namespace b747::control {

SpcMoveResponse::SpcMoveResponse(int num_inputs, int num_outputs, int prediction_horizon, int control_horizon,
                                 const Eigen::Ref<const Eigen::VectorXd>& output_weight)
    : m_(num_inputs), l_(num_outputs), np_(prediction_horizon), nc_(control_horizon), m_live_(num_inputs) {
  if (m_ < 1 || l_ < 1 || nc_ < 1 || nc_ > np_ || output_weight.size() != l_ || (output_weight.array() < 0.0).any())
    throw std::invalid_argument("SpcMoveResponse: need m, l >= 1, 1 <= N_c <= N_p, l weights >= 0");
  lw_ = static_cast<int>((output_weight.array() > 0.0).count());
  weighted_rows_.resize(np_ * lw_);
  weighted_scale_.resize(np_ * lw_);
  for (int o = 0, k = 0; o < l_; ++o)
    if (output_weight(o) > 0.0) {
      for (int d = 0; d < np_; ++d) {
        weighted_rows_(d * lw_ + k) = d * l_ + o;
        weighted_scale_(d * lw_ + k) = std::sqrt(output_weight(o));
      }
      ++k;
    }
  running_sum_.setZero(l_);
  live_inputs_ = Eigen::VectorXi::LinSpaced(m_, 0, m_ - 1);
  markov_.setZero(np_ * l_, m_);
  step_.setZero(np_ * l_, m_);
  markov_w_.setZero(np_ * lw_, m_);
  step_w_.setZero(np_ * lw_, m_);
  markov_wt_.setZero(detail::padded_rows(m_), np_ * lw_);
  step_wt_.setZero(detail::padded_rows(m_), np_ * lw_);
  acc_.setZero(m_, m_);
  e_w_.setZero(np_ * lw_);
}

void SpcMoveResponse::set_live_inputs(const Eigen::Ref<const Eigen::VectorXi>& inputs) {
  if (inputs.size() > m_ || (inputs.array() < 0).any() || (inputs.array() >= m_).any())
    throw std::invalid_argument("SpcMoveResponse::set_live_inputs: at most m inputs in [0, m)");
  m_live_ = static_cast<int>(inputs.size());
  live_inputs_.head(m_live_) = inputs;
}

void SpcMoveResponse::set_markov(const Eigen::Ref<const Eigen::MatrixXd>& markov) {
  if (markov.rows() != np_ * l_ || markov.cols() != m_)
    throw std::invalid_argument("SpcMoveResponse::set_markov: (N_p·l) × m");
  // Column by column (every matrix here is column-major). S_d = S_{d−1} + h_d with the l running
  // sums kept apart: a pass that read S_{d−1} back would load across the stores just made
  // (unless l is a multiple of the vector width), and one chain per output at a time would wait
  // on each addition.
  markov_ = markov;
  double* sum = running_sum_.data();
  for (int c = 0; c < m_; ++c) {
    const double* h = &markov_(0, c);
    double* S = &step_(0, c);
    for (int i = 0; i < l_; ++i) S[i] = sum[i] = h[i];
    for (int d = 1; d < np_; ++d)
      for (int i = 0; i < l_; ++i) S[d * l_ + i] = sum[i] += h[d * l_ + i];
  }
  // raw pointers, offset only where an entry exists (an empty block has no data)
  const Eigen::Index ts = markov_wt_.outerStride(), ws = markov_w_.outerStride();
  double *h_w = markov_w_.data(), *S_w = step_w_.data(), *h_wt = markov_wt_.data(), *S_wt = step_wt_.data();
  for (int c = 0; c < m_live_; ++c) {
    const double* h = &markov_(0, live_inputs_(c));
    const double* S = &step_(0, live_inputs_(c));
    for (int t = 0; t < np_ * lw_; ++t) {
      h_w[c * ws + t] = h_wt[c + t * ts] = weighted_scale_(t) * h[weighted_rows_(t)];
      S_w[c * ws + t] = S_wt[c + t * ts] = weighted_scale_(t) * S[weighted_rows_(t)];
    }
  }
  gather_bounded_rows();
}

void SpcMoveResponse::add_gram(const Eigen::Ref<const Eigen::MatrixXd>& H0, Eigen::Ref<Eigen::MatrixXd> H) {
  const int free = nc_ - 1, m = m_live_;
  auto acc = acc_.topLeftCorner(m, m);
  const Eigen::Index ts = markov_wt_.outerStride(), ws = markov_w_.outerStride();
  // Free moves k ≥ j, lag s = k − j: Σ_{d ≤ N_p−k} h_dᵀ Q h_{d+s}, summed from the largest k (the
  // shortest sum) down, each k adding the terms its shorter neighbour did not have.
  for (int s = 0; s < free; ++s) {
    acc.setZero();
    int done = 0;  // terms d = 1 … done are in acc_
    for (int k = free - 1; k >= s; --k) {
      const int n = np_ - k, j = k - s;
      detail::panel_product(markov_wt_.data() + done * lw_ * ts, ts, markov_w_.data() + (done + s) * lw_, ws,
                                  (n - done) * lw_, acc, true);
      done = n;
      H.block(k * m, j * m, m, m) = H0.block(k * m, j * m, m, m) + acc;
    }
  }
  // The held move against each move j: Σ_{d ≤ N_p−N_c+1} S_dᵀ Q X_{d+N_c−1−j}.
  const int k = free, n = np_ - free;
  for (int j = 0; j <= free; ++j) {
    const Eigen::MatrixXd& x_w = j < free ? markov_w_ : step_w_;
    detail::panel_product(step_wt_.data(), ts, x_w.data() + (k - j) * lw_, ws, n * lw_, acc, false);
    H.block(k * m, j * m, m, m) = H0.block(k * m, j * m, m, m) + acc;
  }
}

void SpcMoveResponse::weighted_gradient(const Eigen::Ref<const Eigen::VectorXd>& e, Eigen::Ref<Eigen::VectorXd> g) {
  for (int t = 0; t < np_ * lw_; ++t) e_w_(t) = weighted_scale_(t) * e(weighted_rows_(t));
  // g_j = Σ_{d ≤ N_p−j} X_dᵀ Q e_{d+j}
  for (int j = 0; j < nc_; ++j) {
    const Eigen::MatrixXd& x_wt = j + 1 < nc_ ? markov_wt_ : step_wt_;
    detail::panel_product(x_wt.data(), x_wt.outerStride(), e_w_.data() + j * lw_, e_w_.size(), (np_ - j) * lw_,
                          g.segment(j * m_live_, m_live_), false);
  }
}

void SpcMoveResponse::add_response(const Eigen::Ref<const Eigen::VectorXd>& x, Eigen::Ref<Eigen::VectorXd> y) const {
  for (int j = 0; j < nc_; ++j)
    for (int i = 0; i < m_live_; ++i)
      y.segment(j * l_, (np_ - j) * l_) += full(j + 1 == nc_).col(live_inputs_(i)).head((np_ - j) * l_) * x(j * m_live_ + i);
}

void SpcMoveResponse::set_bounded_outputs(const Eigen::Ref<const Eigen::VectorXi>& outputs) {
  if ((outputs.array() < 0).any() || (outputs.array() >= l_).any())
    throw std::invalid_argument("SpcMoveResponse::set_bounded_outputs: outputs in [0, l)");
  const int k = static_cast<int>(outputs.size());
  bounded_rows_.resize(np_ * k);
  for (int d = 0; d < np_; ++d)
    for (int o = 0; o < k; ++o) bounded_rows_(d * k + o) = d * l_ + outputs(o);
  markov_b_.setZero(np_ * k, m_);
  step_b_.setZero(np_ * k, m_);
  gather_bounded_rows();
}

void SpcMoveResponse::gather_bounded_rows() {
  const Eigen::Index bs = markov_b_.outerStride();
  double *h_b = markov_b_.data(), *S_b = step_b_.data();
  for (int c = 0; c < m_live_; ++c) {
    const double* h = &markov_(0, live_inputs_(c));
    const double* S = &step_(0, live_inputs_(c));
    for (Eigen::Index r = 0; r < bounded_rows_.size(); ++r) {
      h_b[c * bs + r] = h[bounded_rows_(r)];
      S_b[c * bs + r] = S[bounded_rows_(r)];
    }
  }
}

void SpcMoveResponse::write_band(Eigen::Ref<Eigen::MatrixXd> out) const {
  const int k = static_cast<int>(bounded_rows_.size()) / np_;
  if (out.rows() != np_ * k || out.cols() != nc_ * m_live_)
    throw std::invalid_argument("SpcMoveResponse::write_band: out is (N_p·k) × (N_c·m_live)");
  for (int j = 0; j < nc_; ++j) {
    const Eigen::MatrixXd& x = j + 1 == nc_ ? step_b_ : markov_b_;
    const int len = (np_ - j) * k;
    for (int i = 0; i < m_live_; ++i) out.col(j * m_live_ + i).segment(j * k, len) = x.col(i).head(len);
  }
}

}  // namespace b747::control
