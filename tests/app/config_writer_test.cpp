#include "app/config_writer.h"

#include <gtest/gtest.h>

#include <cfloat>
#include <climits>
#include <cmath>
#include <limits>

#include "app/config_reader.h"
#include "config_test_types.h"

namespace b747::app::test {
namespace {

Scenario read_back(const std::string& text) {
  return decode<Scenario>(parse_document(text, "written.yaml"), "written.yaml");
}

TEST(ConfigWriter, WritesEveryFieldInDeclarationOrder) {
  const Scenario s = decode<Scenario>(parse_document(kValidScenario, "s.yaml"), "s.yaml");
  EXPECT_EQ(to_yaml(s), R"(name: rudder runaway
duration_s: 120
seed: 42
gusts: true
severity: moderate
wind_n_mps: [1.5, -2, 0]
faults:
  - surface: rudder
    onset_s: 10.5
    value: 0
  - surface: elevator
    onset_s: 30
    value: -0.25
engine:
  max_thrust_N: 250000
  spool_tau_s: 1.2
  model: jt9d
  note: none
window:
  min_s: 0
  max_s: 60
steps: 10
channels: []
)");
}

TEST(ConfigWriter, RoundTripsAwkwardValuesExactly) {
  Scenario s = decode<Scenario>(parse_document(kValidScenario, "s.yaml"), "s.yaml");
  for (const std::string name : {"", "true", "12", "~", "null", "a: b", "- x", " lead", "#c",
                                 "multi\nline", "quote\"d", "ünï"}) {
    s.name = name;
    s.engine.note = name;
    EXPECT_EQ(read_back(to_yaml(s)), s) << name;
  }
  s.name = "x";
  for (const double value : {0.1, 1.0 / 3.0, 1e-300, DBL_MIN, 5e-324, DBL_MAX, -0.0, 123456789.125,
                             std::numeric_limits<double>::infinity()}) {
    s.wind_n_mps = {value, -value, value * 0.5};
    s.faults[0].value = std::isfinite(value) && std::abs(value) <= 1 ? value : 0.5;
    const Scenario back = read_back(to_yaml(s));
    EXPECT_EQ(back, s) << value;
    EXPECT_EQ(std::signbit(back.wind_n_mps[0]), std::signbit(value));
  }
  for (const int seed : {INT_MIN, -1, 0, INT_MAX}) {
    s.seed = seed;
    EXPECT_EQ(read_back(to_yaml(s)), s) << seed;
  }
  for (const Severity severity : {Severity::light, Severity::moderate, Severity::severe}) {
    s.severity = severity;
    EXPECT_EQ(read_back(to_yaml(s)), s);
  }
  s.channels = {0, 7, 29};
  s.faults.clear();
  EXPECT_EQ(read_back(to_yaml(s)), s);
}

TEST(ConfigWriter, IsDeterministic) {
  const Scenario s = decode<Scenario>(parse_document(kValidScenario, "s.yaml"), "s.yaml");
  EXPECT_EQ(to_yaml(s), to_yaml(Scenario(s)));
}

TEST(ConfigWriter, ValueWithNoNameIsALogicError) {
  Scenario s = decode<Scenario>(parse_document(kValidScenario, "s.yaml"), "s.yaml");
  s.severity = static_cast<Severity>(7);
  EXPECT_THROW(to_yaml(s), std::logic_error);
}

}  // namespace
}  // namespace b747::app::test
