// The parameter structs declare the keys, ranges and cross-field checks of the configuration
// protocol (helper guide): recorded here with a minimal visitor.
#include <gtest/gtest.h>

#include <initializer_list>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "aircraft/dryden.h"
#include "aircraft/sensors.h"
#include "aircraft/wind.h"

namespace b747::aircraft {
namespace {

struct KeyRecorder {
  std::vector<std::string> required, optionals, choices;
  template <class T>
  void field(const char* key, T&) { required.emplace_back(key); }
  template <class T>
  void field(const char* key, T&, double, double) { required.emplace_back(key); }
  template <class T>
  void optional(const char* key, T&) { optionals.emplace_back(key); }
  template <class T>
  void optional(const char* key, T&, double, double) { optionals.emplace_back(key); }
  template <class E>
  void choice(const char* key, E& value, std::initializer_list<std::pair<std::string_view, E>> names) {
    choices.emplace_back(key);
    for (const auto& [name, e] : names) {
      if (name == "severe" || name == "logarithmic") value = e;  // the mapping is usable
    }
  }
};

struct FailRecorder {
  std::vector<std::string> keys;
  void fail(const char* key, const char*) { keys.emplace_back(key); }
};

using Keys = std::vector<std::string>;

TEST(Params, TurbulenceDeclaresItsIntensityChoice) {
  TurbulenceParams p;
  KeyRecorder r;
  p.visit(r);
  EXPECT_EQ(r.choices, Keys{"intensity"});
  EXPECT_EQ(p.intensity, TurbulenceIntensity::severe);
}

TEST(Params, WindKeysAndCheck) {
  WindParams p;
  KeyRecorder r;
  p.visit(r);
  EXPECT_EQ(r.required, (Keys{"speed_mps", "from_deg"}));
  EXPECT_EQ(r.choices, Keys{"profile"});
  EXPECT_EQ(r.optionals, (Keys{"reference_altitude_m", "roughness_length_m"}));
  EXPECT_EQ(p.profile, WindProfile::logarithmic);
  FailRecorder ok;
  p.check(ok);
  EXPECT_TRUE(ok.keys.empty());
  p.reference_altitude_m = 0.01;
  FailRecorder bad;
  p.check(bad);
  EXPECT_EQ(bad.keys, Keys{"reference_altitude_m"});
}

TEST(Params, SensorKeys) {
  SensorParams p;
  KeyRecorder r;
  p.visit(r);
  EXPECT_EQ(r.required, Keys{"noise_enabled"});
  EXPECT_EQ(r.optionals, Keys{"noise_scale"});
  EXPECT_EQ(p.noise_scale, 1.0);
}

}  // namespace
}  // namespace b747::aircraft
