#include "app/config_override.h"

#include <gtest/gtest.h>

#include <fstream>

#include "app/config_reader.h"
#include "config_errors.h"
#include "config_test_types.h"

namespace b747::app::test {
namespace {

Scenario with_overrides(const std::vector<std::string>& assignments) {
  YAML::Node document = parse_document(kValidScenario, "s.yaml");
  for (const std::string& assignment : assignments) apply_override(document, assignment);
  return decode<Scenario>(document, "s.yaml");
}

std::vector<std::string> errors_of(const std::vector<std::string>& assignments) {
  return config_errors([&] { with_overrides(assignments); });
}

TEST(ConfigOverride, ReplacesScalarsSequencesAndElements) {
  const Scenario s = with_overrides({"duration_s=200", "severity=severe", "wind_n_mps=[0, 0, 5]",
                                     "faults[1].onset_s=45", "engine.model=\"12\"",
                                     "faults[0]={surface: aileron, onset_s: 1}"});
  EXPECT_EQ(s.duration_s, 200.0);
  EXPECT_EQ(s.severity, Severity::severe);
  EXPECT_EQ(s.wind_n_mps, (std::array<double, 3>{0, 0, 5}));
  EXPECT_EQ(s.faults[1].onset_s, 45.0);
  EXPECT_EQ(s.faults[1].value, -0.25);  // the rest of the element is untouched
  EXPECT_EQ(s.faults[0], (Fault{"aileron", 1.0, 0.0}));
  EXPECT_EQ(s.engine.model, "12");
}

TEST(ConfigOverride, SetsOptionalFieldsAbsentFromTheFile) {
  const Scenario s = with_overrides({"steps=7", "engine.note=tuned"});
  EXPECT_EQ(s.steps, 7);
  EXPECT_EQ(s.engine.note, "tuned");
}

TEST(ConfigOverride, LaterOverridesWin) {
  EXPECT_EQ(with_overrides({"seed=1", "seed=2"}).seed, 2);
}

TEST(ConfigOverride, ValueErrorsNameTheOverride) {
  EXPECT_EQ(errors_of({"duration_s=abc"}),
            std::vector<std::string>{"--set duration_s: expected a number, got \"abc\""});
  EXPECT_EQ(errors_of({"faults[0].onset_s=5000"}),
            std::vector<std::string>{"--set faults[0].onset_s: must be in [0, 1000], got 5000"});
  EXPECT_EQ(errors_of({"faults[0]={surface: aileron}"}),
            std::vector<std::string>{"--set faults[0].onset_s: missing required key"});
  EXPECT_EQ(errors_of({"window.max_s=-5"}),
            std::vector<std::string>{"s.yaml:19:3: window.max_s: must be greater than min_s"});
}

TEST(ConfigOverride, UnknownKeyIsNotSilentlyAdded) {
  EXPECT_EQ(errors_of({"engine.max_thrust=1"}),
            std::vector<std::string>{
                "--set engine.max_thrust: unknown key; did you mean 'max_thrust_N'?"});
  EXPECT_EQ(errors_of({"nested.deeper.key=1"}),
            std::vector<std::string>{"--set nested: unknown key (expected one of 'name', "
                                     "'duration_s', 'seed', 'gusts', 'severity', 'wind_n_mps', "
                                     "'faults', 'engine', 'window', 'steps', 'channels')"});
}

std::string structural_error(std::string_view assignment) {
  YAML::Node document = parse_document(kValidScenario, "s.yaml");
  try {
    apply_override(document, assignment);
  } catch (const ConfigError& error) {
    return error.what();
  }
  return "no error";
}

TEST(ConfigOverride, MalformedAssignmentsThrowAtOnce) {
  EXPECT_EQ(structural_error("duration_s"), "--set duration_s: expected key.path=value");
  EXPECT_EQ(structural_error("a..b=1"), "--set a..b: invalid key path 'a..b': empty key");
  EXPECT_EQ(structural_error("faults[x].onset_s=1"),
            "--set faults[x].onset_s: invalid key path 'faults[x].onset_s': an index must be a "
            "non-negative integer");
  EXPECT_EQ(structural_error("faults[2].onset_s=1"),
            "--set faults[2].onset_s: index 2 is out of range: 'faults' has 2 elements");
  EXPECT_EQ(structural_error("engine[0]=1"), "--set engine[0]: 'engine' is a map, not a sequence");
  EXPECT_EQ(structural_error("faults.onset_s=1"),
            "--set faults.onset_s: 'faults' is a sequence, not a map");
  EXPECT_EQ(structural_error("wind_n_mps=[1, 2"),
            "--set wind_n_mps: invalid YAML value '[1, 2': end of sequence flow not found");
}

TEST(ConfigOverride, LoadConfigCollectsFileAndOverrideErrors) {
  const std::string path = std::string(B747SIM_BINARY_DIR) + "/config_override_test.yaml";
  {
    std::ofstream out(path);
    out << kValidScenario << "stepz: 3\n";
  }
  try {
    load_config<Scenario>(path, {"seed=x", "faults[9].onset_s=1"}, "campaign.yaml");
    FAIL() << "no error";
  } catch (const ConfigError& error) {
    EXPECT_EQ(error.errors(),
              (std::vector<std::string>{
                  "campaign.yaml faults[9].onset_s: index 9 is out of range: 'faults' has 2 "
                  "elements",
                  "campaign.yaml seed: expected an integer, got \"x\"",
                  path + ":20:1: stepz: unknown key; did you mean 'steps'?"}));
  }
}

}  // namespace
}  // namespace b747::app::test
