// Loop overhead per 100 Hz tick: the TickLoop with its stages and the integrator advance, on a
// trivial plant, so what is measured is the machinery, not the aircraft.
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdint>

#include "app/gust_ramp.h"
#include "app/tick_loop.h"

namespace {

using namespace b747::app;

// The per-tick signal's sample k.
b747::aircraft::Gust sample(std::int64_t k) {
  b747::aircraft::Gust g;
  const double a = 0.05 * static_cast<double>(k);
  g.velocity_b_mps = {std::sin(a), std::cos(1.3 * a), std::sin(0.7 * a)};
  return g;
}

// x' = u + g(t) - x: u a held 10 Hz command, g a gust-like per-tick signal.
class Decay : public OdeSystem {
 public:
  double u = 0.0;
  GustRamp gust;
  int size() const override { return 3; }
  int derivatives(double t, const double* x, double* xdot) noexcept override {
    const b747::aircraft::Gust g = gust.at(t);
    for (int i = 0; i < 3; ++i) xdot[i] = u + g.velocity_b_mps[i] - x[i];
    return 0;
  }
};

// range(0): how the per-tick signal acts between ticks. 1 = held, a jump (and a restart) every
// tick, as the run's turbulence was before it was made continuous; 10 = ramped linearly to the
// next sample (GustRamp, as the run does now), so the integrator restarts only at the 10 Hz
// command changes; 0 = ramped with the command held, so it never restarts (what the ramp's
// kinks alone cost). Stepping across a jump without a restart is not an option: CVODE's error
// test fails repeatedly at the jump (CV_ERR_FAILURE).
// range(1): the method, 0 = CVODE BDF, 1 = CVODE Adams, 2 = Dormand–Prince 5(4).
void BM_TickLoopOverhead(benchmark::State& state) {
  const bool held = state.range(0) == 1, commands_change = state.range(0) != 0;
  constexpr IntegrationMethod kMethods[] = {IntegrationMethod::bdf, IntegrationMethod::adams,
                                            IntegrationMethod::dopri5};
  const std::int64_t ticks = 30000;  // the 300 s paper flight
  IntegratorStats stats;
  for (auto _ : state) {
    Decay sys;
    sys.gust.hold(0.0, sample(0));
    const double x0[3] = {0.0, 0.0, 0.0};
    IntegratorSettings settings;
    settings.relative_tol = 1e-6;
    settings.absolute_tol = 1e-8;
    settings.method = kMethods[state.range(1)];
    settings.max_order = 2;  // as the scenarios: the per-tick signal kinks every tick
    const auto integrator = make_integrator(sys, settings, 0.0, x0);
    TickLoop loop(0.01);
    double sink = 0.0;
    loop.add_stage("sensors", 1, [&](const Tick& t) { sink += t.x[0]; });
    loop.add_stage("commands", 10, [&](const Tick& t) {
      if (!commands_change) return;
      sys.u = (t.k / 10) % 2 == 0 ? 1.0 : -1.0;
      loop.mark_discontinuity();
    });
    loop.add_stage("turbulence", 1, [&](const Tick& t) {
      if (held) {
        sys.gust.hold(t.t_s, sample(t.k));
        loop.mark_discontinuity();
      } else {
        sys.gust.ramp_to(static_cast<double>(t.k + 1) * 0.01, sample(t.k + 1));
      }
    });
    loop.run(*integrator, ticks, nullptr);
    benchmark::DoNotOptimize(sink);
    stats = integrator->stats();
  }
  state.counters["steps_per_tick"] = static_cast<double>(stats.steps) / static_cast<double>(ticks);
  state.counters["rhs_per_tick"] = static_cast<double>(stats.rhs_evaluations) / static_cast<double>(ticks);
  state.SetItemsProcessed(state.iterations() * ticks);
  state.counters["ns_per_tick"] = benchmark::Counter(
      static_cast<double>(state.iterations() * ticks), benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_TickLoopOverhead)
    ->ArgNames({"restart_every", "method"})
    ->ArgsProduct({{1, 10, 0}, {0, 1, 2}})
    ->Unit(benchmark::kMillisecond);

// For the record, what a smoother signal would buy (the run does not do this: its gust sample
// k+2 is not drawn at tick k): the same samples joined by a Catmull-Rom cubic, continuous in
// slope at the ticks, CVODE Adams up to order 5. range(0): 0 = the command held (no restart),
// 10 = the 10 Hz command changes and their restarts.
class SmoothDecay : public OdeSystem {
 public:
  double u = 0.0;
  std::int64_t k = 0;  // the segment [t_k, t_k+1]
  int size() const override { return 3; }
  int derivatives(double t, const double* x, double* xdot) noexcept override {
    const double s = t / 0.01 - static_cast<double>(k), s2 = s * s, s3 = s2 * s;
    const b747::aircraft::Gust g0 = sample(k - 1), g1 = sample(k), g2 = sample(k + 1), g3 = sample(k + 2);
    for (int i = 0; i < 3; ++i) {
      const double m1 = 0.5 * (g2.velocity_b_mps[i] - g0.velocity_b_mps[i]);
      const double m2 = 0.5 * (g3.velocity_b_mps[i] - g1.velocity_b_mps[i]);
      const double g = (2 * s3 - 3 * s2 + 1) * g1.velocity_b_mps[i] + (s3 - 2 * s2 + s) * m1 +
                       (3 * s2 - 2 * s3) * g2.velocity_b_mps[i] + (s3 - s2) * m2;
      xdot[i] = u + g - x[i];
    }
    return 0;
  }
};

void BM_TickLoopSmoothSignal(benchmark::State& state) {
  const bool commands_change = state.range(0) != 0;
  const std::int64_t ticks = 30000;
  IntegratorStats stats;
  for (auto _ : state) {
    SmoothDecay sys;
    const double x0[3] = {0.0, 0.0, 0.0};
    IntegratorSettings settings;
    settings.relative_tol = 1e-6;
    settings.absolute_tol = 1e-8;
    settings.method = IntegrationMethod::adams;
    settings.max_order = 5;
    const auto integrator = make_integrator(sys, settings, 0.0, x0);
    TickLoop loop(0.01);
    loop.add_stage("commands", 10, [&](const Tick& t) {
      if (!commands_change) return;
      sys.u = (t.k / 10) % 2 == 0 ? 1.0 : -1.0;
      loop.mark_discontinuity();
    });
    loop.add_stage("signal", 1, [&](const Tick& t) { sys.k = t.k; });
    loop.run(*integrator, ticks, nullptr);
    stats = integrator->stats();
  }
  state.counters["steps_per_tick"] = static_cast<double>(stats.steps) / static_cast<double>(ticks);
  state.counters["ns_per_tick"] = benchmark::Counter(
      static_cast<double>(state.iterations() * ticks), benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_TickLoopSmoothSignal)->ArgNames({"restart_every"})->Arg(0)->Arg(10)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
