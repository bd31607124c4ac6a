#include "fdi/imm.h"

#include <cmath>
#include <stdexcept>
#include <utility>

namespace b747::fdi {

Eigen::MatrixXd fault_transition_matrix(Eigen::Index num_models, double onset_probability,
                                        double recovery_probability, double switch_probability) {
  const Eigen::Index faults = num_models - 1;
  if (num_models < 1 || onset_probability < 0 || recovery_probability < 0 ||
      switch_probability < 0 || static_cast<double>(faults) * onset_probability >= 1 ||
      recovery_probability + static_cast<double>(faults - 1) * switch_probability >= 1) {
    throw std::invalid_argument("fault_transition_matrix: probabilities out of range");
  }
  Eigen::MatrixXd transition = Eigen::MatrixXd::Zero(num_models, num_models);
  for (Eigen::Index j = 1; j < num_models; ++j) {
    transition(0, j) = onset_probability;
    transition(j, 0) = recovery_probability;
    for (Eigen::Index l = 1; l < num_models; ++l) {
      if (l != j) transition(j, l) = switch_probability;
    }
  }
  for (Eigen::Index i = 0; i < num_models; ++i) transition(i, i) = 1 - transition.row(i).sum();
  return transition;
}

void apply_weight_floor(Eigen::VectorXd& weights, double floor) {
  const Eigen::Index n = weights.size();
  // Each pass floors at least one more entry or stops, so n passes suffice.
  for (Eigen::Index pass = 0; pass < n; ++pass) {
    double free_sum = 0;
    Eigen::Index floored = 0;
    for (Eigen::Index j = 0; j < n; ++j) {
      if (weights[j] <= floor) {
        weights[j] = floor;
        ++floored;
      } else {
        free_sum += weights[j];
      }
    }
    const double scale = (1 - static_cast<double>(floored) * floor) / free_sum;
    bool changed = false;
    for (Eigen::Index j = 0; j < n; ++j) {
      if (weights[j] > floor) {
        weights[j] *= scale;
        changed = changed || weights[j] <= floor;
      }
    }
    if (!changed) return;
  }
}

Imm::Imm(ModelSet set, const Eigen::MatrixXd& transition, double weight_floor)
    : set_(std::move(set)), transition_(transition), weight_floor_(weight_floor) {
  set_.validate();
  const auto N = static_cast<Eigen::Index>(set_.models.size());
  const Eigen::Index n = set_.num_states();
  if (transition_.rows() != N || transition_.cols() != N || (transition_.array() < 0).any() ||
      ((transition_.rowwise().sum().array() - 1).abs() > 1e-12).any()) {
    throw std::invalid_argument("Imm: transition matrix must be N x N row-stochastic");
  }
  if (!(weight_floor_ > 0) || static_cast<double>(N) * weight_floor_ >= 1) {
    throw std::invalid_argument("Imm: weight floor must be in (0, 1/N)");
  }
  filters_.reserve(static_cast<std::size_t>(N));
  for (Eigen::Index j = 0; j < N; ++j) {
    filters_.emplace_back(n, set_.num_outputs());
    mixed_x_.emplace_back(n);
    mixed_P_.emplace_back(n, n);
  }
  weights_.resize(N);
  predicted_weights_.resize(N);
  nis_.resize(N);
  log_likelihoods_.resize(N);
  mixing_.resize(N, N);
  difference_.resize(n);
  if (set_.remainder) remainder_.resize(set_.remainder->size());
  known_.resize(n);
  reset();
}

void Imm::reset() {
  for (KalmanFilter& f : filters_) f.set(set_.x0, set_.P0);
  weights_.setConstant(weight_floor_);
  weights_[0] = 1 - static_cast<double>(num_models() - 1) * weight_floor_;
  predicted_weights_ = weights_;
  nis_.setZero();
  log_likelihoods_.setZero();
}

void Imm::mix() {
  const Eigen::Index N = num_models();
  predicted_weights_.noalias() = transition_.transpose() * weights_;
  for (Eigen::Index j = 0; j < N; ++j) {
    for (Eigen::Index i = 0; i < N; ++i) {
      mixing_(i, j) = transition_(i, j) * weights_[i] / predicted_weights_[j];
    }
  }
  for (Eigen::Index j = 0; j < N; ++j) {
    Eigen::VectorXd& x = mixed_x_[static_cast<std::size_t>(j)];
    Eigen::MatrixXd& P = mixed_P_[static_cast<std::size_t>(j)];
    x.setZero();
    for (Eigen::Index i = 0; i < N; ++i) x += mixing_(i, j) * filter(i).x();
    P.setZero();
    for (Eigen::Index i = 0; i < N; ++i) {
      const double w = mixing_(i, j);
      if (w == 0) continue;
      difference_ = filter(i).x() - x;
      P += w * filter(i).P();
      P.noalias() += w * difference_ * difference_.transpose();
    }
  }
  for (Eigen::Index j = 0; j < N; ++j) {
    filters_[static_cast<std::size_t>(j)].set(mixed_x_[static_cast<std::size_t>(j)],
                                              mixed_P_[static_cast<std::size_t>(j)]);
  }
}

void Imm::step(const Eigen::Ref<const Eigen::VectorXd>& du,
               const Eigen::Ref<const Eigen::VectorXd>& dy) {
  mix();
  const Eigen::Index N = num_models();
  for (Eigen::Index j = 0; j < N; ++j) {
    KalmanFilter& f = filters_[static_cast<std::size_t>(j)];
    const LinearModel& model = set_.models[static_cast<std::size_t>(j)];
    if (set_.remainder) {
      set_.remainder->evaluate(f.x(), remainder_);
      known_.noalias() = set_.remainder_input * remainder_;
      f.predict(model, du, known_);
    } else {
      f.predict(model, du);
    }
    f.update(model.C, set_.R, dy);
    nis_[j] = f.nis();
    log_likelihoods_[j] = f.log_likelihood();
  }
  // μ_j ∝ c̄_j Λ_j, normalised in logs (likelihoods of tiny-noise outputs underflow).
  double max_log = -INFINITY;
  for (Eigen::Index j = 0; j < N; ++j) {
    weights_[j] = std::log(predicted_weights_[j]) + log_likelihoods_[j];
    max_log = std::max(max_log, weights_[j]);
  }
  weights_ = (weights_.array() - max_log).exp();
  weights_ /= weights_.sum();
  apply_weight_floor(weights_, weight_floor_);
}

}  // namespace b747::fdi
