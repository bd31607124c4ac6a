// Subspace predictive control (paper Sec. III): the closed-loop predictor of SpcPredictor and
// the constrained predictive control law of eqs. 18-30, solved by DenseQp every sample.
//
// A general library: m inputs u, l outputs y, references r; it knows nothing of aircraft. It
// works in scaled deviations from the user's operating point (SpcOperatingPoint); step() takes
// and returns physical values. One instance is one input set (the app switches modes by holding
// several instances).
//
// Timing per step(y_t, r): (1) a-priori innovation y_t − ŷ_{t|t−1}; (2) eq. 17 update with
// [w_p(t); y_t] (after p real samples); (3) free response and Markov parameters; (4) QP of
// eqs. 23-30 with soft output bounds; (5) u_t = first move. D = 0: u_t acts on y_{t+1} on.
// Everything is sized at construction; step() does not allocate.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "control/dead_input_test.h"
#include "control/qp.h"
#include "control/spc_move_response.h"
#include "control/spc_params.h"
#include "control/spc_predictor.h"

namespace b747::control {

enum class SpcStatus {
  solved,             // QP solved, u_t is its first move
  held_last_input,    // QP did not solve: u_{t−1} held (clamped into the reachable bounds)
};

const char* to_string(SpcStatus status);

struct SpcStepReport {
  SpcStatus status = SpcStatus::solved;
  QpStatus qp_status = QpStatus::solved;
  int qp_iterations = 0;
  bool predictor_updated = false;   // eq. 17 ran this step
  bool predictor_rejected = false;  // the new Ξ₀ failed a guard; the last accepted one is used
  bool limits_relaxed = false;      // u bounds widened to what the rate limits can reach
  double slack = 0.0;               // output-constraint slack ε, the largest if one per output (scaled units)
  int input_declared_dead = -1;     // the input the dead-input test declared this step, or −1
};

// Health signals for logging (read-only; sized at construction).
struct SpcHealth {
  Eigen::VectorXd innovation;       // a-priori y_t − ŷ_{t|t−1}, scaled units (l)
  double innovation_normalised = 0; // eᵀ Σ̂⁻¹ e / l, Σ̂ = R22R22ᵀ/N_eff (≈ 1 when consistent)
  double min_diag_r11 = 0;
  double cond_estimate_r11 = 0;     // max|R11_ii| / min|R11_ii|
  double growth_ratio = 0;          // of the latest candidate Ξ₀
  double effective_samples = 0;     // N_eff = Σ λ^k
  Eigen::VectorXd input_effect;     // per input: ‖Markov column‖ over the horizon, scaled (m)
  Eigen::VectorXd limit_fraction;   // per input: EW fraction of steps on a u bound (m)
  Eigen::VectorXd dead_evidence;    // per input: ΔJ of the dead-input test over its window (m)
  Eigen::VectorXi dead;             // per input: 1 once declared dead and held (m)
  long steps = 0;
  long updates = 0;
  long rejected_predictors = 0;
  long floor_folds = 0;
  long ridge_folds = 0;
  long relaxed_limits = 0;
  long qp_failures = 0;
};

class Spc {
 public:
  Spc(int num_inputs, int num_outputs, const SpcParams& params, const SpcOperatingPoint& op,
      QpSettings qp_settings = {});

  // Batch factor (eq. 11) from physical data u (m × (j+p)), y (l × (j+p)), columns = samples.
  void initialise(const Eigen::Ref<const Eigen::MatrixXd>& u, const Eigen::Ref<const Eigen::MatrixXd>& y);
  // From a factor in scaled units (n × n lower triangular) and its effective sample count.
  void initialise_from_factor(const Eigen::Ref<const Eigen::MatrixXd>& R, double effective_samples);

  // Past window at the operating point; updates start after p real samples. Last input = u0.
  void reset();
  // Past window from p physical samples (columns oldest first); updates start after
  // learning_delay samples. This arms the dead-input test (if configured): a mode entered on a
  // fault declaration, when a dead input has sat still over the whole past window.
  void reset(const Eigen::Ref<const Eigen::MatrixXd>& u_past, const Eigen::Ref<const Eigen::MatrixXd>& y_past);

  // Physical limits. Input bounds and per-sample rate limits (rate_min ≤ 0 ≤ rate_max) are
  // hard; output bounds are soft (±inf = none, and no QP rows). Settable at run time (e.g.
  // after a fault).
  void set_input_limits(const Eigen::Ref<const Eigen::VectorXd>& u_min, const Eigen::Ref<const Eigen::VectorXd>& u_max,
                        const Eigen::Ref<const Eigen::VectorXd>& rate_min,
                        const Eigen::Ref<const Eigen::VectorXd>& rate_max);
  void set_output_limits(const Eigen::Ref<const Eigen::VectorXd>& y_min, const Eigen::Ref<const Eigen::VectorXd>& y_max);

