#include <utility>

#include "app/config_decode.h"

namespace b747::app::config_detail {
namespace {

// An empty value (`key:` with nothing after it) has the mark of the next token, often on the
// next line; the key's position is where the reader should look.
Location locate_value(const YAML::Node& value, const Location& key_at) {
  if (value.IsNull() && locate(value, key_at).label == key_at.document) return key_at;
  return locate(value, key_at);
}

std::string first_segment(std::string_view key) {
  return std::string(key.substr(0, key.find_first_of(".[")));
}

}  // namespace

MapReader::MapReader(Context& ctx, const YAML::Node& map, const Location& at, std::string path)
    : ctx_(ctx), at_(at), path_(std::move(path)) {
  for (auto it = map.begin(); it != map.end(); ++it) {
    const YAML::Node key = it->first;
    const Location key_at = locate(key, at_);
    if (!key.IsScalar()) {
      ctx_.report(key_at, path_, "expected a key name, got " + describe(key));
      continue;
    }
    const std::string& name = key.Scalar();
    bool duplicate = false;
    for (const Entry& entry : entries_) {
      if (entry.key != name) continue;
      // yaml-cpp keeps both entries and lets lookups pick one; a duplicate is always a mistake.
      ctx_.report(key_at, child_path(name),
                  "duplicate key (first given at " + entry.key_at.label +
                      (entry.key_at.positioned() ? ':' + std::to_string(entry.key_at.line) + ':' +
                                                       std::to_string(entry.key_at.column)
                                                 : std::string()) +
                      ")");
      duplicate = true;
      break;
    }
    if (duplicate) continue;
    const YAML::Node value = it->second;
    entries_.push_back(Entry{name, value, key_at, locate_value(value, key_at), false});
  }
}

std::string MapReader::child_path(std::string_view key) const {
  return path_.empty() ? std::string(key) : path_ + '.' + std::string(key);
}

const MapReader::Entry* MapReader::take(std::string_view key, bool required) {
  known_keys_.emplace_back(key);
  for (Entry& entry : entries_) {
    if (entry.key == key) {
      entry.used = true;
      return &entry;
    }
  }
  if (required) ctx_.report(at_, child_path(key), "missing required key");
  return nullptr;
}

void MapReader::report_unknown_keys() {
  for (const Entry& entry : entries_) {
    if (entry.used) continue;
    const std::string suggestion = closest_name(entry.key, known_keys_);
    std::string message = "unknown key";
    if (!suggestion.empty()) {
      message += "; did you mean '" + suggestion + "'?";
    } else if (known_keys_.empty()) {
      message += " (this map takes no keys)";
    } else {
      message += " (expected one of " + quoted_list(known_keys_) + ")";
    }
    ctx_.report(entry.key_at, child_path(entry.key), message);
  }
}

void MapReader::report_check(std::string_view key, std::string_view message) {
  const std::string name = first_segment(key);
  for (const Entry& entry : entries_) {
    if (entry.key == name) {
      ctx_.report(entry.key_at, child_path(key), message);
      return;
    }
  }
  ctx_.report(at_, child_path(key), message);
}

}  // namespace b747::app::config_detail
