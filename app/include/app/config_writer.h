// Writes a parameter struct as YAML through the same visit() the reader uses: every field,
// defaults filled in, includes expanded, in declaration order. load(to_yaml(x)) == x.
#pragma once

#include <stdexcept>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>

#include <yaml-cpp/yaml.h>

#include "app/config_decode.h"

namespace b747::app {
namespace config_detail {

void write_leaf(YAML::Emitter& out, double value);
void write_leaf(YAML::Emitter& out, int value);
void write_leaf(YAML::Emitter& out, bool value);
void write_leaf(YAML::Emitter& out, const std::string& value);

class Writer;
template <class T>
concept WriterVisitable = requires(T& t, Writer& writer) { t.visit(writer); };

template <class T> void write_value(YAML::Emitter& out, const T& value);

/// The visitor handed to `visit()` while writing.
class Writer {
 public:
  explicit Writer(YAML::Emitter& out) : out_(out) {}

  template <class T> void field(std::string_view key, const T& value) { write(key, value); }
  template <class T, class Lo, class Hi>
  void field(std::string_view key, const T& value, const Lo&, const Hi&) {
    write(key, value);
  }
  template <class T> void optional(std::string_view key, const T& value) { write(key, value); }
  template <class T, class Lo, class Hi>
  void optional(std::string_view key, const T& value, const Lo&, const Hi&) {
    write(key, value);
  }
  template <class E>
  void choice(std::string_view key, const E& value,
              std::initializer_list<std::pair<std::string_view, std::type_identity_t<E>>> names) {
    write_choice(key, value, names);
  }
  template <class E>
  void optional_choice(
      std::string_view key, const E& value,
      std::initializer_list<std::pair<std::string_view, std::type_identity_t<E>>> names) {
    write_choice(key, value, names);
  }

 private:
  template <class T> void write(std::string_view key, const T& value) {
    if constexpr (is_std_optional<T>::value) {
      if (value) write(key, *value);  // an empty optional is an absent key
    } else {
      out_ << YAML::Key << std::string(key) << YAML::Value;
      write_value(out_, value);
    }
  }
  template <class E>
  void write_choice(std::string_view key, const E& value,
                    std::initializer_list<std::pair<std::string_view, E>> names) {
    for (const auto& [name, option] : names) {
      if (option == value) {
        write(key, std::string(name));
        return;
      }
    }
    throw std::logic_error("to_yaml: '" + std::string(key) + "' holds a value with no name");
  }

  YAML::Emitter& out_;
};

template <class T> constexpr bool is_leaf_v =
    std::is_same_v<T, double> || std::is_same_v<T, int> || std::is_same_v<T, bool> ||
    std::is_same_v<T, std::string>;

template <class T> void write_value(YAML::Emitter& out, const T& value) {
  if constexpr (is_vector<T>::value || is_array<T>::value) {
    // Numbers on one line (`[0, 0.5, 1]`), structs one per block entry.
    if constexpr (is_leaf_v<typename T::value_type>) out << YAML::Flow;
    out << YAML::BeginSeq;
    for (const auto& element : value) write_value<typename T::value_type>(out, element);
    out << YAML::EndSeq;
  } else if constexpr (is_included<T>::value) {
    out << YAML::BeginMap;
    if (!value.path.empty()) out << YAML::Key << "from" << YAML::Value << value.path;
    out << YAML::Key << "value" << YAML::Value;
    write_value(out, value.value);
    out << YAML::EndMap;
  } else if constexpr (WriterVisitable<T>) {
    Writer writer(out);
    out << YAML::BeginMap;
    // visit() is non-const because the reader fills fields through it; the writer only reads.
    const_cast<T&>(value).visit(writer);
    out << YAML::EndMap;
  } else {
    static_assert(is_leaf_v<T>, "no YAML form for this field type");
    write_leaf(out, value);
  }
}

}  // namespace config_detail

/// The YAML text of `config` (a struct with visit()), ending in a newline.
template <class T> std::string to_yaml(const T& config) {
  YAML::Emitter out;
  config_detail::write_value(out, config);
  if (!out.good()) throw std::logic_error("to_yaml: " + out.GetLastError());
  return std::string(out.c_str()) + '\n';
}

}  // namespace b747::app
