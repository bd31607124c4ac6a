// The strict decoding visitor behind load_config: walks a parameter struct's visit() against
// a YAML tree and records every problem with its position. See docs/config-reader.md.
#pragma once

#include <array>
#include <cstddef>
#include <initializer_list>
#include <optional>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "app/config_context.h"
#include "app/config_include.h"

namespace b747::app::config_detail {

template <class T> struct is_vector : std::false_type {};
template <class U, class A> struct is_vector<std::vector<U, A>> : std::true_type {};
template <class T> struct is_array : std::false_type {};
template <class U, std::size_t N> struct is_array<std::array<U, N>> : std::true_type {};
template <class T> struct is_included : std::false_type {};
template <class U> struct is_included<Included<U>> : std::true_type {};
/// std::optional<T>: a field that may be absent (written by `v.optional`); empty when absent.
template <class T> struct is_std_optional : std::false_type {};
template <class U> struct is_std_optional<std::optional<U>> : std::true_type {};

/// The element type a `min, max` range applies to: the number itself, or each number of a
/// vector or array (an extension of the protocol).
template <class T> struct range_of { using type = T; };
template <class U, class A> struct range_of<std::vector<U, A>> : range_of<U> {};
template <class U, std::size_t N> struct range_of<std::array<U, N>> : range_of<U> {};
template <class U> struct range_of<std::optional<U>> : range_of<U> {};
template <class T> using range_t = typename range_of<T>::type;
template <class T>
concept Rangeable = std::is_arithmetic_v<range_t<T>> && !std::is_same_v<range_t<T>, bool>;

struct NoBounds {};
template <class R> struct Bounds { R min; R max; };

// Leaves: each reports its own problem and returns false when the node is not usable.
bool read_leaf(Context& ctx, const YAML::Node& node, const Location& at, const std::string& path,
               double& out);
bool read_leaf(Context& ctx, const YAML::Node& node, const Location& at, const std::string& path,
               int& out);
bool read_leaf(Context& ctx, const YAML::Node& node, const Location& at, const std::string& path,
               bool& out);
bool read_leaf(Context& ctx, const YAML::Node& node, const Location& at, const std::string& path,
               std::string& out);
void report_out_of_range(Context& ctx, const Location& at, const std::string& path,
                         const std::string& min, const std::string& max, const std::string& got);
bool expect_sequence(Context& ctx, const YAML::Node& node, const Location& at,
                     const std::string& path, std::size_t exact_size, std::string_view what);
/// Reads `names` into the enum index; reports an invalid name with the allowed ones.
bool read_choice(Context& ctx, const YAML::Node& node, const Location& at,
                 const std::string& path, const std::vector<std::string>& names,
                 std::size_t& index);
std::string element_path(const std::string& path, std::size_t index);

class MapReader;
class Checker;

template <class T>
concept Visitable = requires(T& t, MapReader& reader) { t.visit(reader); };
template <class T>
concept Checkable = requires(const T& t, Checker& checker) { t.check(checker); };

/// A file (or inline value) an Included<T> field names, ready to be decoded. Leaves the
/// include-cycle guard when destroyed.
class IncludeSource {
 public:
  IncludeSource(Context& ctx, const YAML::Node& node, const Location& at, const std::string& path);
  ~IncludeSource();
  IncludeSource(const IncludeSource&) = delete;
  IncludeSource& operator=(const IncludeSource&) = delete;

  bool ok() const { return ok_; }
  const YAML::Node& tree() const { return tree_; }
  const Location& root() const { return root_; }
  const std::string& file() const { return file_; }

 private:
  Context& ctx_;
  bool ok_ = false;
  bool entered_ = false;
  YAML::Node tree_;
  Location root_;
  std::string file_;
};

template <class T, class B>
void decode_value(Context& ctx, const YAML::Node& node, const Location& at,
                  const std::string& path, T& out, const B& bounds);

/// The visitor handed to `visit()` while decoding one YAML map into one struct.
class MapReader {
 public:
  MapReader(Context& ctx, const YAML::Node& map, const Location& at, std::string path);

  template <class T> void field(std::string_view key, T& value) {
    read(key, value, true, NoBounds{});
  }
  template <class T>
    requires Rangeable<T>
  void field(std::string_view key, T& value, std::type_identity_t<range_t<T>> min,
             std::type_identity_t<range_t<T>> max) {
    read(key, value, true, Bounds<range_t<T>>{min, max});
  }
  template <class T> void optional(std::string_view key, T& value) {
    read(key, value, false, NoBounds{});
  }
  template <class T>
    requires Rangeable<T>
  void optional(std::string_view key, T& value, std::type_identity_t<range_t<T>> min,
                std::type_identity_t<range_t<T>> max) {
    read(key, value, false, Bounds<range_t<T>>{min, max});
  }
  template <class E>
  void choice(std::string_view key, E& value,
              std::initializer_list<std::pair<std::string_view, std::type_identity_t<E>>> names) {
    read_enum(key, value, names, true);
  }
  /// Extension: a named enum that keeps its in-class default when absent.
  template <class E>
  void optional_choice(
      std::string_view key, E& value,
      std::initializer_list<std::pair<std::string_view, std::type_identity_t<E>>> names) {
    read_enum(key, value, names, false);
  }

