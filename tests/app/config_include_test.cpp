#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "app/config_reader.h"
#include "app/config_writer.h"
#include "config_errors.h"
#include "config_test_types.h"

namespace b747::app::test {
namespace {

namespace fs = std::filesystem;

// Each test gets a fresh tree: <build>/config_include_test/<test>/{scenarios,config}/.
class ConfigInclude : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = fs::path(B747SIM_BINARY_DIR) / "config_include_test" /
            ::testing::UnitTest::GetInstance()->current_test_info()->name();
    fs::remove_all(root_);
    fs::create_directories(root_ / "scenarios");
    fs::create_directories(root_ / "config");
    write("config/engine.yaml", "max_thrust_N: 2.5e5\nspool_tau_s: 1.2\nmodel: jt9d\n");
    write("config/fault.yaml", "surface: rudder\nonset_s: 10\n");
  }
  void write(const std::string& relative, std::string_view text) {
    std::ofstream(root_ / relative) << text;
  }
  std::string path(const std::string& relative) const { return (root_ / relative).string(); }
  std::vector<std::string> errors_of(const std::string& scenario,
                                     const std::vector<std::string>& overrides = {}) {
    return config_errors([&] { load_config<IncludingScenario>(path(scenario), overrides); });
  }

  fs::path root_;
};

TEST_F(ConfigInclude, PathsResolveFromTheIncludingFile) {
  write("scenarios/s.yaml",
        "name: x\n"
        "engine: ../config/engine.yaml\n"
        "faults:\n"
        "  - ../config/fault.yaml\n"
        "  - {file: ../config/fault.yaml, set: {onset_s: 20, value: 0.5}}\n"
        "  - {value: {surface: aileron, onset_s: 3}}\n");
  const auto s = load_config<IncludingScenario>(path("scenarios/s.yaml"));
  EXPECT_EQ(s.engine.path, path("config/engine.yaml"));
  EXPECT_EQ(s.engine->max_thrust_N, 2.5e5);
  EXPECT_EQ(s.engine->note, "none");
  ASSERT_EQ(s.faults.size(), 3u);
  EXPECT_EQ(*s.faults[0], (Fault{"rudder", 10.0, 0.0}));
  EXPECT_EQ(*s.faults[1], (Fault{"rudder", 20.0, 0.5}));
  EXPECT_EQ(s.faults[1].path, path("config/fault.yaml"));
  EXPECT_EQ(*s.faults[2], (Fault{"aileron", 3.0, 0.0}));
  EXPECT_EQ(s.faults[2].path, "");
}

TEST_F(ConfigInclude, ErrorsInsideAnIncludedFileNameThatFile) {
  write("config/engine.yaml", "max_thrust_N: lots\nspool_tau_s: 1.2\nmodel: jt9d\nmodle: x\n");
  write("scenarios/s.yaml", "name: x\nengine: ../config/engine.yaml\n");
  const std::string engine = path("config/engine.yaml");
  EXPECT_EQ(errors_of("scenarios/s.yaml"),
            (std::vector<std::string>{
                engine + ":1:15: engine.max_thrust_N: expected a number, got \"lots\"",
                engine + ":4:1: engine.modle: unknown key; did you mean 'model'?"}));
}

TEST_F(ConfigInclude, SyntaxErrorInsideAnIncludedFile) {
  write("config/engine.yaml", "max_thrust_N: [1\n");
  write("scenarios/s.yaml", "name: x\nengine: ../config/engine.yaml\n");
  EXPECT_EQ(errors_of("scenarios/s.yaml"),
            std::vector<std::string>{path("config/engine.yaml") +
                                     ":2:1: invalid YAML: end of sequence flow not found"});
}

TEST_F(ConfigInclude, MissingIncludedFileIsPositionedAtItsPath) {
  write("scenarios/s.yaml", "name: x\nengine: config/engine.yaml\n");
  EXPECT_EQ(errors_of("scenarios/s.yaml"),
            std::vector<std::string>{
                path("scenarios/s.yaml") +
                ":2:9: engine: cannot open included file 'config/engine.yaml' (no such file at '" +
                path("scenarios/config/engine.yaml") +
                "'; relative paths start from the including file's directory)"});
}

TEST_F(ConfigInclude, SetValuesAreReportedWhereTheyWereWritten) {
  const std::string bad_set =
      "name: x\n"
      "engine:\n"
      "  file: ../config/engine.yaml\n"
      "  set:\n"
      "    spool_tau_s: 99\n"
      "    mass_kg: 3\n";
  write("scenarios/s.yaml", bad_set + "    model[0]: x\n");
  const std::string s = path("scenarios/s.yaml");
  EXPECT_EQ(errors_of("scenarios/s.yaml"),
            (std::vector<std::string>{
                s + ":7:5: engine.model[0]: 'model' is a scalar, not a sequence"}));
  write("scenarios/s.yaml", bad_set);
  EXPECT_EQ(errors_of("scenarios/s.yaml"),
            (std::vector<std::string>{
                s + ":5:18: engine.spool_tau_s: must be in [0.01, 20], got 99",
                s + ":6:5: engine.mass_kg: unknown key (expected one of 'max_thrust_N', "
                    "'spool_tau_s', 'model', 'note')"}));
}

