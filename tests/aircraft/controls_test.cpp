#include "aircraft/controls.h"

#include <gtest/gtest.h>

namespace b747::aircraft {
namespace {

TEST(Controls, TableA1NumbersAndNamesRoundTrip) {
  EXPECT_EQ(table_a1_number(Control::right_inner_aileron), 1u);
  EXPECT_EQ(table_a1_number(Control::spoiler_01), 5u);
  EXPECT_EQ(table_a1_number(Control::spoiler_12), 16u);
  EXPECT_EQ(table_a1_number(Control::stabilizer), 21u);
  EXPECT_EQ(table_a1_number(Control::engine_1), 26u);
  EXPECT_EQ(table_a1_number(Control::landing_gear), 30u);
  for (Control c : all_controls()) EXPECT_EQ(control_from_name(name(c)), c);
  EXPECT_FALSE(control_from_name("rudder").has_value());
}

TEST(Controls, Kinds) {
  EXPECT_TRUE(is_engine(Control::engine_3));
  EXPECT_FALSE(is_surface(Control::engine_3));
  EXPECT_TRUE(is_surface(Control::upper_rudder));
  EXPECT_FALSE(is_surface(Control::landing_gear));
}

}  // namespace
}  // namespace b747::aircraft
