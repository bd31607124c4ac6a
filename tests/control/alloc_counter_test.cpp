// The allocation counter of tests/common/alloc_counter.h sees every way the code under test
// allocates (malloc, operator new, Eigen), so a zero in a "does not allocate" test is a real zero.
#include "alloc_counter.h"

#include <gtest/gtest.h>

#include <Eigen/Core>
#include <cstdlib>
#include <memory>

namespace b747::test_alloc {
namespace {

TEST(AllocCounter, SeesMallocNewAndEigen) {
  void* volatile sink = nullptr;  // the allocations escape: the compiler cannot elide them
  {
    AllocationCounter counter;
    sink = std::malloc(64);
    EXPECT_GE(counter.count(), 1) << "malloc";
  }
  std::free(sink);
  {
    AllocationCounter counter;
    auto owned = std::make_unique<double[]>(16);
    sink = owned.get();
    EXPECT_GE(counter.count(), 1) << "operator new";
  }
  {
    AllocationCounter counter;
    Eigen::VectorXd eigen_vector(100);
    sink = eigen_vector.data();
    EXPECT_GE(counter.count(), 1) << "Eigen";
  }
}

TEST(AllocCounter, CountsNothingWhilePaused) {
  void* volatile sink = nullptr;
  AllocationCounter counter;
  counter.pause();
  sink = std::malloc(64);
  std::free(sink);
  counter.resume();
  sink = std::malloc(32);
  std::free(sink);
  EXPECT_EQ(counter.count(), 1);
}

}  // namespace
}  // namespace b747::test_alloc
