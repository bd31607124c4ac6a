// read_campaign: the strict reader's MapReader for the fixed keys; `set` and `axes` are maps
// whose keys are key paths, walked here with the same positions and message format.
#include <array>
#include <cmath>
#include <filesystem>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "app/campaign.h"
#include "app/config_reader.h"
#include "campaign_flow_text.h"

namespace b747::app {
namespace {

using config_detail::Context;
using config_detail::Location;

std::string where(const Location& at) {
  return at.label + ':' + std::to_string(at.line) + ':' + std::to_string(at.column);
}

struct RawEntry {
  YAML::Node key;
  YAML::Node value;
  Location key_at;
  Location value_at;
};

// The first entry named `key` (a duplicate is reported by the MapReader of that map).
std::optional<RawEntry> find_entry(const YAML::Node& map, std::string_view key, const Location& at) {
  for (auto it = map.begin(); it != map.end(); ++it) {
    if (!it->first.IsScalar() || it->first.Scalar() != key) continue;
    const Location key_at = config_detail::locate(it->first, at);
    // an empty value is marked at the next token: report it at its key
    const Location value_at = it->second.IsNull() ? key_at : config_detail::locate(it->second, key_at);
    return RawEntry{it->first, it->second, key_at, value_at};
  }
  return std::nullopt;
}

class CampaignReader {
 public:
  CampaignReader(Context& ctx, Campaign& out) : ctx_(ctx), out_(out) {}

  void read(const YAML::Node& document, const Location& at) {
    if (!document.IsMap()) {
      ctx_.report(at, "", "expected a campaign map, got " + config_detail::describe(document));
      return;
    }
    config_detail::MapReader reader(ctx_, document, at, "");
    std::string scenario;
    reader.field("name", out_.name);
    reader.optional("description", out_.description);
    reader.field("scenario", scenario);
    reader.mark_raw("set");
    reader.optional("samples", samples_, 1, static_cast<int>(kMaxCampaignRuns));
    reader.optional("seed", seed_, 0, 2147483647);
    reader.mark_raw("axes");
    reader.report_unknown_keys();

    if (const auto entry = find_entry(document, "name", at)) one_line(entry->value_at, "name", out_.name);
    if (const auto entry = find_entry(document, "scenario", at); entry && !scenario.empty()) {
      resolve_scenario(scenario, entry->value_at);
    }
    if (const auto entry = find_entry(document, "set", at)) read_set(*entry);
    const auto axes = find_entry(document, "axes", at);
    if (!axes) {
      ctx_.report(at, "axes", "missing required key");
      return;
    }
    read_axes(*axes);
    check_sampling(document, at);
  }

 private:
  void one_line(const Location& at, std::string_view path, const std::string& text) {
    if (text.find_first_of("\t\n\r") != std::string::npos) ctx_.report(at, path, "must be one line without tabs");
  }

  void resolve_scenario(const std::string& written, const Location& at) {
    namespace fs = std::filesystem;
    const fs::path relative(written);
    const fs::path base = fs::path(out_.file).parent_path();
    const fs::path resolved = fs::absolute(relative.is_absolute() ? relative : base / relative).lexically_normal();
    out_.scenario_path = resolved.string();
    std::error_code ec;
    if (!fs::is_regular_file(resolved, ec)) {
      std::string message = "no scenario file at '" + out_.scenario_path + "'";
      if (!relative.is_absolute()) message += " (relative paths start from the campaign file's directory)";
      ctx_.report(at, "scenario", message);
    }
    one_line(at, "scenario", out_.scenario_path);
  }

