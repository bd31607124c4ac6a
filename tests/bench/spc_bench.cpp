// Per-step cost of the SPC at the paper's sizes (l = 7, p = 20, N_c = 5; m = 4, 7; N_p = 20, 50),
// by part: the eq. 17 Givens update (with the prior-floor fold), the Ξ₀ triangular solve, the
// Markov parameters, the free response, and the whole step (QP set-up and solve included). Also
// the recursive update against a batch Householder RQ of j = 1000 columns.
//   build/tests/bench/spc_bench --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <Eigen/QR>
#include <string>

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

Data record(int m, int samples) {
  test::Normal normal(5u + static_cast<unsigned>(m));
  test::InnovationPlant plant = test::stable_plant(10, m, kOutputs, 0.9, 0.99, normal);
  plant.noise_std = 0.05;
  Data data{normal.matrix(m, samples), MatrixXd(kOutputs, samples)};
  for (int k = 0; k < samples; ++k) {
    const VectorXd e = plant.noise_std * normal.vector(kOutputs);
    data.y.col(k) = plant.output(e);
    plant.advance(data.u.col(k), e);
  }
  return data;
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

void BM_SpcGivensUpdate(benchmark::State& state) {
  const int m = static_cast<int>(state.range(0));
  PredictorSetup setup(m, 20, 512);
  size_t k = 0;
  for (auto _ : state) {
    const size_t i = k++ % setup.windows.size();
    setup.predictor.absorb(setup.windows[i], setup.data.y.col(kColumns + kPast + static_cast<int>(i)));
    benchmark::ClobberMemory();
  }
  state.SetLabel("n = " + std::to_string(setup.predictor.factor_size()) + ", with prior-floor fold");
}

void BM_SpcXiSolve(benchmark::State& state) {  // refit at N_p = 1: the triangular solve alone
  const int m = static_cast<int>(state.range(0));
  PredictorSetup setup(m, 1, 1);
  for (auto _ : state) {
    benchmark::DoNotOptimize(setup.predictor.refit());
    benchmark::ClobberMemory();
  }
}

void BM_SpcRefit(benchmark::State& state) {  // Ξ₀ solve + Markov parameters + growth guard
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

// The whole 10 Hz step: innovation, update, refit, free response, QP set-up and solve.
void BM_SpcStep(benchmark::State& state) {
  const int m = static_cast<int>(state.range(0)), np = static_cast<int>(state.range(1));
  const int extra = 2000;
  const Data data = record(m, kColumns + kPast + extra);
  SpcOperatingPoint op{std::vector<double>(m, 0.0), std::vector<double>(m, 1.0),
                       std::vector<double>(kOutputs, 0.0), std::vector<double>(kOutputs, 1.0)};
  Spc spc(m, kOutputs, bench_params(m, np), op);
  spc.initialise(data.u.leftCols(kColumns + kPast), data.y.leftCols(kColumns + kPast));
  const VectorXd limit = VectorXd::Constant(m, 1.0), rate = VectorXd::Constant(m, 0.1);
  spc.set_input_limits(-limit, limit, -rate, rate);
  VectorXd r = VectorXd::Zero(kOutputs);
  r(1) = 0.5;
  long k = 0, iterations = 0;
  for (auto _ : state) {
    const int t = kColumns + kPast + static_cast<int>(k++ % extra);
    benchmark::DoNotOptimize(spc.step(data.y.col(t), r).data());
    iterations += spc.report().qp_iterations;
  }
  state.counters["qp_iterations"] = static_cast<double>(iterations) / static_cast<double>(k);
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

void step_sizes(benchmark::internal::Benchmark* b) {
  for (int m : {4, 7})
    for (int np : {20, 50}) b->Args({m, np});
  b->ArgNames({"m", "Np"});
}

BENCHMARK(BM_SpcGivensUpdate)->Arg(4)->Arg(7)->ArgName("m")->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_SpcXiSolve)->Arg(4)->Arg(7)->ArgName("m")->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_SpcRefit)->Apply(step_sizes)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_SpcFreeResponse)->Apply(step_sizes)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_SpcStep)->Apply(step_sizes)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_SpcBatchRq)->Arg(4)->Arg(7)->ArgName("m")->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace b747::control

BENCHMARK_MAIN();
