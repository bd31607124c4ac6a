#include "app/references.h"

#include <gtest/gtest.h>

#include <numbers>

namespace b747::app {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

TEST(ReferenceSchedule, PaperTrajectory) {
  const Setpoints start{980.0, 180.0 * kDeg, 92.6};
  ReferenceSchedule refs(start, {{.t_s = 200.0, .h_m = 100.0}, {.t_s = 100.0, .psi_deg = 300.0}});
  EXPECT_DOUBLE_EQ(refs.at(0.0).h_m, 980.0);
  EXPECT_DOUBLE_EQ(refs.at(99.99).psi_rad, 180.0 * kDeg);
  EXPECT_DOUBLE_EQ(refs.at(100.0).psi_rad, 300.0 * kDeg);  // in force at its own time
  EXPECT_DOUBLE_EQ(refs.at(150.0).h_m, 980.0);
  EXPECT_DOUBLE_EQ(refs.at(250.0).h_m, 100.0);
  EXPECT_DOUBLE_EQ(refs.at(250.0).psi_rad, 300.0 * kDeg);
  EXPECT_DOUBLE_EQ(refs.at(250.0).V_tas_mps, 92.6);
}

TEST(ReferenceSchedule, HeadingTakesTheShortWayRound) {
  ReferenceSchedule refs({0.0, 350.0 * kDeg, 90.0},
                         {{.t_s = 1.0, .psi_deg = 10.0}, {.t_s = 2.0, .psi_deg = -160.0},
                          {.t_s = 3.0, .psi_deg = 170.0}});
  EXPECT_NEAR(refs.at(1.0).psi_rad, 370.0 * kDeg, 1e-12);   // 20 deg right, not 340 left
  EXPECT_NEAR(refs.at(2.0).psi_rad, 200.0 * kDeg, 1e-12);   // -160 nearest to 370 is 200
  EXPECT_NEAR(refs.at(3.0).psi_rad, 170.0 * kDeg, 1e-12);
}

TEST(ReferenceSchedule, EqualTimesApplyInFileOrder) {
  ReferenceSchedule refs({0.0, 0.0, 90.0}, {{.t_s = 5.0, .V_tas_mps = 100.0}, {.t_s = 5.0, .V_tas_mps = 110.0}});
  EXPECT_DOUBLE_EQ(refs.at(5.0).V_tas_mps, 110.0);
  EXPECT_DOUBLE_EQ(refs.at(4.999).V_tas_mps, 90.0);
}

}  // namespace
}  // namespace b747::app
