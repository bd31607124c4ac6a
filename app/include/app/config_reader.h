// The strict YAML reader for scenarios and every config file.
//
// A parameter struct lists its fields once in `template <class V> void visit(V& v)` (the
// configuration protocol, docs/config-reader.md); this reader rejects unknown and duplicate
// keys, wrong types, missing required keys, out-of-range numbers and failed check() rules, and
// reports all of them at once as `file:line:column: key.path: what is wrong`.
//
//     auto scenario = b747::app::load_config<Scenario>("scenarios/rudder_runaway.yaml",
//                                                      {"controller.horizon=20"});
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "app/config_context.h"
#include "app/config_decode.h"
#include "app/config_error.h"
#include "app/config_include.h"
#include "app/config_override.h"

namespace b747::app {

/// Reads and parses a YAML file; throws ConfigError when it is missing, unreadable or not
/// valid YAML (positioned).
YAML::Node load_document(const std::string& path);
/// Parses YAML text; `file_label` names it in messages.
YAML::Node parse_document(std::string_view text, std::string_view file_label);

/// Decodes an in-memory document into T (relative include paths resolve from the directory of
/// `file_label`). Throws ConfigError listing every problem.
template <class T>
T decode(const YAML::Node& document, std::string_view file_label) {
  config_detail::Context ctx;
  ctx.enter_file(file_label);  // so that an include of this very file is a cycle
  const config_detail::Location start = config_detail::document_start(file_label);
  T value{};
  config_detail::decode_value(ctx, document, config_detail::locate(document, start), "", value,
                              config_detail::NoBounds{});
  if (ctx.error_count() > 0) throw ConfigError(ctx.take_errors());
  return value;
}

/// Loads `path`, applies each `key.path=value` of `overrides` (see apply_override), decodes.
/// Problems of the file, of the overrides and of the decode are reported together.
template <class T>
T load_config(const std::string& path, const std::vector<std::string>& overrides = {},
              std::string_view override_origin = "--set") {
  YAML::Node document = load_document(path);
  std::vector<std::string> errors;
  for (const std::string& assignment : overrides) {
    try {
      apply_override(document, assignment, override_origin);
    } catch (const ConfigError& error) {
      errors.insert(errors.end(), error.errors().begin(), error.errors().end());
    }
  }
  try {
    T value = decode<T>(document, path);
    if (errors.empty()) return value;
  } catch (const ConfigError& error) {
    errors.insert(errors.end(), error.errors().begin(), error.errors().end());
  }
  throw ConfigError(std::move(errors));
}

}  // namespace b747::app
