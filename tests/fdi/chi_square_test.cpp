#include "fdi/chi_square.h"

#include <gtest/gtest.h>

#include <stdexcept>

namespace b747::fdi {
namespace {

// Reference quantiles from scipy.stats.chi2.ppf (SciPy 1.10.1).
TEST(ChiSquare, QuantilesMatchReferenceValues) {
  EXPECT_NEAR(chi_square_quantile(0.95, 1), 3.841458820694124, 1e-9);
  EXPECT_NEAR(chi_square_quantile(0.99, 10), 23.209251158954356, 1e-9);
  EXPECT_NEAR(chi_square_quantile(0.999, 70), 112.31693185051572, 1e-8);
  EXPECT_NEAR(chi_square_quantile(1 - 1e-4, 140), 210.93222233256296, 1e-8);
  EXPECT_NEAR(chi_square_quantile(0.5, 3), 2.3659738843753377, 1e-9);
}

TEST(ChiSquare, CdfMatchesReferenceAndInvertsQuantile) {
  EXPECT_NEAR(chi_square_cdf(5.0, 4), 0.7127025048163542, 1e-12);
  EXPECT_EQ(chi_square_cdf(-1.0, 4), 0.0);
  EXPECT_NEAR(chi_square_cdf(chi_square_quantile(0.123, 17), 17), 0.123, 1e-12);
}

TEST(ChiSquare, RejectsInvalidArguments) {
  EXPECT_THROW(chi_square_quantile(0.0, 3), std::invalid_argument);
  EXPECT_THROW(chi_square_quantile(1.0, 3), std::invalid_argument);
  EXPECT_THROW(chi_square_quantile(0.5, 0), std::invalid_argument);
}

}  // namespace
}  // namespace b747::fdi
