#include "app/config_context.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <optional>
#include <system_error>

namespace b747::app::config_detail {
namespace {

// Origin tags: "!b747:<P|Q><kind>:<line>:<column>:<label>". Kind 'D' (fixed position in the
// current document) is internal: a copy of a document node that lost its mark.
constexpr std::string_view kTagPrefix = "!b747:";

struct TagOrigin {
  bool plain = false;
  char kind = 'U';
  int line = 0;
  int column = 0;
  std::string label;
};

std::optional<TagOrigin> parse_tag(const std::string& tag) {
  if (tag.rfind(kTagPrefix, 0) != 0) return std::nullopt;
  std::string_view rest = std::string_view(tag).substr(kTagPrefix.size());
  if (rest.size() < 2) return std::nullopt;
  TagOrigin origin;
  origin.plain = rest[0] == 'P';
  origin.kind = rest[1];
  rest.remove_prefix(2);
  for (int* number : {&origin.line, &origin.column}) {
    if (rest.empty() || rest[0] != ':') return std::nullopt;
    rest.remove_prefix(1);
    const auto [end, ec] = std::from_chars(rest.data(), rest.data() + rest.size(), *number);
    if (ec != std::errc{}) return std::nullopt;
    rest.remove_prefix(static_cast<std::size_t>(end - rest.data()));
  }
  if (rest.empty() || rest[0] != ':') return std::nullopt;
  origin.label = std::string(rest.substr(1));
  return origin;
}

std::string make_tag(bool plain, char kind, int line, int column, std::string_view label) {
  std::string tag(kTagPrefix);
  tag += plain ? 'P' : 'Q';
  tag += kind;
  tag += ':' + std::to_string(line) + ':' + std::to_string(column) + ':';
  tag += label;
  return tag;
}

bool written_plain(const YAML::Node& node) { return node.Tag() == "?"; }

// Anchors can make a YAML graph cyclic (`&a [*a]`); nothing here recurses without bound.
constexpr int kMaxTagDepth = 64;

void tag_subtree(YAML::Node node, const Origin& origin, int depth) {
  if (depth > kMaxTagDepth || parse_tag(node.Tag())) return;
  node.SetTag(make_tag(written_plain(node), static_cast<char>(origin.kind), origin.line,
                       origin.column, origin.label));
  if (node.IsMap()) {
    for (auto it = node.begin(); it != node.end(); ++it) {
      tag_subtree(it->first, origin, depth + 1);
      tag_subtree(it->second, origin, depth + 1);
    }
  } else if (node.IsSequence()) {
    for (auto it = node.begin(); it != node.end(); ++it) tag_subtree(*it, origin, depth + 1);
  }
}

std::size_t edit_distance(std::string_view a, std::string_view b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t above = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = above;
    }
  }
  return row[b.size()];
}

}  // namespace

Location document_start(std::string_view file_label) {
  const std::string label = file_label.empty() ? std::string("<memory>") : std::string(file_label);
  return Location{label, label, 1, 1};
}

Location locate(const YAML::Node& node, const Location& parent) {
  Location at = parent;
  if (!node.IsDefined()) return at;
  if (const auto origin = parse_tag(node.Tag())) {
    switch (origin->kind) {
      case 'O': {
        const YAML::Mark mark = node.Mark();
        at.label = origin->label;
        at.line = mark.is_null() ? 0 : mark.line + 1;
        at.column = mark.is_null() ? 0 : mark.column + 1;
        return at;
      }
      case 'F':
        at.label = origin->label;
        at.line = origin->line;
        at.column = origin->column;
        return at;
      case 'D':
        at.label = parent.document;
        at.line = origin->line;
        at.column = origin->column;
        return at;
      default:
        at.label = origin->label;
        at.line = 0;
        at.column = 0;
        return at;
    }
  }
  const YAML::Mark mark = node.Mark();
  if (mark.is_null()) return at;
  at.label = parent.document;
  at.line = mark.line + 1;
  at.column = mark.column + 1;
  return at;
}

void tag_origin(YAML::Node node, const Origin& origin) { tag_subtree(node, origin, 0); }