TEST_F(ConfigInclude, IncludeMapIsStrict) {
  write("scenarios/s.yaml", "name: x\nengine: {file: ../config/engine.yaml, sett: {}}\n");
  EXPECT_EQ(errors_of("scenarios/s.yaml"),
            std::vector<std::string>{path("scenarios/s.yaml") +
                                     ":2:39: engine.sett: unknown key; did you mean 'set'?"});
  write("scenarios/s.yaml", "name: x\nengine: [a]\n");
  EXPECT_EQ(errors_of("scenarios/s.yaml"),
            std::vector<std::string>{
                path("scenarios/s.yaml") +
                ":2:9: engine: expected an included file: a path, {file: path, set: {key.path: "
                "value}} or {value: {...}}, got a sequence of 1 element"});
}

TEST_F(ConfigInclude, OverridesReachIntoIncludedFiles) {
  write("scenarios/s.yaml",
        "name: x\n"
        "engine: ../config/engine.yaml\n"
        "faults:\n"
        "  - {file: ../config/fault.yaml, set: {onset_s: 20}}\n");
  const auto s = load_config<IncludingScenario>(
      path("scenarios/s.yaml"), {"engine.max_thrust_N=3e5", "faults[0].onset_s=30"});
  EXPECT_EQ(s.engine->max_thrust_N, 3e5);
  EXPECT_EQ(s.engine.path, path("config/engine.yaml"));
  EXPECT_EQ(s.faults[0]->onset_s, 30.0);  // the later override replaces the file's set entry
  EXPECT_EQ(errors_of("scenarios/s.yaml", {"engine.max_thrust_N=heavy", "engine.mass_kg=1"}),
            (std::vector<std::string>{
                "--set engine.max_thrust_N: expected a number, got \"heavy\"",
                "--set engine.mass_kg: unknown key (expected one of 'max_thrust_N', "
                "'spool_tau_s', 'model', 'note')"}));
}

TEST_F(ConfigInclude, OverrideCanSwapTheIncludedFile) {
  write("config/other.yaml", "max_thrust_N: 1e5\nspool_tau_s: 2\nmodel: cf6\n");
  write("scenarios/s.yaml", "name: x\nengine: ../config/engine.yaml\n");
  // Paths given on the command line are relative to the working directory.
  const auto s = load_config<IncludingScenario>(path("scenarios/s.yaml"),
                                                {"engine=" + path("config/other.yaml")});
  EXPECT_EQ(s.engine->model, "cf6");
}

struct TreeNode {
  std::string name;
  std::vector<Included<TreeNode>> children;
  template <class V> void visit(V& v) {
    v.field("name", name);
    v.optional("children", children);
  }
};

TEST_F(ConfigInclude, IncludeCycleIsAnError) {
  write("config/a.yaml", "name: a\nchildren: [b.yaml]\n");
  write("config/b.yaml", "name: b\nchildren: [a.yaml]\n");
  try {
    load_config<TreeNode>(path("config/a.yaml"));
    FAIL() << "no error";
  } catch (const ConfigError& error) {
    EXPECT_EQ(std::string(error.what()),
              path("config/b.yaml") + ":2:12: children[0].children[0]: include cycle: '" +
                  path("config/a.yaml") + "' is already being read");
  }
}

TEST_F(ConfigInclude, WriterExpandsIncludesAndReadsBack) {
  write("scenarios/s.yaml",
        "name: x\n"
        "engine: {file: ../config/engine.yaml, set: {note: tuned}}\n"
        "faults: [../config/fault.yaml]\n");
  const auto s = load_config<IncludingScenario>(path("scenarios/s.yaml"));
  const std::string text = to_yaml(s);
  EXPECT_EQ(text, "name: x\n"
                  "engine:\n"
                  "  from: " + path("config/engine.yaml") + "\n"
                  "  value:\n"
                  "    max_thrust_N: 250000\n"
                  "    spool_tau_s: 1.2\n"
                  "    model: jt9d\n"
                  "    note: tuned\n"
                  "faults:\n"
                  "  - from: " + path("config/fault.yaml") + "\n"
                  "    value:\n"
                  "      surface: rudder\n"
                  "      onset_s: 10\n"
                  "      value: 0\n");
  // The expanded text stands alone: no file is read again.
  fs::remove_all(root_);
  EXPECT_EQ(decode<IncludingScenario>(parse_document(text, "log"), "log"), s);
}

}  // namespace
}  // namespace b747::app::test
