// The gust a tick record carries (and /plant/wind/* logs) is the one the plant's air data used
// at t_k: the logged true airspeed and sideslip follow from the body velocity of x(t_k) minus
// the recorded air-mass velocity, to rounding. Open loop at the paper's condition (app::Flight).
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "aircraft/state.h"
#include "app/flight.h"
#include "paper_condition.h"
#include "paper_model.h"

namespace b747::app {
namespace {

struct Sample {
  double V_tas_mps, beta_rad, V_air_mps, beta_air_rad;
  Eigen::Vector3d gust_mps, gust_radps;
};

std::vector<Sample> fly(aircraft::TurbulenceIntensity turbulence, double wind_mps, double duration_s) {
  FlightSetup setup;
  setup.model = &test::paper_model();
  setup.initial = test::paper_condition();
  setup.turbulence.intensity = turbulence;
  setup.wind.speed_mps = wind_mps;
  setup.wind.from_deg = 90.0;  // a crosswind on the 180° heading
  setup.seed = 3;
  Flight flight(setup);
  std::vector<Sample> samples;
  flight.set_recorder([&](const TickRecord& r) {
    const Eigen::Vector3d v_b(r.tick.x[aircraft::kU], r.tick.x[aircraft::kV], r.tick.x[aircraft::kW]);
    const Eigen::Vector3d v_air = v_b - r.gust.velocity_b_mps;
    samples.push_back({r.flight.V_tas_mps, r.flight.beta_rad, v_air.norm(), std::asin(v_air.y() / v_air.norm()),
                       r.gust.velocity_b_mps, r.gust.rates_b_radps});
  });
  EXPECT_EQ(flight.run(duration_s), LoopEnd::completed);
  return samples;
}

TEST(FlightRecordGust, IsTheAirMassTheAirDataWereComputedFrom) {
  const std::vector<Sample> samples = fly(aircraft::TurbulenceIntensity::light, 5.0, 20.0);
  ASSERT_EQ(samples.size(), 2000u);
  double v_mean = 0.0, v_squares = 0.0, p_squares = 0.0;
  for (const Sample& s : samples) {
    EXPECT_NEAR(s.V_tas_mps, s.V_air_mps, 1e-12 * s.V_air_mps);
    EXPECT_NEAR(s.beta_rad, s.beta_air_rad, 1e-12);
    v_mean += s.gust_mps.y() / static_cast<double>(samples.size());
    v_squares += s.gust_mps.y() * s.gust_mps.y() / static_cast<double>(samples.size());
    p_squares += s.gust_radps.x() * s.gust_radps.x();
  }
  EXPECT_GT(v_squares - v_mean * v_mean, 0.1);  // the turbulence is in it
  EXPECT_GT(p_squares, 0.0);
}

// Heading 180° at t = 0, wings level: body y points west, the way a wind from the east blows.
TEST(FlightRecordGust, CarriesTheSteadyWindInBodyAxes) {
  const Sample first = fly(aircraft::TurbulenceIntensity::off, 5.0, 0.1).front();
  EXPECT_NEAR(first.gust_mps.y(), 5.0, 1e-12);
  EXPECT_NEAR(first.gust_mps.x(), 0.0, 1e-12);
  EXPECT_NEAR(first.gust_mps.z(), 0.0, 1e-12);
}

TEST(FlightRecordGust, IsZeroInCalmAir) {
  for (const Sample& s : fly(aircraft::TurbulenceIntensity::off, 0.0, 2.0)) {
    EXPECT_EQ(s.gust_mps, Eigen::Vector3d::Zero());
    EXPECT_EQ(s.gust_radps, Eigen::Vector3d::Zero());
  }
}

}  // namespace
}  // namespace b747::app