  // One sample: measured y_t (physical) and the reference, either held (l) or previewed
  // (l × N_p, column r−1 = r_{t+r}). Returns u_t (physical).
  const Eigen::VectorXd& step(const Eigen::Ref<const Eigen::VectorXd>& y_meas, const Eigen::Ref<const Eigen::VectorXd>& r);
  const Eigen::VectorXd& step_preview(const Eigen::Ref<const Eigen::VectorXd>& y_meas,
                                      const Eigen::Ref<const Eigen::MatrixXd>& r_future);
  // Learn without controlling: y_t measured, u_t the input applied next (physical).
  void observe(const Eigen::Ref<const Eigen::VectorXd>& y_meas, const Eigen::Ref<const Eigen::VectorXd>& u_applied);
  // If the applied u_{t−1} differed from the last output (e.g. another instance was in
  // control), say so before the next step().
  void set_applied_input(const Eigen::Ref<const Eigen::VectorXd>& u_applied);
  // Off: the predictor keeps its Ξ₀ (e.g. while its user knows the plant is changing and the
  // data would pull the model away); innovations and the dead-input test still run.
  void set_learning(bool on) { learning_ = on; }

  const Eigen::VectorXd& input() const { return u_phys_; }
  const SpcStepReport& report() const { return report_; }
  const SpcHealth& health() const { return health_; }
  const SpcPredictor& predictor() const { return predictor_; }
  SpcPredictor& predictor() { return predictor_; }
  const SpcParams& params() const { return params_; }
  // Predicted outputs of the last plan, ŷ_{t+1..t+N_p} (physical, step-major N_p·l), computed
  // on request (the loop never needs them); valid until the next step, observe or reset.
  Eigen::VectorXd predicted_outputs() const;
  // The inputs of that plan, u_t … u_{t+N_c−1} (physical, m × N_c; held after N_c), a dead input
  // at its held value; also computed on request.
  Eigen::MatrixXd planned_moves() const;

 private:
  const Eigen::VectorXd& run_step(const Eigen::Ref<const Eigen::VectorXd>& y_meas);
  void learn(const Eigen::Ref<const Eigen::VectorXd>& y_scaled);
  void plan();
  void allocate_qp();
  void layout_qp();
  // The solver sized for the inputs live now.
  DenseQp& qp() { return qps_[static_cast<std::size_t>(m_ - m_live_)]; }
  const DenseQp& qp() const { return qps_[static_cast<std::size_t>(m_ - m_live_)]; }
  // live_ and m_live_ from health_.dead.
  void find_live_inputs();
  void build_qp();
  void bound_moves();
  void push_sample(const Eigen::Ref<const Eigen::VectorXd>& u_scaled, const Eigen::Ref<const Eigen::VectorXd>& y_scaled);
  void note_limit_usage();
  void test_dead_inputs(const Eigen::Ref<const Eigen::VectorXd>& innovation);
  void hold_dead_input(int i, double value);

  int m_, l_, p_, np_, nc_, q_;
  SpcParams params_;
  SpcPredictor predictor_;
  QpSettings qp_settings_;
  // One per number of dead inputs (0 … dead_input_max): box, rate and slack rows of the live
  // inputs' moves, then a row per bounded output side and step.
  std::vector<DenseQp> qps_;
  Eigen::VectorXd q_w_;     // Q per scaled unit (l)
  SpcMoveResponse response_;  // ŷ = y_free + G ū and the QP terms of G, from the Markov parameters
  Eigen::VectorXi bounded_outputs_;  // the outputs with a finite y_min or y_max
  int ns_ = 1;                       // slack variables: 1, or one per bounded output

  // scaling
  Eigen::VectorXd u0_, su_, y0_, sy_;
  // scaled limits
  Eigen::VectorXd u_min_, u_max_, du_min_, du_max_, y_min_, y_max_;
  // scaled weights
  Eigen::VectorXd r_w_, rd_w_;

  // past: hist_ = w_p(t) = [z_{t−p}; …; z_{t−1}]
  Eigen::VectorXd hist_, window_, y_s_, u_prev_, y_hat_;
  int real_samples_ = 0;
  bool learning_ = true;
  int gate_closed_for_ = 0;     // samples the learning gate stays shut
  DeadInputTest dead_test_;
  bool dead_test_armed_ = false;  // by a reset from flown data
  Eigen::VectorXd dead_value_;  // scaled value a dead input is held at
  Eigen::VectorXi live_;        // the inputs not held, first m_live_ entries
  int m_live_ = 0;

  // QP data: x = [ū (N_c·m_live); ε], sized for m_live = m (blocks of it are used)
  Eigen::VectorXd y_free_, r_s_;
  Eigen::VectorXd residual_;     // y_free − r (N_p·l)
  Eigen::MatrixXd H_, H_const_, A_;
  Eigen::VectorXd g_, b_, lo_, hi_;

  Eigen::VectorXd u_s_, u_phys_;
  SpcStepReport report_;
  SpcHealth health_;
};

}  // namespace b747::control
