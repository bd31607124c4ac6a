#include "app/config_reader.h"

#include <gtest/gtest.h>

#include "config_test_types.h"

namespace b747::app::test {
namespace {

Scenario decode_text(std::string_view text) {
  return decode<Scenario>(parse_document(text, "s.yaml"), "s.yaml");
}

std::vector<std::string> errors_of(std::string_view text) {
  try {
    decode_text(text);
  } catch (const ConfigError& error) {
    return error.errors();
  }
  ADD_FAILURE() << "no error for:\n" << text;
  return {};
}

std::string replace(std::string text, std::string_view from, std::string_view to) {
  const std::size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return text.replace(at, from.size(), to);
}

TEST(ConfigReader, DecodesEveryFieldKind) {
  const Scenario s = decode_text(kValidScenario);
  EXPECT_EQ(s.name, "rudder runaway");
  EXPECT_EQ(s.duration_s, 120.0);
  EXPECT_EQ(s.seed, 42);
  EXPECT_TRUE(s.gusts);
  EXPECT_EQ(s.severity, Severity::moderate);
  EXPECT_EQ(s.wind_n_mps, (std::array<double, 3>{1.5, -2.0, 0.0}));
  ASSERT_EQ(s.faults.size(), 2u);
  EXPECT_EQ(s.faults[0].surface, "rudder");
  EXPECT_EQ(s.faults[0].onset_s, 10.5);
  EXPECT_EQ(s.faults[0].value, 0.0);  // optional, absent: in-class default
  EXPECT_EQ(s.faults[1].value, -0.25);
  EXPECT_EQ(s.engine.max_thrust_N, 2.5e5);
  EXPECT_EQ(s.engine.note, "none");
  EXPECT_EQ(s.window.max_s, 60.0);
  EXPECT_EQ(s.steps, 10);
  EXPECT_TRUE(s.channels.empty());
}

TEST(ConfigReader, WrongTypeIsPositionedAtTheValue) {
  const auto errors = errors_of(replace(kValidScenario, "onset_s: 10.5", "onset_s: twelve"));
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_EQ(errors[0], "s.yaml:9:14: faults[0].onset_s: expected a number, got \"twelve\"");
}

TEST(ConfigReader, MissingRequiredKeyIsPositionedAtItsMap) {
  const auto errors = errors_of(replace(kValidScenario, "  spool_tau_s: 1.2\n", ""));
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_EQ(errors[0], "s.yaml:14:3: engine.spool_tau_s: missing required key");
}

TEST(ConfigReader, OutOfRange) {
  const auto errors = errors_of(replace(kValidScenario, "max_thrust_N: 2.5e5", "max_thrust_N: 5"));
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_EQ(errors[0], "s.yaml:14:17: engine.max_thrust_N: must be in [10000, 1e+06], got 5");
}

}  // namespace
}  // namespace b747::app::test
