// The forced response of the SPC's blocked moves (eq. 21), ŷ − y_free = G ū, and the QP terms
// it feeds (GᵀQG, GᵀQe, the rows of G for output bounds), from the Markov parameters without
// forming G.
//
// With u_{t+s} = ū_{min(s, N_c−1)}, column block j of G is block-Toeplitz: row block r
// (r = 1 … N_p) is X_{r−j} (zero for r ≤ j), with X = h (the Markov parameters h_d) for the free
// moves j < N_c − 1 and X = S (the step response S_n = Σ_{d≤n} h_d) for the held last move.
// Block (k, j), k ≥ j, of GᵀQG is therefore Σ_{d=1}^{N_p−k} Y_dᵀ Q X_{d+k−j} (Y the type of
// move k): for two free moves a running sum per lag k − j, read off at n = N_p − k, instead of
// the N_p·l_w-deep product per pair of columns of the dense rank update. Only the outputs with a
// weight q > 0 enter GᵀQG and GᵀQe. The moves are those of the live inputs (all of them until
// set_live_inputs says otherwise): a dead input is held, not planned. Sized at construction;
// nothing here allocates but set_bounded_outputs.
#pragma once

#include <Eigen/Core>

namespace b747::control {

class SpcMoveResponse {
 public:
  // output_weight: the diagonal of Q (l entries, ≥ 0).
  SpcMoveResponse(int num_inputs, int num_outputs, int prediction_horizon, int control_horizon,
                  const Eigen::Ref<const Eigen::VectorXd>& output_weight);

  int num_moves() const { return nc_ * m_live_; }

  // The inputs that have moves, in order (a subset of 0 … m−1); the next set_markov reads them.
  void set_live_inputs(const Eigen::Ref<const Eigen::VectorXi>& inputs);
  int num_live_inputs() const { return m_live_; }

  // Markov parameters (N_p·l) × m, block d−1 = h_d (as SpcPredictor::markov()).
  void set_markov(const Eigen::Ref<const Eigen::MatrixXd>& markov);

  // H = H0 + GᵀQG on the N_c·m_live moves (move j of live input i is column j·m_live + i): the
  // lower triangle and the diagonal blocks are written (the strict upper triangle off the
  // diagonal blocks is left as it is).
  void add_gram(const Eigen::Ref<const Eigen::MatrixXd>& H0, Eigen::Ref<Eigen::MatrixXd> H);
  // g = Gᵀ Q e for an output-shaped e (N_p·l, step-major).
  void weighted_gradient(const Eigen::Ref<const Eigen::VectorXd>& e, Eigen::Ref<Eigen::VectorXd> g);
  // y += G x (y: N_p·l, x: N_c·m_live).
  void add_response(const Eigen::Ref<const Eigen::VectorXd>& x, Eigen::Ref<Eigen::VectorXd> y) const;
  // The outputs whose rows of G write_band writes (k of them, any order; none at construction).
  // Allocates: call it when the output bounds change, not every sample.
  void set_bounded_outputs(const Eigen::Ref<const Eigen::VectorXi>& outputs);
  // Those rows of G into the (N_p·k) × (N_c·m_live) block out: row r·k + c is row
  // r·l + outputs(c) of G. Column j·m_live + i is live column i of X shifted down by j row blocks, a
  // contiguous copy; only that band is written, and the entries above it (row blocks r < j) must
  // be zero already and stay so.
  void write_band(Eigen::Ref<Eigen::MatrixXd> out) const;

  // Step response S (N_p·l) × m (every input, live or not), block n−1 = S_n: the response to
  // an input held from t on.
  const Eigen::MatrixXd& step_response() const { return step_; }

 private:
  // A block of G for move type `held` (S) or not (h): block n−1 of h or S, at output rows.
  const Eigen::MatrixXd& full(bool held) const { return held ? step_ : markov_; }
  // h and S at the bounded outputs' rows, from markov_ and step_.
  void gather_bounded_rows();

  int m_, l_, np_, nc_, lw_;
  int m_live_;
  Eigen::VectorXi live_inputs_;  // first m_live_ entries
  // Row t of the weighted blocks is row weighted_rows_(t) of h or S, times weighted_scale_(t) (√q
  // of that output); row r of the bounded ones is row bounded_rows_(r).
  Eigen::VectorXi weighted_rows_;
  Eigen::VectorXd weighted_scale_;
  Eigen::VectorXd running_sum_;    // l: S_d of one input while it is summed
  Eigen::MatrixXd markov_, step_;  // (N_p·l) × m
  // √Q-weighted rows of the weighted outputs, (N_p·l_w) × m, and the same transposed with the
  // rows padded for the tiled product (padded(m) × N_p·l_w); live columns first.
  Eigen::MatrixXd markov_w_, step_w_, markov_wt_, step_wt_;
  Eigen::VectorXi bounded_rows_;
  Eigen::MatrixXd markov_b_, step_b_;  // h and S at the bounded outputs' rows, (N_p·k) × m, live first
  Eigen::MatrixXd acc_;           // m × m running sum
  Eigen::VectorXd e_w_;           // √Q e on the weighted outputs (N_p·l_w)
};

}  // namespace b747::control
