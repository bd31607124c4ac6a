#include "app/spc_flight.h"

#include <algorithm>
#include <array>
#include <cstdint>
#include <cstdio>
#include <optional>
#include <numbers>
#include <stdexcept>
#include <string>

#include "app/config_error.h"

namespace b747::app {
namespace {

constexpr double kDeg = 180.0 / std::numbers::pi;
constexpr double kControlDt_s = kTick_s * kTicksPerControlStep;
// identification flights draw their own turbulence and noise: a stream of their own per mode
constexpr std::uint64_t kIdentificationStream = 0x1D3A'F11C'0000'0001ULL;

std::uint64_t identification_seed(int design_seed, InputSetKind kind) {
  return static_cast<std::uint64_t>(design_seed) ^ (kIdentificationStream + static_cast<std::uint64_t>(kind));
}

std::string hex(double x) {
  char text[32];
  std::snprintf(text, sizeof text, "%a", x);
  return text;
}

std::vector<double> switch_probabilities(const SpcModeParams& p, const SpcFlightParams& all) {
  if (!p.excitation_switch_probability.empty()) return p.excitation_switch_probability;
  return std::vector<double>(p.excitation_amplitude.size(), all.excitation.switch_probability);
}

std::string hex_list(const std::vector<double>& values) {
  std::string text = "[";
  for (const double x : values) text += hex(x) + ",";
  return text + "]";
}

// Everything the mode adds to the run's context: the identification flight is a function of
// the two together.
std::string identification_key(const std::string& context, InputSetKind kind, const SpcModeParams& p,
                               const SpcFlightParams& all, int samples) {
  return context + "\nidentification: {set: " + std::string(to_string(kind)) + ", samples: " +
         std::to_string(samples) + ", seed: " + std::to_string(all.identification_seed) +
         ", switch_probabilities: " + hex_list(switch_probabilities(p, all)) +
         ", amplitudes: " + hex_list(p.excitation_amplitude) + "}";
}

IdentificationData identification_data(const IdentificationSource& source, const FlightSetup& setup,
                                       InputSetKind kind, const SpcModeParams& p, const SpcFlightParams& all,
                                       int samples) {
  const std::string key = identification_key(source.context, kind, p, all, samples);
  if (source.cache)
    if (std::optional<IdentificationData> hit = source.cache->load(key)) return *std::move(hit);
  IdentificationData data = identification_flight(setup, kind, p.excitation_amplitude, switch_probabilities(p, all), samples, {},
                                                  identification_seed(all.identification_seed, kind));
  if (source.cache) source.cache->store(key, data);
  return data;
}

// The predictor's starting factor depends on the data and on how the mode's SPC reads them.
std::string factor_key(const std::string& data_key, const SpcModeParams& p) {
  return data_key + "\npredictor factor: {past_horizon: " + std::to_string(p.spc.past_horizon) +
         ", estimate_offset: " + std::to_string(p.spc.estimate_offset) + ", output_scale: " +
         hex_list(p.output_scale) + "}";
}

// The starting factor of `spc` from the mode's identification data: computed once (a QR of the
// j × n data matrix, as costly as a few seconds of flight) and cached like the data.
void initialise_from_identification(control::Spc& spc, const IdentificationSource& source, const FlightSetup& setup,
                                    InputSetKind kind, const SpcModeParams& p, const SpcFlightParams& all,
                                    int samples) {
  const std::string key = factor_key(identification_key(source.context, kind, p, all, samples), p);
  const double effective_samples = samples - p.spc.past_horizon;
  if (source.cache)
    if (std::optional<Eigen::MatrixXd> hit = source.cache->load_factor(key);
        hit && hit->rows() == spc.predictor().factor_size()) {
      spc.initialise_from_factor(*hit, effective_samples);
      return;
    }
  const IdentificationData data = identification_data(source, setup, kind, p, all, samples);
  spc.initialise(data.u, data.y);
  if (source.cache) source.cache->store_factor(key, spc.predictor().factor());
}

std::vector<double> zeros(int n) { return std::vector<double>(static_cast<std::size_t>(n), 0.0); }

void require_size(const std::vector<double>& v, std::size_t n, const char* what) {
  if (v.size() != n)
    throw std::invalid_argument(std::string("SPC mode: ") + what + " needs " + std::to_string(n) +
                                " values, got " + std::to_string(v.size()));
}

const SpcModeParams& mode_params(const SpcFlightParams& p, InputSetKind kind) {
  switch (kind) {
    case InputSetKind::nominal: return p.nominal;
    case InputSetKind::elevator_lock: return p.elevator_lock;
    case InputSetKind::unanticipated: return p.unanticipated;
  }
  throw std::logic_error("unknown input set");
}

}  // namespace

struct SpcFlight::Mode {
  // The elevator-lock mode is identified on the unfaulted aircraft: its input set leaves the
  // elevators at trim, exactly where a lock at the trim position would hold them.
  Mode(InputSetKind kind, const SpcModeParams& p, const FlightSetup& setup,
       const aircraft::TrimResult& trim, const aircraft::Outputs& y_trim, const SpcFlightParams& all,
       const IdentificationSource& source)
      : set(kind, trim.u),
        spc(set.size(), static_cast<int>(aircraft::kNumOutputs), p.spc, operating_point(p, y_trim)),
        u(set.size()) {
    require_size(p.excitation_amplitude, static_cast<std::size_t>(set.size()), "excitation_amplitude");
    const int samples = static_cast<int>(std::lround(all.identification_s / kControlDt_s)) + p.spc.past_horizon;
    try {
      initialise_from_identification(spc, source, setup, kind, p, all, samples);
    } catch (const control::SpcDataError& e) {
      throw ConfigError({"controller.spc." + std::string(to_string(kind)) +
                         ": its identification data do not determine the predictor (" + e.what() +
                         "): the excitation must move every input independently (excitation_amplitude, "
                         "the PRBS switch probability, identification_s)"});
    }
    Eigen::VectorXd u_min(set.size()), u_max(set.size()), rate_min(set.size()), rate_max(set.size());
    set.limits(*setup.model, kControlDt_s, u_min.data(), u_max.data(), rate_min.data(), rate_max.data());
    spc.set_input_limits(u_min, u_max, rate_min, rate_max);
    if (!p.output_min.empty() || !p.output_max.empty()) {
      require_size(p.output_min, aircraft::kNumOutputs, "output_min");
      require_size(p.output_max, aircraft::kNumOutputs, "output_max");
      spc.set_output_limits(Eigen::Map<const Eigen::VectorXd>(p.output_min.data(), aircraft::kNumOutputs),
                            Eigen::Map<const Eigen::VectorXd>(p.output_max.data(), aircraft::kNumOutputs));
    }
    spc.reset();
  }

