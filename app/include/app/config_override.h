// Command-line overrides (`--set key.path=value`) applied to a YAML tree before decoding.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "app/config_context.h"

namespace b747::app {

/// Sets `key.path[i].key` in `document` to `value`, parsed as a YAML scalar or flow
/// collection (`3.5`, `rudder`, `[1, 2, 3]`, `{onset_s: 5}`). The value is type-checked by the
/// decode that follows, which also rejects keys the struct does not have; a missing key is
/// created so that optional fields can be set. A path that passes through an included file
/// (`aircraft.mass_kg` where `aircraft: config/b747.yaml`) becomes that include's `set:` entry.
/// Errors name `origin` (e.g. `--set aircraft.mass_kg: expected a number, got "heavy"`).
/// Throws ConfigError for a malformed assignment, invalid YAML, or an index out of range.
void apply_override(YAML::Node& document, std::string_view assignment,
                    std::string_view origin = "--set");

namespace config_detail {

struct PathSegment {
  std::string key;        // empty for an index
  std::size_t index = 0;
};
/// Parses `a.b[2].c`; returns the problem, or nothing on success.
std::optional<std::string> parse_key_path(std::string_view text, std::vector<PathSegment>& out);
/// `a.b[2].c` for segments [first, end).
std::string key_path_text(const std::vector<PathSegment>& segments, std::size_t first,
                          std::size_t end = static_cast<std::size_t>(-1));
/// Puts `value` at `segments` below `root`; new keys and maps report at `origin`.
std::optional<std::string> assign_at(YAML::Node& root, const std::vector<PathSegment>& segments,
                                     const YAML::Node& value, const Origin& origin);

}  // namespace config_detail
}  // namespace b747::app
