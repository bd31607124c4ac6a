// Which inputs have stopped acting: a surface locked or run away keeps its position whatever
// it is commanded, and a predictor that still believes in it plans with it (docs/spc.md §1.6).
//
// On the one-step VARX predictor ŷ_t = Ξ₀ w_p(t), hypothesis H_i "input i sits at an unknown
// constant c" replaces input i's p past values in w_p by c:
//   e_t(H_i, c) = e_t + a_t − b_t c,   a_t = Σ_s Ξ₀[u_i, s] u_i(t−s),   b_t = Σ_s Ξ₀[u_i, s],
// with e_t the a-priori innovation of H_0 (all inputs act). Over the last W samples, whitened by
// the predictor's innovation covariance, J_0 = Σ‖ẽ_t‖² and J_i = min_c Σ‖ẽ_t + ã_t − b̃_t c‖²
// (least squares in c, within the input's travel). The evidence for input i being dead is
// ΔJ_i = J_0 − J_i: a χ²(1)-sized number when input i acts or holds still, large when its
// commands move and the response does not follow. Allocation-free after construction.
#pragma once

#include <Eigen/Core>

#include "control/spc_predictor.h"

namespace b747::control {

class DeadInputTest {
 public:
  DeadInputTest(int num_inputs, int num_outputs, int past_horizon, int window);

  // One sample: the regressor w_p(t) the innovation was predicted from and e_t (scaled).
  void add(const SpcPredictor& predictor, const Eigen::Ref<const Eigen::VectorXd>& past_window,
           const Eigen::Ref<const Eigen::VectorXd>& innovation);
  void clear();
  // Where each input can sit (scaled, as the regressor): c is sought within [lo, hi]. ±∞ until set.
  void set_travel(const Eigen::Ref<const Eigen::VectorXd>& lo, const Eigen::Ref<const Eigen::VectorXd>& hi);

  bool full() const { return samples_ >= window_; }
  const Eigen::VectorXd& evidence() const { return evidence_; }  // ΔJ_i over the window
  const Eigen::VectorXd& estimate() const { return estimate_; }  // c* per input (scaled)
  double innovation_energy() const { return sums_(0); }           // J_0 over the window

 private:
  int m_, l_, p_, q_, window_;
  int next_ = 0, samples_ = 0;
  // per sample, columns: ‖ẽ‖², then per input ‖ẽ + ã‖², b̃ᵀ(ẽ + ã), ‖b̃‖²
  Eigen::MatrixXd terms_;
  Eigen::VectorXd e_, f_, b_, sums_, evidence_, estimate_, travel_lo_, travel_hi_;
};

}  // namespace b747::control
