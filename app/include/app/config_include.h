// A configuration field whose value lives in another YAML file (see docs/config-reader.md).
#pragma once

#include <string>

namespace b747::app {

/// In YAML either a path string `config/b747.yaml`, a map `{file: path, set: {key.path: value}}`
/// (the file with per-scenario overrides), or the expanded form `{from: path, value: {...}}`
/// that to_yaml writes. Relative paths are resolved from the directory of the file that
/// contains them (the working directory for --set values).
template <class T>
struct Included {
  std::string path;  // the file that was read, normalized; empty when the value was inline
  T value{};

  const T& operator*() const { return value; }
  const T* operator->() const { return &value; }
  bool operator==(const Included&) const = default;
};

}  // namespace b747::app
