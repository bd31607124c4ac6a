#include "app/campaign_manifest.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>

#include "app/config_error.h"
#include "app/config_override.h"

namespace b747::app {
namespace {

constexpr std::string_view kMagic = "# b747sim campaign manifest, format 1";
constexpr std::string_view kFields =
    "# fields: run_id, scenario, then one key.path=value override per field, tab-separated";

void require_one_line(const std::string& text, std::string_view what) {
  if (text.find_first_of("\t\n\r") != std::string::npos) {
    throw std::logic_error("manifest " + std::string(what) + " holds a tab or line break: " + text);
  }
}

bool valid_run_id(std::string_view id) {
  if (id.empty() || id == "." || id == "..") return false;
  for (const char c : id) {
    const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                    c == '_' || c == '.' || c == '-';
    if (!ok) return false;
  }
  return true;
}

// `# key: value` header lines; false for any other line.
bool header_value(std::string_view line, std::string_view key, std::string& out) {
  const std::string prefix = "# " + std::string(key) + ": ";
  if (line.substr(0, prefix.size()) != prefix) return false;
  out = std::string(line.substr(prefix.size()));
  return true;
}

class ManifestParser {
 public:
  explicit ManifestParser(std::string file) : file_(std::move(file)) {}

  Manifest parse(const std::string& text) {
    std::size_t start = 0;
    int line_number = 0;
    while (start < text.size()) {
      std::size_t end = text.find('\n', start);
      if (end == std::string::npos) end = text.size();
      line(std::string_view(text).substr(start, end - start), ++line_number);
      start = end + 1;
    }
    if (line_number == 0) report(1, 1, "empty file: not a b747sim campaign manifest");
    if (runs_line_ == 0 && line_number > 0) {
      report(1, 1, "missing header line '# runs: N'");
    } else if (declared_runs_ >= 0 && declared_runs_ != static_cast<long long>(manifest_.runs.size())) {
      report(runs_line_, 1, "the header says " + std::to_string(declared_runs_) + " runs, found " +
                                std::to_string(manifest_.runs.size()));
    }
    if (!errors_.empty()) throw ConfigError(std::move(errors_));
    return std::move(manifest_);
  }

 private:
  void report(int line, std::size_t column, const std::string& what) {
    errors_.push_back(file_ + ':' + std::to_string(line) + ':' + std::to_string(column) + ": " + what);
  }

  void line(std::string_view text, int number) {
    if (!text.empty() && text.back() == '\r') {
      report(number, text.size(), "carriage return: lines must end with \\n alone");
      text.remove_suffix(1);
    }
    if (number == 1) {
      if (text != kMagic) report(1, 1, "not a b747sim campaign manifest (the first line must be '" + std::string(kMagic) + "')");
      return;
    }
    if (text.empty()) return;
    if (text.front() == '#') {
      header(text, number);
      return;
    }
    run(text, number);
  }

  void header(std::string_view text, int number) {
    std::string value;
    if (header_value(text, "campaign", value)) {
      manifest_.campaign = value;
    } else if (header_value(text, "source", value)) {
      manifest_.source = value;
    } else if (header_value(text, "runs", value)) {
      std::size_t used = 0;
      try {
        declared_runs_ = std::stoll(value, &used);
      } catch (const std::exception&) {
        used = 0;
      }
      if (used != value.size() || value.empty() || declared_runs_ < 0) {
        report(number, 9, "expected a run count, got '" + value + "'");
        declared_runs_ = -1;
      }
      runs_line_ = number;
    }
  }

