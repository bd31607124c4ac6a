// The run's plant integrated by each method against a tight CVODE reference: 30 s of the
// paper's condition with light Dryden turbulence, a new gust sample every tick ramped to
// linearly (no restart), the way the app flies it (app::Flight, open loop).
#include "app/flight.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "app/config_reader.h"

namespace b747::app {
namespace {

const aircraft::Model& model() {
  static const aircraft::Model m = aircraft::build_model(load_config<aircraft::AircraftParams>(
      std::string(B747SIM_SOURCE_DIR) + "/config/b747_100_200.yaml"));
  return m;
}

struct Trace {
  std::vector<double> h_m, V_tas_mps, theta_rad;
  IntegratorStats stats;
};

Trace fly(IntegrationMethod method, double relative_tol, double absolute_tol) {
  FlightSetup setup;
  setup.model = &model();
  setup.initial.h_m = 980;
  setup.initial.V_tas_mps = 92.6;
  setup.initial.heading_deg = 180;
  setup.initial.flap_deg = 20;
  setup.turbulence.intensity = aircraft::TurbulenceIntensity::light;
  setup.integrator.method = method;
  setup.integrator.relative_tol = relative_tol;
  setup.integrator.absolute_tol = absolute_tol;
  setup.seed = 1;
  Flight flight(setup);
  Trace trace;
  flight.set_recorder([&](const TickRecord& r) {
    trace.h_m.push_back(r.flight.h_m);
    trace.V_tas_mps.push_back(r.flight.V_tas_mps);
    trace.theta_rad.push_back(r.flight.theta_rad);
  });
  EXPECT_EQ(flight.run(30.0), LoopEnd::completed);
  trace.stats = flight.integrator_stats();
  return trace;
}

double max_difference(const std::vector<double>& a, const std::vector<double>& b) {
  double worst = 0.0;
  for (std::size_t i = 0; i < std::min(a.size(), b.size()); ++i) worst = std::max(worst, std::abs(a[i] - b[i]));
  return worst;
}

TEST(FlightIntegrator, DormandPrinceMatchesATightCvodeReferenceWithTurbulence) {
  const Trace reference = fly(IntegrationMethod::adams, 1e-10, 1e-12);
  const Trace dopri = fly(IntegrationMethod::dopri5, 1e-6, 1e-8);
  ASSERT_EQ(dopri.h_m.size(), 3000u);
  ASSERT_EQ(reference.h_m.size(), 3000u);
  // The turbulence moves the aircraft by metres; the integration error is micrometres (over
  // 300 s: 8 µm of altitude, docs/closed-loop.md), where CVODE Adams at the same tolerances
  // is off by centimetres. One step per tick is what makes the run fast.
  EXPECT_GT(max_difference(reference.h_m, std::vector<double>(3000, reference.h_m[0])), 0.5);
  EXPECT_LT(max_difference(dopri.h_m, reference.h_m), 1e-4);
  EXPECT_LT(max_difference(dopri.V_tas_mps, reference.V_tas_mps), 1e-5);
  EXPECT_LT(max_difference(dopri.theta_rad, reference.theta_rad), 1e-6);
  EXPECT_EQ(dopri.stats.steps, 3000);
  EXPECT_EQ(dopri.stats.reinits, 0);  // the gust is continuous; open loop, no fault: no restart
}

TEST(FlightIntegrator, SameSeedGivesBitIdenticalFlights) {
  const Trace a = fly(IntegrationMethod::dopri5, 1e-6, 1e-8);
  const Trace b = fly(IntegrationMethod::dopri5, 1e-6, 1e-8);
  EXPECT_EQ(a.h_m, b.h_m);
  EXPECT_EQ(a.theta_rad, b.theta_rad);
}

}  // namespace
}  // namespace b747::app
