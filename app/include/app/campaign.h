// Campaigns: a base scenario and the axes to sweep (a list of values: grid) or to sample (a
// distribution, drawn `samples` times with the campaign's seed), expanded into a manifest of
// runs. Axes are scenario keys, exactly the `--set` keys b747sim accepts (docs/campaigns.md):
//
//     name: rudder_sweep
//     scenario: ../rudder_runaway.yaml          # relative to this file
//     set: {duration_s: 60}                     # every run
//     samples: 10                               # draws per grid cell
//     seed: 7                                   # the sampler's
//     axes:
//       faults[0].kind: [runaway, lock_in_place]           # grid
//       faults[0].t_s: {uniform: [10, 30]}                  # sampled
//       seed: {integer: [1, 1000000]}
//       faults[0].controls: {choice: [[upper_rudder], [upper_rudder, lower_rudder]]}
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "app/campaign_manifest.h"

namespace b747::app {

/// A value as `--set` text (`12`, `runaway`, `[upper_rudder, lower_rudder]`) and where it was
/// written (`file:line:column`).
struct CampaignValue {
  std::string text;
  std::string origin;
  bool operator==(const CampaignValue&) const = default;
};

struct FixedOverride {
  std::string key;
  CampaignValue value;
};

struct GridAxis {
  std::string key;
  std::vector<CampaignValue> values;  // at least one
};

enum class Distribution {
  uniform,  // a double in [min, max)
  integer,  // an integer in [min, max], both included
  choice,   // one of `choices`, equally likely
};

struct SampledAxis {
  std::string key;
  Distribution distribution = Distribution::uniform;
  double min = 0.0;  // uniform, integer
  double max = 0.0;
  std::vector<CampaignValue> choices;
  std::string origin;  // of the distribution
};

struct Campaign {
  std::string file;           // the campaign file, as given
  std::string name;
  std::string description;
  std::string scenario_path;  // absolute, lexically normal
  std::vector<FixedOverride> fixed;
  std::vector<GridAxis> grid;
  std::vector<SampledAxis> sampled;
  int samples = 1;            // per grid cell
  int seed = 0;               // the sampler's
};

/// The most runs one campaign may expand to.
constexpr long long kMaxCampaignRuns = 1000000;

/// Reads a campaign file strictly; throws ConfigError listing every problem
/// (`file:line:column: key.path: what is wrong`).
Campaign read_campaign(const std::string& path);

/// The runs of a campaign: the grid's cartesian product (first axis slowest), each cell
/// flown `samples` times (sample index fastest). Sample j draws the same values in every
/// cell (paired comparisons), from a stream derived from (seed, j, axis key): adding an axis
/// or raising `samples` leaves the other draws unchanged. Overrides per run: `set`, then the
/// grid axes, then the sampled axes, each in file order (a later one wins where paths overlap). Run ids are `run_0000`, `run_0001`, ... Deterministic.
Manifest expand(const Campaign& campaign);

/// read_campaign + expand.
Manifest expand_campaign(const std::string& path);

/// The body of `b747sim campaign CAMPAIGN.yaml -o MANIFEST`: expands, validates every run
/// against its scenario (nothing is written when one is bad), writes the manifest. Returns
/// an exit code (app/exit_codes.h): 0, 2 for a bad campaign or run, 4 when the manifest
/// cannot be written. Messages go to stderr, the summary line to stdout.
int campaign_command(const std::string& campaign_path, const std::string& manifest_path);

}  // namespace b747::app
