#include "app/run.h"

#include <chrono>
#include <cmath>
#include <sstream>

#include "app/config_writer.h"
#include "app/progress.h"
#include "app/tick_loop.h"
#include "plant_channels.h"
#include "plant_system.h"

namespace b747::app {
namespace {

constexpr double kTick_s = 0.01;

// The state left the region where the model means anything: the run has diverged.
class EnvelopeExceeded : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

std::int64_t tick_of(double t_s) { return std::llround(t_s / kTick_s); }

struct ScheduledFault {
  std::int64_t tick;
  const FaultEvent* event;
};

}  // namespace

RunSummary fly(const Scenario& scenario, const RunOptions& options) {
  const auto wall_start = std::chrono::steady_clock::now();
  const aircraft::Model model = aircraft::build_model(*scenario.aircraft);
  aircraft::Data data = aircraft::make_data(model);
  const aircraft::TrimResult trimmed = aircraft::trim(model, data, scenario.initial);

  RunLog log(options.log_path, LogOptions{.deflate_level = scenario.log.deflate_level});
  log.set_attribute("scenario", options.resolved_yaml);
  log.set_attribute("scenario_name", scenario.name);
  log.set_attribute("seed", options.seed);
  log.set_attribute("sample_convention", "x(t_k) and the inputs applied on [t_k, t_k+1)");
  PlantChannels plant_log(log.group("/plant", 1.0 / kTick_s));

  PlantSystem plant(model, data);
  plant.commands = trimmed.u;
  aircraft::State x = trimmed.x;
  IntegratorSettings integrator_settings = scenario.integrator;
  CvodeIntegrator integrator(plant, integrator_settings, 0.0, x.data());

  const auto seed = static_cast<std::uint64_t>(options.seed);
  aircraft::DrydenTurbulence turbulence(scenario.turbulence, model.span_m, kTick_s, seed);
  const aircraft::SteadyWind wind(scenario.wind);
  aircraft::SensorModel sensors(scenario.sensors, seed);
  aircraft::SensorModel true_heading({.noise_enabled = false}, 0);  // unwraps ψ for the log
  aircraft::Outputs measured;

  std::vector<ScheduledFault> faults;
  for (const FaultEvent& f : scenario.faults) faults.push_back({tick_of(f.t_s), &f});

  TickLoop loop(kTick_s);
  aircraft::FlightState flight;
  loop.add_stage("sensors", 1, [&](const Tick& tick) {
    flight = aircraft::observe(model, data, tick.x, plant.gust);
    if (plant.last_status() == aircraft::Status::out_of_envelope) {
      std::ostringstream msg;
      msg << "state left the model's envelope before t = " << tick.t_s << " s (h " << flight.h_m
          << " m, V " << flight.V_tas_mps << " m/s, alpha " << flight.alpha_rad * 57.29578
          << " deg, beta " << flight.beta_rad * 57.29578 << " deg)";
      throw EnvelopeExceeded(msg.str());
    }
    measured = sensors.measure(aircraft::true_outputs(flight));
  });
  loop.add_stage("faults", 1, [&](const Tick& tick) {
    for (const ScheduledFault& f : faults) {
      if (f.tick != tick.k) continue;
      std::copy(tick.x, tick.x + aircraft::kNumStates, x.begin());
      aircraft::activate_fault(model, data, f.event->fault, tick.t_s, x.data());
      loop.replace_state(x.data());
      log.event(tick.t_s, "fault", to_yaml(f.event->fault));
    }
  });
  loop.add_stage("turbulence", 1, [&](const Tick& tick) {
    const Eigen::Matrix3d C_b_to_n = aircraft::rotation_body_to_ned(aircraft::quaternion_of(tick.x));
    plant.gust = turbulence.step(flight.V_tas_mps, flight.h_m);
    plant.gust.velocity_b_mps += wind.velocity_b_mps(C_b_to_n, flight.h_m);
    loop.mark_discontinuity();
  });
  loop.add_stage("log", 1, [&](const Tick& tick) {
    flight.psi_rad = true_heading.measure(aircraft::true_outputs(flight))[aircraft::Output::psi];
    plant_log.record(tick.t_s, flight, plant.commands);
  });

  RunSummary summary;
  Progress progress(scenario.duration_s, options.show_progress);
  loop.add_stage("progress", 10, [&](const Tick& tick) { progress.update(tick.t_s); });
  try {
    const LoopEnd end = loop.run(integrator, tick_of(scenario.duration_s), options.stop);
    if (end == LoopEnd::interrupted) {
      summary.status = RunStatus::interrupted;
      summary.message = "interrupted by a signal";
      summary.exit_code = ExitCode::interrupted;
    } else {
      summary.status = RunStatus::completed;
      summary.message = "flown to the end";
    }
  } catch (const IntegrationError& e) {
    summary.status = RunStatus::diverged;
    summary.message = e.what();
    summary.exit_code = ExitCode::numerical;
  } catch (const EnvelopeExceeded& e) {
    summary.status = RunStatus::diverged;
    summary.message = e.what();
    summary.exit_code = ExitCode::numerical;
  }
  progress.finish();
  summary.end_time_s = static_cast<double>(loop.last_tick()) * kTick_s;
  summary.integrator = integrator.stats();
  summary.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  log.set_attribute("end_time_s", summary.end_time_s);
  log.set_attribute("integrator_steps", summary.integrator.steps);
  log.set_attribute("integrator_rhs_evaluations", summary.integrator.rhs_evaluations);
  log.close(summary.status, summary.message);
  return summary;
}

}  // namespace b747::app