  void run(std::string_view text, int number) {
    std::vector<std::pair<std::string_view, std::size_t>> fields;  // text, 1-based column
    std::size_t start = 0;
    while (true) {
      const std::size_t tab = text.find('\t', start);
      const std::size_t end = tab == std::string_view::npos ? text.size() : tab;
      fields.emplace_back(text.substr(start, end - start), start + 1);
      if (tab == std::string_view::npos) break;
      start = tab + 1;
    }
    const std::size_t errors_before = errors_.size();
    RunSpec spec;
    const auto [id, id_column] = fields[0];
    if (!valid_run_id(id)) {
      report(number, id_column, "run id '" + std::string(id) + "' is not made of [A-Za-z0-9_.-]");
    } else if (const auto seen = first_line_.find(std::string(id)); seen != first_line_.end()) {
      report(number, id_column, "duplicate run id '" + std::string(id) + "' (first at line " + std::to_string(seen->second) + ")");
    }
    spec.id = std::string(id);
    if (fields.size() < 2 || fields[1].first.empty()) {
      report(number, fields.size() < 2 ? text.size() + 1 : fields[1].second, "expected a scenario path after the run id and a tab");
    } else {
      namespace fs = std::filesystem;
      const fs::path written(fields[1].first);
      spec.scenario_path = written.is_absolute()
                               ? written.lexically_normal().string()
                               : fs::absolute(fs::path(file_).parent_path() / written).lexically_normal().string();
    }
    for (std::size_t i = 2; i < fields.size(); ++i) {
      const auto [field, column] = fields[i];
      const std::size_t equals = field.find('=');
      if (field.empty()) {
        report(number, column, "empty field (two tabs in a row, or a trailing tab)");
        continue;
      }
      if (equals == std::string_view::npos) {
        report(number, column, "expected key.path=value, got '" + std::string(field) + "'");
        continue;
      }
      std::vector<config_detail::PathSegment> segments;
      if (const auto problem = config_detail::parse_key_path(field.substr(0, equals), segments)) {
        report(number, column, *problem);
        continue;
      }
      spec.overrides.push_back(Override{std::string(field),
                                        file_ + ':' + std::to_string(number) + ':' + std::to_string(column)});
    }
    if (errors_.size() != errors_before) return;
    first_line_.emplace(spec.id, number);
    manifest_.runs.push_back(std::move(spec));
  }

  std::string file_;
  Manifest manifest_;
  std::vector<std::string> errors_;
  std::map<std::string, int> first_line_;
  long long declared_runs_ = -1;
  int runs_line_ = 0;
};

}  // namespace

std::string manifest_text(const Manifest& manifest) {
  require_one_line(manifest.campaign, "campaign name");
  require_one_line(manifest.source, "source");
  std::ostringstream out;
  out << kMagic << '\n'
      << "# campaign: " << manifest.campaign << '\n'
      << "# source: " << manifest.source << '\n'
      << "# runs: " << manifest.runs.size() << '\n'
      << kFields << '\n';
  for (const RunSpec& run : manifest.runs) {
    if (!valid_run_id(run.id)) throw std::logic_error("invalid run id: " + run.id);
    require_one_line(run.scenario_path, "scenario path");
    out << run.id << '\t' << run.scenario_path;
    for (const Override& o : run.overrides) {
      require_one_line(o.assignment, "override");
      out << '\t' << o.assignment;
    }
    out << '\n';
  }
  return out.str();
}

void write_manifest(const std::string& path, const Manifest& manifest) {
  const std::string text = manifest_text(manifest);
  const std::string temporary = path + ".partial";
  {
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    out << text;
    out.flush();
    if (!out) throw std::runtime_error("cannot write '" + temporary + "': " + std::strerror(errno));
  }
  std::error_code ec;
  std::filesystem::rename(temporary, path, ec);
  if (ec) throw std::runtime_error("cannot rename '" + temporary + "' to '" + path + "': " + ec.message());
}

Manifest parse_manifest(const std::string& text, const std::string& file_label) {
  return ManifestParser(file_label).parse(text);
}

Manifest read_manifest(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) throw ConfigError({path + ": cannot open: no such file"});
  if (std::filesystem::is_directory(path, ec)) throw ConfigError({path + ": cannot open: is a directory"});
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ConfigError({path + ": cannot read the file"});
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw ConfigError({path + ": cannot read the file"});
  return parse_manifest(text.str(), path);
}

}  // namespace b747::app
