// Identification data sets (identification.h) kept on disk between runs, keyed by the full text
// of everything that determines them: the aircraft, the initial condition, the turbulence,
// wind, sensors and integrator, the mode's input set and excitation, the sample count, the
// seed and the build. A hit returns the very doubles the flight would produce, so a run with
// the cache and one without write identical logs; a campaign flies each set once.
//
// Files are `<dir>/id-<16 hex of a hash of the key>.bin` holding the key itself (a hash
// collision is a miss, not a wrong data set); they are written to a temporary name and renamed,
// so parallel runs never read a half-written file. A missing, unreadable or foreign file is a
// miss; a failed write is ignored (the run does not depend on the cache).
#pragma once

#include <filesystem>
#include <optional>
#include <string>

#include "app/identification.h"

namespace b747::app {

class IdentificationCache {
 public:
  // An empty directory disables the cache.
  explicit IdentificationCache(std::filesystem::path directory);
  // B747SIM_CACHE_DIR if set (empty or "off": disabled), else $XDG_CACHE_HOME/b747sim, else
  // $HOME/.cache/b747sim, else disabled.
  static IdentificationCache from_environment();

  bool enabled() const { return !directory_.empty(); }
  std::optional<IdentificationData> load(const std::string& key) const;
  // True when the set was written.
  bool store(const std::string& key, const IdentificationData& data) const;

 private:
  std::filesystem::path file_for(const std::string& key) const;
  std::filesystem::path directory_;
};

}  // namespace b747::app
