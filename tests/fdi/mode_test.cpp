#include "fdi/mode.h"

#include <gtest/gtest.h>

namespace b747::fdi {
namespace {

TEST(FaultMode, DescribesEveryKind) {
  const std::vector<std::string> labels{"elevator_lock", "stabilizer_runaway"};
  EXPECT_EQ(describe(FaultMode{0}, labels), "nominal");
  EXPECT_EQ(describe(FaultMode{-1}, labels), "unanticipated");
  EXPECT_EQ(describe(FaultMode{2}, labels), "stabilizer_runaway");
  EXPECT_THROW(describe(FaultMode{3}, labels), std::out_of_range);
}

}  // namespace
}  // namespace b747::fdi
