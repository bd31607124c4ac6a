// Loop overhead per 100 Hz tick: the TickLoop with its stages and the CVODE advance, on a
// trivial plant, so what is measured is the machinery, not the aircraft.
#include <benchmark/benchmark.h>

#include "app/tick_loop.h"

namespace {

using namespace b747::app;

class Decay : public OdeSystem {
 public:
  double u = 0.0;
  int size() const override { return 3; }
  int derivatives(double, const double* x, double* xdot) noexcept override {
    for (int i = 0; i < 3; ++i) xdot[i] = u - x[i];
    return 0;
  }
};

// range(0): the held input jumps (and the integrator restarts) every N ticks: 10 = the 10 Hz
// commands alone, 1 = also a new turbulence sample every tick. Stepping across a jump without
// a restart is not an option: CVODE's error test fails repeatedly at the jump (CV_ERR_FAILURE).
// range(1): the method, 0 = CVODE BDF, 1 = CVODE Adams, 2 = Dormand–Prince 5(4).
void BM_TickLoopOverhead(benchmark::State& state) {
  const int every = static_cast<int>(state.range(0));
  constexpr IntegrationMethod kMethods[] = {IntegrationMethod::bdf, IntegrationMethod::adams,
                                            IntegrationMethod::dopri5};
  const std::int64_t ticks = 30000;  // the 300 s paper flight
  for (auto _ : state) {
    Decay sys;
    const double x0[3] = {0.0, 0.0, 0.0};
    IntegratorSettings settings;
    settings.relative_tol = 1e-6;
    settings.absolute_tol = 1e-8;
    settings.method = kMethods[state.range(1)];
    const auto integrator = make_integrator(sys, settings, 0.0, x0);
    TickLoop loop(0.01);
    double sink = 0.0;
    loop.add_stage("sensors", 1, [&](const Tick& t) { sink += t.x[0]; });
    loop.add_stage("inputs", every, [&](const Tick& t) {
      sys.u = (t.k / 10) % 2 == 0 ? 1.0 : -1.0;
      loop.mark_discontinuity();
    });
    loop.run(*integrator, ticks, nullptr);
    benchmark::DoNotOptimize(sink);
  }
  state.SetItemsProcessed(state.iterations() * ticks);
  state.counters["ns_per_tick"] = benchmark::Counter(
      static_cast<double>(state.iterations() * ticks), benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_TickLoopOverhead)
    ->ArgNames({"restart_every", "method"})
    ->ArgsProduct({{10, 1}, {0, 1, 2}})
    ->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
