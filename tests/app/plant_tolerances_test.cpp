// The per-kind absolute tolerances land on the states of their kind, in the plant's layout.
#include "app/plant_tolerances.h"

#include <gtest/gtest.h>

#include "aircraft/state.h"

namespace b747::app {
namespace {

TEST(PlantTolerances, EachKindScalesTheAbsoluteToleranceOfItsStates) {
  using namespace aircraft;
  const PlantToleranceScales scales{.position_m = 2, .velocity_mps = 3, .attitude = 5, .rate_radps = 7,
                                    .surface_rad = 11, .engine_epr = 13, .gear = 17};
  const std::vector<double> tol = plant_absolute_tolerances(1e-8, scales);
  ASSERT_EQ(tol.size(), kNumStates);
  for (std::size_t i : {kXNorth, kYEast, kZDown}) EXPECT_DOUBLE_EQ(tol[i], 2e-8);
  for (std::size_t i : {kU, kV, kW}) EXPECT_DOUBLE_EQ(tol[i], 3e-8);
  for (std::size_t i : {kQuatW, kQuatX, kQuatY, kQuatZ}) EXPECT_DOUBLE_EQ(tol[i], 5e-8);
  for (std::size_t i : {kP, kQ, kR}) EXPECT_DOUBLE_EQ(tol[i], 7e-8);
  EXPECT_DOUBLE_EQ(tol[servo_state(Control::right_inner_aileron)], 11e-8);
  EXPECT_DOUBLE_EQ(tol[servo_state(Control::stabilizer)], 11e-8);
  EXPECT_DOUBLE_EQ(tol[servo_state(Control::inner_flaps)], 11e-8);
  for (Control e : {Control::engine_1, Control::engine_2, Control::engine_3, Control::engine_4})
    EXPECT_DOUBLE_EQ(tol[servo_state(e)], 13e-8);
  EXPECT_DOUBLE_EQ(tol[servo_state(Control::landing_gear)], 17e-8);
  int surfaces = 0;
  for (Control c : all_controls()) surfaces += is_surface(c) ? 1 : 0;
  EXPECT_EQ(surfaces, 25);
}

}  // namespace
}  // namespace b747::app
