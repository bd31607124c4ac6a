// The identification flight's excitation (app/identification.h): a PRBS of ±amplitude on each
// SPC input, flipped with that input's own probability per 0.1 s step, so a slow actuator (the
// engines spool at 0.11 EPR/s) can be held long enough to reach its amplitude.
#include "app/identification.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "paper_condition.h"
#include "paper_model.h"

namespace b747::app {
namespace {

FlightSetup paper_setup() {
  FlightSetup setup;
  setup.model = &test::paper_model();
  setup.initial = test::paper_condition();
  setup.turbulence.intensity = aircraft::TurbulenceIntensity::light;
  return setup;
}

TEST(Identification, EachInputHoldsItsAmplitudeAndFlipsAtItsOwnRate) {
  const std::vector<double> amplitude{0.035, 0.009, 0.035, 0.1};
  const std::vector<double> p{0.2, 0.5, 0.2, 0.05};
  constexpr int kSamples = 1000;  // the paper's j: 100 s
  const IdentificationData data =
      identification_flight(paper_setup(), InputSetKind::elevator_lock, amplitude, p, kSamples, {}, 7);
  ASSERT_EQ(data.u.rows(), 4);
  ASSERT_EQ(data.u.cols(), kSamples);
  for (Eigen::Index i = 0; i < 4; ++i) {
    const auto k = static_cast<std::size_t>(i);
    int flips = 0;
    for (Eigen::Index t = 0; t < kSamples; ++t) {
      EXPECT_EQ(std::abs(data.u(i, t)), amplitude[k]) << "input " << i << " at sample " << t;
      if (t > 0 && data.u(i, t) != data.u(i, t - 1)) ++flips;
    }
    // each of the kSamples − 1 steps flips independently: a binomial count, within 4 sigma
    const double mean = p[k] * (kSamples - 1);
    const double sigma = std::sqrt(mean * (1.0 - p[k]));
    EXPECT_NEAR(flips, mean, 4.0 * sigma) << "input " << i;
  }
}

TEST(Identification, SwitchProbabilitiesNotOnePerInputAreRejected) {
  EXPECT_THROW(identification_flight(paper_setup(), InputSetKind::nominal, {0.035, 0.017, 0.035, 0.1},
                                     {0.2, 0.2, 0.2}, 10, {}, 1),
               std::invalid_argument);
}

}  // namespace
}  // namespace b747::app
