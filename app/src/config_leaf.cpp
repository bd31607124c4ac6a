// Scalars: strict YAML 1.2 core numbers and booleans, parsed here rather than by yaml-cpp's
// as<T>(), which accepts `yes`/`on` as booleans, depends on the stream locale and loses the
// reason for a failure.
#include <charconv>
#include <climits>
#include <cmath>
#include <limits>
#include <system_error>

#include "app/config_decode.h"

namespace b747::app::config_detail {
namespace {

enum class NumberStatus { ok, not_a_number, not_a_finite_value, out_of_range };

std::string_view without_plus(std::string_view text) {
  if (!text.empty() && text[0] == '+') text.remove_prefix(1);
  return text;
}

NumberStatus parse_double(std::string_view text, double& out) {
  const std::string_view unsigned_text = text.empty() || text[0] != '-' ? without_plus(text)
                                                                        : text.substr(1);
  if (unsigned_text == ".inf" || unsigned_text == ".Inf" || unsigned_text == ".INF") {
    out = text[0] == '-' ? -std::numeric_limits<double>::infinity()
                         : std::numeric_limits<double>::infinity();
    return NumberStatus::ok;
  }
  if (unsigned_text == ".nan" || unsigned_text == ".NaN" || unsigned_text == ".NAN") {
    return NumberStatus::not_a_finite_value;
  }
  // from_chars also takes "inf", "nan" and "infinity", which YAML reads as strings.
  if (unsigned_text.empty() || !(std::isdigit(static_cast<unsigned char>(unsigned_text[0])) ||
                                 unsigned_text[0] == '.')) {
    return NumberStatus::not_a_number;
  }
  text = without_plus(text);
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), out);
  if (end != text.data() + text.size()) return NumberStatus::not_a_number;
  if (ec == std::errc::result_out_of_range) return NumberStatus::out_of_range;
  if (ec != std::errc{}) return NumberStatus::not_a_number;
  return NumberStatus::ok;
}

NumberStatus parse_int(std::string_view text, long long& out) {
  text = without_plus(text);
  if (text.empty() || text[0] == '+') return NumberStatus::not_a_number;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), out);
  if (end != text.data() + text.size()) return NumberStatus::not_a_number;
  if (ec == std::errc::result_out_of_range) return NumberStatus::out_of_range;
  if (ec != std::errc{}) return NumberStatus::not_a_number;
  return NumberStatus::ok;
}

// A quoted "12" is a string: say so, since the text alone looks like a number.
std::string got(const YAML::Node& node) {
  return (node.IsScalar() && !is_plain(node) ? "the string " : "") + describe(node);
}

}  // namespace

bool read_leaf(Context& ctx, const YAML::Node& node, const Location& at, const std::string& path,
               double& out) {
  if (!node.IsScalar() || !is_plain(node)) {
    ctx.report(at, path, "expected a number, got " + got(node));
    return false;
  }
  switch (parse_double(node.Scalar(), out)) {
    case NumberStatus::ok:
      return true;
    case NumberStatus::not_a_finite_value:
      ctx.report(at, path, "expected a number, got " + describe(node) + " (NaN is not allowed)");
      return false;
    case NumberStatus::out_of_range:
      ctx.report(at, path, "number " + describe(node) + " is not representable as a double");
      return false;
    default:
      ctx.report(at, path, "expected a number, got " + describe(node));
      return false;
  }
}

bool read_leaf(Context& ctx, const YAML::Node& node, const Location& at, const std::string& path,
               int& out) {
  if (!node.IsScalar() || !is_plain(node)) {
    ctx.report(at, path, "expected an integer, got " + got(node));
    return false;
  }
  long long wide = 0;
  const NumberStatus status = parse_int(node.Scalar(), wide);
  if (status == NumberStatus::ok && wide >= INT_MIN && wide <= INT_MAX) {
    out = static_cast<int>(wide);
    return true;
  }
  if (status == NumberStatus::out_of_range || status == NumberStatus::ok) {
    ctx.report(at, path,
               "expected an integer in [" + std::to_string(INT_MIN) + ", " +
                   std::to_string(INT_MAX) + "], got " + describe(node));
  } else {
    ctx.report(at, path, "expected an integer, got " + describe(node));
  }
  return false;
}

bool read_leaf(Context& ctx, const YAML::Node& node, const Location& at, const std::string& path,
               bool& out) {
  if (node.IsScalar() && is_plain(node) && (node.Scalar() == "true" || node.Scalar() == "false")) {
    out = node.Scalar() == "true";
    return true;
  }
  ctx.report(at, path, "expected true or false, got " + got(node));
  return false;
}

bool read_leaf(Context& ctx, const YAML::Node& node, const Location& at, const std::string& path,
               std::string& out) {
  if (!node.IsScalar()) {
    ctx.report(at, path, "expected a string, got " + describe(node));
    return false;
  }
  out = node.Scalar();
  return true;
}

void report_out_of_range(Context& ctx, const Location& at, const std::string& path,
                         const std::string& min, const std::string& max, const std::string& got) {
  ctx.report(at, path, "must be in [" + min + ", " + max + "], got " + got);
}

bool expect_sequence(Context& ctx, const YAML::Node& node, const Location& at,
                     const std::string& path, std::size_t exact_size, std::string_view what) {
  if (what.empty()) {
    if (node.IsSequence()) return true;
    ctx.report(at, path, "expected a sequence, got " + describe(node));
    return false;
  }
  if (node.IsSequence() && node.size() == exact_size) return true;
  ctx.report(at, path,
             "expected a sequence of " + std::to_string(exact_size) + ' ' + std::string(what) +
                 ", got " + describe(node));
  return false;
}

bool read_choice(Context& ctx, const YAML::Node& node, const Location& at,
                 const std::string& path, const std::vector<std::string>& names,
                 std::size_t& index) {
  if (node.IsScalar()) {
    for (index = 0; index < names.size(); ++index) {
      if (names[index] == node.Scalar()) return true;
    }
  }
  std::string message = "expected one of " + quoted_list(names) + ", got " + describe(node);
  if (node.IsScalar()) {
    const std::string suggestion = closest_name(node.Scalar(), names);
    if (!suggestion.empty()) message += "; did you mean '" + suggestion + "'?";
  }
  ctx.report(at, path, message);
  return false;
}

std::string element_path(const std::string& path, std::size_t index) {
  return path + '[' + std::to_string(index) + ']';
}

}  // namespace b747::app::config_detail
