// DenseQp solve times on SPC-shaped problems (docs/qp.md has the figures and the command).
//
// Mpc: the condensed MPC of a random stable 7-output plant, N_c = 5, N_p = 20, hard u and Δu
// bounds, soft output bounds with one slack: 4 inputs → n = 21, 361 rows; 7 inputs → n = 36,
// 421 rows. A 400-step closed loop (reference changes every 40 steps) is recorded once and
// then replayed forwards and backwards, so that consecutive solves are always neighbouring
// MPC steps: Warm is the production use, Cold the same problems from an empty active set, and
// WarmMirrored the warm solves with the lower output bounds passed as mirrors (QpMirror), as
// the SPC passes them.
// Random: generic random problems (many active rows), a harder case than the MPC.
// Counters: per-solve median and maximum in µs, mean active-set changes and active-set size.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <vector>

#include "../control/qp_test_problems.h"
#include "control/qp.h"

namespace b747::control {
namespace {

using qp_test::Qp;

struct Recording {
  Qp shared;                       // H, A fixed along the loop
  QpMirror mirror;                 // the lower output bounds, as mirrors of the upper ones
  std::vector<Eigen::VectorXd> g, b;
};

Recording record_mpc(int inputs, qp_test::MpcSequence::Rows rows) {
  qp_test::MpcSequence mpc(inputs, 2024u + static_cast<unsigned>(inputs), rows);
  Recording rec;
  rec.shared = mpc.qp();
  if (rows == qp_test::MpcSequence::Rows::mirrored_last) rec.mirror = mpc.mirror();
  DenseQp solver(mpc.num_variables(), mpc.num_constraints());
  for (int step = 1; step <= 400; ++step) {
    rec.g.push_back(mpc.qp().g);
    rec.b.push_back(mpc.qp().b);
    solver.solve(mpc.qp().H, mpc.qp().g, mpc.qp().A, mpc.qp().b);
    mpc.advance(solver.solution(), step);
  }
  return rec;
}

// The written-out problems keep the slack row last, as the figures in docs/qp.md were measured.
const Recording& mpc_recording(int inputs, bool mirrored) {
  using Rows = qp_test::MpcSequence::Rows;
  static const Recording four = record_mpc(4, Rows::slack_last), seven = record_mpc(7, Rows::slack_last);
  static const Recording four_m = record_mpc(4, Rows::mirrored_last), seven_m = record_mpc(7, Rows::mirrored_last);
  if (mirrored) return inputs == 4 ? four_m : seven_m;
  return inputs == 4 ? four : seven;
}

// Runs `solve_one(k)` for k along a forward-backward sweep of `count` problems and sets counters.
template <class SolveOne>
void run_sweep(benchmark::State& state, int count, DenseQp& solver, SolveOne solve_one) {
  std::vector<double> times_us;
  times_us.reserve(1 << 16);
  long changes = 0, active = 0, solves = 0, failures = 0;
  int k = 0, direction = 1;
  for (auto _ : state) {
    const auto start = std::chrono::steady_clock::now();
    const QpStatus status = solve_one(k);
    const auto stop = std::chrono::steady_clock::now();
    benchmark::DoNotOptimize(solver.solution().data());
    if (times_us.size() < times_us.capacity()) {
      times_us.push_back(std::chrono::duration<double, std::micro>(stop - start).count());
    }
    failures += status != QpStatus::solved;
    changes += solver.iterations();
    active += solver.active_set_size();
    ++solves;
    if (k + direction < 0 || k + direction >= count) direction = -direction;
    k += direction;
  }
  std::sort(times_us.begin(), times_us.end());
  state.counters["median_us"] = times_us[times_us.size() / 2];
  state.counters["max_us"] = times_us.back();
  state.counters["changes"] = double(changes) / double(solves);
  state.counters["active"] = double(active) / double(solves);
  state.counters["failures"] = double(failures);
}

void BM_QpMpc(benchmark::State& state, bool warm, bool mirrored) {
  const Recording& rec = mpc_recording(static_cast<int>(state.range(0)), mirrored);
  const Qp& qp = rec.shared;
  const QpMirror mirror = rec.mirror;
  const auto A = qp.A.topRows(qp.A.rows() - mirror.rows);
  DenseQp solver(static_cast<int>(qp.H.rows()), static_cast<int>(qp.A.rows()),
                 {.warm_start = warm}, mirror);
  run_sweep(state, static_cast<int>(rec.g.size()), solver,
            [&](int k) { return solver.solve(qp.H, rec.g[k], A, rec.b[k]); });
}

void BM_QpMpcWarm(benchmark::State& state) { BM_QpMpc(state, true, false); }
void BM_QpMpcCold(benchmark::State& state) { BM_QpMpc(state, false, false); }
void BM_QpMpcWarmMirrored(benchmark::State& state) { BM_QpMpc(state, true, true); }

void BM_QpRandomCold(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0)), m = static_cast<int>(state.range(1));
  qp_test::Random random(99);
  std::vector<Qp> problems;
  for (int k = 0; k < 64; ++k) problems.push_back(qp_test::random_feasible_qp(random, n, m));
  DenseQp solver(n, m, {.warm_start = false});
  run_sweep(state, 64, solver, [&](int k) {
    const Qp& qp = problems[k];
    return solver.solve(qp.H, qp.g, qp.A, qp.b);
  });
}

BENCHMARK(BM_QpMpcWarm)->Arg(4)->Arg(7)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_QpMpcCold)->Arg(4)->Arg(7)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_QpMpcWarmMirrored)->Arg(4)->Arg(7)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_QpRandomCold)->Args({20, 360})->Args({35, 420})->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace b747::control

BENCHMARK_MAIN();
