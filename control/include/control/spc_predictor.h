// The closed-loop subspace predictor of paper eqs. 9-17, in scaled deviation units.
//
// Data column at time t: φ_t = [w_p(t); (1); y_t] with w_p(t) = [z_{t−p}; …; z_{t−1}],
// z = [u; y] (oldest first, eq. 7). The lower-triangular factor R of [Z; Y] (eq. 11) is kept and
// updated with exponential forgetting by Givens rotations (eq. 17); the one-step VARX
// Ξ₀ = R21 R11⁻¹ (eq. 12) comes from one triangular solve. D = 0 (paper eq. 4, u_t computed after
// y_t is measured), so the regressor holds past samples only.
//
// Instead of the full Γ, Λ of eq. 13 this class builds what the QP needs: the Markov parameters
// h_d (the blocks of the block-Toeplitz Λ, h_1 = CB, h_2 = CAB, …) by the recursion
// h_d = Θᵘ_d + Σ_τ Θʸ_τ h_{d−τ}, and the free response Γ w_p as a vector recursion that runs the
// VARX forward with predicted outputs in place of future ones (eqs. 14-16).
//
// Ξ₀ is not solved afresh per sample: each column φ_c folded into R moves the least-squares
// solution by a rank-one term, Ξ₀⁺ = Ξ₀ + e_c k_cᵀ with the a-priori error e_c = y_c − Ξ₀ φ_c
// and the gain k_c = (R11R11ᵀ)⁻¹φ_c. R11⁻¹φ_c falls out of the rotations (the last row of the
// sweep's orthogonal factor), so the gains of all the columns of one update cost one triangular
// solve with one right-hand side per column instead of l (docs/spc.md §1.2).
//
// Guards (each switchable): a candidate Ξ₀ is accepted only if finite and, with the growth guard
// on, its Markov parameters do not grow over the horizon; otherwise the last accepted one is
// kept. A prior floor folds δ_p(1−λ)·n·r_i r_iᵀ of one column r_i of the initial factor R₀ per
// sample (cyclically), so R Rᵀ ≳ δ_p R₀R₀ᵀ in steady state; a ridge does the same with e_i on
// the regressor rows. Everything is sized at construction: update() and free_response() do not
// allocate.
#pragma once

#include <Eigen/Core>
#include <stdexcept>

#include "control/spc_params.h"

namespace b747::control {

// Data that cannot identify the predictor (not persistently exciting): a property of the data,
// so of whoever chose them, not a fault of the algorithm.
class SpcDataError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class SpcPredictor {
 public:
  SpcPredictor(int num_inputs, int num_outputs, const SpcParams& params);

  int num_inputs() const { return m_; }
  int num_outputs() const { return l_; }
  int past_horizon() const { return p_; }
  int horizon() const { return np_; }
  int window_size() const { return p_ * q_; }      // length of w_p
  int regressor_size() const { return nr_; }       // w_p (+ constant)
  int factor_size() const { return n_; }           // regressor + outputs

  // Batch factor of eq. 11 from scaled data u (m × (j+p)), y (l × (j+p)), columns = samples,
  // by Householder QR (needs j ≥ factor_size()). Sets R, the prior R₀ and N_eff = j. Throws
  // SpcDataError when the data do not determine Ξ₀ (R11 singular: inputs that do not excite).
  void initialise(const Eigen::Ref<const Eigen::MatrixXd>& u, const Eigen::Ref<const Eigen::MatrixXd>& y);
  // From a given lower-triangular factor (n × n) and its effective sample count.
  void initialise_from_factor(const Eigen::Ref<const Eigen::MatrixXd>& R, double effective_samples);
  bool initialised() const { return initialised_; }

  // Eq. 17 plus the floors: append φ = [w_p; (1); y], discount by √λ, restore the triangle.
  void absorb(const Eigen::Ref<const Eigen::VectorXd>& past_window, const Eigen::Ref<const Eigen::VectorXd>& y);
  // Ξ₀ from R (eq. 12), its Markov parameters and the guard; returns true if accepted.
  bool refit();
  bool update(const Eigen::Ref<const Eigen::VectorXd>& past_window, const Eigen::Ref<const Eigen::VectorXd>& y) {
    absorb(past_window, y);
    return refit();
  }

  // ŷ_{t|t−1} = Ξ₀ w_p(t) (+ offset), with the accepted Ξ₀.
  void predict_one(const Eigen::Ref<const Eigen::VectorXd>& past_window, Eigen::Ref<Eigen::VectorXd> y_hat) const;
  // Free response ŷ_{t+1..t+N_p} (N_p·l, step-major) with all inputs from u_t on at zero.
  // window = [z_{t−p+1}; …; z_{t−1}; [·; y_t]]; the u part of its last block is ignored.
  void free_response(const Eigen::Ref<const Eigen::VectorXd>& window, Eigen::Ref<Eigen::VectorXd> y_free);

