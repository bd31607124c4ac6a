// The multiple-model fault classifier (paper Sec. II.B) at the 10 Hz rate: an IMM over the
// model set gives the model weights; windowed normalised-innovation-squared (NIS) chi-square
// tests say which models explain the data. Decision, latched with its time:
//   anticipated fault k  when model k has weight >= weight_threshold, passes its NIS test and
//                        beats the nominal model by evidence_log_likelihood_ratio over the NIS
//                        window, for anticipated_dwell_s;
//   unanticipated        when every model, nominal included, fails its NIS test for
//                        unanticipated_dwell_s (also after an anticipated declaration: the
//                        fault then was not the anticipated one).
// A declared fault never returns to nominal. Allocation-free step().
#pragma once

#include <Eigen/Dense>
#include <string>
#include <vector>

#include "fdi/imm.h"
#include "fdi/linear_model.h"
#include "fdi/mode.h"

namespace b747::fdi {

struct ClassifierParams {
  double sample_time_s = 0;
  double weight_floor = 0;           // minimum model weight, so a model can come back
  double onset_probability = 0;      // per step, nominal → each anticipated fault
  double recovery_probability = 0;   // per step, fault → nominal
  double switch_probability = 0;     // per step, fault → each other fault (optional, default 0)
  double weight_threshold = 0;       // a fault model "dominates" at this weight
  double anticipated_dwell_s = 0;
  double nis_window_s = 0;                 // window of the summed NIS, W = round(window / T)
  double nis_false_alarm_probability = 0;  // per test, under the tested model: the χ²(W·p) tail
  double unanticipated_dwell_s = 0;
  // Evidence for an anticipated declaration: Σ over the NIS window of ln Λ_k − ln Λ_nominal.
  // A surface locked where its command sits explains the data exactly as well as the nominal
  // (ratio ≈ 0); only a command that moves while the response does not follow builds the ratio.
  // Optional, default 0 (the weight alone decides).
  double evidence_log_likelihood_ratio = 0;
  // For the unanticipated decision ("no model explains the data"), the fault model that
  // dominates (weight ≥ weight_threshold and the evidence over the nominal) explains them up to
  // this multiple of the χ² quantile; every other test is exact, the anticipated declaration's
  // too. A fault model is linear about the pre-fault condition while the aircraft departs from
  // it, so it explains a real fault less well than its noise model says. Optional, default 1.
  double fault_model_nis_factor = 1;

  template <class V>
  void visit(V& v) {
    v.field("sample_time_s", sample_time_s, 1e-3, 10.0);
    v.field("weight_floor", weight_floor, 1e-12, 0.1);
    v.field("onset_probability", onset_probability, 0.0, 0.1);
    v.field("recovery_probability", recovery_probability, 0.0, 0.1);
    v.optional("switch_probability", switch_probability, 0.0, 0.1);
    v.field("weight_threshold", weight_threshold, 0.5, 1.0);
    v.field("anticipated_dwell_s", anticipated_dwell_s, 0.0, 100.0);
    v.field("nis_window_s", nis_window_s, 1e-3, 100.0);
    v.field("nis_false_alarm_probability", nis_false_alarm_probability, 1e-15, 0.5);
    v.field("unanticipated_dwell_s", unanticipated_dwell_s, 0.0, 100.0);
    v.optional("evidence_log_likelihood_ratio", evidence_log_likelihood_ratio, 0.0, 1e6);
    v.optional("fault_model_nis_factor", fault_model_nis_factor, 1.0, 100.0);
  }
  template <class C>
  void check(C& c) const {
    if (nis_window_s < sample_time_s) c.fail("nis_window_s", "shorter than one sample");
    if (weight_threshold <= weight_floor) c.fail("weight_threshold", "not above weight_floor");
  }
};

class Classifier {
 public:
  // Throws std::invalid_argument for an inconsistent model set or parameters.
  Classifier(ModelSet set, const ClassifierParams& params);

  // Back to the state of construction: nominal, no declaration, empty windows. No allocation.
  void reset();

  // One 10 Hz tick at time t_s: y_meas the measured outputs now, u_held the commands held over
  // the interval that ends now (absolute values; the operating point is subtracted here).
  void step(double t_s, const Eigen::Ref<const Eigen::VectorXd>& y_meas,
            const Eigen::Ref<const Eigen::VectorXd>& u_held);

  FaultMode mode() const { return mode_; }
  // Time of the current declaration; NaN while nominal.
  double mode_time_s() const { return mode_time_s_; }

  // For logging, all sized at construction and updated by step().
  double time_s() const { return time_s_; }
  const std::vector<std::string>& model_labels() const { return model_labels_; }  // [0] nominal
  const std::vector<std::string>& fault_labels() const { return fault_labels_; }  // for describe()
  const Eigen::VectorXd& weights() const { return imm_.weights(); }
  const Eigen::VectorXd& nis() const { return imm_.nis(); }           // this step, per model
  const Eigen::VectorXd& nis_window() const { return nis_window_; }   // summed over the window
  double nis_threshold() const { return nis_threshold_; }             // χ²(W·p) quantile
  // Model j explains the data: its window passes the test (the dominant fault model's at
  // fault_model_nis_factor × the quantile).
  bool explains(Eigen::Index j) const;
  bool nis_window_full() const { return samples_ >= window_; }
  // Σ over the same window of ln Λ_j − ln Λ_nominal, per model ([0] is 0).
  const Eigen::VectorXd& log_likelihood_ratio_window() const { return llr_window_; }
  // Every fault model's parameters (stuck positions, runaway rates), estimated by its filter.
  const std::vector<std::string>& parameter_labels() const { return parameter_labels_; }
  const Eigen::VectorXd& parameters() const { return parameters_; }
  const Imm& imm() const { return imm_; }

 private:
  void decide();
  // The most probable fault model if it has weight_threshold and the evidence, else 0.
  Eigen::Index dominant_fault() const;

  ClassifierParams params_;
  Imm imm_;
  std::vector<std::string> model_labels_, fault_labels_, parameter_labels_;
  Eigen::Index window_ = 0;
  int anticipated_dwell_steps_ = 0, unanticipated_dwell_steps_ = 0;
  double nis_threshold_ = 0;
  Eigen::MatrixXd nis_history_, llr_history_;  // window_ x N ring buffers
  Eigen::VectorXd nis_window_, llr_window_, parameters_, du_, dy_;
  Eigen::Index samples_ = 0;
  Eigen::Index candidate_ = 0;
  int candidate_steps_ = 0, unexplained_steps_ = 0;
  FaultMode mode_{};
  double mode_time_s_;
  double time_s_;
};

}  // namespace b747::fdi