  // The key of a `set` or `axes` entry: a key path given once in the two maps together.
  bool take_key(const YAML::Node& key, const Location& key_at, std::string_view map_name, std::string& out) {
    const std::string map_path(map_name);
    if (!key.IsScalar()) {
      ctx_.report(key_at, map_path, "expected a key.path, got " + config_detail::describe(key));
      return false;
    }
    out = key.Scalar();
    std::vector<config_detail::PathSegment> segments;
    if (const auto problem = config_detail::parse_key_path(out, segments)) {
      ctx_.report(key_at, map_path, *problem);
      return false;
    }
    if (out.find_first_of("\t\n\r") != std::string::npos) {
      ctx_.report(key_at, map_path, "a key path must be one line without tabs");
      return false;
    }
    for (const auto& [seen, seen_at] : keys_) {
      if (seen != out) continue;
      ctx_.report(key_at, map_path + '.' + out, "given twice (first at " + where(seen_at) + ")");
      return false;
    }
    keys_.emplace_back(out, key_at);
    return true;
  }

  bool take_value(const YAML::Node& value, const Location& at, const std::string& path, CampaignValue& out) {
    if (value.IsNull()) {
      ctx_.report(at, path, "expected a value, got nothing");
      return false;
    }
    try {
      out.text = campaign_detail::flow_text(value);
    } catch (const std::invalid_argument& e) {
      ctx_.report(at, path, e.what());
      return false;
    }
    out.origin = where(at);
    return true;
  }

  bool expect_map(const RawEntry& entry, const std::string& path, std::string_view what) {
    if (entry.value.IsMap()) return true;
    ctx_.report(entry.value_at, path, "expected " + std::string(what) + ", got " + config_detail::describe(entry.value));
    return false;
  }

  void read_set(const RawEntry& set) {
    if (!expect_map(set, "set", "a map of key.path: value")) return;
    for (auto it = set.value.begin(); it != set.value.end(); ++it) {
      const Location key_at = config_detail::locate(it->first, set.value_at);
      FixedOverride fixed;
      if (!take_key(it->first, key_at, "set", fixed.key)) continue;
      const Location value_at = it->second.IsNull() ? key_at : config_detail::locate(it->second, key_at);
      if (take_value(it->second, value_at, "set." + fixed.key, fixed.value)) out_.fixed.push_back(std::move(fixed));
    }
  }

  void read_axes(const RawEntry& axes) {
    if (!expect_map(axes, "axes", "a map of key.path: [values] or key.path: {distribution}")) return;
    if (axes.value.size() == 0) ctx_.report(axes.value_at, "axes", "names no axis");
    for (auto it = axes.value.begin(); it != axes.value.end(); ++it) {
      const Location key_at = config_detail::locate(it->first, axes.value_at);
      std::string key;
      if (!take_key(it->first, key_at, "axes", key)) continue;
      const RawEntry entry{it->first, it->second, key_at,
                           it->second.IsNull() ? key_at : config_detail::locate(it->second, key_at)};
      const std::string path = "axes." + key;
      if (entry.value.IsSequence()) {
        read_grid_axis(key, entry, path);
      } else if (entry.value.IsMap()) {
        read_sampled_axis(key, entry, path);
      } else {
        ctx_.report(entry.value_at, path,
                    "expected a list of values (a grid axis) or a distribution ({uniform: [min, max]}, "
                    "{integer: [min, max]} or {choice: [values]}), got " + config_detail::describe(entry.value));
      }
    }
  }

  bool read_values(const YAML::Node& list, const Location& at, const std::string& path,
                   std::vector<CampaignValue>& out) {
    if (list.size() == 0) {
      ctx_.report(at, path, "expected at least one value");
      return false;
    }
    bool ok = true;
    std::size_t index = 0;
    for (auto it = list.begin(); it != list.end(); ++it, ++index) {
      const Location value_at = config_detail::locate(*it, at);
      CampaignValue value;
      if (take_value(*it, value_at, config_detail::element_path(path, index), value)) {
        out.push_back(std::move(value));
      } else {
        ok = false;
      }
    }
    return ok;
  }

  void read_grid_axis(const std::string& key, const RawEntry& entry, const std::string& path) {
    GridAxis axis{key, {}};
    if (read_values(entry.value, entry.value_at, path, axis.values)) out_.grid.push_back(std::move(axis));
  }