  // Accepted predictor: Ξ₀ (l × regressor_size), Markov parameters h_1..h_{N_p} stacked
  // ((N_p·l) × m, block d−1 = h_d).
  auto xi() const { return xi_.topRows(l_); }
  const Eigen::MatrixXd& markov() const { return markov_; }
  auto factor() const { return W_.topLeftCorner(n_, n_); }  // lower triangular, diagonal ≥ 0
  const Eigen::MatrixXd& prior_factor() const { return R0_; }
  // Replace the prior-floor target (e.g. a post-fault factor); n × n lower triangular.
  void set_prior_factor(const Eigen::Ref<const Eigen::MatrixXd>& R0);

  // Health (read-only).
  double effective_samples() const { return n_eff_; }
  double growth_ratio() const { return growth_ratio_; }    // of the latest candidate
  double min_diag_r11() const { return min_diag_; }
  double cond_estimate_r11() const { return cond_estimate_; }  // max|R11_ii| / min|R11_ii|
  long rejected_count() const { return rejected_; }
  long floor_folds() const { return floor_folds_; }
  long ridge_folds() const { return ridge_folds_; }
  // eᵀ Σ̂⁻¹ e / l with Σ̂ = R22 R22ᵀ / N_eff: ≈ 1 for a consistent innovation e (scaled).
  double normalised_innovation(const Eigen::Ref<const Eigen::VectorXd>& e);
  // v ← √N_eff R22⁻¹ v: an innovation-shaped vector in units of the innovation's std.
  void whiten(Eigen::Ref<Eigen::VectorXd> v) const;
  // Per input: ‖[h_1; …; h_{N_p}](:, i)‖₂ of the accepted predictor (scaled units).
  void input_effect(Eigen::Ref<Eigen::VectorXd> effect) const;

 private:
  void build_column(const Eigen::Ref<const Eigen::VectorXd>& past_window, const Eigen::Ref<const Eigen::VectorXd>& y);
  // The work column holds the next φ: note its a-priori error and start its gain row.
  void open_gain_row();
  void sweep(int first, double scale);  // Givens sweep of the work column into R
  void fold_prior();
  void fold_ridge();
  void update_xi();  // the rank-one Ξ₀ updates of the columns folded since the last one
  // x ← R11⁻ᵀ x (back substitution on the contiguous columns of R11), for each column of x.
  void solve_r11_transposed(Eigen::Ref<Eigen::MatrixXd> x) const;
  void solve_xi();
  void markov_from(const Eigen::MatrixXd& xiT);
  void refresh_diag_health();
  bool fit(bool initial);

  int m_, l_, p_, np_, q_, nr_, n_;
  SpcParams params_;
  bool initialised_ = false;

  // Rows 0 … n−1: [R | φ], n × (n+1), the last column is the Givens work column. Below them one
  // gain row per column of an update (data, prior floor, ridge): the rotations applied to R are
  // applied to them too, which turns e_nᵀ into the last row of the sweep's orthogonal factor.
  Eigen::MatrixXd W_;
  int gain_rows_ = 1, open_gains_ = 0;
  Eigen::MatrixXd gain_;         // regressor_size × gain_rows_: the gains k_c
  Eigen::MatrixXd innovations_;  // l × gain_rows_: the a-priori errors e_c
  Eigen::MatrixXd R0_;       // prior-floor target
  Eigen::MatrixXd xiT_;      // candidate Ξ₀ᵀ (regressor_size × l)
  Eigen::MatrixXd xi_;       // accepted Ξ₀ and zero pad rows (padded_rows(l) × regressor_size)
  Eigen::MatrixXd theta_y_;  // [Θʸ_1 … Θʸ_p] of the candidate (l × p·l), rows padded with zeros
  Eigen::MatrixXd theta_y_accepted_;  // the same of the accepted Ξ₀
  Eigen::MatrixXd h_work_;            // (N_p·l) × m, h_d at block N_p − d
  Eigen::MatrixXd markov_candidate_, markov_;
  Eigen::VectorXd y_future_;  // free-response work: ŷ_{t+s} at block N_p − s, s = 0 … N_p
  Eigen::VectorXd solve_work_;  // l
  Eigen::VectorXd padded_work_;  // padded_rows(l): one free-response step, pad rows included

  double n_eff_ = 0.0;
  double growth_ratio_ = 0.0;
  double min_diag_ = 0.0, cond_estimate_ = 0.0;
  long rejected_ = 0, floor_folds_ = 0, ridge_folds_ = 0;
  int prior_index_ = 0, ridge_index_ = 0;
};

}  // namespace b747::control
