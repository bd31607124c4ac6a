// Reading YAML files and text, and the files named by Included<T> fields.
#include <filesystem>
#include <fstream>
#include <sstream>

#include "app/config_reader.h"

namespace b747::app {
namespace {

using config_detail::Context;
using config_detail::Location;

/// Reads `file` into `text`; otherwise returns why not.
std::optional<std::string> read_file(const std::string& file, std::string& text) {
  std::error_code ec;
  if (!std::filesystem::exists(file, ec)) return "no such file";
  if (std::filesystem::is_directory(file, ec)) return "is a directory";
  std::ifstream in(file, std::ios::binary);
  std::ostringstream contents;
  contents << in.rdbuf();
  if (!in || !contents) return "cannot read the file";
  text = std::move(contents).str();
  return std::nullopt;
}

/// Parses `text`; on a syntax error reports it at its position in `label` and returns false.
bool parse(std::string_view text, const std::string& label, Context& ctx, YAML::Node& out) {
  try {
    out = YAML::Load(std::string(text));
    return true;
  } catch (const YAML::Exception& error) {
    Location at = config_detail::document_start(label);
    if (!error.mark.is_null()) {
      at.line = error.mark.line + 1;
      at.column = error.mark.column + 1;
    }
    ctx.report(at, "", "invalid YAML: " + error.msg);
    return false;
  }
}

}  // namespace

YAML::Node parse_document(std::string_view text, std::string_view file_label) {
  Context ctx;
  YAML::Node document;
  if (!parse(text, config_detail::document_start(file_label).label, ctx, document)) {
    throw ConfigError(ctx.take_errors());
  }
  return document;
}

YAML::Node load_document(const std::string& path) {
  std::string text;
  if (const auto problem = read_file(path, text)) {
    throw ConfigError({path + ": cannot open: " + *problem});
  }
  return parse_document(text, path);
}

namespace config_detail {
namespace {

bool has_key(const YAML::Node& map, std::string_view key) {
  for (auto it = map.begin(); it != map.end(); ++it) {
    if (it->first.IsScalar() && it->first.Scalar() == key) return true;
  }
  return false;
}

/// The include map's `set:` and `value:` entries, which are not decoded as a struct.
struct RawEntry {
  YAML::Node value;
  Location at;
  bool found = false;
};
RawEntry raw_entry(const YAML::Node& map, std::string_view key, const Location& map_at) {
  for (auto it = map.begin(); it != map.end(); ++it) {
    if (it->first.IsScalar() && it->first.Scalar() == key) {
      return RawEntry{it->second, locate(it->second, locate(it->first, map_at)), true};
    }
  }
  return RawEntry{};
}

std::string parent_directory(const Location& at) {
  if (!at.positioned()) return {};  // values from the command line: the working directory
  return std::filesystem::path(at.label).parent_path().string();
}

}  // namespace

IncludeSource::IncludeSource(Context& ctx, const YAML::Node& node, const Location& at,
                             const std::string& path)
    : ctx_(ctx) {
  std::string written;
  Location written_at = at;
  RawEntry set;
  if (node.IsScalar()) {
    written = node.Scalar();
  } else if (node.IsMap() && has_key(node, "file")) {
    MapReader reader(ctx, node, at, path);
    const std::size_t errors_before = ctx.error_count();
    reader.field("file", written);
    reader.mark_raw("set");
    reader.report_unknown_keys();
    if (ctx.error_count() != errors_before) return;
    written_at = raw_entry(node, "file", at).at;
    set = raw_entry(node, "set", at);
  } else if (node.IsMap() && has_key(node, "value")) {
    MapReader reader(ctx, node, at, path);
    const std::size_t errors_before = ctx.error_count();
    reader.optional("from", file_);
    reader.mark_raw("value");
    reader.report_unknown_keys();
    if (ctx.error_count() != errors_before) return;
    const RawEntry value = raw_entry(node, "value", at);
    tree_ = value.value;
    root_ = value.at;
    ok_ = true;
    return;
  } else {
    ctx.report(at, path,
               "expected an included file: a path, {file: path, set: {key.path: value}} or "
               "{value: {...}}, got " + describe(node));
    return;
  }

  namespace fs = std::filesystem;
  const fs::path written_path(written);
  file_ = (written_path.is_absolute() ? written_path
                                      : fs::path(parent_directory(written_at)) / written_path)
              .lexically_normal()
              .string();
  std::string text;
  if (const auto problem = read_file(file_, text)) {
    std::string message = "cannot open included file '" + written + "' (" + *problem +
                          " at '" + file_ + "'";
    if (!written_path.is_absolute() && file_ != written_path.lexically_normal().string()) {
      message += "; relative paths start from the including file's directory";
    }
    ctx.report(written_at, path, message + ")");
    return;
  }
  if (!ctx.enter_file(file_)) {
    ctx.report(written_at, path, "include cycle: '" + file_ + "' is already being read");
    return;
  }
  entered_ = true;
  if (!parse(text, file_, ctx, tree_)) return;
  root_ = document_start(file_);

  if (set.found) {
    if (!set.value.IsMap()) {
      ctx.report(set.at, path + ".set", "expected a map of key.path: value, got " +
                                            describe(set.value));
      return;
    }
    const std::size_t errors_before = ctx.error_count();
    for (auto it = set.value.begin(); it != set.value.end(); ++it) {
      const Location key_at = locate(it->first, set.at);
      const std::string key_text = it->first.IsScalar() ? it->first.Scalar() : std::string();
      std::vector<PathSegment> segments;
      if (const auto problem = parse_key_path(key_text, segments)) {
        ctx.report(key_at, path + ".set", *problem);
        continue;
      }
      const Location value_at = locate(it->second, key_at);
      tag_origin(it->second, origin_of(value_at));
      const Origin key_origin = key_at.positioned()
                                    ? Origin{OriginKind::fixed, key_at.label, key_at.line,
                                             key_at.column}
                                    : Origin{OriginKind::unpositioned, key_at.label, 0, 0};
      if (const auto problem = assign_at(tree_, segments, it->second, key_origin)) {
        ctx.report(key_at, path + '.' + key_text, *problem);
      }
    }
    if (ctx.error_count() != errors_before) return;
  }
  ok_ = true;
}

IncludeSource::~IncludeSource() {
  if (entered_) ctx_.leave_file();
}

}  // namespace config_detail
}  // namespace b747::app
