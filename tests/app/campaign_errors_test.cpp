// Bad campaign files: every problem at once, each at its position.
#include <gtest/gtest.h>

#include "campaign_fixture.h"

namespace b747::app::test {
namespace {

using Strings = std::vector<std::string>;

class CampaignErrors : public CampaignFiles {
 protected:
  std::string at(const std::string& rest) const { return path("c.yaml") + ':' + rest; }
};

TEST_F(CampaignErrors, TopLevelKeys) {
  write("c.yaml",
        "scenario: missing.yaml\n"
        "samples: 0\n"
        "sed: 3\n");
  EXPECT_EQ(campaign_errors("c.yaml"),
            (Strings{at("1:1: name: missing required key"),
                     at("2:10: samples: must be in [1, 1000000], got 0"),
                     at("3:1: sed: unknown key; did you mean 'set'?"),
                     at("1:11: scenario: no scenario file at '" + path("missing.yaml") +
                        "' (relative paths start from the campaign file's directory)"),
                     at("1:1: axes: missing required key")}));
}

TEST_F(CampaignErrors, AxesAndSet) {
  write("c.yaml",
        "name: bad\n"
        "scenario: base.yaml\n"
        "set: {duration_s: 20, a..b: 1, empty: }\n"
        "axes:\n"
        "  duration_s: [1, 2]\n"
        "  faults[0].t_s: 12\n"
        "  x[y]: [1]\n"
        "  none: []\n"
        "  u: {uniform: [3, 1]}\n"
        "  i: {integer: [1.5, 2]}\n"
        "  both: {uniform: [0, 1], choice: [a]}\n"
        "  neither: {normal: [0, 1]}\n"
        "  c: {choice: a}\n");
  EXPECT_EQ(campaign_errors("c.yaml"),
            (Strings{at("3:23: set: invalid key path 'a..b': empty key"),
                     at("3:32: set.empty: expected a value, got nothing"),
                     at("5:3: axes.duration_s: given twice (first at " + at("3:7") + ")"),
                     at("6:18: axes.faults[0].t_s: expected a list of values (a grid axis) or a distribution "
                        "({uniform: [min, max]}, {integer: [min, max]} or {choice: [values]}), got \"12\""),
                     at("7:3: axes: invalid key path 'x[y]': an index must be a non-negative integer"),
                     at("8:9: axes.none: expected at least one value"),
                     at("9:6: axes.u.uniform: needs finite [min, max] with min < max"),
                     at("10:17: axes.i.integer[0]: expected an integer, got \"1.5\""),
                     at("11:9: axes.both: give one distribution, not several"),
                     at("12:13: axes.neither.normal: unknown key (expected one of 'uniform', 'integer', 'choice')"),
                     at("13:15: axes.c.choice: expected a list of values, got \"a\""),
                     at("1:1: samples: missing required key (a sampled axis needs a sample count)"),
                     at("1:1: seed: missing required key (a sampled axis needs the sampler's seed)")}));
}

TEST_F(CampaignErrors, SamplesWithoutASampledAxis) {
  write("c.yaml", "name: x\nscenario: base.yaml\nsamples: 3\naxes: {seed: [1, 2]}\n");
  EXPECT_EQ(campaign_errors("c.yaml"),
            (Strings{at("3:1: samples: more than one sample needs a sampled axis (the runs would be identical)")}));
}

TEST_F(CampaignErrors, TooManyRuns) {
  write("c.yaml",
        "name: x\nscenario: base.yaml\nsamples: 10000\nseed: 1\n"
        "axes: {a: [1, 2, 3, 4, 5, 6, 7, 8, 9, 10], b: [1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11], c: {uniform: [0, 1]}}\n");
  EXPECT_EQ(campaign_errors("c.yaml"), (Strings{at("1:1: axes: expands to more than 1000000 runs")}));
}

TEST_F(CampaignErrors, FileAndSyntax) {
  EXPECT_EQ(campaign_errors("absent.yaml"), (Strings{path("absent.yaml") + ": cannot open: no such file"}));
  write("c.yaml", "name: [unclosed\n");
  const Strings errors = campaign_errors("c.yaml");
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_EQ(errors[0].rfind(at("2:1: invalid YAML: "), 0), 0u) << errors[0];
  write("c.yaml", "- a\n- b\n");
  EXPECT_EQ(campaign_errors("c.yaml"), (Strings{at("1:1: expected a campaign map, got a sequence of 2 elements")}));
}

}  // namespace
}  // namespace b747::app::test
