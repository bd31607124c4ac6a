#include <gtest/gtest.h>

#include <filesystem>

#include "app/config_error.h"
#include "campaign_fixture.h"
#include "config_errors.h"

namespace b747::app::test {
namespace {

using Strings = std::vector<std::string>;

const std::string kHeader =
    "# b747sim campaign manifest, format 1\n# campaign: c\n# source: c.yaml\n";

Strings manifest_errors(const std::string& text) {
  return config_errors([&] { parse_manifest(text, "/m/manifest.txt"); }, "accepted:\n" + text);
}

class CampaignManifest : public CampaignFiles {};

TEST_F(CampaignManifest, WrittenManifestReadsBackEqual) {
  write("c.yaml",
        "name: round trip\nscenario: base.yaml\nsamples: 3\nseed: 11\n"
        "set: {note: \"tab\\there\", references: []}\n"
        "axes:\n  faults[0].controls: [[upper_rudder, lower_rudder], [\"a b\"]]\n"
        "  faults[0].t_s: {uniform: [1, 2]}\n");
  const Manifest written = expand_campaign(path("c.yaml"));
  write_manifest(path("manifest.txt"), written);
  EXPECT_FALSE(std::filesystem::exists(path("manifest.txt.partial")));
  const Manifest read = read_manifest(path("manifest.txt"));
  EXPECT_EQ(read, written);
  ASSERT_EQ(read.runs.size(), 6u);
  EXPECT_EQ(read.campaign, "round trip");
  EXPECT_EQ(assignments(read.runs[0])[0], "note=\"tab\\there\"");  // escaped: one line, one field
  // origins now point into the manifest: line 6 is the first run, its third field
  const std::size_t column = read.runs[0].id.size() + read.runs[0].scenario_path.size() +
                             read.runs[0].overrides[0].assignment.size() + 4;
  EXPECT_EQ(read.runs[0].overrides[1].origin, path("manifest.txt") + ":6:" + std::to_string(column));
}

TEST_F(CampaignManifest, RelativeScenarioPathsStartFromTheManifest) {
  const Manifest m = parse_manifest(kHeader + "# runs: 1\nr1\t../s/nominal.yaml\tseed=3\n", "/m/x/manifest.txt");
  ASSERT_EQ(m.runs.size(), 1u);
  EXPECT_EQ(m.runs[0].scenario_path, "/m/s/nominal.yaml");
  EXPECT_EQ(assignments(m.runs[0]), (Strings{"seed=3"}));
  EXPECT_EQ(m.runs[0].overrides[0].origin, "/m/x/manifest.txt:5:22");
}

TEST_F(CampaignManifest, BadLinesArePositioned) {
  EXPECT_EQ(manifest_errors(kHeader +
                            "# runs: 6\n"
                            "\n"
                            "r1\t/s.yaml\tseed=1\n"
                            "r1\t/s.yaml\n"
                            "r/2\t/s.yaml\n"
                            "r3\n"
                            "r4\t/s.yaml\tseed\tx..y=2\t\n"
                            "r5\t/s.yaml\tseed=1\r\n"),
            (Strings{"/m/manifest.txt:7:1: duplicate run id 'r1' (first at line 6)",
                     "/m/manifest.txt:8:1: run id 'r/2' is not made of [A-Za-z0-9_.-]",
                     "/m/manifest.txt:9:3: expected a scenario path after the run id and a tab",
                     "/m/manifest.txt:10:12: expected key.path=value, got 'seed'",
                     "/m/manifest.txt:10:17: invalid key path 'x..y': empty key",
                     "/m/manifest.txt:10:24: empty field (two tabs in a row, or a trailing tab)",
                     "/m/manifest.txt:11:18: carriage return: lines must end with \\n alone",
                     "/m/manifest.txt:4:1: the header says 6 runs, found 2"}));
}

TEST_F(CampaignManifest, HeaderIsRequired) {
  EXPECT_EQ(manifest_errors("r1\t/s.yaml\n"),
            (Strings{"/m/manifest.txt:1:1: not a b747sim campaign manifest (the first line must be "
                     "'# b747sim campaign manifest, format 1')",
                     "/m/manifest.txt:1:1: missing header line '# runs: N'"}));
  EXPECT_EQ(manifest_errors(""), (Strings{"/m/manifest.txt:1:1: empty file: not a b747sim campaign manifest"}));
  EXPECT_EQ(manifest_errors(kHeader + "# runs: many\n"),
            (Strings{"/m/manifest.txt:4:9: expected a run count, got 'many'"}));
  // a truncated file: fewer runs than the header promises
  EXPECT_EQ(manifest_errors(kHeader + "# runs: 2\nr1\t/s.yaml\n"),
            (Strings{"/m/manifest.txt:4:1: the header says 2 runs, found 1"}));
}

TEST_F(CampaignManifest, MissingFile) {
  try {
    read_manifest(path("absent.txt"));
    FAIL() << "read";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.errors(), (Strings{path("absent.txt") + ": cannot open: no such file"}));
  }
}

TEST_F(CampaignManifest, WriterRefusesFieldsThatBreakTheFormat) {
  Manifest m;
  m.campaign = "c";
  m.runs.push_back(RunSpec{"r1", "/s.yaml", {Override{"a=1\t2", ""}}});
  EXPECT_THROW(manifest_text(m), std::logic_error);
  m.runs[0] = RunSpec{"r 1", "/s.yaml", {}};
  EXPECT_THROW(manifest_text(m), std::logic_error);
}

}  // namespace
}  // namespace b747::app::test
