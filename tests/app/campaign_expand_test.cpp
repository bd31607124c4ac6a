#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <set>
#include <string>

#include "campaign_fixture.h"

namespace b747::app::test {
namespace {

using Strings = std::vector<std::string>;

// The value of `key` among a run's assignments.
std::string value_of(const RunSpec& run, const std::string& key) {
  for (const Override& o : run.overrides) {
    if (o.assignment.rfind(key + '=', 0) == 0) return o.assignment.substr(key.size() + 1);
  }
  ADD_FAILURE() << run.id << " does not set " << key;
  return {};
}

class CampaignExpand : public CampaignFiles {};

TEST_F(CampaignExpand, GridIsTheCartesianProductFirstAxisSlowest) {
  write("c.yaml",
        "name: grid\n"
        "scenario: base.yaml\n"
        "set: {duration_s: 20, references: []}\n"
        "axes:\n"
        "  faults[0].t_s: [5, 10, 15]\n"
        "  turbulence.intensity: [off, light]\n");
  const Manifest m = expand_campaign(path("c.yaml"));
  EXPECT_EQ(m.campaign, "grid");
  EXPECT_EQ(m.source, path("c.yaml"));
  ASSERT_EQ(m.runs.size(), 6u);
  const Strings expected_t = {"5", "5", "10", "10", "15", "15"};
  const Strings expected_turbulence = {"off", "light", "off", "light", "off", "light"};
  for (std::size_t i = 0; i < 6; ++i) {
    const RunSpec& run = m.runs[i];
    EXPECT_EQ(run.id, "run_000" + std::to_string(i));
    EXPECT_EQ(run.scenario_path, path("base.yaml"));  // relative to the campaign file
    EXPECT_EQ(assignments(run), (Strings{"duration_s=20", "references=[]", "faults[0].t_s=" + expected_t[i],
                                         "turbulence.intensity=" + expected_turbulence[i]}));
  }
  // each override remembers where its value was written
  EXPECT_EQ(m.runs[3].overrides[0].origin, path("c.yaml") + ":3:19");
  EXPECT_EQ(m.runs[3].overrides[2].origin, path("c.yaml") + ":5:22");
  EXPECT_EQ(m.runs[3].overrides[3].origin, path("c.yaml") + ":6:31");
}

TEST_F(CampaignExpand, RunIdsWidenForLargeCampaigns) {
  write("c.yaml", "name: wide\nscenario: base.yaml\nsamples: 10001\nseed: 1\naxes: {seed: {integer: [0, 9]}}\n");
  const Manifest m = expand_campaign(path("c.yaml"));
  ASSERT_EQ(m.runs.size(), 10001u);
  EXPECT_EQ(m.runs.front().id, "run_00000");
  EXPECT_EQ(m.runs.back().id, "run_10000");
}

TEST_F(CampaignExpand, ValuesKeepTheirYamlTypes) {
  write("c.yaml",
        "name: types\n"
        "scenario: base.yaml\n"
        "axes:\n"
        "  a: [\"12\", 12, -1.5e-3, .inf, true, [upper_rudder, \"lower rudder\"], {x: 1, y: 'q\"t'}]\n"
        "  b:\n"
        "    - plain text, with a comma\n");
  const Manifest m = expand_campaign(path("c.yaml"));
  ASSERT_EQ(m.runs.size(), 7u);
  const Strings expected = {"\"12\"", "12", "-1.5e-3", ".inf", "true", "[upper_rudder, \"lower rudder\"]",
                            "{x: 1, y: \"q\\\"t\"}"};
  for (std::size_t i = 0; i < expected.size(); ++i) {
    EXPECT_EQ(value_of(m.runs[i], "a"), expected[i]);
    EXPECT_EQ(value_of(m.runs[i], "b"), "\"plain text, with a comma\"");
  }
}

class CampaignSample : public CampaignFiles {
 protected:
  Manifest expand_with(int samples, int seed, const std::string& extra_axis = "") {
    write("c.yaml", "name: mc\nscenario: base.yaml\nsamples: " + std::to_string(samples) +
                        "\nseed: " + std::to_string(seed) +
                        "\naxes:\n"
                        "  faults[0].t_s: {uniform: [10, 30]}\n" + extra_axis +
                        "  seed: {integer: [1, 6]}\n"
                        "  faults[0].controls: {choice: [[upper_rudder], [upper_rudder, lower_rudder]]}\n");
    return expand_campaign(path("c.yaml"));
  }
};

TEST_F(CampaignSample, SameFileSameManifest) {
  const Manifest a = expand_with(50, 7);
  const Manifest b = expand_with(50, 7);
  EXPECT_EQ(manifest_text(a), manifest_text(b));
  const Manifest c = expand_with(50, 8);
  EXPECT_NE(manifest_text(a), manifest_text(c));
}

TEST_F(CampaignSample, DrawsStayInRangeAndFollowTheirDistribution) {
  constexpr int kSamples = 6000;
  const Manifest m = expand_with(kSamples, 7);
  ASSERT_EQ(m.runs.size(), static_cast<std::size_t>(kSamples));
  double sum = 0.0, min = 1e9, max = -1e9;
  std::map<std::string, int> seeds, controls;
  for (const RunSpec& run : m.runs) {
    const double t = std::stod(value_of(run, "faults[0].t_s"));
    sum += t;
    min = std::min(min, t);
    max = std::max(max, t);
    ++seeds[value_of(run, "seed")];
    ++controls[value_of(run, "faults[0].controls")];
  }
  EXPECT_GE(min, 10.0);
  EXPECT_LT(max, 30.0);
  // mean of U(10, 30): 20, standard error 20 / sqrt(12 n); 4 sigma
  EXPECT_NEAR(sum / kSamples, 20.0, 4.0 * 20.0 / std::sqrt(12.0 * kSamples));
  EXPECT_LT(min, 10.1);  // the ends are reached: 1 - (1 - 0.005)^6000 ~ 1 - 1e-13
  EXPECT_GT(max, 29.9);
  // integer [1, 6]: every face, chi-square with 5 dof below 20.5 (p = 0.001)
  ASSERT_EQ(seeds.size(), 6u);
  double chi2 = 0.0;
  for (const auto& [face, n] : seeds) {
    EXPECT_TRUE(face >= "1" && face <= "6") << face;
    chi2 += (n - kSamples / 6.0) * (n - kSamples / 6.0) / (kSamples / 6.0);
  }
  EXPECT_LT(chi2, 20.5);
  ASSERT_EQ(controls.size(), 2u);
  EXPECT_NEAR(controls["[upper_rudder]"], kSamples / 2.0, 4.0 * std::sqrt(kSamples * 0.25));
  EXPECT_GT(controls["[upper_rudder, lower_rudder]"], 0);
}

TEST_F(CampaignSample, DrawsDependOnlyOnSeedSampleAndKey) {
  const Manifest base = expand_with(20, 7);
  // another axis, and more samples: the existing draws do not move
  const Manifest more = expand_with(30, 7, "  faults[0].target_deg: {uniform: [-25, 25]}\n");
  for (std::size_t j = 0; j < 20; ++j) {
    for (const char* key : {"faults[0].t_s", "seed", "faults[0].controls"}) {
      EXPECT_EQ(value_of(base.runs[j], key), value_of(more.runs[j], key)) << j << ' ' << key;
    }
  }
}

TEST_F(CampaignSample, EveryGridCellGetsTheSameDraws) {
  write("c.yaml",
        "name: paired\nscenario: base.yaml\nsamples: 4\nseed: 3\n"
        "axes:\n"
        "  controller.kind: [open_loop, spc]\n"
        "  faults[0].t_s: {uniform: [10, 30]}\n");
  const Manifest m = expand_campaign(path("c.yaml"));
  ASSERT_EQ(m.runs.size(), 8u);
  std::set<std::string> distinct;
  for (std::size_t j = 0; j < 4; ++j) {
    EXPECT_EQ(value_of(m.runs[j], "controller.kind"), "open_loop");
    EXPECT_EQ(value_of(m.runs[4 + j], "controller.kind"), "spc");
    EXPECT_EQ(value_of(m.runs[j], "faults[0].t_s"), value_of(m.runs[4 + j], "faults[0].t_s"));
    distinct.insert(value_of(m.runs[j], "faults[0].t_s"));
    // the override's origin is the distribution
    EXPECT_EQ(m.runs[j].overrides[1].origin, path("c.yaml") + ":7:18");
  }
  EXPECT_EQ(distinct.size(), 4u);
}

}  // namespace
}  // namespace b747::app::test
