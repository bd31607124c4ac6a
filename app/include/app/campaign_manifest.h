// A campaign's run manifest: one line per run, `run_id TAB scenario TAB key.path=value ...`,
// the `--set` overrides b747sim is called with. Written by `b747sim campaign`, read by the
// campaign tools (docs/campaigns.md, "Manifest").
#pragma once

#include <string>
#include <vector>

namespace b747::app {

/// One `--set` assignment of a run and where it was written (`file:line:column`), so that a
/// bad value is reported there. The origin is not stored in the manifest file, so equality
/// compares the assignment only (a manifest read back equals the one written).
struct Override {
  std::string assignment;  // key.path=value
  std::string origin;
  bool operator==(const Override& other) const { return assignment == other.assignment; }
};

struct RunSpec {
  std::string id;             // [A-Za-z0-9_.-]+, also the log's file name
  std::string scenario_path;  // absolute in what `b747sim campaign` writes
  std::vector<Override> overrides;
  bool operator==(const RunSpec&) const = default;
};

struct Manifest {
  std::string campaign;  // the campaign's name
  std::string source;    // the campaign file it was expanded from (informational)
  std::vector<RunSpec> runs;
  bool operator==(const Manifest&) const = default;
};

/// The manifest's text: a header of `#` lines, then one tab-separated line per run.
/// Throws std::logic_error for a field that cannot be written on one line (a tab or newline).
std::string manifest_text(const Manifest& manifest);
/// Writes manifest_text to `path` (through a temporary file renamed into place); throws
/// std::runtime_error when it cannot.
void write_manifest(const std::string& path, const Manifest& manifest);

/// Parses and validates a manifest; `file_label` names it in messages. Throws ConfigError
/// listing every bad line as `file:line:column: what is wrong` (a missing or wrong header,
/// an empty or duplicate run id, a field that is not key.path=value, a run count that
/// disagrees with the header). A relative scenario path is resolved from the directory of
/// `file_label`. Each override's origin is its position in the manifest.
Manifest parse_manifest(const std::string& text, const std::string& file_label);
/// Reads and parses `path` (ConfigError when it cannot be read).
Manifest read_manifest(const std::string& path);

/// Decodes every run's scenario with its overrides, exactly as b747sim will, before anything
/// runs. Throws ConfigError with every problem; a message shared by several runs is given
/// once, followed by the runs it concerns.
void validate_runs(const Manifest& manifest);

}  // namespace b747::app