  static control::SpcOperatingPoint operating_point(const SpcModeParams& p, const aircraft::Outputs& y_trim) {
    require_size(p.output_scale, aircraft::kNumOutputs, "output_scale");
    const int m = static_cast<int>(p.excitation_amplitude.size());
    return {zeros(m), p.excitation_amplitude,
            std::vector<double>(y_trim.values.begin(), y_trim.values.end()), p.output_scale};
  }

  InputSet set;
  control::Spc spc;
  Eigen::VectorXd u;
};

struct SpcFlight::Channels {
  explicit Channels(RunLog& log) : g(log.group("/control", 1.0 / kControlDt_s)) {
    h_ref = g.add("reference/h_ref_m", "m", "altitude reference (scenario)");
    psi_ref = g.add("reference/psi_ref_deg", "deg", "heading reference (scenario), unwrapped");
    phi_ref = g.add("reference/phi_ref_deg", "deg", "roll reference from the outer loop (eq. 2)");
    theta_ref = g.add("reference/theta_ref_deg", "deg", "pitch reference from the outer loop (eq. 1)");
    V_ref = g.add("reference/V_tas_ref_mps", "m/s", "airspeed reference");
    beta_ref = g.add("reference/beta_ref_deg", "deg", "sideslip reference");
    status = g.add_int("spc/status", "1", "0 solved, 1 held last input (QP did not solve)");
    qp_status = g.add_int("spc/qp_status", "1", "0 solved, 1 max iterations, 2 infeasible, 3 numerical failure");
    qp_iterations = g.add_int("spc/qp_iterations", "1", "active-set changes of the QP");
    rejected = g.add_int("spc/predictor_rejected", "1", "1 when the growth guard kept the last predictor");
    innovation = g.add("spc/innovation_normalised", "1", "a-priori innovation against R22 R22'/N_eff, per output");
    growth = g.add("spc/growth_ratio", "1", "Markov-parameter growth over the horizon of the candidate predictor");
    min_r11 = g.add("spc/min_diag_r11", "1", "smallest |diag R11| (scaled)");
    cond_r11 = g.add("spc/cond_r11", "1", "max/min |diag R11|");
    slack = g.add("spc/slack", "1", "soft output-constraint slack (scaled)");
    input_set = g.add_int("spc/input_set", "1", "Table 1 input set flying: labels[k]");
    learning = g.add_int("spc/learning", "1", "1 when the predictor learned this step (0: learning gate shut, or the first p samples)");
    dead_inputs = g.add_int("spc/dead_inputs", "1", "bit k set: input k of the flying set is held as dead");
    dead_evidence = g.add("spc/dead_evidence_max", "1", "largest dead-input evidence among inputs still acting");
    g.set_attribute(input_set, "labels", {"nominal", "elevator_lock", "unanticipated"});
    relaxed_limits = g.add_int("spc/relaxed_limits", "1",
                               "steps whose input bounds were widened to the rate-reachable set, counted since the "
                               "flying mode started (restarts at 0 on a reconfiguration)");
    for (std::size_t k = 0; k < kMaxLoggedInputs; ++k) {
      const std::string index = std::to_string(k);
      input_effect[k] = g.add("spc/input_effect_" + index, "1",
                              "input " + index + " of the flying set: norm of its Markov column over the horizon "
                              "(scaled); NaN when the set has fewer inputs");
      limit_fraction[k] = g.add("spc/limit_fraction_" + index, "1",
                                "input " + index + " of the flying set: exponentially weighted fraction of steps "
                                "on a u bound; NaN when the set has fewer inputs");
    }
  }

