#include "app/config_override.h"

#include <algorithm>
#include <cctype>
#include <charconv>

#include "app/config_error.h"

namespace b747::app {
namespace config_detail {
namespace {

bool is_key_char(char c) {
  return c != '.' && c != '[' && c != ']' && c != '=' &&
         std::isspace(static_cast<unsigned char>(c)) == 0;
}

/// Finds `key` in `map` (the first one: a duplicate is reported by the decode).
bool find_key(const YAML::Node& map, std::string_view key, YAML::Node& out) {
  for (auto it = map.begin(); it != map.end(); ++it) {
    if (it->first.IsScalar() && it->first.Scalar() == key) {
      out.reset(it->second);
      return true;
    }
  }
  return false;
}

/// True when every key of `map` is in `allowed` and `required` is among them: the two map
/// forms of an Included field, told apart from structs without knowing the struct.
bool has_only_keys(const YAML::Node& map, std::initializer_list<std::string_view> allowed,
                   std::string_view required) {
  if (!map.IsMap()) return false;
  bool found = false;
  for (auto it = map.begin(); it != map.end(); ++it) {
    if (!it->first.IsScalar()) return false;
    const std::string& key = it->first.Scalar();
    bool is_allowed = false;
    for (std::string_view name : allowed) is_allowed = is_allowed || key == name;
    if (!is_allowed) return false;
    found = found || key == required;
  }
  return found;
}

/// A scalar is taken for an include's path, and a path through it for an entry of the
/// include's `set:`, only when it names a YAML file.
bool names_yaml_file(const YAML::Node& node) {
  if (!node.IsScalar()) return false;
  const std::string& text = node.Scalar();
  const auto ends_with = [&text](std::string_view suffix) {
    return text.size() > suffix.size() && text.compare(text.size() - suffix.size(), suffix.size(), suffix) == 0;
  };
  return ends_with(".yaml") || ends_with(".yml");
}

/// Puts `value` under `key` in `map`, replacing an existing entry.
void put(YAML::Node& map, std::string_view key, const YAML::Node& value, const Origin& origin) {
  YAML::Node existing;
  if (map.IsMap() && find_key(map, key, existing)) {
    existing = value;  // yaml-cpp assignment rebinds the shared node in place
  } else {
    map.force_insert(make_key(key, origin), value);
  }
}

std::string kind_of(const YAML::Node& node) {
  if (node.IsMap()) return "a map";
  if (node.IsSequence()) return "a sequence";
  if (node.IsScalar()) return "a scalar";
  return "empty";
}

}  // namespace

std::optional<std::string> parse_key_path(std::string_view text, std::vector<PathSegment>& out) {
  out.clear();
  const std::string quoted = "invalid key path '" + std::string(text) + "'";
  std::size_t i = 0;
  while (i < text.size()) {
    if (text[i] == '[') {
      const std::size_t close = text.find(']', i);
      if (close == std::string_view::npos) return quoted + ": missing ']'";
      std::size_t index = 0;
      const char* first = text.data() + i + 1;
      const char* last = text.data() + close;
      const auto [end, ec] = std::from_chars(first, last, index);
      if (first == last || ec != std::errc{} || end != last) {
        return quoted + ": an index must be a non-negative integer";
      }
      out.push_back(PathSegment{"", index});
      i = close + 1;
    } else {
      if (!out.empty()) {
        if (text[i] != '.') return quoted + ": expected '.' or '[' after a key or index";
        ++i;
      }
      const std::size_t start = i;
      while (i < text.size() && is_key_char(text[i])) ++i;
      if (i == start) return quoted + ": empty key";
      out.push_back(PathSegment{std::string(text.substr(start, i - start)), 0});
    }
  }
  if (out.empty()) return quoted + ": empty key";
  return std::nullopt;
}

std::string key_path_text(const std::vector<PathSegment>& segments, std::size_t first,
                          std::size_t end) {
  std::string text;
  for (std::size_t i = first; i < std::min(end, segments.size()); ++i) {
    if (segments[i].key.empty()) {
      text += '[' + std::to_string(segments[i].index) + ']';
    } else {
      if (!text.empty()) text += '.';
      text += segments[i].key;
    }
  }
  return text;
}

std::optional<std::string> assign_at(YAML::Node& root, const std::vector<PathSegment>& segments,
                                     const YAML::Node& value, const Origin& origin) {
  if (root.IsNull() && !segments.empty() && !segments[0].key.empty()) {
    root = YAML::Node(YAML::NodeType::Map);  // an empty document gains its first key
  }
  YAML::Node current;
  current.reset(root);
  // Anchors can make `{value: *a}` refer to itself; inline includes nest only a few levels.
  constexpr int kMaxInlineLevels = 64;
  int inline_levels = 0;
  for (std::size_t i = 0; i < segments.size(); ++i) {
    const PathSegment& segment = segments[i];
    const bool last = i + 1 == segments.size();
    const bool names_include_key = segment.key == "file" || segment.key == "set" ||
                                   segment.key == "value" || segment.key == "from";
    while (!names_include_key && has_only_keys(current, {"from", "value"}, "value")) {
      if (++inline_levels > kMaxInlineLevels) return std::string("inline includes nest too deep");
      YAML::Node inline_value;
      find_key(current, "value", inline_value);
      current.reset(inline_value);
    }
    // Passing through an included file: the rest of the path becomes an entry of its `set:`.
    if (names_yaml_file(current) ||
        (!names_include_key && has_only_keys(current, {"file", "set"}, "file"))) {
      const std::string rest = key_path_text(segments, i);
      if (current.IsScalar()) {
        YAML::Node include = make_map(origin);
        include.force_insert(make_key("file", origin), copy_scalar(current));
        YAML::Node set = make_map(origin);
        set.force_insert(make_key(rest, origin), value);
        include.force_insert(make_key("set", origin), set);
        current = include;
      } else {
        YAML::Node set;
        if (!find_key(current, "set", set)) {
          set.reset(make_map(origin));
          current.force_insert(make_key("set", origin), set);
        }
        if (!set.IsMap()) return std::string("the include's 'set' is not a map");
        put(set, rest, value, origin);
      }
      return std::nullopt;
    }
    const std::string prefix =
        i == 0 ? std::string("the document") : "'" + key_path_text(segments, 0, i) + "'";
    if (!segment.key.empty()) {
      if (!current.IsMap() && !current.IsNull()) {
        return prefix + " is " + kind_of(current) + ", not a map";
      }
      YAML::Node child;
      if (current.IsMap() && find_key(current, segment.key, child)) {
        if (last) {
          child = value;
          return std::nullopt;
        }
        current.reset(child);
        continue;
      }
      if (last) {
        current.force_insert(make_key(segment.key, origin), value);
        return std::nullopt;
      }
      YAML::Node created = make_map(origin);
      current.force_insert(make_key(segment.key, origin), created);
      current.reset(created);
      continue;
    }
    if (!current.IsSequence()) return prefix + " is " + kind_of(current) + ", not a sequence";
    if (segment.index >= current.size()) {
      return "index " + std::to_string(segment.index) + " is out of range: " + prefix + " has " +
             std::to_string(current.size()) + (current.size() == 1 ? " element" : " elements");
    }
    std::size_t index = 0;
    YAML::Node element;
    for (auto it = current.begin(); it != current.end(); ++it, ++index) {
      if (index == segment.index) element.reset(*it);
    }
    if (last) {
      element = value;
      return std::nullopt;
    }
    current.reset(element);
  }
  return std::nullopt;
}

}  // namespace config_detail

void apply_override(YAML::Node& document, std::string_view assignment, std::string_view origin) {
  using namespace config_detail;
  const std::string label(origin);
  const std::size_t equals = assignment.find('=');
  if (equals == std::string_view::npos) {
    throw ConfigError({label + ' ' + std::string(assignment) + ": expected key.path=value"});
  }
  const std::string key(assignment.substr(0, equals));
  const std::string text(assignment.substr(equals + 1));
  std::vector<PathSegment> segments;
  if (const auto problem = parse_key_path(key, segments)) {
    throw ConfigError({label + ' ' + key + ": " + *problem});
  }
  YAML::Node value;
  try {
    value = YAML::Load(text);
  } catch (const YAML::Exception& error) {
    throw ConfigError({label + ' ' + key + ": invalid YAML value '" + text + "': " + error.msg});
  }
  const Origin here{OriginKind::unpositioned, label, 0, 0};
  tag_origin(value, here);
  if (const auto problem = assign_at(document, segments, value, here)) {
    throw ConfigError({label + ' ' + key + ": " + *problem});
  }
}

}  // namespace b747::app