YAML::Node make_key(std::string_view text, const Origin& origin) {
  YAML::Node key{std::string(text)};
  key.SetTag(make_tag(true, static_cast<char>(origin.kind), origin.line, origin.column,
                      origin.label));
  return key;
}

YAML::Node make_map(const Origin& origin) {
  YAML::Node map(YAML::NodeType::Map);
  map.SetTag(make_tag(false, static_cast<char>(origin.kind), origin.line, origin.column,
                      origin.label));
  return map;
}

YAML::Node copy_scalar(const YAML::Node& scalar) {
  YAML::Node copy{scalar.Scalar()};
  if (parse_tag(scalar.Tag())) {
    copy.SetTag(scalar.Tag());
  } else {
    const YAML::Mark mark = scalar.Mark();
    copy.SetTag(make_tag(written_plain(scalar), mark.is_null() ? 'U' : 'D',
                         mark.is_null() ? 0 : mark.line + 1, mark.is_null() ? 0 : mark.column + 1,
                         ""));
  }
  return copy;
}

Origin origin_of(const Location& where) {
  if (!where.positioned()) return Origin{OriginKind::unpositioned, where.label, 0, 0};
  return Origin{OriginKind::own_marks, where.label, 0, 0};
}

bool is_plain(const YAML::Node& node) {
  if (const auto origin = parse_tag(node.Tag())) return origin->plain;
  return written_plain(node);
}

std::string describe(const YAML::Node& node) {
  switch (node.Type()) {
    case YAML::NodeType::Map:
      return "a map";
    case YAML::NodeType::Sequence:
      return "a sequence of " + std::to_string(node.size()) +
             (node.size() == 1 ? " element" : " elements");
    case YAML::NodeType::Scalar: {
      constexpr std::size_t kMaxShown = 40;
      const std::string& text = node.Scalar();
      return '"' + (text.size() > kMaxShown ? text.substr(0, kMaxShown) + "..." : text) + '"';
    }
    default:
      return "nothing";
  }
}

std::string format_number(double value) {
  if (std::isnan(value)) return ".nan";
  if (std::isinf(value)) return value > 0 ? ".inf" : "-.inf";
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
  return std::string(buffer, result.ptr);
}

std::string format_number(int value) { return std::to_string(value); }

std::string closest_name(std::string_view key, const std::vector<std::string>& candidates) {
  constexpr std::size_t kMaxDistance = 2;
  std::string best;
  std::size_t best_distance = kMaxDistance + 1;
  for (const std::string& candidate : candidates) {
    const std::size_t distance = edit_distance(key, candidate);
    if (distance < best_distance) {
      best = candidate;
      best_distance = distance;
    }
  }
  return best;
}

std::string quoted_list(const std::vector<std::string>& names) {
  std::string text;
  for (const std::string& name : names) {
    if (!text.empty()) text += ", ";
    text += '\'' + name + '\'';
  }
  return text;
}

void Context::report(const Location& at, std::string_view path, std::string_view what) {
  std::string message = at.label;
  if (at.positioned()) {
    message += ':' + std::to_string(at.line) + ':' + std::to_string(at.column) + ": ";
    if (!path.empty()) message += std::string(path) + ": ";
  } else {
    message += path.empty() ? std::string(": ") : ' ' + std::string(path) + ": ";
  }
  message += what;
  // One message per line, whatever bytes the keys and values contain.
  std::string printable;
  for (const char c : message) {
    const auto byte = static_cast<unsigned char>(c);
    if (byte < 0x20 || byte == 0x7f) {
      constexpr char kHex[] = "0123456789abcdef";
      printable += "\\x";
      printable += kHex[byte >> 4];
      printable += kHex[byte & 0xf];
    } else {
      printable += c;
    }
  }
  errors_.push_back(std::move(printable));
}

bool Context::enter_file(std::string_view file) {
  std::error_code ec;
  std::string identity = std::filesystem::weakly_canonical(std::filesystem::path(file), ec).string();
  if (ec) identity = std::string(file);
  if (std::find(open_files_.begin(), open_files_.end(), identity) != open_files_.end()) {
    return false;
  }
  open_files_.push_back(std::move(identity));
  return true;
}

}  // namespace b747::app::config_detail
