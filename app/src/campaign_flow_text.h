// A YAML value as the one-line text `--set key.path=VALUE` reads back to the same value.
#pragma once

#include <string>

#include <yaml-cpp/yaml.h>

namespace b747::app::campaign_detail {

/// Plain scalars stay plain (so numbers stay numbers and `"12"` stays a string), quoted
/// scalars and plain ones that flow syntax would split are double-quoted with escapes,
/// sequences become `[a, b]`, maps `{k: v}`. Never contains a tab or a newline. Throws
/// std::invalid_argument for collections nested deeper than 64 levels (an alias cycle).
std::string flow_text(const YAML::Node& value);

}  // namespace b747::app::campaign_detail
