// Every run is decoded against its scenario before anything runs; `b747sim campaign` writes
// no manifest when one run is bad.
#include <gtest/gtest.h>

#include <filesystem>

#include "app/config_reader.h"
#include "app/scenario.h"
#include "campaign_fixture.h"
#include "config_errors.h"

namespace b747::app::test {
namespace {

using Strings = std::vector<std::string>;

class CampaignValidate : public CampaignFiles {
 protected:
  void write_campaign(const std::string& axes) {
    write("c.yaml", "name: v\nscenario: " + nominal_scenario() +
                        "\nset: {duration_s: 20, references: []}\n"
                        "axes:\n" + axes);
  }
  Strings validation_errors() {
    const Manifest m = expand_campaign(path("c.yaml"));
    return config_errors([&] { validate_runs(m); }, "every run accepted");
  }
  std::string at(const std::string& rest) const { return path("c.yaml") + ':' + rest; }
};

TEST_F(CampaignValidate, GoodRunsDecodeToTheirOverrides) {
  write_campaign("  turbulence.intensity: [off, moderate]\n"
                 "  faults: [[{t_s: 5, kind: runaway, controls: [upper_rudder], target_deg: -20, rate_deg_s: 40}]]\n");
  const Manifest m = expand_campaign(path("c.yaml"));
  validate_runs(m);
  ASSERT_EQ(m.runs.size(), 2u);
  std::vector<std::string> texts;
  for (const Override& o : m.runs[1].overrides) texts.push_back(o.assignment);
  const Scenario s = load_config<Scenario>(m.runs[1].scenario_path, texts);
  EXPECT_EQ(s.duration_s, 20.0);
  EXPECT_TRUE(s.references.empty());
  EXPECT_EQ(s.turbulence.intensity, aircraft::TurbulenceIntensity::moderate);
  ASSERT_EQ(s.faults.size(), 1u);
  EXPECT_EQ(s.faults[0].fault.kind, aircraft::FaultKind::runaway);
  EXPECT_EQ(s.faults[0].fault.target_deg, -20.0);
}

TEST_F(CampaignValidate, BadValuesAreReportedWhereTheCampaignWroteThem) {
  write_campaign("  turbulence.intensity: [light, extreme]\n"
                 "  initial.h_m: [980, -1000]\n"
                 "  sed: [1]\n");
  EXPECT_EQ(validation_errors(),
            (Strings{at("7:9: sed: unknown key; did you mean 'seed'?") + " (in all 4 runs)",
                     at("6:22: initial.h_m: must be in [-500, 15000], got -1000") +
                         " (in 2 runs: run_0001, run_0003)",
                     at("5:33: turbulence.intensity: expected one of 'off', 'light', 'moderate', 'severe', got "
                        "\"extreme\"") + " (in 2 runs: run_0002, run_0003)"}));
}

TEST_F(CampaignValidate, CommandWritesNothingWhenARunIsBad) {
  write_campaign("  faults[0].t_s: [5]\n");  // the nominal scenario has no fault 0
  const std::string manifest = path("manifest.txt");
  testing::internal::CaptureStderr();
  EXPECT_EQ(campaign_command(path("c.yaml"), manifest), 2);
  const std::string stderr_text = testing::internal::GetCapturedStderr();
  EXPECT_NE(stderr_text.find(at("5:19: faults[0].t_s: ")), std::string::npos) << stderr_text;
  EXPECT_FALSE(std::filesystem::exists(manifest));

  write_campaign("  seed: [1, 2, 3]\n");
  testing::internal::CaptureStdout();
  EXPECT_EQ(campaign_command(path("c.yaml"), manifest), 0);
  EXPECT_EQ(testing::internal::GetCapturedStdout(), "v: 3 runs, each validated; manifest " + manifest + "\n");
  EXPECT_EQ(read_manifest(manifest), expand_campaign(path("c.yaml")));
  EXPECT_EQ(campaign_command(path("c.yaml"), path("no/such/dir/manifest.txt")), 4);
}

}  // namespace
}  // namespace b747::app::test
