// b747sim: the thin command line over the b747_app library. Exit codes: app/exit_codes.h.
#include <CLI/CLI.hpp>

#include <cstdio>
#include <iostream>
#include <string>
#include <vector>

#include "aircraft/model.h"
#include "aircraft/trim.h"
#include "app/campaign.h"
#include "app/commands.h"
#include "app/config_reader.h"
#include "app/config_writer.h"
#include "app/interrupt.h"
#include "app/progress.h"
#include "app/run.h"
#include "app/version.h"

namespace {

using namespace b747::app;

struct Arguments {
  std::string scenario_path;
  std::string log_path;
  std::vector<std::string> overrides;
  long long seed = -1;
  bool quiet = false;
  std::string fgfs;           // HOST:PORT
  double fgfs_rate_hz = 50.0;
  std::string realtime;       // "" = batch speed, else the factor ("1" for a bare --realtime)
  bool no_cache = false;
};

std::string default_log_path(const Scenario& s) { return s.name + ".h5"; }

Scenario load(const Arguments& args) {
  std::vector<std::string> overrides = args.overrides;
  if (args.seed >= 0) overrides.push_back("seed=" + std::to_string(args.seed));
  return load_config<Scenario>(args.scenario_path, overrides);
}

int fly_command(const Arguments& args) {
  const Scenario scenario = load(args);
  RunOptions options;
  options.log_path = args.log_path.empty() ? default_log_path(scenario) : args.log_path;
  options.resolved_yaml = to_yaml(scenario);
  options.seed = scenario.seed;
  options.show_progress = !args.quiet && stderr_is_terminal();
  options.stop = &install_interrupt_handlers();
  options.live.fgfs = args.fgfs;
  options.live.fgfs_rate_hz = args.fgfs_rate_hz;
  options.live.realtime_factor = args.realtime.empty() ? 0.0 : std::stod(args.realtime);
  options.use_cache = !args.no_cache;
  const RunSummary run = fly(scenario, options);
  if (!args.quiet) {
    std::printf("%s: %s, %.2f s simulated in %.3f s (%.0fx real time); log %s\n",
                std::string(to_string(run.status)).c_str(), scenario.name.c_str(), run.end_time_s,
                run.wall_time_s, run.wall_time_s > 0 ? run.end_time_s / run.wall_time_s : 0.0,
                options.log_path.c_str());
    if (run.status != RunStatus::completed && run.status != RunStatus::failed) std::printf("  %s\n", run.message.c_str());
  }
  if (run.status == RunStatus::failed) std::fprintf(stderr, "%s\n", run.message.c_str());
  if (run.live_send_failures > 0)
    std::fprintf(stderr, "b747sim: %llu of %llu FlightGear frames could not be sent\n",
                 static_cast<unsigned long long>(run.live_send_failures),
                 static_cast<unsigned long long>(run.live_send_failures + run.live_frames_sent));
  return to_int(run.exit_code);
}

int check_command(const Arguments& args) {
  const Scenario scenario = load(args);
  check_preflight(scenario);
  if (!args.quiet)
    std::printf("%s: valid scenario '%s' (trimmed at its initial condition)\n", args.scenario_path.c_str(),
                scenario.name.c_str());
  return to_int(ExitCode::completed);
}

void add_scenario_options(CLI::App& cmd, Arguments& args) {
  cmd.add_option("scenario", args.scenario_path, "scenario file (YAML)")->required();
  cmd.add_option("--set", args.overrides, "override a scenario key: KEY.PATH=VALUE (repeatable)");
  cmd.add_option("--seed", args.seed, "run seed (overrides the scenario's)")->check(CLI::NonNegativeNumber);
  cmd.add_flag("-q,--quiet", args.quiet, "print nothing but errors");
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App cli{"b747sim: fault-tolerant flight control benchmark on a nonlinear Boeing 747.\n"
               "Flies SCENARIO.yaml and writes an HDF5 log."};
  const std::string version = std::string(b747::app::version()) + " (" + std::string(b747::app::git_commit()) + ")";
  cli.set_version_flag("--version", "b747sim " + version);
  cli.require_subcommand(0, 1);

  Arguments fly_args, check_args;
  add_scenario_options(cli, fly_args);
  cli.add_option("-o,--output", fly_args.log_path, "HDF5 log to write (default: <scenario name>.h5)");
  cli.add_option("--fgfs", fly_args.fgfs, "stream the aircraft to FlightGear at HOST:PORT (native-fdm v24, UDP)");
  cli.add_option("--fgfs-rate", fly_args.fgfs_rate_hz, "FlightGear frames per simulated second (default 50)")
      ->check(CLI::Range(1.0, 100.0));
  // a string flag: CLI11 2.1 would cut a double flag's "=2.5" to 2
  cli.add_flag("--realtime{1}", fly_args.realtime,
               "hold the run to the wall clock; --realtime=FACTOR flies FACTOR times faster")
      ->check(CLI::Range(0.01, 1000.0));
  cli.add_flag("--no-cache", fly_args.no_cache,
               "fly the SPC's identification flights even if the cache ($B747SIM_CACHE_DIR) holds them");
  CLI::App* check = cli.add_subcommand("check", "validate a scenario and everything it includes, fly nothing");
  add_scenario_options(*check, check_args);
  // campaigns (app/campaign.h)
  std::string campaign_path, manifest_path;
  CLI::App* campaign = cli.add_subcommand("campaign", "expand a campaign into a run manifest, validating every run");
  campaign->add_option("campaign", campaign_path, "campaign file (YAML)")->required();
  campaign->add_option("-o,--output", manifest_path, "manifest to write (DIR/manifest.txt)")->required();
  // trim and linearize (app/commands.h)
  OperatingPointArgs trim_args, linearize_args;
  CLI::App* trim_cmd = cli.add_subcommand("trim", "trim at the scenario's initial condition and print the trim");
  CLI::App* linearize_cmd =
      cli.add_subcommand("linearize", "trim, linearize, write A, B, C, D and the modes to HDF5, print the modes");
  for (auto [cmd, args] : {std::pair{trim_cmd, &trim_args}, std::pair{linearize_cmd, &linearize_args}}) {
    cmd->add_option("scenario", args->scenario_path, "scenario file (YAML)")->required();
    cmd->add_option("--set", args->overrides, "override a scenario key: KEY.PATH=VALUE (repeatable)");
  }
  linearize_cmd->add_option("-o,--output", linearize_args.output_path, "HDF5 file to write (lin.h5)")->required();
  // the positional of the fly command must not swallow a subcommand's name
  cli.get_option("scenario")->required(false);

  try {
    cli.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = cli.exit(e);
    return code == 0 ? 0 : to_int(ExitCode::usage);
  }

  try {
    if (check->parsed()) return check_command(check_args);
    if (campaign->parsed()) return campaign_command(campaign_path, manifest_path);
    if (trim_cmd->parsed()) return trim_command(trim_args);
    if (linearize_cmd->parsed()) return linearize_command(linearize_args);
    if (fly_args.scenario_path.empty()) {
      std::cerr << "b747sim: no scenario given (see --help)\n";
      return to_int(ExitCode::usage);
    }
    return fly_command(fly_args);
  } catch (const ConfigError& e) {
    std::cerr << e.what() << '\n';
    return to_int(ExitCode::usage);
  } catch (const b747::aircraft::ModelError& e) {
    std::cerr << "b747sim: the aircraft configuration is inconsistent: " << e.what() << '\n';
    return to_int(ExitCode::usage);
  } catch (const b747::aircraft::TrimError& e) {
    std::cerr << "b747sim: cannot trim at the initial condition: " << e.what() << '\n';
    return to_int(ExitCode::usage);
  } catch (const b747::app::fgfs::EndpointError& e) {
    std::cerr << "b747sim: " << e.what() << '\n';
    return to_int(ExitCode::usage);
  } catch (const LogError& e) {
    std::cerr << "b747sim: " << e.what() << '\n';
    return to_int(ExitCode::io);
  } catch (const std::exception& e) {
    std::cerr << "b747sim: internal error: " << e.what() << '\n';
    return to_int(ExitCode::internal);
  }
}
