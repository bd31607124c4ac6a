// Interacting multiple model estimator (Blom & Bar-Shalom) over a ModelSet: Markov switching
// between the models, mixing of the mode-matched Kalman filters, likelihood-weighted model
// probabilities with a floor so that every model can come back. Allocation-free step().
#pragma once

#include <Eigen/Dense>
#include <vector>

#include "fdi/kalman_filter.h"
#include "fdi/linear_model.h"

namespace b747::fdi {

// Row-stochastic transition matrix over N models, model 0 nominal: from nominal to each fault
// with onset_probability per step, from a fault back to nominal with recovery_probability and
// to each other fault with switch_probability; the rest stays on the diagonal.
Eigen::MatrixXd fault_transition_matrix(Eigen::Index num_models, double onset_probability,
                                        double recovery_probability, double switch_probability);

// μ ← max(μ, floor) renormalised so that floored entries stay at the floor. Needs N·floor < 1.
void apply_weight_floor(Eigen::VectorXd& weights, double floor);

class Imm {
 public:
  // transition(i, j) = P(model j at k | model i at k−1). Starts at x0, P0 in every filter with
  // the nominal weight 1 − (N−1)·floor.
  Imm(ModelSet set, const Eigen::MatrixXd& transition, double weight_floor);

  // Back to the initial condition of construction (every filter at x0, P0). No allocation.
  void reset();

  // One sample: du the input deviation held since the previous sample, dy the output deviation
  // measured now.
  void step(const Eigen::Ref<const Eigen::VectorXd>& du, const Eigen::Ref<const Eigen::VectorXd>& dy);

  const ModelSet& models() const { return set_; }
  Eigen::Index num_models() const { return weights_.size(); }
  const Eigen::VectorXd& weights() const { return weights_; }
  // Of the last step, per model.
  const Eigen::VectorXd& nis() const { return nis_; }
  const Eigen::VectorXd& log_likelihoods() const { return log_likelihoods_; }
  const KalmanFilter& filter(Eigen::Index model) const { return filters_[static_cast<std::size_t>(model)]; }

 private:
  void mix();

  ModelSet set_;
  Eigen::MatrixXd transition_;
  double weight_floor_;
  std::vector<KalmanFilter> filters_;
  Eigen::VectorXd weights_, predicted_weights_, nis_, log_likelihoods_;
  // Workspace.
  Eigen::MatrixXd mixing_;  // mixing_(i, j) = μ_{i|j}
  std::vector<Eigen::VectorXd> mixed_x_;
  std::vector<Eigen::MatrixXd> mixed_P_;
  Eigen::VectorXd difference_, remainder_, known_;
};

}  // namespace b747::fdi
