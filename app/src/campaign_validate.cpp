// validate_runs: each run's scenario decoded with its overrides, as b747sim will decode it.
#include <map>
#include <string>
#include <vector>

#include "app/campaign_manifest.h"
#include "app/config_reader.h"
#include "app/scenario.h"

namespace b747::app {
namespace {

constexpr std::size_t kRunsNamed = 3;

// Every problem of one run, in the reader's format; an override's problems are reported at
// the override's origin (`file:line:column: key.path: what`).
std::vector<std::string> problems_of(const RunSpec& run) {
  std::vector<std::string> errors;
  try {
    YAML::Node document = load_document(run.scenario_path);
    for (const Override& o : run.overrides) {
      try {
        apply_override(document, o.assignment, o.origin.empty() ? std::string("--set") : o.origin + ':');
      } catch (const ConfigError& e) {
        errors.insert(errors.end(), e.errors().begin(), e.errors().end());
      }
    }
    decode<Scenario>(document, run.scenario_path);
  } catch (const ConfigError& e) {
    errors.insert(errors.end(), e.errors().begin(), e.errors().end());
  }
  return errors;
}

std::string runs_text(const std::vector<std::string>& ids, std::size_t total) {
  if (ids.size() == total && total > 1) return " (in all " + std::to_string(total) + " runs)";
  std::string text = ids.size() == 1 ? " (in " : " (in " + std::to_string(ids.size()) + " runs: ";
  for (std::size_t i = 0; i < std::min(ids.size(), kRunsNamed); ++i) text += (i > 0 ? ", " : "") + ids[i];
  if (ids.size() > kRunsNamed) text += ", ...";
  return text + ')';
}

}  // namespace

void validate_runs(const Manifest& manifest) {
  std::vector<std::string> order;
  std::map<std::string, std::vector<std::string>> runs_of;
  for (const RunSpec& run : manifest.runs) {
    for (const std::string& problem : problems_of(run)) {
      auto& ids = runs_of[problem];
      if (ids.empty()) order.push_back(problem);
      if (ids.empty() || ids.back() != run.id) ids.push_back(run.id);
    }
  }
  if (order.empty()) return;
  std::vector<std::string> errors;
  for (const std::string& problem : order) errors.push_back(problem + runs_text(runs_of[problem], manifest.runs.size()));
  throw ConfigError(std::move(errors));
}

}  // namespace b747::app
