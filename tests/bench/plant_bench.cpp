// Cost of the plant: one right-hand-side evaluation (CVODE calls it a few times per 0.01 s tick),
// a 300 s open-loop flight with plain fixed-step RK4 at 100 Hz for orientation (the app's CVODE
// run is measured by the lead's loop benchmark), trim and linearisation.
#include <benchmark/benchmark.h>

#include <atomic>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <new>
#include <string>

#include "aircraft/linearize.h"
#include "aircraft/plant.h"
#include "aircraft/trim.h"
#include "app/config_reader.h"
#include "app/config_writer.h"
#include "app/integrator.h"
#include "app/run.h"
#include "paper_condition.h"
#include "paper_model.h"

// Every heap allocation of this executable is counted: the derivatives must make none.
namespace {
std::atomic<long> g_allocations{0};
}  // namespace

void* operator new(std::size_t n) {
  ++g_allocations;
  if (void* p = std::malloc(n ? n : 1)) return p;
  throw std::bad_alloc();
}
// GCC pairs the inlined replacement new with free() and warns; the pair is malloc/free here.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
#pragma GCC diagnostic pop

namespace b747::aircraft {
namespace {

const Model& model() { return test::paper_model(); }


const TrimResult& trimmed() {
  static const TrimResult t = trim(model(), make_data(model()), test::paper_condition());
  return t;
}

void BM_PlantDerivatives(benchmark::State& state) {
  const Data d = make_data(model());
  State x = trimmed().x;
  State xdot{};
  Gust gust;
  gust.velocity_b_mps = Eigen::Vector3d(0.5, -0.3, 0.8);
  double t = 0;
  const TrimResult& trim_point = trimmed();
  const long before = g_allocations.load();
  for (auto _ : state) {
    x[kW] += 1e-9;  // a different state each call
    benchmark::DoNotOptimize(derivatives(model(), d, t, x.data(), trim_point.u, gust, xdot.data()));
    benchmark::DoNotOptimize(xdot.data());
    t += 1e-3;
  }
  if (g_allocations.load() != before) state.SkipWithError("derivatives() allocated on the heap");
}
BENCHMARK(BM_PlantDerivatives);

// 300 s at 100 Hz, RK4 (4 evaluations per tick), an elevator doublet to leave the trim.
void BM_OpenLoop300sRk4(benchmark::State& state) {
  const Data d = make_data(model());
  for (auto _ : state) {
    State x = trimmed().x;
    Commands u = trimmed().u;
    const double dt = 0.01;
    State k1{}, k2{}, k3{}, k4{}, tmp{};
    for (int n = 0; n < 30000; ++n) {
      const double t = n * dt;
      const double de = (t > 10 && t < 12) ? 0.02 : (t >= 12 && t < 14) ? -0.02 : 0.0;
      for (Control e : {Control::right_inner_elevator, Control::left_inner_elevator,
                        Control::right_outer_elevator, Control::left_outer_elevator})
        u[e] = trimmed().u[e] + de;
      derivatives(model(), d, t, x.data(), u, Gust{}, k1.data());
      for (std::size_t i = 0; i < kNumStates; ++i) tmp[i] = x[i] + 0.5 * dt * k1[i];
      derivatives(model(), d, t + 0.5 * dt, tmp.data(), u, Gust{}, k2.data());
      for (std::size_t i = 0; i < kNumStates; ++i) tmp[i] = x[i] + 0.5 * dt * k2[i];
      derivatives(model(), d, t + 0.5 * dt, tmp.data(), u, Gust{}, k3.data());
      for (std::size_t i = 0; i < kNumStates; ++i) tmp[i] = x[i] + dt * k3[i];
      derivatives(model(), d, t + dt, tmp.data(), u, Gust{}, k4.data());
      for (std::size_t i = 0; i < kNumStates; ++i) x[i] += dt / 6 * (k1[i] + 2 * k2[i] + 2 * k3[i] + k4[i]);
    }
    benchmark::DoNotOptimize(x.data());
  }
  state.counters["real_time_factor"] =
      benchmark::Counter(300.0 * static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_OpenLoop300sRk4)->Unit(benchmark::kMillisecond);

// The plant as CVODE sees it: commands held between ticks.
class PlantSystem : public app::OdeSystem {
 public:
  PlantSystem(const Model& m, const Data& d, const Commands& u) : m_(m), d_(d), u_(u) {}
  int size() const override { return static_cast<int>(kNumStates); }
  int derivatives(double t, const double* x, double* xdot) noexcept override {
    last_ = aircraft::derivatives(m_, d_, t, x, u_, Gust{}, xdot);
    return last_ == Status::ok ? 0 : 1;
  }
  const char* failure_reason() const noexcept override { return describe(last_); }
  Commands& commands() { return u_; }

 private:
  const Model& m_;
  const Data& d_;
  Commands u_;
  Status last_ = Status::ok;
};

// The plant alone, no turbulence: 300 s at 100 Hz with BDF (arg 1 = 0), Adams with fixed-point
// iteration (1) or Dormand–Prince 5(4) (2) at relative tolerance 10^-arg 0, the same elevator
// doublet, re-initialised when it steps (BM_OpenLoopFlight300s below is the whole run).
void BM_OpenLoop300sIntegrator(benchmark::State& state) {
  const Data d = make_data(model());
  app::IntegratorSettings settings;
  settings.relative_tol = std::pow(10.0, -static_cast<double>(state.range(0)));
  settings.absolute_tol = 1e-8;
  constexpr app::IntegrationMethod kMethods[] = {
      app::IntegrationMethod::bdf, app::IntegrationMethod::adams, app::IntegrationMethod::dopri5};
  settings.method = kMethods[state.range(1)];
  long rhs = 0;
  for (auto _ : state) {
    PlantSystem plant(model(), d, trimmed().u);
    const auto integrator = app::make_integrator(plant, settings, 0.0, trimmed().x.data());
    double held = 0.0;
    for (int n = 0; n < 30000; ++n) {
      const double t = n * 0.01;
      const double de = (t > 10 && t < 12) ? 0.02 : (t >= 12 && t < 14) ? -0.02 : 0.0;
      if (de != held) {
        held = de;
        for (Control e : {Control::right_inner_elevator, Control::left_inner_elevator,
                          Control::right_outer_elevator, Control::left_outer_elevator})
          plant.commands()[e] = trimmed().u[e] + de;
        integrator->reinit(t, integrator->state());
      }
      integrator->advance_to(t + 0.01);
    }
    rhs = integrator->stats().rhs_evaluations;
    benchmark::DoNotOptimize(integrator->state());
  }
  state.counters["rhs_per_run"] = static_cast<double>(rhs);
  state.counters["real_time_factor"] =
      benchmark::Counter(300.0 * static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_OpenLoop300sIntegrator)
    ->ArgNames({"rtol_exp", "method"})
    ->ArgsProduct({{6, 8}, {0, 1, 2}})
    ->Unit(benchmark::kMillisecond);

// Issue 3's figure: the whole 300 s open-loop run of scenarios/nominal.yaml (light Dryden
// turbulence, Table 2 sensor noise, the HDF5 log), as `b747sim scenarios/nominal.yaml
// --set controller.kind=open_loop --set duration_s=300` flies it (the scenario goes on to 360 s;
// trim and log creation included) but without the
// scenario's classifier, with the scenario's integrator (CVODE Adams, per-state absolute
// tolerances, order <= 2: docs/closed-loop.md; arg 0 = 1) or
// Dormand–Prince at the same tolerances (arg 0 = 2).
void BM_OpenLoopFlight300s(benchmark::State& state) {
  const std::string method = state.range(0) == 2 ? "dopri5" : "adams";
  app::Scenario scenario = app::load_config<app::Scenario>(
      std::string(B747SIM_SOURCE_DIR) + "/scenarios/nominal.yaml",
      {"controller.kind=open_loop", "duration_s=300", "integrator.method=" + method});
  scenario.classifier.reset();  // issue 3's flight: plant, turbulence, sensors and log only
  app::RunOptions options;
  options.log_path = (std::filesystem::temp_directory_path() / "b747sim_plant_bench.h5").string();
  options.resolved_yaml = app::to_yaml(scenario);
  options.seed = scenario.seed;
  app::RunSummary run;
  for (auto _ : state) run = app::fly(scenario, options);
  std::filesystem::remove(options.log_path);
  if (run.status != app::RunStatus::completed) state.SkipWithError(run.message.c_str());
  state.counters["rhs_per_tick"] = static_cast<double>(run.integrator.rhs_evaluations) / 30000.0;
  state.counters["steps_per_tick"] = static_cast<double>(run.integrator.steps) / 30000.0;
  state.counters["error_test_failures_per_tick"] = static_cast<double>(run.integrator.error_test_failures) / 30000.0;
  state.counters["real_time_factor"] =
      benchmark::Counter(300.0 * static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_OpenLoopFlight300s)->ArgName("method")->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond);

void BM_Trim(benchmark::State& state) {
  const Data d = make_data(model());
  for (auto _ : state) benchmark::DoNotOptimize(trim(model(), d, test::paper_condition()));
}
BENCHMARK(BM_Trim)->Unit(benchmark::kMicrosecond);

void BM_Linearize(benchmark::State& state) {
  const Data d = make_data(model());
  for (auto _ : state) benchmark::DoNotOptimize(linearize(model(), d, trimmed().x, trimmed().u));
}
BENCHMARK(BM_Linearize)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace b747::aircraft
BENCHMARK_MAIN();
