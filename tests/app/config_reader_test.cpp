#include "app/config_reader.h"

#include <gtest/gtest.h>

#include "config_errors.h"
#include "config_test_types.h"

namespace b747::app::test {
namespace {

Scenario decode_text(std::string_view text) {
  return decode<Scenario>(parse_document(text, "s.yaml"), "s.yaml");
}

std::vector<std::string> errors_of(std::string_view text) {
  return config_errors([&] { decode_text(text); }, "no error for:\n" + std::string(text));
}

std::string replace(std::string text, std::string_view from, std::string_view to) {
  const std::size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return at == std::string::npos ? text : text.replace(at, from.size(), to);
}

// Lines of kValidScenario: 1 name, 2 duration_s, 3 seed, 4 gusts, 5 severity, 6 wind_n_mps,
// 7 faults, 8-9 faults[0], 10-12 faults[1], 13 engine, 14-16 its fields, 17 window, 18-19.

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

TEST(ConfigReader, OptionalFieldsAreReadWhenPresent) {
  const Scenario s = decode_text(std::string(kValidScenario) + "steps: 250\nchannels: [0, 29]\n");
  EXPECT_EQ(s.steps, 250);
  EXPECT_EQ(s.channels, (std::vector<int>{0, 29}));
}

TEST(ConfigReader, WrongTypeIsPositionedAtTheValue) {
  const auto errors = errors_of(replace(kValidScenario, "onset_s: 10.5", "onset_s: twelve"));
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_EQ(errors[0], "s.yaml:9:14: faults[0].onset_s: expected a number, got \"twelve\"");
}

TEST(ConfigReader, WrongShapes) {
  EXPECT_EQ(errors_of(replace(kValidScenario, "duration_s: 120", "duration_s: {a: 1}")),
            std::vector<std::string>{"s.yaml:2:13: duration_s: expected a number, got a map"});
  EXPECT_EQ(errors_of(replace(kValidScenario, "wind_n_mps: [1.5, -2, 0]", "wind_n_mps: [1, 2]")),
            std::vector<std::string>{"s.yaml:6:13: wind_n_mps: expected a sequence of 3 numbers, "
                                     "got a sequence of 2 elements"});
  EXPECT_EQ(errors_of(replace(kValidScenario, "wind_n_mps: [1.5, -2, 0]", "wind_n_mps: calm")),
            std::vector<std::string>{
                "s.yaml:6:13: wind_n_mps: expected a sequence of 3 numbers, got \"calm\""});
  EXPECT_EQ(errors_of(replace(kValidScenario, "window:\n  min_s: 0\n  max_s: 60\n", "window: 5\n")),
            std::vector<std::string>{"s.yaml:17:9: window: expected a map, got \"5\""});
  EXPECT_EQ(errors_of(std::string(kValidScenario) + "channels: 3\n"),
            std::vector<std::string>{"s.yaml:20:11: channels: expected a sequence, got \"3\""});
  EXPECT_EQ(errors_of(replace(kValidScenario, "name: rudder runaway", "name: [a]")),
            std::vector<std::string>{"s.yaml:1:7: name: expected a string, got a sequence of 1 "
                                     "element"});
}

TEST(ConfigReader, ScalarsAreStrict) {
  EXPECT_EQ(errors_of(replace(kValidScenario, "seed: 42", "seed: 1.5")),
            std::vector<std::string>{"s.yaml:3:7: seed: expected an integer, got \"1.5\""});
  EXPECT_EQ(errors_of(replace(kValidScenario, "seed: 42", "seed: 3000000000")),
            std::vector<std::string>{"s.yaml:3:7: seed: expected an integer in [-2147483648, "
                                     "2147483647], got \"3000000000\""});
  EXPECT_EQ(errors_of(replace(kValidScenario, "gusts: true", "gusts: yes")),
            std::vector<std::string>{"s.yaml:4:8: gusts: expected true or false, got \"yes\""});
  EXPECT_EQ(errors_of(replace(kValidScenario, "duration_s: 120", "duration_s: \"120\"")),
            std::vector<std::string>{
                "s.yaml:2:13: duration_s: expected a number, got the string \"120\""});
  EXPECT_EQ(errors_of(replace(kValidScenario, "duration_s: 120", "duration_s: .nan")),
            std::vector<std::string>{
                "s.yaml:2:13: duration_s: expected a number, got \".nan\" (NaN is not allowed)"});
  EXPECT_EQ(errors_of(replace(kValidScenario, "duration_s: 120", "duration_s: 12 s")),
            std::vector<std::string>{"s.yaml:2:13: duration_s: expected a number, got \"12 s\""});
  EXPECT_EQ(errors_of(replace(kValidScenario, "duration_s: 120", "duration_s: inf")),
            std::vector<std::string>{"s.yaml:2:13: duration_s: expected a number, got \"inf\""});
  // An empty value is reported at its key, since yaml-cpp marks it at the next token.
  EXPECT_EQ(errors_of(replace(kValidScenario, "name: rudder runaway", "name:")),
            std::vector<std::string>{"s.yaml:1:1: name: expected a string, got nothing"});
}

TEST(ConfigReader, NumbersInYamlCoreSyntax) {
  const Scenario s = decode_text(replace(replace(kValidScenario, "seed: 42", "seed: -7"),
                                         "spool_tau_s: 1.2", "spool_tau_s: +1.25e-1"));
  EXPECT_EQ(s.seed, -7);
  EXPECT_EQ(s.engine.spool_tau_s, 0.125);
}

TEST(ConfigReader, MissingRequiredKeyIsPositionedAtItsMap) {
  const auto errors = errors_of(replace(kValidScenario, "  spool_tau_s: 1.2\n", ""));
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_EQ(errors[0], "s.yaml:14:3: engine.spool_tau_s: missing required key");
}

TEST(ConfigReader, OutOfRange) {
  EXPECT_EQ(errors_of(replace(kValidScenario, "max_thrust_N: 2.5e5", "max_thrust_N: 5")),
            std::vector<std::string>{
                "s.yaml:14:17: engine.max_thrust_N: must be in [10000, 1e+06], got 5"});
  EXPECT_EQ(errors_of(replace(kValidScenario, "duration_s: 120", "duration_s: .inf")),
            std::vector<std::string>{"s.yaml:2:13: duration_s: must be in [1, 3600], got .inf"});
  EXPECT_EQ(errors_of(std::string(kValidScenario) + "channels: [1, 30]\nsteps: 0\n"),
            (std::vector<std::string>{"s.yaml:21:8: steps: must be in [1, 1000], got 0",
                                      "s.yaml:20:15: channels[1]: must be in [0, 29], got 30"}));
}

TEST(ConfigReader, RangeBoundsAreInclusive) {
  const Scenario s = decode_text(replace(replace(kValidScenario, "duration_s: 120", "duration_s: 1"),
                                         "max_thrust_N: 2.5e5", "max_thrust_N: 1e6"));
  EXPECT_EQ(s.duration_s, 1.0);
  EXPECT_EQ(s.engine.max_thrust_N, 1e6);
}

TEST(ConfigReader, UnknownKeySuggestsTheClosestName) {
  EXPECT_EQ(errors_of(replace(kValidScenario, "  model: jt9d", "  model: jt9d\n  mdoel: x")),
            std::vector<std::string>{"s.yaml:17:3: engine.mdoel: unknown key; did you mean 'model'?"});
  EXPECT_EQ(errors_of(std::string(kValidScenario) + "colour: red\n"),
            std::vector<std::string>{
                "s.yaml:20:1: colour: unknown key (expected one of 'name', 'duration_s', 'seed', "
                "'gusts', 'severity', 'wind_n_mps', 'faults', 'engine', 'window', 'steps', "
                "'channels')"});
}

TEST(ConfigReader, DuplicateKeyIsAnError) {
  EXPECT_EQ(errors_of(replace(kValidScenario, "seed: 42", "seed: 42\nseed: 43")),
            std::vector<std::string>{"s.yaml:4:1: seed: duplicate key (first given at s.yaml:3:1)"});
}

TEST(ConfigReader, InvalidChoiceListsTheNames) {
  EXPECT_EQ(errors_of(replace(kValidScenario, "severity: moderate", "severity: extreme")),
            std::vector<std::string>{"s.yaml:5:11: severity: expected one of 'light', "
                                     "'moderate', 'severe', got \"extreme\""});
  EXPECT_EQ(errors_of(replace(kValidScenario, "severity: moderate", "severity: sever")),
            std::vector<std::string>{"s.yaml:5:11: severity: expected one of 'light', "
                                     "'moderate', 'severe', got \"sever\"; did you mean 'severe'?"});
}

TEST(ConfigReader, FailedCheckIsPositionedAtItsKey) {
  EXPECT_EQ(errors_of(replace(kValidScenario, "max_s: 60", "max_s: -1")),
            std::vector<std::string>{"s.yaml:19:3: window.max_s: must be greater than min_s"});
}

TEST(ConfigReader, ChecksRunOnlyOnCleanlyReadStructs) {
  // max_s missing: one error, not a second one from check() comparing against the default.
  EXPECT_EQ(errors_of(replace(kValidScenario, "  max_s: 60\n", "")),
            std::vector<std::string>{"s.yaml:18:3: window.max_s: missing required key"});
}

TEST(ConfigReader, ReportsEveryErrorAtOnce) {
  std::string text = kValidScenario;
  text = replace(text, "seed: 42", "seed: x");
  text = replace(text, "onset_s: 30", "onset_s: 3000");
  text = replace(text, "  model: jt9d\n", "");
  text += "stepz: 1\n";
  const auto errors = errors_of(text);
  EXPECT_EQ(errors, (std::vector<std::string>{
                        "s.yaml:3:7: seed: expected an integer, got \"x\"",
                        "s.yaml:11:14: faults[1].onset_s: must be in [0, 1000], got 3000",
                        "s.yaml:14:3: engine.model: missing required key",
                        "s.yaml:19:1: stepz: unknown key; did you mean 'steps'?"}));
  try {
    decode_text(text);
  } catch (const ConfigError& error) {
    EXPECT_EQ(std::string(error.what()), errors[0] + '\n' + errors[1] + '\n' + errors[2] + '\n' +
                                             errors[3]);
  }
}

TEST(ConfigReader, SyntaxErrorIsPositioned) {
  try {
    parse_document("a: 1\nb: [1, 2\n", "bad.yaml");
    FAIL() << "no error";
  } catch (const ConfigError& error) {
    ASSERT_EQ(error.errors().size(), 1u);
    EXPECT_EQ(error.errors()[0], "bad.yaml:3:1: invalid YAML: end of sequence flow not found");
  }
}

TEST(ConfigReader, EmptyDocumentAndNonNameKeys) {
  EXPECT_EQ(errors_of(""), std::vector<std::string>{"s.yaml:1:1: expected a map, got nothing"});
  EXPECT_EQ(errors_of(std::string(kValidScenario) + "[1, 2]: x\n"),
            std::vector<std::string>{"s.yaml:20:1: expected a key name, got a sequence of 2 "
                                     "elements"});
}

TEST(ConfigReader, LoadConfigReportsFileProblems) {
  try {
    load_config<Scenario>("no/such/file.yaml");
    FAIL() << "no error";
  } catch (const ConfigError& error) {
    EXPECT_EQ(std::string(error.what()), "no/such/file.yaml: cannot open: no such file");
  }
  try {
    load_config<Scenario>(B747SIM_SOURCE_DIR);
    FAIL() << "no error";
  } catch (const ConfigError& error) {
    EXPECT_EQ(std::string(error.what()), std::string(B747SIM_SOURCE_DIR) +
                                             ": cannot open: is a directory");
  }
}

TEST(ConfigReader, ConfigErrorIsARuntimeError) {
  EXPECT_THROW(decode_text("x: 1"), std::runtime_error);
}

}  // namespace
}  // namespace b747::app::test