  void read_sampled_axis(const std::string& key, const RawEntry& entry, const std::string& path) {
    wants_samples_ = true;  // even when the distribution itself is wrong
    const std::size_t errors_before = ctx_.error_count();
    config_detail::MapReader reader(ctx_, entry.value, entry.value_at, path);
    std::optional<std::array<double, 2>> uniform;
    std::optional<std::array<int, 2>> integer;
    reader.optional("uniform", uniform);
    reader.optional("integer", integer);
    reader.mark_raw("choice");
    reader.report_unknown_keys();
    if (ctx_.error_count() != errors_before) return;
    const auto choice = find_entry(entry.value, "choice", entry.value_at);
    const int given = (uniform ? 1 : 0) + (integer ? 1 : 0) + (choice ? 1 : 0);
    if (given != 1) {
      ctx_.report(entry.value_at, path,
                  given == 0 ? "expected a distribution: uniform, integer or choice"
                             : "give one distribution, not several");
      return;
    }
    SampledAxis axis;
    axis.key = key;
    axis.origin = where(entry.value_at);
    if (uniform) {
      const auto [min, max] = *uniform;
      if (!(std::isfinite(min) && std::isfinite(max) && min < max)) {
        ctx_.report(entry.value_at, path + ".uniform", "needs finite [min, max] with min < max");
        return;
      }
      axis.distribution = Distribution::uniform;
      axis.min = min;
      axis.max = max;
    } else if (integer) {
      const auto [min, max] = *integer;
      if (min > max) {
        ctx_.report(entry.value_at, path + ".integer", "needs [min, max] with min <= max");
        return;
      }
      axis.distribution = Distribution::integer;
      axis.min = min;
      axis.max = max;
    } else {
      axis.distribution = Distribution::choice;
      if (!choice->value.IsSequence()) {
        ctx_.report(choice->value_at, path + ".choice",
                    "expected a list of values, got " + config_detail::describe(choice->value));
        return;
      }
      if (!read_values(choice->value, choice->value_at, path + ".choice", axis.choices)) return;
    }
    out_.sampled.push_back(std::move(axis));
  }

  void check_sampling(const YAML::Node& document, const Location& at) {
    const auto samples = find_entry(document, "samples", at);
    const auto seed = find_entry(document, "seed", at);
    if (wants_samples_) {
      if (!samples) ctx_.report(at, "samples", "missing required key (a sampled axis needs a sample count)");
      if (!seed) ctx_.report(at, "seed", "missing required key (a sampled axis needs the sampler's seed)");
    } else if (samples && samples_ > 1) {
      ctx_.report(samples->key_at, "samples", "more than one sample needs a sampled axis (the runs would be identical)");
    }
    out_.samples = samples_;
    out_.seed = seed_;
    long long runs = out_.samples;
    for (const GridAxis& axis : out_.grid) {
      runs *= static_cast<long long>(axis.values.size());
      if (runs > kMaxCampaignRuns) break;
    }
    if (runs > kMaxCampaignRuns) {
      ctx_.report(at, "axes", "expands to more than " + std::to_string(kMaxCampaignRuns) + " runs");
    }
  }

  Context& ctx_;
  Campaign& out_;
  int samples_ = 1;
  int seed_ = 0;
  bool wants_samples_ = false;
  std::vector<std::pair<std::string, Location>> keys_;
};

}  // namespace

Campaign read_campaign(const std::string& path) {
  const YAML::Node document = load_document(path);
  Context ctx;
  ctx.enter_file(path);
  Campaign campaign;
  campaign.file = path;
  const Location start = config_detail::document_start(path);
  CampaignReader(ctx, campaign).read(document, config_detail::locate(document, start));
  if (ctx.error_count() > 0) throw ConfigError(ctx.take_errors());
  return campaign;
}

}  // namespace b747::app
