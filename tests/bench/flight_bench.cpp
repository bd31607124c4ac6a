// Issue 6's figure: the whole 300 s paper flight in closed loop — plant, turbulence, sensors,
// the classifier, the SPC with its reconfiguration, the HDF5 log — as `b747sim SCENARIO
// --set duration_s=300` flies it, for the three paper scenarios and both integrators. The
// identification flights that initialise each SPC mode come from the cache, as in every run
// after the first: one untimed flight before the loop fills it (B747SIM_CACHE_DIR, else the
// user's cache). Target: ≥ 500× real time, under 0.6 s a flight.
#include <benchmark/benchmark.h>

#include <filesystem>
#include <string>

#include "app/config_reader.h"
#include "app/config_writer.h"
#include "app/run.h"

namespace b747::app {
namespace {

const char* const kScenarios[] = {"nominal", "elevator_lock", "rudder_runaway"};
const char* const kMethods[] = {"adams", "dopri5"};

void BM_PaperFlight300s(benchmark::State& state, const std::string& scenario_name, const std::string& method) {
  const Scenario scenario = load_config<Scenario>(
      std::string(B747SIM_SOURCE_DIR) + "/scenarios/" + scenario_name + ".yaml",
      {"duration_s=300", "integrator.method=" + method});
  RunOptions options;
  options.log_path = (std::filesystem::temp_directory_path() / ("b747sim_flight_bench_" + scenario_name + ".h5")).string();
  options.resolved_yaml = to_yaml(scenario);
  options.seed = scenario.seed;
  RunSummary run = fly(scenario, options);  // fills the identification cache, untimed
  for (auto _ : state) run = fly(scenario, options);
  std::filesystem::remove(options.log_path);
  if (run.status != RunStatus::completed) state.SkipWithError(run.message.c_str());
  state.counters["real_time_factor"] =
      benchmark::Counter(300.0 * static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}

// BM_PaperFlight300s/<scenario>/<method>
const bool kRegistered = [] {
  for (const char* scenario : kScenarios)
    for (const char* method : kMethods)
      benchmark::RegisterBenchmark(("BM_PaperFlight300s/" + std::string(scenario) + "/" + method).c_str(),
                                   BM_PaperFlight300s, std::string(scenario), std::string(method))
          ->Unit(benchmark::kMillisecond)
          ->MinTime(2.0);
  return true;
}();

}  // namespace
}  // namespace b747::app
BENCHMARK_MAIN();
