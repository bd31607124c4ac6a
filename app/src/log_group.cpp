#include <algorithm>
#include <cstdint>
#include <limits>
#include <string>

#include "app/run_log.h"
#include "h5_attributes.h"
#include "log_file.h"

namespace b747::app {
namespace {

constexpr double kMissingValue = std::numeric_limits<double>::quiet_NaN();
constexpr std::int32_t kMissingInt = std::numeric_limits<std::int32_t>::min();

// Channel buffers one block apart would all map to the same L1 cache set when the block is a
// power of two; one extra cache line per channel spreads them.
std::size_t padded_stride(std::size_t block) { return block + 64 / sizeof(double); }

h5::Group create_group(hid_t file, const std::string& path) {
  h5::PropertyList link(H5Pcreate(H5P_LINK_CREATE), "link property list", path);
  h5::check(H5Pset_create_intermediate_group(link.get(), 1), "intermediate groups", path);
  h5::check(H5Pset_char_encoding(link.get(), H5T_CSET_UTF8), "link name encoding", path);
  h5::PropertyList create(H5Pcreate(H5P_GROUP_CREATE), "group property list", path);
  h5::check(H5Pset_obj_track_times(create.get(), 0), "disable time tracking", path);
  return h5::Group(H5Gcreate2(file, path.c_str(), link.get(), create.get(), H5P_DEFAULT),
                   "group create", path);
}

void write_descriptions(const h5::Series& series, std::string_view units,
                        std::string_view description, const std::string& time_axis) {
  h5::write_attribute(series.id(), series.path(), "units", units);
  if (!description.empty()) {
    h5::write_attribute(series.id(), series.path(), "description", description);
  }
  if (series.path() != time_axis) {
    h5::write_attribute(series.id(), series.path(), "time_axis", time_axis);
  }
}

}  // namespace

LogGroup::LogGroup(detail::LogFile& file, std::string path, double rate_hz, std::uint32_t id)
    : file_(file),
      datasets_(std::make_unique<detail::GroupDatasets>()),
      path_(std::move(path)),
      rate_hz_(rate_hz),
      id_(id),
      block_(file.options.block_samples),
      stride_(padded_stride(block_)) {
  datasets_->group = create_group(file.file.get(), path_);
  h5::write_attribute(datasets_->group.get(), path_, "rate_hz", rate_hz_);
  add("time_s", "s", "time since the start of the run");
}

LogGroup::~LogGroup() = default;

void LogGroup::require_declaring(std::string_view name) const {
  const std::string where = path_ + "/" + std::string(name);
  if (!datasets_) throw LogError("log is closed: cannot declare " + where);
  if (samples() > 0) throw LogError(where + " declared after the first sample of " + path_);
  if (name.empty() || name.front() == '/' || name.back() == '/') {
    throw LogError("invalid channel name " + where + " (relative, non-empty, no trailing '/')");
  }
}

Channel LogGroup::add(std::string_view name, std::string_view units,
                      std::string_view description) {
  require_declaring(name);
  auto& series = datasets_->values;
  series.emplace_back(datasets_->group.get(), path_ + "/" + std::string(name), name,
                      h5::Element::float64, &kMissingValue, block_, file_.options.deflate_level);
  write_descriptions(series.back(), units, description, series.front().path());
  return Channel{id_, static_cast<std::uint32_t>(series.size() - 1)};
}

IntChannel LogGroup::add_int(std::string_view name, std::string_view units,
                             std::string_view description) {
  require_declaring(name);
  auto& series = datasets_->int_values;
  series.emplace_back(datasets_->group.get(), path_ + "/" + std::string(name), name,
                      h5::Element::int32, &kMissingInt, block_, file_.options.deflate_level);
  write_descriptions(series.back(), units, description, datasets_->values.front().path());
  return IntChannel{id_, static_cast<std::uint32_t>(series.size() - 1)};
}

// Once, at the first sample, when every channel is declared: growing the block with each add
// copied it and touched fresh pages again for every channel.
void LogGroup::allocate_block() {
  if (!datasets_) throw LogError("log is closed: cannot write " + path_);
  values_.assign(datasets_->values.size() * stride_, kMissingValue);
  int_values_.assign(datasets_->int_values.size() * stride_, kMissingInt);
}

void LogGroup::flush_block() {
  if (rows_ == 0) return;
  if (!datasets_) throw LogError("log is closed: cannot write " + path_);
  // Each channel's buffer is one whole chunk whose unset tail already holds the fill value.
  for (std::size_t i = 0; i < datasets_->values.size(); ++i) {
    datasets_->values[i].append_chunk(&values_[i * stride_], rows_, file_.codec.get());
  }
  for (std::size_t i = 0; i < datasets_->int_values.size(); ++i) {
    datasets_->int_values[i].append_chunk(&int_values_[i * stride_], rows_, file_.codec.get());
  }
  // Unset values of the next block must read as missing, not as this block's values.
  std::fill(values_.begin(), values_.end(), kMissingValue);
  std::fill(int_values_.begin(), int_values_.end(), kMissingInt);
  flushed_ += rows_;
  rows_ = 0;
  h5::check(H5Fflush(file_.file.get(), H5F_SCOPE_GLOBAL), "flush", file_.file_path);
}

void LogGroup::release() { datasets_.reset(); }

void LogGroup::set_attribute(std::string_view key, const AttributeValue& value) {
  if (!datasets_) throw LogError("log is closed: cannot set attribute " + std::string(key));
  h5::write_attribute(datasets_->group.get(), path_, key, value);
}

void LogGroup::set_attribute(Channel c, std::string_view key, const AttributeValue& value) {
  if (c.group != id_) reject_channel(c.group);
  if (!datasets_) throw LogError("log is closed: cannot set attribute " + std::string(key));
  const h5::Series& series = datasets_->values.at(c.index);
  h5::write_attribute(series.id(), series.path(), key, value);
}

void LogGroup::set_attribute(IntChannel c, std::string_view key, const AttributeValue& value) {
  if (c.group != id_) reject_channel(c.group);
  if (!datasets_) throw LogError("log is closed: cannot set attribute " + std::string(key));
  const h5::Series& series = datasets_->int_values.at(c.index);
  h5::write_attribute(series.id(), series.path(), key, value);
}

void LogGroup::reject_time(double time_s) const {
  throw LogError("sample time " + std::to_string(time_s) + " of " + path_ +
                 " is not finite and after " + std::to_string(last_time_s_));
}

void LogGroup::reject_channel(std::uint32_t group) const {
  if (group != id_) throw LogError("channel of another group used with " + path_);
  throw LogError("set() before begin_sample() in " + path_);
}

}  // namespace b747::app
