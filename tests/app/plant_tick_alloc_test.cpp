// One 100 Hz plant tick of the configured 747 (Dryden turbulence step, an RK4 step of
// derivatives(), observe(), the Table 2 sensor measurement) does not touch the heap; the count
// is taken by tests/common/alloc_counter.h at the malloc level, so Eigen is seen too.
#include <gtest/gtest.h>

#include <cstdlib>

#include "aircraft/dryden.h"
#include "aircraft/outputs.h"
#include "aircraft/sensors.h"
#include "alloc_counter.h"
#include "plant_fixture.h"

namespace b747::aircraft {
namespace {

using test::model;
using test_alloc::AllocationCounter;

TEST(PlantTickAlloc, TurbulenceDerivativesAndSensorsDoNotAllocate) {
  {  // the counter is live in this executable
    void* volatile sink = nullptr;
    AllocationCounter counter;
    sink = std::malloc(64);
    EXPECT_GE(counter.count(), 1);
    std::free(sink);
  }
  Data d = make_data(model());
  const TrimResult t = trim(model(), d, test::paper_condition());
  State x = t.x;
  FaultSpec rudder;  // a fault active during the ticks, as in the paper's runaway
  rudder.kind = FaultKind::runaway;
  rudder.controls = {"upper_rudder", "lower_rudder"};
  rudder.target_deg = -25.0;
  rudder.rate_deg_s = 50.0;
  activate_fault(model(), d, rudder, 0.0, x.data());
  TurbulenceParams turbulence;
  turbulence.intensity = TurbulenceIntensity::moderate;
  const double dt = 0.01;
  DrydenTurbulence dryden(turbulence, model().span_m, dt, 20260101u);
  SensorParams sensing;
  sensing.noise_enabled = true;
  SensorModel sensors(sensing, 20260101u);

  State k1{}, k2{}, k3{}, k4{}, stage{};
  const auto rhs = [&](double ts, const State& s, const Gust& g, State& k) {
    return derivatives(model(), d, ts, s.data(), t.u, g, k.data()) == Status::ok;
  };
  const auto at = [&](const State& k, double h) {
    for (std::size_t i = 0; i < kNumStates; ++i) stage[i] = x[i] + h * k[i];
    return stage;
  };
  bool ok = true;
  double h_measured_m = 0;
  AllocationCounter counter;
  for (int n = 0; n < 200; ++n) {  // 2 s, the first tick (stationary draw) included
    const double ts = static_cast<double>(n) * dt;
    const FlightState fs = observe(model(), d, x.data());
    const Gust g = dryden.step(fs.V_tas_mps, fs.h_m);
    ok = ok && rhs(ts, x, g, k1);
    ok = ok && rhs(ts + dt / 2, at(k1, dt / 2), g, k2);
    ok = ok && rhs(ts + dt / 2, at(k2, dt / 2), g, k3);
    ok = ok && rhs(ts + dt, at(k3, dt), g, k4);
    for (std::size_t i = 0; i < kNumStates; ++i) x[i] += dt / 6 * (k1[i] + 2 * k2[i] + 2 * k3[i] + k4[i]);
    const Outputs y = sensors.measure(true_outputs(observe(model(), d, x.data(), g)));
    h_measured_m = y[Output::h];
  }
  EXPECT_EQ(counter.count(), 0);
  EXPECT_TRUE(ok);
  EXPECT_NEAR(h_measured_m, 980.0, 30.0);  // the ticks flew: the aircraft is still near its trim height
  EXPECT_LT(x[servo_state(Control::upper_rudder)], -20.0 * test::kDeg);  // and the runaway ran
}

}  // namespace
}  // namespace b747::aircraft
