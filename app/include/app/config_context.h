// Internals of the configuration reader shared by its templates: where a YAML node was
// written, and the list of problems found so far. Parameter structs never include this.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include <yaml-cpp/yaml.h>

namespace b747::app::config_detail {

/// Where a node was written. `document` is the file whose untagged nodes are being read (their
/// marks refer to it); `label` is what a message names: that file, another file (a value
/// copied in by an include's `set:`), or a command-line origin such as `--set`.
struct Location {
  std::string document;
  std::string label;
  int line = 0;    // 1-based; 0 for values without a position (command line)
  int column = 0;
  bool positioned() const { return line > 0; }
};

/// The top of a document read from `file_label`.
Location document_start(std::string_view file_label);

/// The location of `node`, inheriting from `parent` what the node does not record itself.
Location locate(const YAML::Node& node, const Location& parent);

/// Nodes copied into a document from elsewhere carry their origin in their tag, because
/// yaml-cpp marks carry no file name. The original tag's only meaning we need is whether the
/// scalar was written plain (so `"12"` stays a string).
enum class OriginKind : char { own_marks = 'O', fixed = 'F', unpositioned = 'U' };
struct Origin {
  OriginKind kind = OriginKind::unpositioned;
  std::string label;
  int line = 0;
  int column = 0;
};
/// Tags `node` and everything below it that does not already carry an origin.
void tag_origin(YAML::Node node, const Origin& origin);
/// A fresh scalar (a map key) that reports at `origin`.
YAML::Node make_key(std::string_view text, const Origin& origin);
/// A fresh empty map that reports at `origin`.
YAML::Node make_map(const Origin& origin);
/// A copy of a scalar that still reports where the original was written.
YAML::Node copy_scalar(const YAML::Node& scalar);
/// The origin of a value found at `where`, for nodes copied elsewhere.
Origin origin_of(const Location& where);

/// True when a scalar was written without quotes or an explicit tag.
bool is_plain(const YAML::Node& node);
/// `"twelve"`, `a map`, `a sequence of 2`, `nothing`: what a message says it got.
std::string describe(const YAML::Node& node);
/// Shortest text that reads back to the same double (YAML `.inf` for infinities).
std::string format_number(double value);
std::string format_number(int value);
/// The candidate within edit distance 2 of `key`, closest first; empty when none.
std::string closest_name(std::string_view key, const std::vector<std::string>& candidates);
/// `'a', 'b', 'c'`.
std::string quoted_list(const std::vector<std::string>& names);

/// Collects every problem of one decode; the reader never stops at the first.
class Context {
 public:
  void report(const Location& at, std::string_view path, std::string_view what);
  std::size_t error_count() const { return errors_.size(); }
  std::vector<std::string> take_errors() { return std::move(errors_); }

  /// Include cycle guard: false (and nothing pushed) when `file` is already being read.
  bool enter_file(std::string_view file);
  void leave_file() { open_files_.pop_back(); }

 private:
  std::vector<std::string> errors_;
  std::vector<std::string> open_files_;
};

}  // namespace b747::app::config_detail
