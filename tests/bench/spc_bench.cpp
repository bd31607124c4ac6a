// Per-step cost of the SPC at the paper's sizes (l = 7, p = 20, N_c = 5; m = 4, 7; N_p = 20, 50),
// by part: the eq. 17 update (Givens sweeps of the data column and the prior-floor fold, and the
// rank-one Ξ₀ updates they imply), Markov parameters + growth guard (refit), the free response,
// and the whole step. Also the
// recursive update against a batch Householder RQ of j = 1000 columns. docs/spc.md §4 has the
// figures and the command.
//
// Whole step, two loads:
//  - BM_SpcStep/m7/Np50 …: the SPC in closed loop on a stable 10-state plant (noise σ = 0.05,
//    reference steps of ±0.5 on output 1 every 100 samples, |u| ≤ 1, |Δu| ≤ 0.1). This is the
//    production use; only the step is timed, not the plant.
//  - BM_SpcStepSaturated/…: the old replay load: y is replayed from an open-loop recording, so it
//    does not respond to u. The QP then sits on 33–36 rate bounds that change every sample
//    (≈ 75 active-set changes at m = 7): a worst case for the QP, not an operating point.
// Counters: median_us / p90_us are per-step thread-CPU times, wall_median_us the same in wall time
// (the shared VM inflates wall time), qp_iterations the mean active-set changes per step.
#include <benchmark/benchmark.h>

#include <time.h>

#include <Eigen/QR>
#include <algorithm>
#include <chrono>
#include <string>
#include <vector>

#include "control/spc.h"
#include "../control/spc_test_plants.h"