  /// Accepts `key` without decoding it (the reader's own maps, e.g. an include's `set:`).
  void mark_raw(std::string_view key) { take(key, false); }
  /// Reports every key the struct did not ask for.
  void report_unknown_keys();
  /// A failed cross-field rule, at `key` (or at this map when the key is absent).
  void report_check(std::string_view key, std::string_view message);

 private:
  struct Entry {
    std::string key;
    YAML::Node value;
    Location key_at;
    Location value_at;
    bool used = false;
  };

  /// The entry for `key`, marked used; reports it missing when required; nullptr if absent.
  const Entry* take(std::string_view key, bool required);
  std::string child_path(std::string_view key) const;

  template <class T, class B> void read(std::string_view key, T& value, bool required,
                                        const B& bounds) {
    if (const Entry* entry = take(key, required)) {
      decode_value(ctx_, entry->value, entry->value_at, child_path(key), value, bounds);
    }
  }
  template <class E>
  void read_enum(std::string_view key, E& value,
                 std::initializer_list<std::pair<std::string_view, E>> names, bool required) {
    const Entry* entry = take(key, required);
    if (entry == nullptr) return;
    std::vector<std::string> texts;
    for (const auto& [name, unused] : names) texts.emplace_back(name);
    std::size_t index = 0;
    if (read_choice(ctx_, entry->value, entry->value_at, child_path(key), texts, index)) {
      value = (names.begin() + index)->second;
    }
  }

  Context& ctx_;
  Location at_;
  std::string path_;
  std::vector<Entry> entries_;
  std::vector<std::string> known_keys_;
};

/// The object handed to a struct's `check()`.
class Checker {
 public:
  explicit Checker(MapReader& reader) : reader_(reader) {}
  void fail(std::string_view key, std::string_view message) { reader_.report_check(key, message); }

 private:
  MapReader& reader_;
};

template <class T, class B>
void decode_value(Context& ctx, const YAML::Node& node, const Location& at,
                  const std::string& path, T& out, const B& bounds) {
  if constexpr (is_std_optional<T>::value) {
    typename T::value_type value{};
    const std::size_t errors_before = ctx.error_count();
    decode_value(ctx, node, at, path, value, bounds);
    if (ctx.error_count() == errors_before) out = std::move(value);
  } else if constexpr (is_vector<T>::value) {
    if (!expect_sequence(ctx, node, at, path, 0, "")) return;
    out.clear();
    out.reserve(node.size());
    std::size_t index = 0;
    for (const auto& element : node) {
      typename T::value_type item{};
      decode_value(ctx, element, locate(element, at), element_path(path, index), item, bounds);
      out.push_back(std::move(item));
      ++index;
    }
  } else if constexpr (is_array<T>::value) {
    using U = typename T::value_type;
    constexpr std::string_view what = std::is_same_v<U, double> ? "numbers"
                                      : std::is_same_v<U, int>  ? "integers"
                                                                : "elements";
    if (!expect_sequence(ctx, node, at, path, out.size(), what)) return;
    std::size_t index = 0;
    for (const auto& element : node) {
      decode_value(ctx, element, locate(element, at), element_path(path, index), out[index],
                   bounds);
      ++index;
    }
  } else if constexpr (is_included<T>::value) {
    const IncludeSource source(ctx, node, at, path);
    if (!source.ok()) return;
    out.path = source.file();
    decode_value(ctx, source.tree(), locate(source.tree(), source.root()), path, out.value,
                 bounds);
  } else if constexpr (Visitable<T>) {
    if (!node.IsMap()) {
      ctx.report(at, path, "expected a map, got " + describe(node));
      return;
    }
    const std::size_t errors_before = ctx.error_count();
    MapReader reader(ctx, node, at, path);
    out.visit(reader);
    reader.report_unknown_keys();
    if constexpr (Checkable<T>) {
      // Cross-field rules only make sense on fields that were all read correctly.
      if (ctx.error_count() == errors_before) {
        Checker checker(reader);
        std::as_const(out).check(checker);
      }
    }
  } else {
    static_assert(std::is_same_v<T, double> || std::is_same_v<T, int> ||
                      std::is_same_v<T, bool> || std::is_same_v<T, std::string>,
                  "config fields are double, int, bool, std::string, a struct with visit(), "
                  "std::vector, std::array or Included of these");
    T value{};
    if (!read_leaf(ctx, node, at, path, value)) return;
    if constexpr (!std::is_same_v<B, NoBounds>) {
      if (!(value >= bounds.min && value <= bounds.max)) {
        report_out_of_range(ctx, at, path, format_number(bounds.min), format_number(bounds.max),
                            format_number(value));
        return;
      }
    }
    out = std::move(value);
  }
}

}  // namespace b747::app::config_detail
