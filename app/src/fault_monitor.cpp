#include "app/fault_monitor.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include "aircraft/atmosphere.h"
#include "aircraft/dryden_scales.h"
#include "fdi/b747_models.h"
#include "fdi/mode.h"

namespace b747::app {
namespace {

constexpr double kDeg = 180.0 / std::numbers::pi;

// The reduced model's rigid states lead its state vector: u v w p q r phi theta psi h
// (fdi/b747_models.h).
constexpr Eigen::Index kRigidStates = 10;

std::unique_ptr<fdi::Classifier> make_classifier(const fdi::FdiConfig& config, const aircraft::Model& model,
                                                 const aircraft::TrimResult& trim, bool restart) {
  fdi::ModelSet set = fdi::build_b747_model_set(model, aircraft::make_data(model), trim, config.models);
  if (restart) {
    const fdi::SchedulingParams& s = config.scheduling;
    const double sd[kRigidStates] = {s.restart_velocity_std_mps, s.restart_velocity_std_mps, s.restart_velocity_std_mps,
                                     s.restart_rate_std_radps,   s.restart_rate_std_radps,   s.restart_rate_std_radps,
                                     s.restart_attitude_std_rad, s.restart_attitude_std_rad, s.restart_attitude_std_rad,
                                     s.restart_altitude_std_m};
    for (Eigen::Index i = 0; i < kRigidStates; ++i) set.P0(i, i) += sd[i] * sd[i];
  }
  return std::make_unique<fdi::Classifier>(std::move(set), config.classifier);
}

// sin of the flight-path angle from the Table 2 outputs (wind-axis kinematics, no wind)
double sin_flight_path(const aircraft::Outputs& y) {
  using aircraft::Output;
  const double a = y[Output::alpha], b = y[Output::beta], phi = y[Output::phi], th = y[Output::theta];
  return std::cos(a) * std::cos(b) * std::sin(th) -
         (std::sin(phi) * std::sin(b) + std::cos(phi) * std::sin(a) * std::cos(b)) * std::cos(th);
}

// config/fdi.yaml models light turbulence; a stronger one scales its gust deviations by the
// ratio of the MIL-F-8785C sigmas at the trim altitude. Never below light: tuned there, the gust
// model also covers what the linear bank misses of the nonlinear aircraft (with the turbulence
// off and no gust model, the 25 deg turn was declared unanticipated).
fdi::FdiConfig for_turbulence(fdi::FdiConfig config, const aircraft::TurbulenceParams& turbulence, double h_m) {
  const double light = aircraft::dryden_scales(aircraft::TurbulenceIntensity::light, h_m).sigma_u_mps;
  const double ratio = std::max(1.0, aircraft::dryden_scales(turbulence.intensity, h_m).sigma_u_mps / light);
  config.models.turbulence_std_mps *= ratio;
  config.models.turbulence_rate_std_radps *= ratio;
  config.models.turbulence_slow_std_mps *= ratio;
  return config;
}

}  // namespace

struct FaultMonitor::Channels {
  Channels(RunLog& log, const fdi::Classifier& c, double sample_time_s) : g(log.group("/fdi", 1.0 / sample_time_s)) {
    mode = g.add_int("mode", "1", "0 nominal, k > 0 anticipated fault labels[k], -1 unanticipated");
    g.set_attribute(mode, "labels", AttributeValue::Strings(c.model_labels()));
    for (const std::string& label : c.model_labels()) {
      weights.push_back(g.add("weights/" + label, "1", "model probability (IMM)"));
      nis_window.push_back(g.add("nis_window/" + label, "1", "normalised innovations squared, summed over the window"));
      llr_window.push_back(g.add("log_likelihood_ratio/" + label, "1", "sum over the window of ln L_k - ln L_nominal"));
    }
    nis_threshold = g.add("nis_threshold", "1", "chi-square quantile of the windowed NIS test (NaN: window not full)");
    for (const std::string& label : c.parameter_labels())
      parameters.push_back(g.add("parameters/" + label, "SI", "fault parameter estimated by its model's filter"));
    for (const char* output : {"phi", "theta", "psi", "V_tas", "alpha", "beta", "h"})  // Table 2 order
      innovation.push_back(g.add(std::string("nominal_innovation/") + output, "1",
                                 "innovation of the nominal model's filter over its predicted standard deviation"));
    bank = g.add("operating_point/bank_deg", "deg", "bank of the steady turn the model set is linearised at");
    V = g.add("operating_point/V_tas_mps", "m/s", "airspeed the model set is linearised at");
    h = g.add("operating_point/h_m", "m", "altitude the model set is linearised at");
  }

