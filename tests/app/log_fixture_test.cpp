// Writes the file that tests/python/test_log_roundtrip.py reads with h5py: the contract's
// fixed names, values given by a formula both sides compute exactly.
#include <gtest/gtest.h>

#include <array>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "aircraft/controls.h"
#include "app/run_log.h"

namespace b747::app {
namespace {

constexpr std::size_t kPlantSamples = 1234;  // several blocks of 256 and a partial one
constexpr std::size_t kBlock = 256;

// Exact in binary: k * 0.25 and c * 1e4 and their sum need far fewer than 53 bits.
double value_of(std::size_t sample, std::size_t channel) {
  return static_cast<double>(sample) * 0.25 + static_cast<double>(channel) * 1.0e4 - 3.5;
}

TEST(LogFixture, WritesPythonRoundTripFile) {
  // The Python test names its own file, so a parallel ctest run of this test cannot race it.
  const char* requested = std::getenv("B747SIM_LOG_FIXTURE_PATH");
  const std::filesystem::path path =
      requested ? std::filesystem::path(requested)
                : std::filesystem::path(B747SIM_BINARY_DIR) / "test-logs" / "python_roundtrip.h5";
  std::filesystem::create_directories(path.parent_path());
  RunLog log(path, LogOptions{.block_samples = kBlock, .deflate_level = 1});
  log.set_attribute("scenario", "name: python_roundtrip\nseed: 42\n");
  log.set_attribute("seed", 42);

  LogGroup& plant = log.group("/plant", 100.0);
  const std::array<std::pair<const char*, const char*>, 12> states{{
      {"h_m", "m"}, {"V_tas_mps", "m/s"}, {"alpha_deg", "deg"}, {"beta_deg", "deg"},
      {"phi_deg", "deg"}, {"theta_deg", "deg"}, {"psi_deg", "deg"}, {"p_degps", "deg/s"},
      {"q_degps", "deg/s"}, {"r_degps", "deg/s"}, {"x_north_m", "m"}, {"y_east_m", "m"}}};
  std::vector<Channel> plant_channels;
  for (const auto& [name, units] : states) plant_channels.push_back(plant.add(name, units));
  for (const char* kind : {"surfaces/", "commands/"}) {
    for (aircraft::Control c : aircraft::all_controls()) {
      const std::string units = aircraft::is_engine(c) ? "1" : "deg";
      plant_channels.push_back(plant.add(kind + std::string(aircraft::name(c)), units));
    }
  }

  LogGroup& control = log.group("/control", 10.0);
  std::vector<Channel> references;
  for (const char* name : {"h_ref_m", "psi_ref_deg", "phi_ref_deg", "theta_ref_deg",
                           "V_tas_ref_mps", "beta_ref_deg"}) {
    references.push_back(control.add("reference/" + std::string(name), "1"));
  }

  LogGroup& fdi = log.group("/fdi", 10.0);
  const IntChannel mode = fdi.add_int("mode", "1", "0 nominal, k>0 labels[k], -1 unanticipated");
  fdi.set_attribute(mode, "labels", {"nominal", "elevator_jam", "rudder_loss"});
  std::vector<Channel> weights;
  for (const char* model : {"nominal", "elevator_jam", "rudder_loss"}) {
    weights.push_back(fdi.add("weights/" + std::string(model), "1"));
  }

  for (std::size_t k = 0; k < kPlantSamples; ++k) {
    const double t = static_cast<double>(k) * 0.01;
    plant.begin_sample(t);
    for (std::size_t c = 0; c < plant_channels.size(); ++c) {
      plant.set(plant_channels[c], value_of(k, c));
    }
    if (k % 10 == 0) {
      const std::size_t j = k / 10;
      control.begin_sample(t);
      for (std::size_t c = 0; c < references.size(); ++c) control.set(references[c], value_of(j, c));
      fdi.begin_sample(t);
      fdi.set(mode, static_cast<std::int32_t>(j % 4) - 1);
      for (std::size_t c = 0; c < weights.size(); ++c) fdi.set(weights[c], value_of(j, 100 + c));
    }
  }
  log.event(2.0, "fault_injected", "elevator jam at −3°");
  log.event(4.5, "mode_switch", "classified elevator_jam");
  log.close(RunStatus::completed, "fixture complete");
  EXPECT_TRUE(std::filesystem::exists(path));
}

}  // namespace
}  // namespace b747::app
