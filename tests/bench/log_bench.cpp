// Cost of logging one 100 Hz tick: plant signals + time at 100 Hz and 20 control signals at
// 10 Hz. One benchmark iteration is a whole run (create, N ticks, close), so every block flush,
// the compression and the final close are in the figure; ns_per_tick is that total over N ticks.
// Arguments: the deflate level, how many plant channels vary, and how many there are. 72 (12
// states, 30 surface positions, 30 commands) with all varying (worst case: every value has
// full-entropy low mantissa bytes) or only the 12 states (surfaces and commands held constant,
// as unused controls are); and 84 with 52 varying, as a flight logs them: the 12 states, Mach,
// q̄, four thrusts, six wind channels and the 14 surfaces a nominal SPC flight moves with their
// commands.
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <random>
#include <string>
#include <vector>

#include "app/run_log.h"

namespace b747::app {
namespace {

constexpr std::size_t kMaxPlantChannels = 84;
constexpr std::size_t kControlChannels = 20;
constexpr std::size_t kTicks = 100'000;  // 1000 s of flight at 100 Hz
// Longer than one chunk, so deflate cannot shortcut a period of the benchmark data.
constexpr std::size_t kTableTicks = 8192;

// Smooth signals with sensor-like noise: full-entropy low mantissa bytes, as in a real run.
std::vector<double> signal_table() {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  constexpr std::size_t channels = kMaxPlantChannels + kControlChannels;
  std::vector<double> table(kTableTicks * channels);
  for (std::size_t c = 0; c < channels; ++c) {
    const double offset = 100.0 * unit(rng);
    const double amplitude = 10.0 * unit(rng);
    const double omega = 0.05 + 0.5 * std::abs(unit(rng));
    for (std::size_t k = 0; k < kTableTicks; ++k) {
      const double t = 0.01 * static_cast<double>(k);
      table[k * channels + c] = offset + amplitude * std::sin(omega * t) + 1e-3 * unit(rng);
    }
  }
  return table;
}

void BM_LogRun(benchmark::State& state) {
  const std::vector<double> table = signal_table();
  const std::filesystem::path path =
      std::filesystem::temp_directory_path() / "b747sim_log_bench.h5";
  const LogOptions options{.block_samples = 4096,
                           .deflate_level = static_cast<int>(state.range(0))};
  const auto varying = static_cast<std::size_t>(state.range(1));
  const auto plant_count = static_cast<std::size_t>(state.range(2));
  constexpr std::size_t channels = kMaxPlantChannels + kControlChannels;
  for (auto _ : state) {
    RunLog log(path, options);
    LogGroup& plant = log.group("/plant", 100.0);
    LogGroup& control = log.group("/control", 10.0);
    std::vector<Channel> plant_channels;
    std::vector<Channel> control_channels;
    for (std::size_t c = 0; c < plant_count; ++c) {
      plant_channels.push_back(plant.add("signal_" + std::to_string(c), "1"));
    }
    for (std::size_t c = 0; c < kControlChannels; ++c) {
      control_channels.push_back(control.add("reference/signal_" + std::to_string(c), "1"));
    }
    for (std::size_t k = 0; k < kTicks; ++k) {
      const double* row = &table[(k % kTableTicks) * channels];
      const double* held = &table[0];
      const double t = 0.01 * static_cast<double>(k);
      plant.begin_sample(t);
      for (std::size_t c = 0; c < plant_count; ++c) {
        plant.set(plant_channels[c], c < varying ? row[c] : held[c]);
      }
      if (k % 10 == 0) {
        control.begin_sample(t);
        for (std::size_t c = 0; c < kControlChannels; ++c) {
          control.set(control_channels[c], row[kMaxPlantChannels + c]);
        }
      }
    }
    log.close(RunStatus::completed, "benchmark");
  }
  state.counters["ns_per_tick"] = benchmark::Counter(
      static_cast<double>(kTicks) * 1e-9,
      benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
  state.counters["file_MB"] = static_cast<double>(std::filesystem::file_size(path)) / 1e6;
  std::filesystem::remove(path);
}
BENCHMARK(BM_LogRun)
    ->ArgNames({"deflate", "varying", "plant"})
    ->ArgsProduct({{0, 1, 4}, {72, 12}, {72}})
    ->Args({0, 52, 84})
    ->Args({1, 52, 84})
    ->Iterations(1)
    ->Repetitions(3)
    ->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace b747::app

BENCHMARK_MAIN();
