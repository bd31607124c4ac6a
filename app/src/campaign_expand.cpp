#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "app/campaign.h"
#include "app/config_context.h"
#include "campaign_sampler.h"

namespace b747::app {
namespace {

std::string run_id(std::size_t index, std::size_t count) {
  const std::size_t width = std::max<std::size_t>(4, std::to_string(count > 0 ? count - 1 : 0).size());
  const std::string number = std::to_string(index);
  return "run_" + std::string(width > number.size() ? width - number.size() : 0, '0') + number;
}

CampaignValue draw(const SampledAxis& axis, int seed, std::size_t sample) {
  campaign_detail::SampleStream stream(static_cast<std::uint64_t>(seed), sample, axis.key);
  switch (axis.distribution) {
    case Distribution::uniform:
      return {config_detail::format_number(stream.uniform(axis.min, axis.max)), axis.origin};
    case Distribution::integer:
      return {std::to_string(stream.integer(static_cast<std::int64_t>(axis.min),
                                            static_cast<std::int64_t>(axis.max))),
              axis.origin};
    case Distribution::choice: {
      const auto last = static_cast<std::int64_t>(axis.choices.size()) - 1;
      return axis.choices[static_cast<std::size_t>(stream.integer(0, last))];
    }
  }
  return {};
}

Override assignment(const std::string& key, const CampaignValue& value) {
  return Override{key + '=' + value.text, value.origin};
}

}  // namespace

Manifest expand(const Campaign& campaign) {
  std::size_t cells = 1;
  for (const GridAxis& axis : campaign.grid) cells *= axis.values.size();
  const auto samples = static_cast<std::size_t>(campaign.samples);
  const std::size_t count = cells * samples;

  // The draws of sample j, shared by every cell.
  std::vector<std::vector<CampaignValue>> draws(samples);
  for (std::size_t j = 0; j < samples; ++j) {
    for (const SampledAxis& axis : campaign.sampled) draws[j].push_back(draw(axis, campaign.seed, j));
  }

  Manifest manifest;
  manifest.campaign = campaign.name;
  manifest.source = campaign.file;
  manifest.runs.reserve(count);
  std::vector<std::size_t> cell_index(campaign.grid.size(), 0);
  for (std::size_t cell = 0; cell < cells; ++cell) {
    // mixed-radix digits of `cell`, first axis most significant
    std::size_t rest = cell;
    for (std::size_t a = campaign.grid.size(); a-- > 0;) {
      cell_index[a] = rest % campaign.grid[a].values.size();
      rest /= campaign.grid[a].values.size();
    }
    for (std::size_t j = 0; j < samples; ++j) {
      RunSpec run;
      run.id = run_id(manifest.runs.size(), count);
      run.scenario_path = campaign.scenario_path;
      for (const FixedOverride& fixed : campaign.fixed) run.overrides.push_back(assignment(fixed.key, fixed.value));
      for (std::size_t a = 0; a < campaign.grid.size(); ++a) {
        run.overrides.push_back(assignment(campaign.grid[a].key, campaign.grid[a].values[cell_index[a]]));
      }
      for (std::size_t s = 0; s < campaign.sampled.size(); ++s) {
        run.overrides.push_back(assignment(campaign.sampled[s].key, draws[j][s]));
      }
      manifest.runs.push_back(std::move(run));
    }
  }
  return manifest;
}

Manifest expand_campaign(const std::string& path) { return expand(read_campaign(path)); }

}  // namespace b747::app
