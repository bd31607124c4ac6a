// The HDF5 run log: one file per run, one extendible 1-D dataset per signal, groups with their
// own time axes, an events table, and a `status` root attribute written last. The layout is the
// project's public contract (docs/log-format.md). The logger is generic: the app declares the
// signals. Appending is buffered in memory and written one block (one chunk) at a time, so the
// per-sample path is a few stores and never allocates or calls HDF5.
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <initializer_list>
#include <limits>
#include <memory>
#include <stdexcept>
#include <string>
#include <string_view>
#include <type_traits>
#include <variant>
#include <vector>

namespace b747::app {

// Every HDF5 failure, with the object path it concerned; also misuse of the logger.
class LogError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

enum class RunStatus { completed, diverged, interrupted, failed };
std::string_view to_string(RunStatus status);

struct LogOptions {
  std::size_t block_samples = 4096;  // buffer length = HDF5 chunk length, per dataset
  int deflate_level = 1;  // 0 disables deflate+shuffle; 4 costs 30% more for <1% (docs)
};

// A root, group or dataset attribute: a UTF-8 string, an integer, a double or a string array.
struct AttributeValue {
  using Strings = std::vector<std::string>;
  std::variant<std::string, std::int64_t, std::uint64_t, double, Strings> value;

  AttributeValue(std::string_view s) : value(std::string(s)) {}
  AttributeValue(const char* s) : value(std::string(s)) {}
  AttributeValue(const std::string& s) : value(s) {}
  AttributeValue(double d) : value(d) {}
  AttributeValue(Strings strings) : value(std::move(strings)) {}
  AttributeValue(std::initializer_list<std::string_view> strings)
      : value(Strings(strings.begin(), strings.end())) {}
  template <class I>
    requires std::is_integral_v<I> && (!std::is_same_v<I, bool>)
  AttributeValue(I i) {
    if constexpr (std::is_unsigned_v<I> && sizeof(I) == sizeof(std::uint64_t)) {
      value = static_cast<std::uint64_t>(i);
    } else {
      value = static_cast<std::int64_t>(i);
    }
  }
};

// Cheap handles returned by LogGroup::add / add_int, valid only with the group that made them.
struct Channel {
  std::uint32_t group = 0;
  std::uint32_t index = 0;
};
struct IntChannel {
  std::uint32_t group = 0;
  std::uint32_t index = 0;
};

namespace detail {
struct LogFile;
struct GroupDatasets;
}  // namespace detail

// A group sampled at one rate, with its own `time_s`. Channels are declared before the first
// sample; a name may contain '/' ("surfaces/stabilizer"): the dataset then lives in a subgroup
// and still uses this group's time axis. Values not set in a sample read as NaN (float64) or
// INT32_MIN (int32).
class LogGroup {
 public:
  ~LogGroup();
  LogGroup(const LogGroup&) = delete;
  LogGroup& operator=(const LogGroup&) = delete;

  Channel add(std::string_view name, std::string_view units, std::string_view description = {});
  IntChannel add_int(std::string_view name, std::string_view units,
                     std::string_view description = {});

  // Starts the next sample row; writes the previous block to the file if it is full.
  void begin_sample(double time_s) {
    if (!(time_s > last_time_s_ && time_s < kNoEnd)) [[unlikely]] reject_time(time_s);
    if (rows_ == block_) [[unlikely]] flush_block();
    if (values_.empty()) [[unlikely]] allocate_block();
    last_time_s_ = time_s;
    row_ = rows_++;
    values_[row_] = time_s;  // channel 0 is time_s
  }
  void set(Channel c, double value) {
    if (c.group != id_ || rows_ == 0) [[unlikely]] reject_channel(c.group);
    values_[c.index * stride_ + row_] = value;
  }
  void set(IntChannel c, std::int32_t value) {
    if (c.group != id_ || rows_ == 0) [[unlikely]] reject_channel(c.group);
    int_values_[c.index * stride_ + row_] = value;
  }

  void set_attribute(std::string_view key, const AttributeValue& value);
  void set_attribute(Channel c, std::string_view key, const AttributeValue& value);
  void set_attribute(IntChannel c, std::string_view key, const AttributeValue& value);

  const std::string& path() const { return path_; }
  double rate_hz() const { return rate_hz_; }
  std::size_t samples() const { return flushed_ + rows_; }

 private:
  friend class RunLog;
  LogGroup(detail::LogFile& file, std::string path, double rate_hz, std::uint32_t id);
  void allocate_block();
  void flush_block();
  void release();  // closes the datasets (before the file); the group is unusable afterwards
  void require_declaring(std::string_view name) const;
  [[noreturn]] void reject_time(double time_s) const;
  [[noreturn]] void reject_channel(std::uint32_t group) const;

  detail::LogFile& file_;
  std::unique_ptr<detail::GroupDatasets> datasets_;
  std::string path_;
  double rate_hz_;
  std::uint32_t id_;
  std::size_t block_;
  std::size_t stride_;       // per-channel buffer stride: block_ padded off a power of two
  std::size_t rows_ = 0;     // rows buffered in the current block
  std::size_t row_ = 0;      // the row that set() writes
  std::size_t flushed_ = 0;  // rows already in the file
  static constexpr double kNoEnd = std::numeric_limits<double>::infinity();
  double last_time_s_ = -kNoEnd;
  std::vector<double> values_;            // channel-major: values_[index * stride_ + row]
  std::vector<std::int32_t> int_values_;  // same layout for int32 channels
};

class RunLog {
 public:
  // Creates (truncates) the file and writes the build identity (version, git_commit,
  // log_format_version) as root attributes.
  explicit RunLog(const std::filesystem::path& path, LogOptions options = {});
  // A log still open here (an exception unwound past it) is closed as `failed`.
  ~RunLog();
  RunLog(const RunLog&) = delete;
  RunLog& operator=(const RunLog&) = delete;

  // The group at an absolute path ("/plant"), created on first use; the same path again
  // returns the same group (its rate must match).
  LogGroup& group(std::string_view path, double rate_hz);

  // Root attributes; `status` and `message` are reserved for close().
  void set_attribute(std::string_view key, const AttributeValue& value);

  // Appends a row to /events/{time_s, kind, text}. Events are rare; this copies the strings.
  void event(double time_s, std::string_view kind, std::string_view text);

  // Flushes every buffered sample and event, writes `message`, then `status` last, and closes
  // the file. Safe to call from an error path; calling it twice is a LogError.
  void close(RunStatus status, std::string_view message);
  bool is_open() const;

 private:
  void flush_events();

  std::unique_ptr<detail::LogFile> file_;
  std::vector<std::unique_ptr<LogGroup>> groups_;
  struct Event {
    double time_s;
    std::string kind;
    std::string text;
  };
  std::vector<Event> events_;
};

}  // namespace b747::app
