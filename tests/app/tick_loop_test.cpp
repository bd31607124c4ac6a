#include "app/tick_loop.h"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "app/cvode_integrator.h"
#include "app/gust_ramp.h"

namespace b747::app {
namespace {

// x'' = -ω² x - 2ζω x' with a known closed form.
class DampedOscillator : public OdeSystem {
 public:
  static constexpr double kOmega = 2.0, kZeta = 0.1;
  int size() const override { return 2; }
  int derivatives(double, const double* x, double* xdot) noexcept override {
    xdot[0] = x[1];
    xdot[1] = -kOmega * kOmega * x[0] - 2.0 * kZeta * kOmega * x[1];
    return 0;
  }
  static double exact(double t) {  // x(0) = 1, x'(0) = 0
    const double wd = kOmega * std::sqrt(1.0 - kZeta * kZeta);
    return std::exp(-kZeta * kOmega * t) * (std::cos(wd * t) + kZeta * kOmega / wd * std::sin(wd * t));
  }
};

// x' = u with u held by the system (zero-order hold set by a stage).
class HeldIntegrator : public OdeSystem {
 public:
  double u = 0.0;
  int size() const override { return 1; }
  int derivatives(double, const double*, double* xdot) noexcept override {
    xdot[0] = u;
    return 0;
  }
};

// x' = g(t), g ramped linearly between per-tick samples as the run's gust is: continuous, with
// a kink at every tick.
class RampedIntegrator : public OdeSystem {
 public:
  GustRamp gust;
  int size() const override { return 1; }
  int derivatives(double t, const double*, double* xdot) noexcept override {
    xdot[0] = gust.at(t).velocity_b_mps.x();
    return 0;
  }
};

class FailingSystem : public OdeSystem {
 public:
  double fail_after_s = 0.5;
  int code = -1;
  int size() const override { return 1; }
  int derivatives(double t, const double*, double* xdot) noexcept override {
    xdot[0] = 1.0;
    return t > fail_after_s ? code : 0;
  }
  const char* failure_reason() const noexcept override { return "test envelope exceeded"; }
};

class TickLoopMethods : public ::testing::TestWithParam<IntegrationMethod> {
 protected:
  // The parameter's integrator for `sys` from x0 at t = 0, with the other settings given.
  std::unique_ptr<Integrator> integrator_for(OdeSystem& sys, const double* x0,
                                             IntegratorSettings settings = {}) const {
    settings.method = GetParam();
    return make_integrator(sys, settings, 0.0, x0);
  }
};

TEST_P(TickLoopMethods, IntegratesAnalyticSolutionAcrossTicks) {
  DampedOscillator sys;
  const double x0[2] = {1.0, 0.0};
  IntegratorSettings settings;
  settings.relative_tol = 1e-10;
  settings.absolute_tol = 1e-12;
  const auto integrator_owner = integrator_for(sys, x0, settings);
  Integrator& integrator = *integrator_owner;
  TickLoop loop(0.01);
  double worst = 0.0;
  loop.add_stage("check", 1, [&](const Tick& tick) {
    worst = std::max(worst, std::abs(tick.x[0] - DampedOscillator::exact(tick.t_s)));
  });
  ASSERT_EQ(loop.run(integrator, 2000, nullptr), LoopEnd::completed);
  EXPECT_DOUBLE_EQ(integrator.time_s(), 20.0);
  worst = std::max(worst, std::abs(integrator.state()[0] - DampedOscillator::exact(20.0)));
  EXPECT_LT(worst, 1e-8);
  EXPECT_GT(worst, 0.0);  // a real integration, not a lookup
}

TEST_P(TickLoopMethods, TenHertzZeroOrderHoldIsExactAndReinitialised) {
  HeldIntegrator sys;
  const double x0[1] = {0.0};
  const auto integrator_owner = integrator_for(sys, x0);
  Integrator& integrator = *integrator_owner;
  TickLoop loop(0.01);
  double expected = 0.0;
  int checks = 0;
  loop.add_stage("controller", 10, [&](const Tick& tick) {
    EXPECT_NEAR(tick.x[0], expected, 1e-12) << "at tick " << tick.k;
    sys.u = std::sin(static_cast<double>(tick.k));  // a new held input every 0.1 s
    expected += sys.u * 0.1;
    loop.mark_discontinuity();
    ++checks;
  });
  ASSERT_EQ(loop.run(integrator, 1000, nullptr), LoopEnd::completed);
  EXPECT_EQ(checks, 100);
  EXPECT_NEAR(integrator.state()[0], expected, 1e-12);
  EXPECT_EQ(integrator.stats().reinits, 100);
}

// A new sample every tick without a restart: the integral of the ramp is the trapezoid sum,
// exactly, and the integrator keeps its history (no re-initialisation at all).
TEST_P(TickLoopMethods, PerTickRampIsIntegratedWithoutRestart) {
  RampedIntegrator sys;
  auto sample = [](std::int64_t k) {
    aircraft::Gust g;
    g.velocity_b_mps.x() = std::sin(static_cast<double>(k));  // O(1) jumps of slope at every tick
    return g;
  };
  sys.gust.hold(0.0, sample(0));
  const double x0[1] = {0.0};
  const IntegratorSettings settings;  // the default tolerances bound the error below
  const auto integrator_owner = integrator_for(sys, x0, settings);
  Integrator& integrator = *integrator_owner;
  TickLoop loop(0.01);
  double expected = 0.0, worst = 0.0;
  loop.add_stage("turbulence", 1, [&](const Tick& tick) {
    worst = std::max(worst, std::abs(tick.x[0] - expected));
    sys.gust.ramp_to(static_cast<double>(tick.k + 1) * 0.01, sample(tick.k + 1));
    expected += 0.01 * 0.5 * (std::sin(static_cast<double>(tick.k)) + std::sin(static_cast<double>(tick.k + 1)));
  });
  ASSERT_EQ(loop.run(integrator, 1000, nullptr), LoopEnd::completed);
  worst = std::max(worst, std::abs(integrator.state()[0] - expected));
  // the integrators control the local error: at most about atol + rtol |x| (|x| < 0.01) per
  // tick, 1000 ticks (measured: BDF 5.7e-8, Adams and Dormand-Prince well below)
  EXPECT_LT(worst, 1000 * (settings.absolute_tol + settings.relative_tol * 0.01));
  EXPECT_GT(worst, 0.0);  // a real integration, not a lookup
  EXPECT_EQ(integrator.stats().reinits, 0);
}

TEST(TickLoop, StagesRunInOrderAtTheirRates) {
  HeldIntegrator sys;
  const double x0[1] = {0.0};
  CvodeIntegrator integrator(sys, IntegratorSettings{}, 0.0, x0);
  TickLoop loop(0.01);
  std::vector<std::string> trace;
  for (const char* name : {"sensors", "classifier", "outer", "inner", "commands"}) {
    const int every = std::string(name) == "sensors" ? 1 : 10;
    loop.add_stage(name, every, [&trace, name](const Tick& tick) {
      trace.push_back(std::to_string(tick.k) + ":" + name);
    });
  }
  loop.run(integrator, 12, nullptr);
  const std::vector<std::string> expected = {
      "0:sensors", "0:classifier", "0:outer", "0:inner", "0:commands", "1:sensors", "2:sensors",
      "3:sensors", "4:sensors", "5:sensors", "6:sensors", "7:sensors", "8:sensors", "9:sensors",
      "10:sensors", "10:classifier", "10:outer", "10:inner", "10:commands", "11:sensors"};
  EXPECT_EQ(trace, expected);
}

TEST(TickLoop, TickTimesAreIntegerMultiplesNotAccumulated) {
  HeldIntegrator sys;
  const double x0[1] = {0.0};
  CvodeIntegrator integrator(sys, IntegratorSettings{}, 0.0, x0);
  TickLoop loop(0.01);
  bool exact = true;
  loop.add_stage("clock", 1, [&](const Tick& tick) {
    exact = exact && tick.t_s == static_cast<double>(tick.k) * 0.01;
  });
  loop.run(integrator, 30000, nullptr);
  EXPECT_TRUE(exact);
  EXPECT_EQ(integrator.time_s(), 300.0);
}

TEST(TickLoop, StopFlagEndsBetweenTicks) {
  HeldIntegrator sys;
  const double x0[1] = {0.0};
  CvodeIntegrator integrator(sys, IntegratorSettings{}, 0.0, x0);
  TickLoop loop(0.01);
  std::atomic<bool> stop{false};
  loop.add_stage("raise", 1, [&](const Tick& tick) {
    if (tick.k == 41) stop = true;
  });
  EXPECT_EQ(loop.run(integrator, 1000, &stop), LoopEnd::interrupted);
  EXPECT_EQ(loop.last_tick(), 42);
  EXPECT_DOUBLE_EQ(integrator.time_s(), 0.42);
}

TEST_P(TickLoopMethods, UnrecoverableRightHandSideFailureNamesTheReason) {
  FailingSystem sys;
  const double x0[1] = {0.0};
  const auto integrator_owner = integrator_for(sys, x0);
  Integrator& integrator = *integrator_owner;
  TickLoop loop(0.01);
  try {
    loop.run(integrator, 100, nullptr);
    FAIL() << "expected an IntegrationError";
  } catch (const IntegrationError& e) {
    EXPECT_NE(std::string(e.what()).find("test envelope exceeded"), std::string::npos) << e.what();
    EXPECT_NEAR(e.time_s(), 0.5, 0.011);
    EXPECT_EQ(loop.last_tick(), 50);
  }
}

TEST_P(TickLoopMethods, PersistentRecoverableFailureAlsoEndsTheRun) {
  FailingSystem sys;
  sys.code = 1;  // the integrator retries with smaller steps, then gives up
  const double x0[1] = {0.0};
  const auto integrator_owner = integrator_for(sys, x0);
  Integrator& integrator = *integrator_owner;
  TickLoop loop(0.01);
  EXPECT_THROW(loop.run(integrator, 100, nullptr), IntegrationError);
}

INSTANTIATE_TEST_SUITE_P(AllMethods, TickLoopMethods,
                         ::testing::Values(IntegrationMethod::bdf, IntegrationMethod::adams,
                                           IntegrationMethod::dopri5));

TEST(TickLoop, ReplacedStateIsWhereIntegrationContinues) {
  HeldIntegrator sys;
  sys.u = 1.0;
  const double x0[1] = {0.0};
  CvodeIntegrator integrator(sys, IntegratorSettings{}, 0.0, x0);
  TickLoop loop(0.01);
  const double jump[1] = {100.0};
  loop.add_stage("jump", 1, [&](const Tick& tick) {
    if (tick.k == 50) loop.replace_state(jump);
  });
  loop.run(integrator, 100, nullptr);
  EXPECT_NEAR(integrator.state()[0], 100.0 + 0.5, 1e-12);
}

}  // namespace
}  // namespace b747::app