  // The largest Table 1 input set (unanticipated) has 7 inputs.
  static constexpr std::size_t kMaxLoggedInputs = 7;

  LogGroup& g;
  Channel h_ref, psi_ref, phi_ref, theta_ref, V_ref, beta_ref;
  IntChannel status, qp_status, qp_iterations, rejected, input_set, learning, dead_inputs, relaxed_limits;
  Channel innovation, growth, min_r11, cond_r11, slack, dead_evidence;
  std::array<Channel, kMaxLoggedInputs> input_effect, limit_fraction;
};

// The last p samples of (commands applied after y_k, y_k), for a bumpless switch: the new
// mode's past window is these samples seen through its own input set.
struct SpcFlight::History {
  explicit History(int p) : commands(static_cast<std::size_t>(p)), outputs(static_cast<std::size_t>(p)) {}
  void push(const aircraft::Commands& u, const aircraft::Outputs& y) {
    commands[next] = u;
    outputs[next] = y;
    next = (next + 1) % commands.size();
    size = std::min(size + 1, commands.size());
  }
  bool full() const { return size == commands.size(); }
  std::vector<aircraft::Commands> commands;
  std::vector<aircraft::Outputs> outputs;
  std::size_t next = 0, size = 0;
};

InputSetKind input_set_for(fdi::FaultMode mode, const std::string& fault_label) {
  if (mode.nominal()) return InputSetKind::nominal;
  if (mode.anticipated() && fault_label == "elevator_lock") return InputSetKind::elevator_lock;
  return InputSetKind::unanticipated;
}

SpcFlight::SpcFlight(const SpcFlightParams& params, const FlightSetup& setup,
                     const aircraft::TrimResult& trim, const FaultMonitor* monitor, RunLog* log,
                     IdentificationSource identification)
    : params_(params),
      setup_(setup),
      trim_(trim),
      monitor_(monitor),
      log_(log),
      identification_(std::move(identification)),
      outer_(params.outer),
      y_(static_cast<Eigen::Index>(aircraft::kNumOutputs)),
      r_(static_cast<Eigen::Index>(aircraft::kNumOutputs)) {
  const aircraft::Data data = aircraft::make_data(*setup.model);
  y_trim_ = aircraft::true_outputs(aircraft::observe(*setup.model, data, trim.x.data()));
  active_ = std::make_unique<Mode>(InputSetKind::nominal, params.nominal, setup, trim, y_trim_, params, identification_);
  history_ = std::make_unique<History>(params.nominal.spc.past_horizon);
  if (log) channels_ = std::make_unique<Channels>(*log);
}

SpcFlight::~SpcFlight() = default;

void SpcFlight::reconfigure(double t_s, InputSetKind kind) {
  auto next = std::make_unique<Mode>(kind, mode_params(params_, kind), setup_, trim_, y_trim_, params_, identification_);
  const int p = next->spc.params().past_horizon;
  if (history_->full() && static_cast<std::size_t>(p) <= history_->size) {
    Eigen::MatrixXd u_past(next->set.size(), p), y_past(static_cast<Eigen::Index>(aircraft::kNumOutputs), p);
    const std::size_t n = history_->commands.size();
    for (int k = 0; k < p; ++k) {
      const std::size_t i = (history_->next + n - static_cast<std::size_t>(p) + static_cast<std::size_t>(k)) % n;
      next->set.read(history_->commands[i], u_past.col(k).data());
      for (std::size_t o = 0; o < aircraft::kNumOutputs; ++o)
        y_past(static_cast<Eigen::Index>(o), k) = history_->outputs[i].values[o];
    }
    next->spc.reset(u_past, y_past);
  }
  active_ = std::move(next);
  if (log_) log_->event(t_s, "reconfiguration", std::string("input set ") + std::string(to_string(kind)));
}

void SpcFlight::step(double t_s, const aircraft::Outputs& measured, const Setpoints& refs,
                     aircraft::Commands& commands) {
  using aircraft::Output;
  if (monitor_ && !(monitor_->mode() == handled_)) {
    handled_ = monitor_->mode();
    const std::string label = handled_.anticipated() ? monitor_->fault_label(handled_) : std::string();
    const InputSetKind kind = input_set_for(handled_, label);
    if (kind != active_->set.kind()) reconfigure(t_s, kind);
    if (kind == InputSetKind::elevator_lock)
      airspeed_offset_target_mps_ = params_.reconfiguration.elevator_lock_airspeed_increase_mps;
  }
  const double max_change = params_.reconfiguration.airspeed_reference_rate_mps2 * kControlDt_s;
  airspeed_offset_mps_ += std::clamp(airspeed_offset_target_mps_ - airspeed_offset_mps_, -max_change, max_change);
  const control::OuterLoopCommand c = outer_.step(kControlDt_s, measured[Output::h], refs.h_m,
                                                  measured[Output::psi], refs.psi_rad,
                                                  measured[Output::alpha], refs.V_tas_mps + airspeed_offset_mps_);
  for (std::size_t o = 0; o < aircraft::kNumOutputs; ++o) y_[static_cast<Eigen::Index>(o)] = measured.values[o];
  // only φ, θ, V and β carry weight (paper Sec. V); the others are references to themselves
  r_ = y_;
  r_[static_cast<Eigen::Index>(aircraft::index(Output::phi))] = c.phi_ref_rad;
  r_[static_cast<Eigen::Index>(aircraft::index(Output::theta))] = c.theta_ref_rad;
  r_[static_cast<Eigen::Index>(aircraft::index(Output::V_tas))] = c.V_tas_ref_mps;
  r_[static_cast<Eigen::Index>(aircraft::index(Output::beta))] = 0.0;
  const Eigen::VectorXd& u = active_->spc.step(y_, r_);
  if (const int dead = active_->spc.report().input_declared_dead; dead >= 0 && log_) {
    const SpcInput& input = active_->set.input(dead);
    const double held = u[dead] * (input.is_engine ? 1.0 : kDeg);
    char text[96];
    std::snprintf(text, sizeof text, "%s held at %+.2f %s from trim", input.name.c_str(), held,
                  input.is_engine ? "EPR" : "deg");
    log_->event(t_s, "dead input", text);
  }
  active_->set.apply(u.data(), commands);
  history_->push(commands, measured);

  if (!channels_) return;
  Channels& ch = *channels_;
  const control::SpcStepReport& rep = active_->spc.report();
  const control::SpcHealth& health = active_->spc.health();
  ch.g.begin_sample(t_s);
  ch.g.set(ch.input_set, static_cast<std::int32_t>(active_->set.kind()));
  ch.g.set(ch.h_ref, refs.h_m);
  ch.g.set(ch.psi_ref, refs.psi_rad * kDeg);
  ch.g.set(ch.phi_ref, c.phi_ref_rad * kDeg);
  ch.g.set(ch.theta_ref, c.theta_ref_rad * kDeg);
  ch.g.set(ch.V_ref, c.V_tas_ref_mps);  // with the fault-mode raise
  ch.g.set(ch.beta_ref, 0.0);
  ch.g.set(ch.status, static_cast<std::int32_t>(rep.status));
  ch.g.set(ch.qp_status, static_cast<std::int32_t>(rep.qp_status));
  ch.g.set(ch.qp_iterations, rep.qp_iterations);
  ch.g.set(ch.rejected, rep.predictor_rejected ? 1 : 0);
  ch.g.set(ch.innovation, health.innovation_normalised);
  ch.g.set(ch.growth, health.growth_ratio);
  ch.g.set(ch.min_r11, health.min_diag_r11);
  ch.g.set(ch.cond_r11, health.cond_estimate_r11);
  ch.g.set(ch.slack, rep.slack);
  ch.g.set(ch.learning, rep.predictor_updated ? 1 : 0);
  std::int32_t dead_bits = 0;
  double evidence = 0.0;
  for (Eigen::Index i = 0; i < health.dead.size(); ++i) {
    if (health.dead(i)) dead_bits |= std::int32_t{1} << i;
    else evidence = std::max(evidence, health.dead_evidence(i));
  }
  ch.g.set(ch.dead_inputs, dead_bits);
  ch.g.set(ch.dead_evidence, evidence);
  ch.g.set(ch.relaxed_limits, static_cast<std::int32_t>(std::min<long>(health.relaxed_limits, INT32_MAX)));
  const auto inputs = std::min(static_cast<std::size_t>(health.input_effect.size()), Channels::kMaxLoggedInputs);
  for (std::size_t k = 0; k < inputs; ++k) {
    ch.g.set(ch.input_effect[k], health.input_effect(static_cast<Eigen::Index>(k)));
    ch.g.set(ch.limit_fraction[k], health.limit_fraction(static_cast<Eigen::Index>(k)));
  }
}

}  // namespace b747::app
