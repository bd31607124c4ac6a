#include "aircraft/atmosphere.h"

#include <gtest/gtest.h>

namespace b747::aircraft {
namespace {

// ICAO standard atmosphere table values.
TEST(Atmosphere, SeaLevel) {
  const AirState a = isa(0.0);
  EXPECT_NEAR(a.temperature_K, 288.15, 1e-12);
  EXPECT_NEAR(a.pressure_Pa, 101325.0, 1e-9);
  EXPECT_NEAR(a.density_kgpm3, 1.2250, 1e-4);
  EXPECT_NEAR(a.speed_of_sound_mps, 340.294, 1e-3);
}

TEST(Atmosphere, PaperAltitudeAndTropopause) {
  // 980 m: the paper's condition (b747-data.md §2.3: rho 1.1138, a 336.5).
  const AirState a = isa(980.0);
  EXPECT_NEAR(a.density_kgpm3, 1.1138, 5e-4);
  EXPECT_NEAR(a.speed_of_sound_mps, 336.5, 0.05);
  const AirState t = isa(11000.0);
  EXPECT_NEAR(t.temperature_K, 216.65, 1e-9);
  EXPECT_NEAR(t.pressure_Pa, 22632.0, 1.0);
  const AirState s = isa(15000.0);
  EXPECT_NEAR(s.temperature_K, 216.65, 1e-9);
  EXPECT_NEAR(s.pressure_Pa, 12044.6, 1.0);
}

}  // namespace
}  // namespace b747::aircraft
