#include "fdi/classifier.h"

#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <utility>

#include "fdi/chi_square.h"

namespace b747::fdi {
namespace {

const ClassifierParams& checked(const ClassifierParams& p) {
  if (!(p.sample_time_s > 0) || p.nis_window_s < p.sample_time_s ||
      !(p.nis_false_alarm_probability > 0 && p.nis_false_alarm_probability < 1) ||
      !(p.weight_threshold > p.weight_floor && p.weight_threshold <= 1) ||
      p.anticipated_dwell_s < 0 || p.unanticipated_dwell_s < 0 ||
      !(p.evidence_log_likelihood_ratio >= 0) || !(p.fault_model_nis_factor >= 1)) {
    throw std::invalid_argument("ClassifierParams out of range");
  }
  return p;
}

int steps(double duration_s, double sample_time_s) {
  return static_cast<int>(std::lround(duration_s / sample_time_s));
}

Imm make_imm(ModelSet set, const ClassifierParams& p) {
  const Eigen::MatrixXd transition =
      fault_transition_matrix(static_cast<Eigen::Index>(set.models.size()), p.onset_probability,
                              p.recovery_probability, p.switch_probability);
  return Imm(std::move(set), transition, p.weight_floor);
}

}  // namespace

Classifier::Classifier(ModelSet set, const ClassifierParams& params)
    : params_(checked(params)),
      imm_(make_imm(std::move(set), params_)),
      mode_time_s_(std::numeric_limits<double>::quiet_NaN()),
      time_s_(std::numeric_limits<double>::quiet_NaN()) {
  const ModelSet& models = imm_.models();
  for (const LinearModel& model : models.models) {
    model_labels_.push_back(model.label);
    for (const FaultParameter& parameter : model.parameters) parameter_labels_.push_back(parameter.label);
  }
  fault_labels_ = models.fault_labels();
  window_ = steps(params_.nis_window_s, params_.sample_time_s);
  anticipated_dwell_steps_ = steps(params_.anticipated_dwell_s, params_.sample_time_s);
  unanticipated_dwell_steps_ = steps(params_.unanticipated_dwell_s, params_.sample_time_s);
  nis_threshold_ = chi_square_quantile(1 - params_.nis_false_alarm_probability,
                                       static_cast<double>(window_ * models.num_outputs()));
  nis_history_ = Eigen::MatrixXd::Zero(window_, imm_.num_models());
  nis_window_ = Eigen::VectorXd::Zero(imm_.num_models());
  llr_history_ = nis_history_;
  llr_window_ = nis_window_;
  parameters_ = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(parameter_labels_.size()));
  du_.resize(models.num_inputs());
  dy_.resize(models.num_outputs());
}

void Classifier::reset() {
  imm_.reset();
  nis_history_.setZero();
  nis_window_.setZero();
  llr_history_.setZero();
  llr_window_.setZero();
  parameters_.setZero();
  samples_ = 0;
  candidate_ = 0;
  candidate_steps_ = 0;
  unexplained_steps_ = 0;
  mode_ = FaultMode{};
  mode_time_s_ = std::numeric_limits<double>::quiet_NaN();
  time_s_ = std::numeric_limits<double>::quiet_NaN();
}

void Classifier::step(double t_s, const Eigen::Ref<const Eigen::VectorXd>& y_meas,
                      const Eigen::Ref<const Eigen::VectorXd>& u_held) {
  const ModelSet& models = imm_.models();
  if (y_meas.size() != dy_.size() || u_held.size() != du_.size()) {
    throw std::invalid_argument("Classifier::step: output or input size differs from the model set");
  }
  time_s_ = t_s;
  dy_ = y_meas - models.y_op;
  for (const Eigen::Index i : models.wrapped_outputs) dy_[i] = std::remainder(dy_[i], 2 * std::numbers::pi);
  du_ = u_held - models.u_op;
  imm_.step(du_, dy_);

  nis_history_.row(samples_ % window_) = imm_.nis().transpose();
  llr_history_.row(samples_ % window_) =
      (imm_.log_likelihoods().array() - imm_.log_likelihoods()[0]).transpose();
  ++samples_;
  nis_window_ = nis_history_.colwise().sum().transpose();
  llr_window_ = llr_history_.colwise().sum().transpose();

  Eigen::Index p = 0;
  for (std::size_t j = 0; j < models.models.size(); ++j) {
    const Eigen::VectorXd& x = imm_.filter(static_cast<Eigen::Index>(j)).x();
    for (const FaultParameter& parameter : models.models[j].parameters) {
      parameters_[p++] = parameter.offset + parameter.scale * x[parameter.state];
    }
  }
  decide();
}

Eigen::Index Classifier::dominant_fault() const {
  const Eigen::Index N = imm_.num_models();
  if (N < 2) return 0;
  Eigen::Index best = 1;
  for (Eigen::Index j = 2; j < N; ++j) {
    if (weights()[j] > weights()[best]) best = j;
  }
  return weights()[best] >= params_.weight_threshold &&
                 llr_window_[best] >= params_.evidence_log_likelihood_ratio
             ? best
             : 0;
}

bool Classifier::explains(Eigen::Index j) const {
  if (nis_window_[j] <= nis_threshold_) return true;
  return j != 0 && j == dominant_fault() && nis_window_[j] <= params_.fault_model_nis_factor * nis_threshold_;
}

void Classifier::decide() {
  if (!nis_window_full() || mode_.unanticipated()) return;
  const Eigen::Index N = imm_.num_models();
  bool any_explains = false;
  for (Eigen::Index j = 0; j < N; ++j) any_explains = any_explains || explains(j);
  unexplained_steps_ = any_explains ? 0 : unexplained_steps_ + 1;
  if (unexplained_steps_ > unanticipated_dwell_steps_) {
    mode_ = FaultMode{FaultMode::kUnanticipated};
    mode_time_s_ = time_s_;
    return;
  }
  if (mode_.anticipated()) return;

  const Eigen::Index best = dominant_fault();
  if (best == 0 || nis_window_[best] > nis_threshold_) {
    candidate_steps_ = 0;
    return;
  }
  candidate_steps_ = best == candidate_ ? candidate_steps_ + 1 : 1;
  candidate_ = best;
  if (candidate_steps_ > anticipated_dwell_steps_) {
    mode_ = FaultMode{static_cast<int>(best)};
    mode_time_s_ = time_s_;
  }
}

}  // namespace b747::fdi
