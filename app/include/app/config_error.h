// The one exception the configuration reader throws: every problem of a document at once.
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

namespace b747::app {

/// Thrown by load_config, decode, parse_document and apply_override. what() holds one problem
/// per line, each `file:line:column: key.path: what is wrong` (1-based), or
/// `--set key.path: what is wrong` for values given on the command line.
class ConfigError : public std::runtime_error {
 public:
  explicit ConfigError(std::vector<std::string> errors);
  const std::vector<std::string>& errors() const { return errors_; }

 private:
  std::vector<std::string> errors_;
};

}  // namespace b747::app
