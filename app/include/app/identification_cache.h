// Identification data sets (identification.h), and the SPC starting factors computed from them,
// kept on disk between runs, keyed by the full text of everything that determines them: the
// aircraft, the initial condition, the turbulence, wind, sensors and integrator, the mode's
// input set and excitation, the sample count, the seed and the build (and for a factor, how the
// SPC reads the data). A hit returns the very doubles the run would compute, so a run with the
// cache and one without write identical logs; a campaign flies each set once.
//
// Files are `<dir>/id-<16 hex of a hash of the key>.bin` holding the key itself (a hash
// collision is a miss, not a wrong data set); they are written to a temporary name and renamed,
// so parallel runs never read a half-written file. A missing, unreadable or foreign file is a
// miss; a failed write is ignored (the run does not depend on the cache).
#pragma once

#include <Eigen/Core>
#include <filesystem>
#include <initializer_list>
#include <optional>
#include <string>
#include <vector>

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
  // A square matrix (an SPC predictor's starting factor) under its own key.
  std::optional<Eigen::MatrixXd> load_factor(const std::string& key) const;
  bool store_factor(const std::string& key, const Eigen::MatrixXd& factor) const;

 private:
  std::filesystem::path file_for(const std::string& key) const;
  // The `count` matrices of a file of this kind (its first 8 bytes) stored under `key`, or none.
  std::vector<Eigen::MatrixXd> read(const std::string& key, const char (&kind)[8], std::size_t count) const;
  bool write(const std::string& key, const char (&kind)[8],
             std::initializer_list<const Eigen::MatrixXd*> matrices) const;
  std::filesystem::path directory_;
};

}  // namespace b747::app