  LogGroup& g;
  IntChannel mode;
  std::vector<Channel> weights, nis_window, llr_window, parameters, innovation;
  Channel nis_threshold, bank, V, h;
};

FaultMonitor::FaultMonitor(const fdi::FdiConfig& config, const aircraft::TurbulenceParams& turbulence,
                           const aircraft::Model& model, const aircraft::TrimSpec& initial,
                           const aircraft::TrimResult& trim, RunLog* log)
    : config_(for_turbulence(config, turbulence, initial.h_m)),
      model_(model),
      initial_(initial),
      classifier_(make_classifier(config_, model, trim, false)),
      y_(static_cast<Eigen::Index>(aircraft::kNumOutputs)),
      u_(static_cast<Eigen::Index>(aircraft::kNumControls)),
      log_(log) {
  op_ = {0.0, trim.phi_rad, initial.V_tas_mps, initial.h_m, initial.turn_rate_deg_s / kDeg,
         initial.V_tas_mps * std::sin(initial.flight_path_deg / kDeg)};
  bank_avg_rad_ = op_.bank_rad;
  V_avg_mps_ = op_.V_tas_mps;
  h_avg_m_ = op_.h_m;
  if (log) channels_ = std::make_unique<Channels>(*log, *classifier_, config_.classifier.sample_time_s);
}

FaultMonitor::~FaultMonitor() = default;

const std::string& FaultMonitor::fault_label(fdi::FaultMode mode) const {
  return classifier_->fault_labels().at(static_cast<std::size_t>(mode.value - 1));
}

void FaultMonitor::reschedule(double t_s, const aircraft::Outputs& measured, const aircraft::Commands& held) {
  aircraft::TrimSpec spec = initial_;
  spec.h_m = measured[aircraft::Output::h];
  spec.V_tas_mps = V_avg_mps_;
  spec.heading_deg = std::remainder(measured[aircraft::Output::psi], 2 * std::numbers::pi) * kDeg;
  spec.flight_path_deg = std::asin(std::clamp(sin_gamma_avg_, -0.25, 0.25)) * kDeg;
  spec.turn_rate_deg_s = aircraft::kGravity_mps2 * std::tan(bank_avg_rad_) / V_avg_mps_ * kDeg;
  spec.pitch_surface = aircraft::PitchTrimSurface::elevator;
  spec.stabilizer_deg = held[aircraft::Control::stabilizer] * kDeg;
  if (latched_.anticipated() && fault_label(latched_) == "elevator_lock") {
    // the elevators stay where the lock holds them; the stabilizer trims
    spec.pitch_surface = aircraft::PitchTrimSurface::stabilizer;
    spec.elevator_deg = elevator_lock_rad_ * kDeg;
  }
  // a steep descent may need less than idle thrust: then the set is linearised level and the
  // descent is a deviation from it
  for (const double gamma_deg : {spec.flight_path_deg, 0.0}) {
    spec.flight_path_deg = gamma_deg;
    try {
      const aircraft::TrimResult trim = aircraft::trim(model_, aircraft::make_data(model_), spec);
      classifier_ = make_classifier(config_, model_, trim, true);
      op_ = {t_s, trim.phi_rad, spec.V_tas_mps, spec.h_m, spec.turn_rate_deg_s / kDeg,
             spec.V_tas_mps * std::sin(gamma_deg / kDeg)};
      return;
    } catch (const aircraft::TrimError& e) {
      if (gamma_deg == 0.0 && log_) log_->event(t_s, "fdi", std::string("no trim to linearise the model set at: ") + e.what());
    }
  }
  // keep the last set; try again only after a further step
  op_.bank_rad = bank_avg_rad_;
  op_.V_tas_mps = V_avg_mps_;
  op_.h_m = h_avg_m_;
}

Eigen::Index FaultMonitor::explaining_model() const {
  return latched_.anticipated() ? static_cast<Eigen::Index>(latched_.value) : 0;
}

void FaultMonitor::latch(double t_s) {
  const fdi::FaultMode now = classifier_->mode();
  // a declaration holds across rebuilds; only an unanticipated one can follow an anticipated
  if (now.nominal() || now == latched_ || (latched_.anticipated() && !now.unanticipated())) {
    if (latched_.anticipated() && now == latched_) elevator_lock_rad_ = lock_estimate();
    return;
  }
  latched_ = now;
  if (now.anticipated()) elevator_lock_rad_ = lock_estimate();
  if (log_) log_->event(t_s, "fdi", "declared " + fdi::describe(latched_, classifier_->fault_labels()));
}

double FaultMonitor::lock_estimate() const {
  const std::vector<std::string>& labels = classifier_->parameter_labels();
  for (std::size_t k = 0; k < labels.size(); ++k)
    if (labels[k] == "elevator_lock.position") return classifier_->parameters()[static_cast<Eigen::Index>(k)];
  return 0.0;
}

void FaultMonitor::step(double t_s, const aircraft::Outputs& measured, const aircraft::Commands& held) {
  using aircraft::Output;
  // An unanticipated declaration is final (nothing follows it), so the bank stops with it; its
  // channels read missing from then on.
  if (latched_.unanticipated()) {
    if (log_) {
      channels_->g.begin_sample(t_s);
      channels_->g.set(channels_->mode, latched_.value);
    }
    return;
  }
  const fdi::SchedulingParams& s = config_.scheduling;
  const double a = config_.classifier.sample_time_s / s.averaging_s;
  bank_avg_rad_ += a * (measured[Output::phi] - bank_avg_rad_);
  V_avg_mps_ += a * (measured[Output::V_tas] - V_avg_mps_);
  h_avg_m_ += a * (measured[Output::h] - h_avg_m_);
  sin_gamma_avg_ += a * (sin_flight_path(measured) - sin_gamma_avg_);
  // Re-linearise only while the models still explain the data: a rebuild restarts the windows,
  // and a fault's departure from the condition must be declared, not linearised about.
  const bool consistent = classifier_->nis_window_full() && classifier_->explains(explaining_model());
  if (consistent &&
      (std::abs(bank_avg_rad_ - op_.bank_rad) > s.bank_step_rad ||
       std::abs(V_avg_mps_ - op_.V_tas_mps) > s.airspeed_step_mps || std::abs(h_avg_m_ - op_.h_m) > s.altitude_step_m))
    reschedule(t_s, measured, held);

  for (std::size_t i = 0; i < aircraft::kNumOutputs; ++i) y_[static_cast<Eigen::Index>(i)] = measured.values[i];
  // the model set's heading and altitude are the trim's; a steady turn moves the heading on
  // at the turn rate, a steady climb or descent the altitude at its rate
  y_[static_cast<Eigen::Index>(aircraft::index(Output::psi))] -= op_.turn_rate_radps * (t_s - op_.t_s);
  y_[static_cast<Eigen::Index>(aircraft::index(Output::h))] -= op_.climb_rate_mps * (t_s - op_.t_s);
  for (std::size_t i = 0; i < aircraft::kNumControls; ++i) u_[static_cast<Eigen::Index>(i)] = held.values[i];
  classifier_->step(t_s, y_, u_);
  latch(t_s);
  if (!log_) return;
  Channels& ch = *channels_;
  ch.g.begin_sample(t_s);
  ch.g.set(ch.mode, latched_.value);
  for (std::size_t k = 0; k < ch.weights.size(); ++k) {
    const auto i = static_cast<Eigen::Index>(k);
    ch.g.set(ch.weights[k], classifier_->weights()[i]);
    ch.g.set(ch.nis_window[k], classifier_->nis_window()[i]);
    ch.g.set(ch.llr_window[k], classifier_->log_likelihood_ratio_window()[i]);
  }
  ch.g.set(ch.nis_threshold, classifier_->nis_window_full() ? classifier_->nis_threshold() : std::nan(""));
  for (std::size_t k = 0; k < ch.parameters.size(); ++k)
    ch.g.set(ch.parameters[k], classifier_->parameters()[static_cast<Eigen::Index>(k)]);
  const fdi::KalmanFilter& nominal = classifier_->imm().filter(0);
  for (std::size_t k = 0; k < ch.innovation.size(); ++k) {
    const auto i = static_cast<Eigen::Index>(k);
    ch.g.set(ch.innovation[k], nominal.innovation()[i] / std::sqrt(nominal.innovation_covariance()(i, i)));
  }
  ch.g.set(ch.bank, op_.bank_rad * kDeg);
  ch.g.set(ch.V, op_.V_tas_mps);
  ch.g.set(ch.h, op_.h_m);
}

}  // namespace b747::app
