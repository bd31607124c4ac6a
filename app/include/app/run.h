// One run of a scenario: trim, open the log, fly the ticks, close the log with its status.
#pragma once

#include <atomic>
#include <cstdint>
#include <string>

#include "app/cvode_integrator.h"
#include "app/exit_codes.h"
#include "app/fgfs_live.h"
#include "app/run_log.h"
#include "app/scenario.h"

namespace b747::app {

struct RunOptions {
  std::string log_path;
  std::string resolved_yaml;               // written into the log verbatim
  int seed = 0;                            // the scenario's, or the command line's
  bool show_progress = false;
  const std::atomic<bool>* stop = nullptr; // raised by SIGINT/SIGTERM
  fgfs::LiveOptions live;                  // FlightGear stream and real-time pacing (off by default)
  bool use_cache = true;                   // identification data cache (identification_cache.h)
};

struct RunSummary {
  RunStatus status = RunStatus::failed;
  std::string message;
  double end_time_s = 0.0;   // simulated time reached
  double wall_time_s = 0.0;
  IntegratorStats integrator;
  std::uint64_t live_frames_sent = 0, live_send_failures = 0;
  ExitCode exit_code = ExitCode::completed;
};

// Never throws for what happens during the flight: a divergence or an interruption is a
// status. Throws ConfigError / aircraft::TrimError / fgfs::EndpointError / LogError before the
// first tick when the scenario cannot start (the caller maps them to exit codes 2 and 4).
RunSummary fly(const Scenario& scenario, const RunOptions& options);

// What `b747sim check` adds to decoding: the aircraft is built and trimmed at the initial
// condition, a baseline controller's limits are checked against that trim, and the classifier's
// model bank is built there. Throws as fly() does before its first tick (the SPC's
// identification data are met only when it flies).
void check_preflight(const Scenario& scenario);

}  // namespace b747::app
