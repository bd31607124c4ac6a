#include "app/run_log.h"

#include <exception>

#include "app/version.h"
#include "h5_attributes.h"
#include "h5_file.h"
#include "log_file.h"

namespace b747::app {
namespace {

constexpr std::int64_t kLogFormatVersion = 1;
constexpr std::size_t kEventBlock = 256;

detail::EventDatasets create_events(hid_t file, int deflate_level) {
  const std::string path = "/events";
  h5::PropertyList create(H5Pcreate(H5P_GROUP_CREATE), "group property list", path);
  h5::check(H5Pset_obj_track_times(create.get(), 0), "disable time tracking", path);
  h5::Group group(H5Gcreate2(file, path.c_str(), H5P_DEFAULT, create.get(), H5P_DEFAULT),
                  "group create", path);
  const double no_time = 0.0;
  h5::Series time(group.get(), path + "/time_s", "time_s", h5::Element::float64, &no_time,
                  kEventBlock, deflate_level);
  h5::Series kind(group.get(), path + "/kind", "kind", h5::Element::utf8_string, nullptr,
                  kEventBlock, deflate_level);
  h5::Series text(group.get(), path + "/text", "text", h5::Element::utf8_string, nullptr,
                  kEventBlock, deflate_level);
  h5::write_attribute(time.id(), time.path(), "units", "s");
  h5::write_attribute(kind.id(), kind.path(), "units", "1");
  h5::write_attribute(text.id(), text.path(), "units", "1");
  return detail::EventDatasets{std::move(group), std::move(time), std::move(kind),
                               std::move(text)};
}

}  // namespace

std::string_view to_string(RunStatus status) {
  switch (status) {
    case RunStatus::completed: return "completed";
    case RunStatus::diverged: return "diverged";
    case RunStatus::interrupted: return "interrupted";
    case RunStatus::failed: return "failed";
  }
  return "failed";
}

RunLog::RunLog(const std::filesystem::path& path, LogOptions options)
    : file_(std::make_unique<detail::LogFile>()) {
  file_->file_path = path.string();
  file_->options = options;
  if (options.block_samples == 0) throw LogError("log block_samples must be positive");
  if (options.deflate_level < 0 || options.deflate_level > 9) {
    throw LogError("log deflate_level must be 0..9");
  }
  if (options.deflate_level > 0 && !h5::deflate_available()) {
    throw LogError("this HDF5 library cannot write deflate+shuffle; use deflate_level 0");
  }
  if (options.deflate_level > 0) {
    file_->codec = std::make_unique<h5::ChunkCodec>(options.block_samples * sizeof(double),
                                                    options.deflate_level);
  }
  file_->file = h5::create_reproducible_file(file_->file_path);
  const hid_t root = file_->file.get();
  h5::write_attribute(root, "/", "version", version());
  h5::write_attribute(root, "/", "git_commit", git_commit());
  h5::write_attribute(root, "/", "log_format_version", kLogFormatVersion);
  file_->events.emplace(create_events(root, options.deflate_level));
  events_.reserve(kEventBlock);
}

RunLog::~RunLog() {
  if (!is_open()) return;
  try {
    close(RunStatus::failed, "log closed without a status");
  } catch (const std::exception&) {
    // Nothing more can be saved; the handles below still close the file.
  }
}

bool RunLog::is_open() const { return file_->file.valid(); }

LogGroup& RunLog::group(std::string_view path, double rate_hz) {
  if (!is_open()) throw LogError("log is closed: cannot create group " + std::string(path));
  for (auto& g : groups_) {
    if (g->path() != path) continue;
    if (g->rate_hz() != rate_hz) {
      throw LogError("group " + std::string(path) + " already exists at " +
                     std::to_string(g->rate_hz()) + " Hz");
    }
    return *g;
  }
  if (path.size() < 2 || path.front() != '/' || path.back() == '/') {
    throw LogError("invalid group path " + std::string(path) + " (absolute, not the root)");
  }
  if (!(rate_hz > 0)) throw LogError("group " + std::string(path) + " needs a positive rate");
  const auto id = static_cast<std::uint32_t>(groups_.size() + 1);  // 0 marks "no group"
  groups_.push_back(std::unique_ptr<LogGroup>(new LogGroup(*file_, std::string(path), rate_hz, id)));
  return *groups_.back();
}

void RunLog::set_attribute(std::string_view key, const AttributeValue& value) {
  if (key == "status" || key == "message") {
    throw LogError("root attribute " + std::string(key) + " is written by close()");
  }
  if (!is_open()) throw LogError("log is closed: cannot set attribute " + std::string(key));
  h5::write_attribute(file_->file.get(), "/", key, value);
}

void RunLog::event(double time_s, std::string_view kind, std::string_view text) {
  if (!is_open()) throw LogError("log is closed: cannot record event " + std::string(kind));
  if (events_.size() == kEventBlock) flush_events();
  events_.push_back(Event{time_s, std::string(kind), std::string(text)});
}

void RunLog::flush_events() {
  if (events_.empty()) return;
  std::vector<double> times;
  std::vector<const char*> kinds;
  std::vector<const char*> texts;
  for (const Event& e : events_) {
    times.push_back(e.time_s);
    kinds.push_back(e.kind.c_str());
    texts.push_back(e.text.c_str());
  }
  detail::EventDatasets& datasets = *file_->events;
  datasets.time.append(times.data(), times.size());
  datasets.kind.append(kinds.data(), kinds.size());
  datasets.text.append(texts.data(), texts.size());
  events_.clear();
}

void RunLog::close(RunStatus status, std::string_view message) {
  if (!is_open()) throw LogError("log " + file_->file_path + " is already closed");
  const hid_t root = file_->file.get();
  try {
    for (auto& g : groups_) g->flush_block();
    flush_events();
    h5::write_attribute(root, "/", "message", message);
    h5::write_attribute(root, "/", "status", to_string(status));
  } catch (const LogError& e) {
    // The data could not all be written: say so if the file still takes an attribute.
    try {
      h5::write_attribute(root, "/", "message", std::string("log write failed: ") + e.what());
      h5::write_attribute(root, "/", "status", to_string(RunStatus::failed));
    } catch (const LogError&) {
    }
    for (auto& g : groups_) g->release();
    file_->events.reset();
    file_->file.reset();
    throw;
  }
  for (auto& g : groups_) g->release();
  file_->events.reset();
  file_->file.close(file_->file_path);
}

}  // namespace b747::app