namespace b747::control {
namespace {

using Eigen::MatrixXd;
using Eigen::VectorXd;

constexpr int kOutputs = 7, kPast = 20, kColumns = 1000;

SpcParams bench_params(int m, int np) {
  SpcParams params;
  params.past_horizon = kPast;
  params.prediction_horizon = np;
  params.control_horizon = 5;
  params.forgetting = 0.999;
  params.prior_floor = 0.1;
  params.growth_guard = true;
  params.output_weight = {1, 10, 0, 0.5, 0, 4, 0};
  params.input_weight.assign(m, 1e-3);
  params.input_rate_weight.assign(m, 1.0);
  return params;
}

struct Data {
  MatrixXd u, y;  // columns are samples
};

test::InnovationPlant bench_plant(int m, test::Normal& normal) {
  test::InnovationPlant plant = test::stable_plant(10, m, kOutputs, 0.9, 0.99, normal);
  plant.noise_std = 0.05;
  return plant;
}

// Open-loop identification data with a white input; `plant` is left at the end of it.
Data record(test::InnovationPlant& plant, test::Normal& normal, int samples) {
  const int m = plant.num_inputs();
  Data data{normal.matrix(m, samples), MatrixXd(kOutputs, samples)};
  for (int k = 0; k < samples; ++k) {
    const VectorXd e = plant.noise_std * normal.vector(kOutputs);
    data.y.col(k) = plant.output(e);
    plant.advance(data.u.col(k), e);
  }
  return data;
}

Data record(int m, int samples) {
  test::Normal normal(5u + static_cast<unsigned>(m));
  test::InnovationPlant plant = bench_plant(m, normal);
  return record(plant, normal, samples);
}

VectorXd window_at(const Data& data, int t, int m) {
  const int q = m + kOutputs;
  VectorXd w(kPast * q);
  for (int s = 0; s < kPast; ++s) {
    w.segment(s * q, m) = data.u.col(t - kPast + s);
    w.segment(s * q + m, kOutputs) = data.y.col(t - kPast + s);
  }
  return w;
}

// A predictor initialised from j = 1000 columns plus the windows of the following samples.
struct PredictorSetup {
  PredictorSetup(int m, int np, int extra)
      : data(record(m, kColumns + kPast + extra)), predictor(m, kOutputs, bench_params(m, np)) {
    predictor.initialise(data.u.leftCols(kColumns + kPast), data.y.leftCols(kColumns + kPast));
    for (int k = 0; k < extra; ++k) windows.push_back(window_at(data, kColumns + kPast + k, m));
  }
  Data data;
  SpcPredictor predictor;
  std::vector<VectorXd> windows;
};

Spc make_spc(int m, int np, const Data& identification) {
  SpcOperatingPoint op{std::vector<double>(m, 0.0), std::vector<double>(m, 1.0),
                       std::vector<double>(kOutputs, 0.0), std::vector<double>(kOutputs, 1.0)};
  Spc spc(m, kOutputs, bench_params(m, np), op);
  spc.initialise(identification.u, identification.y);
  const VectorXd limit = VectorXd::Constant(m, 1.0), rate = VectorXd::Constant(m, 0.1);
  spc.set_input_limits(-limit, limit, -rate, rate);
  return spc;
}

double thread_cpu_us() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return 1e6 * static_cast<double>(ts.tv_sec) + 1e-3 * static_cast<double>(ts.tv_nsec);
}

double quantile(std::vector<double>& v, double f) {
  const auto k = static_cast<std::ptrdiff_t>(f * static_cast<double>(v.size() - 1));
  std::nth_element(v.begin(), v.begin() + k, v.end());
  return v[static_cast<std::size_t>(k)];
}

// Times `step()` (which returns after one Spc::step) per iteration, in thread-CPU time.
template <class Step>
void time_steps(benchmark::State& state, const Spc& spc, Step step) {
  std::vector<double> cpu_us, wall_us;
  cpu_us.reserve(1 << 16);
  wall_us.reserve(1 << 16);
  long iterations = 0;
  for (auto _ : state) {
    const double cpu0 = thread_cpu_us();
    const auto wall0 = std::chrono::steady_clock::now();
    step();
    const auto wall1 = std::chrono::steady_clock::now();
    const double cpu = thread_cpu_us() - cpu0;
    state.SetIterationTime(1e-6 * cpu);
    if (cpu_us.size() < cpu_us.capacity()) {
      cpu_us.push_back(cpu);
      wall_us.push_back(std::chrono::duration<double, std::micro>(wall1 - wall0).count());
    }
    iterations += spc.report().qp_iterations;
  }
  state.counters["median_us"] = quantile(cpu_us, 0.5);
  state.counters["p90_us"] = quantile(cpu_us, 0.9);
  state.counters["wall_median_us"] = quantile(wall_us, 0.5);
  state.counters["qp_iterations"] =
      static_cast<double>(iterations) / static_cast<double>(state.iterations());
}

// The whole 10 Hz step in closed loop: innovation, update, refit, free response, QP set-up and
// solve. The plant runs between the timed steps. With output_bounds every output is softly
// bounded at ±10 (the references are ±0.5: the bounds are not reached, their rows only cost), as the flight
// configurations bound every output: the QP then carries 2·N_p·l more rows.
void BM_SpcStep(benchmark::State& state, int m, int np, bool output_bounds) {
  test::Normal normal(5u + static_cast<unsigned>(m));
  test::InnovationPlant plant = bench_plant(m, normal);
  const Data data = record(plant, normal, kColumns + kPast);
  Spc spc = make_spc(m, np, data);
  if (output_bounds) spc.set_output_limits(VectorXd::Constant(kOutputs, -10.0), VectorXd::Constant(kOutputs, 10.0));
  VectorXd r = VectorXd::Zero(kOutputs), e = VectorXd::Zero(kOutputs), u = VectorXd::Zero(m);
  long k = 0;
  time_steps(state, spc, [&] {
    r(1) = (k++ / 100) % 2 == 0 ? 0.5 : -0.5;
    e = plant.noise_std * normal.vector(kOutputs);
    const VectorXd y = plant.output(e);
    u = spc.step(y, r);
    plant.advance(u, e);
  });
}

// The replayed (non-responding) outputs: the QP's worst case, see the header.
void BM_SpcStepSaturated(benchmark::State& state, int m, int np) {
  const int extra = 2000;
  const Data data = record(m, kColumns + kPast + extra);
  Spc spc = make_spc(m, np, Data{data.u.leftCols(kColumns + kPast), data.y.leftCols(kColumns + kPast)});
  VectorXd r = VectorXd::Zero(kOutputs);
  r(1) = 0.5;
  long k = 0;
  time_steps(state, spc, [&] {
    const int t = kColumns + kPast + static_cast<int>(k++ % extra);
    benchmark::DoNotOptimize(spc.step(data.y.col(t), r).data());
  });
}

void BM_SpcGivensUpdate(benchmark::State& state) {
  const int m = static_cast<int>(state.range(0));
  PredictorSetup setup(m, 20, 512);
  size_t k = 0;
  for (auto _ : state) {
    const size_t i = k++ % setup.windows.size();
    setup.predictor.absorb(setup.windows[i], setup.data.y.col(kColumns + kPast + static_cast<int>(i)));
    benchmark::ClobberMemory();
  }
  state.SetLabel("n = " + std::to_string(setup.predictor.factor_size()) + ", with prior-floor fold and Ξ₀");
}

void BM_SpcRefit(benchmark::State& state) {  // Markov parameters + growth guard
  const int m = static_cast<int>(state.range(0)), np = static_cast<int>(state.range(1));
  PredictorSetup setup(m, np, 1);
  for (auto _ : state) {
    benchmark::DoNotOptimize(setup.predictor.refit());
    benchmark::ClobberMemory();
  }
}

void BM_SpcFreeResponse(benchmark::State& state) {
  const int m = static_cast<int>(state.range(0)), np = static_cast<int>(state.range(1));
  PredictorSetup setup(m, np, 1);
  VectorXd y_free(np * kOutputs);
  for (auto _ : state) {
    setup.predictor.free_response(setup.windows[0], y_free);
    benchmark::DoNotOptimize(y_free.data());
  }
}

// Eq. 17 against recomputing the batch RQ (eq. 11) of j = 1000 columns every sample.
void BM_SpcBatchRq(benchmark::State& state) {
  const int m = static_cast<int>(state.range(0));
  PredictorSetup setup(m, 20, 1);
  const int n = setup.predictor.factor_size();
  MatrixXd Mt(kColumns, n);
  for (int k = 0; k < kColumns; ++k) {
    Mt.row(k).head(n - kOutputs) = window_at(setup.data, k + kPast, m).transpose();
    Mt.row(k).tail(kOutputs) = setup.data.y.col(k + kPast).transpose();
  }
  Eigen::HouseholderQR<MatrixXd> qr(kColumns, n);
  for (auto _ : state) {
    qr.compute(Mt);
    benchmark::DoNotOptimize(qr.matrixQR().data());
  }
}

void part_sizes(benchmark::internal::Benchmark* b) {
  for (int m : {4, 7})
    for (int np : {20, 50}) b->Args({m, np});
  b->ArgNames({"m", "Np"});
}

BENCHMARK(BM_SpcGivensUpdate)->Arg(4)->Arg(7)->ArgName("m")->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_SpcRefit)->Apply(part_sizes)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_SpcFreeResponse)->Apply(part_sizes)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_SpcBatchRq)->Arg(4)->Arg(7)->ArgName("m")->Unit(benchmark::kMicrosecond);

// Whole-step benchmarks named by size: BM_SpcStep/m7/Np50 etc.
const bool kStepsRegistered = [] {
  for (int m : {4, 7})
    for (int np : {20, 50}) {
      const std::string size = "/m" + std::to_string(m) + "/Np" + std::to_string(np);
      benchmark::RegisterBenchmark(("BM_SpcStep" + size).c_str(), BM_SpcStep, m, np, false)
          ->UseManualTime()
          ->Unit(benchmark::kMicrosecond);
      benchmark::RegisterBenchmark(("BM_SpcStepOutputBounds" + size).c_str(), BM_SpcStep, m, np, true)
          ->UseManualTime()
          ->Unit(benchmark::kMicrosecond);
      benchmark::RegisterBenchmark(("BM_SpcStepSaturated" + size).c_str(), BM_SpcStepSaturated, m, np)
          ->UseManualTime()
          ->Unit(benchmark::kMicrosecond);
    }
  return true;
}();

}  // namespace
}  // namespace b747::control

BENCHMARK_MAIN();
