// The run's plant integrated by each method against a tight CVODE reference: 30 s of the
// paper's condition with light Dryden turbulence, a new gust sample every tick ramped to
// linearly (no restart), the way the app flies it (app::Flight, open loop). The reference is
// CVODE Adams at rtol 1e-12 / atol 1e-14; over 300 s it agrees with Dormand–Prince at rtol 1e-11
// to 0.26 µm of altitude (docs/closed-loop.md), so its own error is negligible here.
#include "app/flight.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "aircraft/sensors.h"
#include "app/config_reader.h"
#include "app/scenario.h"
#include "paper_condition.h"
#include "paper_model.h"

namespace b747::app {
namespace {

const aircraft::Model& model() { return test::paper_model(); }

struct Trace {
  std::vector<double> h_m, V_tas_mps, phi_rad, theta_rad, psi_rad, alpha_rad, beta_rad;
  IntegratorStats stats;
};

IntegratorSettings scalar_tolerances(IntegrationMethod method, double relative_tol, double absolute_tol) {
  IntegratorSettings s;
  s.method = method;
  s.relative_tol = relative_tol;
  s.absolute_tol = absolute_tol;
  return s;
}

Trace fly(const IntegratorSettings& integrator) {
  FlightSetup setup;
  setup.model = &model();
  setup.initial = test::paper_condition();
  setup.turbulence.intensity = aircraft::TurbulenceIntensity::light;
  setup.integrator = integrator;
  setup.seed = 1;
  Flight flight(setup);
  Trace trace;
  flight.set_recorder([&](const TickRecord& r) {
    trace.h_m.push_back(r.flight.h_m);
    trace.V_tas_mps.push_back(r.flight.V_tas_mps);
    trace.phi_rad.push_back(r.flight.phi_rad);
    trace.theta_rad.push_back(r.flight.theta_rad);
    trace.psi_rad.push_back(r.flight.psi_rad);
    trace.alpha_rad.push_back(r.flight.alpha_rad);
    trace.beta_rad.push_back(r.flight.beta_rad);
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

// ψ is wrapped to (-π, π] and the flight heads 180°: compare modulo 2π.
double max_angle_difference(const std::vector<double>& a, const std::vector<double>& b) {
  double worst = 0.0;
  for (std::size_t i = 0; i < std::min(a.size(), b.size()); ++i)
    worst = std::max(worst, std::abs(std::remainder(a[i] - b[i], 2.0 * std::numbers::pi)));
  return worst;
}

TEST(FlightIntegrator, DormandPrinceMatchesATightCvodeReferenceWithTurbulence) {
  const Trace reference = fly(scalar_tolerances(IntegrationMethod::adams, 1e-10, 1e-12));
  const Trace dopri = fly(scalar_tolerances(IntegrationMethod::dopri5, 1e-6, 1e-8));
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

// The scenarios' CVODE Adams setting (per-kind absolute tolerances, order at most 2) against the
// tight reference over 30 s of turbulence, in units of each output's Table 2 noise σ. Measured:
// h 0.05 σ, V 0.0014 σ, α 0.012 σ, β 0.045 σ; the attitude 0.4–1.0 σ, since Table 2's attitude
// σ is 3 µrad and the body rates are held to 1e-6 rad/s (the old scalar rtol 1e-6 / atol 1e-8
// left 2–9 σ over 300 s; docs/closed-loop.md). One and a half steps per tick is the speed.
TEST(FlightIntegrator, ScenarioAdamsTolerancesKeepTheErrorAtTheSensorNoise) {
  const IntegratorSettings scenario =
      load_config<Scenario>(std::string(B747SIM_SOURCE_DIR) + "/scenarios/nominal.yaml").integrator;
  ASSERT_EQ(scenario.method, IntegrationMethod::adams);
  ASSERT_TRUE(scenario.absolute_tol_scale.has_value());
  const Trace reference = fly(scalar_tolerances(IntegrationMethod::adams, 1e-12, 1e-14));
  const Trace adams = fly(scenario);
  ASSERT_EQ(adams.h_m.size(), 3000u);
  using aircraft::Output;
  const auto sigma = [](Output o) { return aircraft::kTable2NoiseSigma[aircraft::index(o)]; };
  EXPECT_LT(max_difference(adams.h_m, reference.h_m), 0.1 * sigma(Output::h));
  EXPECT_LT(max_difference(adams.V_tas_mps, reference.V_tas_mps), 0.01 * sigma(Output::V_tas));
  EXPECT_LT(max_difference(adams.alpha_rad, reference.alpha_rad), 0.05 * sigma(Output::alpha));
  EXPECT_LT(max_difference(adams.beta_rad, reference.beta_rad), 0.1 * sigma(Output::beta));
  EXPECT_LT(max_difference(adams.phi_rad, reference.phi_rad), 1.5 * sigma(Output::phi));
  EXPECT_LT(max_difference(adams.theta_rad, reference.theta_rad), 1.5 * sigma(Output::theta));
  EXPECT_LT(max_angle_difference(adams.psi_rad, reference.psi_rad), 1.5 * sigma(Output::psi));
  EXPECT_LT(adams.stats.steps, 3000 * 16 / 10);
}

TEST(FlightIntegrator, SameSeedGivesBitIdenticalFlights) {
  const Trace a = fly(scalar_tolerances(IntegrationMethod::dopri5, 1e-6, 1e-8));
  const Trace b = fly(scalar_tolerances(IntegrationMethod::dopri5, 1e-6, 1e-8));
  EXPECT_EQ(a.h_m, b.h_m);
  EXPECT_EQ(a.theta_rad, b.theta_rad);
}

}  // namespace
}  // namespace b747::app
