// SpcParams as the app reads it: config/spc_default.yaml through the strict reader
// (app/config_reader.h) and SpcFlightParams' visitors, and copies of that file with one bad
// setting each, which must be rejected with the file, line, column and key of the mistake.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "app/config_reader.h"
#include "app/spc_flight.h"
#include "config_errors.h"

namespace b747::app {
namespace {

const std::string kDefaultPath = std::string(B747SIM_SOURCE_DIR) + "/config/spc_default.yaml";

std::string read_text(const std::string& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// 1-based line and column of text offset `at`.
struct Position {
  int line = 1, column = 1;
};
Position position_of(const std::string& text, std::size_t at) {
  Position p;
  for (std::size_t i = 0; i < at; ++i) {
    if (text[i] == '\n') {
      ++p.line;
      p.column = 1;
    } else {
      ++p.column;
    }
  }
  return p;
}

class SpcParamsConfig : public ::testing::Test {
 protected:
  void SetUp() override {
    text_ = read_text(kDefaultPath);
    ASSERT_FALSE(text_.empty()) << kDefaultPath;
    path_ = (std::filesystem::temp_directory_path() /
             ("b747sim_spc_params_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) + "_" +
              ::testing::UnitTest::GetInstance()->current_test_info()->name() + ".yaml"))
                .string();
  }
  void TearDown() override { std::filesystem::remove(path_); }

  // Writes the default file with its first `from` (which must occur) replaced by `to`, loads it
  // and returns the errors. `marker` is a substring of `to`; the position of its first
  // character in the written file is where the error must point.
  std::vector<std::string> errors_with(const std::string& from, const std::string& to, const std::string& marker,
                                       Position& where) {
    const std::size_t at = text_.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    if (at == std::string::npos) return {};
    std::string edited = text_;
    edited.replace(at, from.size(), to);
    where = position_of(edited, at + to.find(marker));
    std::ofstream(path_) << edited;
    return test::config_errors([&] { load_config<SpcFlightParams>(path_); }, "accepted: " + to);
  }

  std::string located(const Position& p, const std::string& rest) const {
    return path_ + ":" + std::to_string(p.line) + ":" + std::to_string(p.column) + ": " + rest;
  }

  std::string text_;
  std::string path_;
};

TEST_F(SpcParamsConfig, DefaultFileDecodesToItsValues) {
  const SpcFlightParams params = load_config<SpcFlightParams>(kDefaultPath);
  const control::SpcParams& nominal = params.nominal.spc;
  EXPECT_EQ(nominal.past_horizon, 20);
  EXPECT_EQ(nominal.prediction_horizon, 50);
  EXPECT_EQ(nominal.control_horizon, 5);
  EXPECT_EQ(nominal.forgetting, 0.999);
  EXPECT_EQ(nominal.prior_floor, 0.1);
  EXPECT_TRUE(nominal.growth_guard);
  EXPECT_EQ(nominal.learning_gate_innovation, 100.0);
  EXPECT_EQ(nominal.learning_gate_hold, 10);
  EXPECT_EQ(nominal.output_weight, (std::vector<double>{1.0e4, 3.0e4, 0, 3.0, 0, 1.0e4, 0}));
  EXPECT_EQ(nominal.input_rate_weight, (std::vector<double>{1.0e4, 3.0e3, 1.0e4, 1.0e3}));
  EXPECT_EQ(params.nominal.excitation_amplitude, (std::vector<double>{0.035, 0.017, 0.035, 0.1}));
  EXPECT_TRUE(params.nominal.excitation_switch_probability.empty());  // excitation.switch_probability
  EXPECT_EQ(params.excitation.switch_probability, 0.2);
  EXPECT_EQ(params.elevator_lock.excitation_switch_probability, (std::vector<double>{0.2, 0.2, 0.2, 0.05}));

  const control::SpcParams& unanticipated = params.unanticipated.spc;
  EXPECT_EQ(unanticipated.prediction_horizon, 80);
  EXPECT_EQ(unanticipated.dead_input_window, 15);
  EXPECT_EQ(unanticipated.dead_input_evidence, 3000.0);
  EXPECT_EQ(unanticipated.dead_input_share, 0.5);
  EXPECT_EQ(unanticipated.learning_delay, 15);
  EXPECT_EQ(unanticipated.input_weight, (std::vector<double>{1.0, 1.0, 1.0, 1.0e4, 1.0, 1.0, 1.0}));
  EXPECT_EQ(params.identification_s, 100.0);
}

TEST_F(SpcParamsConfig, ForgettingAboveOneIsRejected) {
  Position where;
  const auto errors = errors_with("    forgetting: 0.999", "    forgetting: 1.5", "1.5", where);
  EXPECT_EQ(errors, std::vector<std::string>{located(where, "nominal.spc.forgetting: must be in [0.5, 1], got 1.5")});
}

TEST_F(SpcParamsConfig, NegativePriorFloorIsRejected) {
  Position where;
  const auto errors = errors_with("    prior_floor: 0.1", "    prior_floor: -0.1", "-0.1", where);
  EXPECT_EQ(errors, std::vector<std::string>{located(where, "nominal.spc.prior_floor: must be in [0, 10], got -0.1")});
}

TEST_F(SpcParamsConfig, UnknownKeyIsRejected) {
  Position where;
  const auto errors = errors_with("    prior_floor: 0.1\n", "    prior_floor: 0.1\n    prior_flor: 0.2\n", "prior_flor:",
                                  where);
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_EQ(errors[0].rfind(located(where, "nominal.spc.prior_flor: unknown key"), 0), 0u) << errors[0];
}

TEST_F(SpcParamsConfig, ControlHorizonBeyondPredictionHorizonIsRejected) {
  Position where;
  const auto errors = errors_with("    control_horizon: 5", "    control_horizon: 60", "control_horizon", where);
  EXPECT_EQ(errors,
            std::vector<std::string>{located(where, "nominal.spc.control_horizon: must not exceed prediction_horizon")});
}

TEST_F(SpcParamsConfig, SwitchProbabilitiesNotOnePerInputAreRejected) {
  Position where;
  const auto errors = errors_with("  excitation_switch_probability: [0.2, 0.2, 0.2, 0.05]",
                                  "  excitation_switch_probability: [0.2, 0.05]", "excitation_switch_probability",
                                  where);
  EXPECT_EQ(errors, std::vector<std::string>{located(
                        where, "elevator_lock.excitation_switch_probability: needs one value per excitation_amplitude")});
}

TEST_F(SpcParamsConfig, SwitchProbabilityOfZeroIsRejected) {
  Position where;
  const auto errors = errors_with("  excitation_switch_probability: [0.2, 0.2, 0.2, 0.05]",
                                  "  excitation_switch_probability: [0.2, 0.2, 0.2, 0]", "0]", where);
  EXPECT_EQ(errors, std::vector<std::string>{located(
                        where, "elevator_lock.excitation_switch_probability[3]: must be in [0.01, 1], got 0")});
}

// Each outer-loop PID needs a nonempty output range: a zero limit used to pass the reader and
// stop the run at its start with an internal error (exit 1) instead of exit 2.
TEST_F(SpcParamsConfig, ZeroBankLimitIsRejected) {
  Position where;
  const auto errors = errors_with("  phi_max_rad: 0.44", "  phi_max_rad: 0.0", "phi_max_rad", where);
  EXPECT_EQ(errors, std::vector<std::string>{located(where, "outer.phi_max_rad: must be > 0")});
}

TEST_F(SpcParamsConfig, EmptyFlightPathRangeIsRejected) {
  Position where;
  const std::string min_line = "  gamma_min_rad: -0.12   # -6.9 deg flight path: the descent to 100 m takes ~90 s\n";
  const auto errors = errors_with(min_line + "  gamma_max_rad: 0.09",
                                  "  gamma_min_rad: 0.0\n  gamma_max_rad: 0.0", "gamma_max_rad", where);
  EXPECT_EQ(errors, std::vector<std::string>{located(where, "outer.gamma_max_rad: must exceed gamma_min_rad")});
}

// Lengths the reader cannot check per key: one value per input of the mode's Table 1 set (4 in
// the nominal mode), and identification samples for each mode's batch factor (p(m + l) + l
// columns: 227 for p = 20, m = 4). Both used to stop the run with an internal error.
TEST_F(SpcParamsConfig, ListsSizedForAnotherInputSetAreRejected) {
  Position where;
  const auto errors = errors_with("  excitation_amplitude: [0.035, 0.017, 0.035, 0.1]",
                                  "  excitation_amplitude: [0.035, 0.017]", "excitation_amplitude", where);
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_NE(errors[0].find("nominal.excitation_amplitude: needs 4 values, one per input of the set, got 2"),
            std::string::npos)
      << errors[0];
}

TEST_F(SpcParamsConfig, IdentificationTooShortForTheRegressorIsRejected) {
  Position where;
  const auto errors = errors_with("identification_s: 100 ", "identification_s: 22 ", "identification_s", where);
  // 220 samples: short of the nominal and elevator-lock modes' 227 and the unanticipated one's 287
  ASSERT_EQ(errors.size(), 3u);
  EXPECT_EQ(errors[0], located(where, "identification_s: gives 220 samples; the nominal mode's past horizon of 20 "
                                      "needs at least 227 (p(m + l) + l)"));
  EXPECT_NE(errors[2].find("the unanticipated mode's past horizon of 20 needs at least 287"), std::string::npos)
      << errors[2];
}

}  // namespace
}  // namespace b747::app
