#include "campaign_flow_text.h"

#include <cstdio>
#include <stdexcept>

#include "app/config_context.h"

namespace b747::app::campaign_detail {
namespace {

constexpr int kMaxDepth = 64;

// Characters that never change a plain scalar's meaning inside flow syntax; numbers,
// booleans, names and `.inf` are made of them.
bool is_safe_plain(const std::string& text) {
  if (text.empty()) return false;
  for (const char c : text) {
    const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                    c == '_' || c == '.' || c == '+' || c == '-' || c == '/';
    if (!ok) return false;
  }
  try {  // and it reads back alone as the same scalar (`-` alone would start a sequence)
    const YAML::Node again = YAML::Load(text);
    return again.IsScalar() && again.Scalar() == text;
  } catch (const YAML::Exception&) {
    return false;
  }
}

std::string double_quoted(const std::string& text) {
  std::string out = "\"";
  for (const char c : text) {
    const auto byte = static_cast<unsigned char>(c);
    if (c == '"' || c == '\\') {
      out += '\\';
      out += c;
    } else if (c == '\n') {
      out += "\\n";
    } else if (c == '\t') {
      out += "\\t";
    } else if (byte < 0x20 || byte == 0x7f) {
      char escaped[8];
      std::snprintf(escaped, sizeof escaped, "\\x%02x", byte);
      out += escaped;
    } else {
      out += c;
    }
  }
  return out + '"';
}

std::string scalar_text(const YAML::Node& scalar) {
  const std::string& text = scalar.Scalar();
  // A plain scalar that is not made of safe characters is a string whatever its quoting.
  if (config_detail::is_plain(scalar) && is_safe_plain(text)) return text;
  return double_quoted(text);
}

std::string text_of(const YAML::Node& node, int depth) {
  if (depth > kMaxDepth) throw std::invalid_argument("a value nests deeper than 64 levels");
  if (node.IsScalar()) return scalar_text(node);
  if (node.IsSequence()) {
    std::string out = "[";
    for (auto it = node.begin(); it != node.end(); ++it) {
      if (out.size() > 1) out += ", ";
      out += text_of(*it, depth + 1);
    }
    return out + ']';
  }
  if (node.IsMap()) {
    std::string out = "{";
    for (auto it = node.begin(); it != node.end(); ++it) {
      if (out.size() > 1) out += ", ";
      out += text_of(it->first, depth + 1) + ": " + text_of(it->second, depth + 1);
    }
    return out + '}';
  }
  return "null";
}

}  // namespace

std::string flow_text(const YAML::Node& value) { return text_of(value, 0); }

}  // namespace b747::app::campaign_detail
