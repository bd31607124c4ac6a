#include "app/run.h"

#include <chrono>
#include <memory>

#include "app/baseline_flight.h"
#include "app/config_error.h"
#include "app/config_writer.h"
#include "app/fault_monitor.h"
#include "app/identification_cache.h"
#include "app/version.h"
#include "app/flight.h"
#include "app/progress.h"
#include "plant_channels.h"

namespace b747::app {
namespace {

// The conventional autopilot as the run's controller.
class BaselineController : public FlightController {
 public:
  BaselineController(const control::BaselineParams& params, const aircraft::Commands& trim) : flight_(params, trim) {}
  void step(double, const aircraft::Outputs& measured, const Setpoints& refs, aircraft::Commands& commands) override {
    commands = flight_.step(measured, refs, kTick_s * kTicksPerControlStep);
  }

 private:
  BaselineFlight flight_;
};

FlightSetup setup_of(const Scenario& s, const aircraft::Model& model, int seed) {
  FlightSetup setup;
  setup.model = &model;
  setup.initial = s.initial;
  setup.turbulence = s.turbulence;
  setup.wind = s.wind;
  setup.sensors = s.sensors;
  setup.integrator = s.integrator;
  for (const FaultEvent& f : s.faults) setup.faults.push_back({f.t_s, f.fault});
  setup.references = s.references;
  setup.seed = static_cast<std::uint64_t>(seed);
  return setup;
}

// What, besides the mode, determines an identification flight: the cache key's first part.
std::string identification_context(const Scenario& s) {
  return "build: " + std::string(version()) + " " + std::string(git_commit()) + "\naircraft: " + to_yaml(*s.aircraft) + "\ninitial: " + to_yaml(s.initial) +
         "\nturbulence: " + to_yaml(s.turbulence) + "\nwind: " + to_yaml(s.wind) + "\nsensors: " + to_yaml(s.sensors) +
         "\nintegrator: " + to_yaml(s.integrator);
}

}  // namespace

void check_preflight(const Scenario& scenario) {
  const aircraft::Model model = aircraft::build_model(*scenario.aircraft);
  const Flight flight(setup_of(scenario, model, scenario.seed));
  if (scenario.controller.kind == ControllerKind::baseline)
    BaselineController(**scenario.controller.baseline, flight.trim().u);
  if (scenario.classifier)
    FaultMonitor(**scenario.classifier, scenario.turbulence, model, scenario.initial, flight.trim(), nullptr);
}

RunSummary fly(const Scenario& scenario, const RunOptions& options) {
  const auto wall_start = std::chrono::steady_clock::now();
  const aircraft::Model model = aircraft::build_model(*scenario.aircraft);
  fgfs::LiveOutput live(options.live, model);  // a bad --fgfs throws here, before the log exists
  const int live_every = live.every_n_ticks(kTick_s);
  const FlightSetup setup = setup_of(scenario, model, options.seed);
  Flight flight(setup);
  // The baseline needs only the trim, so its limits are checked against it before the log
  // exists: limits that exclude the trim are a configuration error (exit 2), not a failed run.
  std::unique_ptr<FlightController> controller, monitored;
  if (scenario.controller.kind == ControllerKind::baseline)
    controller = std::make_unique<BaselineController>(**scenario.controller.baseline, flight.trim().u);

  RunLog log(options.log_path, LogOptions{.deflate_level = scenario.log.deflate_level});
  log.set_attribute("scenario", options.resolved_yaml);
  log.set_attribute("scenario_name", scenario.name);
  log.set_attribute("seed", options.seed);
  log.set_attribute("sample_convention", "x(t_k) and the inputs applied on [t_k, t_k+1)");
  PlantChannels plant_log(log.group("/plant", 1.0 / kTick_s));
  const IdentificationCache identification_cache =
      options.use_cache ? IdentificationCache::from_environment() : IdentificationCache({});
  std::unique_ptr<FaultMonitor> monitor;
  flight.set_recorder([&](const TickRecord& r) {
    plant_log.record(r.tick.t_s, r.flight, r.commands, r.gust);
    if (live.enabled() && r.tick.k % live_every == 0) live.send(r.tick.t_s, r.flight, r.tick.x);
  });
  flight.set_fault_listener([&](double t_s, const aircraft::FaultSpec& f) { log.event(t_s, "fault", to_yaml(f)); });
  Progress progress(scenario.duration_s, options.show_progress);
  flight.set_progress([&](double t_s) { progress.update(t_s); });

  RunSummary summary;
  try {
    // the SPC flies its identification flights here: they can diverge like the run itself
    if (scenario.classifier) monitor = std::make_unique<FaultMonitor>(**scenario.classifier, scenario.turbulence, model,
                                                                   scenario.initial, flight.trim(), &log);
    if (scenario.controller.kind == ControllerKind::spc)
      controller = std::make_unique<SpcFlight>(**scenario.controller.spc, setup, flight.trim(), monitor.get(), &log,
                                               IdentificationSource{&identification_cache, identification_context(scenario)});
    if (monitor) monitored = std::make_unique<MonitoredController>(*monitor, controller.get());
    flight.set_controller(monitored ? monitored.get() : controller.get());
    if (flight.run(scenario.duration_s, options.stop) == LoopEnd::interrupted) {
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
  } catch (const ConfigError& e) {
    // found only once the controller meets its data (its identification flights)
    summary.status = RunStatus::failed;
    summary.message = e.what();
    summary.exit_code = ExitCode::usage;
  }
  progress.finish();
  summary.end_time_s = flight.end_time_s();
  summary.integrator = flight.integrator_stats();
  summary.live_frames_sent = live.frames_sent();
  summary.live_send_failures = live.send_failures();
  summary.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  log.set_attribute("end_time_s", summary.end_time_s);
  log.set_attribute("integrator_steps", summary.integrator.steps);
  log.set_attribute("integrator_rhs_evaluations", summary.integrator.rhs_evaluations);
  log.close(summary.status, summary.message);
  return summary;
}

}  // namespace b747::app
