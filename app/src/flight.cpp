#include "app/flight.h"

#include <cmath>
#include <numbers>
#include <sstream>

#include "plant_system.h"

namespace b747::app {
namespace {

std::vector<double> plant_tolerances(const IntegratorSettings& s) {
  if (!s.absolute_tol_scale) return {};  // absolute_tol for every state
  return plant_absolute_tolerances(s.absolute_tol, *s.absolute_tol_scale);
}

std::int64_t tick_of(double t_s) { return std::llround(t_s / kTick_s); }

Setpoints initial_setpoints(const aircraft::TrimSpec& trim) {
  return {trim.h_m, trim.heading_deg * std::numbers::pi / 180.0, trim.V_tas_mps};
}

std::string envelope_message(double t_s, const aircraft::FlightState& s, const char* what) {
  constexpr double deg = 180.0 / std::numbers::pi;
  std::ostringstream msg;
  msg << what << " before t = " << t_s << " s (h " << s.h_m << " m, V " << s.V_tas_mps
      << " m/s, alpha " << s.alpha_rad * deg << " deg, beta " << s.beta_rad * deg << " deg)";
  return msg.str();
}

}  // namespace

struct Flight::Parts {
  Parts(const aircraft::Model& model, const aircraft::Data& data, const FlightSetup& setup,
        const aircraft::TrimResult& trim)
      : plant(model, data),
        integrator(make_integrator(plant, setup.integrator, 0.0, trim.x.data(),
                                   plant_tolerances(setup.integrator))),
        turbulence(setup.turbulence, model.span_m, kTick_s, setup.seed),
        wind(setup.wind),
        sensors(setup.sensors, setup.seed),
        true_heading({.noise_enabled = false}, 0),
        loop(kTick_s),
        x(trim.x) {
    plant.commands = trim.u;
    // g_0, from the trim state as the first tick's sensors would see it without a gust
    const aircraft::FlightState start = aircraft::observe(model, data, trim.x.data());
    plant.gust.hold(0.0, gust_sample(trim.x.data(), start.V_tas_mps, start.h_m));
  }

  // The next sample of turbulence plus steady wind, drawn at the state x (V, h observed there).
  aircraft::Gust gust_sample(const double* x_now, double V_tas_mps, double h_m) {
    const Eigen::Matrix3d C_b_to_n = aircraft::rotation_body_to_ned(aircraft::quaternion_of(x_now));
    aircraft::Gust g = turbulence.step(V_tas_mps, h_m);
    g.velocity_b_mps += wind.velocity_b_mps(C_b_to_n, h_m);
    return g;
  }

  PlantSystem plant;
  std::unique_ptr<Integrator> integrator;
  aircraft::DrydenTurbulence turbulence;
  aircraft::SteadyWind wind;
  aircraft::SensorModel sensors;
  aircraft::SensorModel true_heading;  // noise off: only unwraps ψ for the record
  TickLoop loop;
  aircraft::State x;                   // scratch for state changes (faults)
  aircraft::FlightState flight;
  aircraft::Gust gust;
  aircraft::Outputs measured;
  Setpoints setpoints;
};

Flight::Flight(const FlightSetup& setup)
    : model_(*setup.model),
      data_(aircraft::make_data(model_)),
      trim_(aircraft::trim(model_, data_, setup.initial)),
      setup_(setup),
      references_(initial_setpoints(setup.initial), setup.references),
      parts_(std::make_unique<Parts>(model_, data_, setup_, trim_)) {
  add_stages();
}

Flight::~Flight() = default;

void Flight::add_stages() {
  Parts& p = *parts_;
  p.loop.add_stage("sensors", 1, [this, &p](const Tick& tick) {
    p.gust = p.plant.gust.at(tick.t_s);  // g_k
    p.flight = aircraft::observe(model_, data_, tick.x, p.gust);
    if (p.plant.last_status() == aircraft::Status::out_of_envelope)
      throw EnvelopeExceeded(envelope_message(tick.t_s, p.flight, "state left the model's envelope"));
    if (p.flight.h_m < 0.0) throw EnvelopeExceeded(envelope_message(tick.t_s, p.flight, "ground impact"));
    const aircraft::Outputs truth = aircraft::true_outputs(p.flight);
    p.measured = p.sensors.measure(truth);
    p.flight.psi_rad = p.true_heading.measure(truth)[aircraft::Output::psi];
  });
  p.loop.add_stage("controller", kTicksPerControlStep, [this, &p](const Tick& tick) {
    p.setpoints = references_.at(tick.t_s);
    if (progress_) progress_(tick.t_s);
    if (!controller_) return;
    controller_->step(tick.t_s, p.measured, p.setpoints, p.plant.commands);
    p.loop.mark_discontinuity();
  });
  p.loop.add_stage("faults", 1, [this, &p](const Tick& tick) {
    for (const TimedFault& f : setup_.faults) {
      if (tick_of(f.t_s) != tick.k) continue;
      std::copy(tick.x, tick.x + aircraft::kNumStates, p.x.begin());
      aircraft::activate_fault(model_, data_, f.fault, tick.t_s, p.x.data());
      p.loop.replace_state(p.x.data());
      if (fault_listener_) fault_listener_(tick.t_s, f.fault);
    }
  });
  // One tick ahead: g_{k+1} from V and h at t_k, the sample the right-hand side ramps to over
  // [t_k, t_{k+1}]. The gust is continuous, so this is no discontinuity (docs/architecture.md).
  p.loop.add_stage("turbulence", 1, [&p](const Tick& tick) {
    p.plant.gust.ramp_to(static_cast<double>(tick.k + 1) * kTick_s,
                         p.gust_sample(tick.x, p.flight.V_tas_mps, p.flight.h_m));
  });
  p.loop.add_stage("recorder", 1, [this, &p](const Tick& tick) {
    if (recorder_) recorder_({tick, p.flight, p.measured, p.plant.commands, p.setpoints, p.gust});
  });
}

LoopEnd Flight::run(double duration_s, const std::atomic<bool>* stop) {
  return parts_->loop.run(*parts_->integrator, tick_of(duration_s), stop);
}

double Flight::end_time_s() const { return static_cast<double>(std::max<std::int64_t>(parts_->loop.last_tick(), 0)) * kTick_s; }

IntegratorStats Flight::integrator_stats() const { return parts_->integrator->stats(); }

}  // namespace b747::app
