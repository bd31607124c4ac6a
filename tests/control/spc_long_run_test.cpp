// Long-run robustness (the slowest SPC test, a few seconds): 20-minute constant-reference holds
// at 10 Hz on an LTI plant with a weakly visible input (like thrust → airspeed) and noise on the
// outputs, over 8 seeds. The recommended settings must keep the Markov-parameter error bounded
// and every run inside a two-sided envelope; the paper's literal settings are run too and their
// outcome is recorded (docs/spc.md reports both), not asserted away. The prototype's guard
// findings (spc-prototype-findings.md §0, §5) are re-run here: the recommended settings without
// the prior floor, a ridge toward zero in its place, and a gain sign flip mid-hold with the floor.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <string>

#include "control/spc.h"
#include "spc_test_plants.h"

namespace b747::control {
namespace {

using Eigen::MatrixXd;
using Eigen::VectorXd;

constexpr int kSeeds = 8;
constexpr int kHoldSamples = 12000;  // 20 min at 10 Hz
constexpr double kEnvelope = 1.5;    // |y_i| bound of the two-sided envelope (noise σ = 0.1)

// Output 0 responds strongly to input 0 ("attitude"); output 1 ("airspeed") responds weakly and
// slowly to input 1 (0.02 per sample, pole 0.98) and is coupled to output 0; noise enters both.
test::InnovationPlant weak_input_plant() {
  test::InnovationPlant plant;
  plant.A.resize(2, 2);
  plant.A << 0.9, 0.0, -0.1, 0.98;
  plant.B.resize(2, 2);
  plant.B << 0.5, 0.0, 0.0, 0.02;
  plant.C = MatrixXd::Identity(2, 2);
  plant.K.resize(2, 2);
  plant.K << 0.2, 0.0, 0.0, 0.8;
  plant.x = VectorXd::Zero(2);
  plant.noise_std = 0.1;
  return plant;
}

SpcParams base_params() {
  SpcParams params;
  params.control_horizon = 5;
  params.output_weight = {1.0, 1.0};
  params.input_weight = {0.0, 0.0};
  params.input_rate_weight = {0.1, 1.0};
  return params;
}

SpcParams recommended_params() {  // spc-prototype-findings.md §5
  SpcParams params = base_params();
  params.past_horizon = 20;
  params.prediction_horizon = 50;
  params.forgetting = 0.999;
  params.prior_floor = 0.1;
  params.growth_guard = true;
  return params;
}

SpcParams paper_params() {  // Sec. V: p = f = N_p = 20, N_c = 5, λ = 0.995, no guards
  SpcParams params = base_params();
  params.past_horizon = 20;
  params.prediction_horizon = 20;
  params.forgetting = 0.995;
  params.growth_guard = false;
  return params;
}

// An abrupt plant change mid-hold: B(input, input) → factor·B(input, input) at sample `at`. From
// then on output 0's reference pulses ±kPulse, 10 s each side, as the prototype's fault runs kept
// manoeuvring after the fault: under a constant reference the closed loop carries too little
// information to re-learn (docs/spc.md §3).
struct GainChange {
  int input = -1;  // −1: no change
  int at = 0;
  double factor = -1.0;
};
constexpr double kPulse = 0.5;

// The changed column has re-adapted once its relative Markov error stays below this (it is 2 right
// after a sign flip; 0.66 is the worst the recommended settings reach in a fault-free hold).
constexpr double kReadaptThreshold = 0.5;

struct RunResult {
  bool left_envelope = false;
  double first_exit_s = 0.0;
  double max_markov_error = 0.0;  // relative, weak-input column, sampled every 100 s
  double final_markov_error = 0.0;
  double error_before_change = 0.0;  // changed column, against the pre-change truth
  int readapt_samples = -1;        // change to the last sample above kReadaptThreshold (+1)
  bool readapted = false;          // below the threshold at the end of the hold
};

double column_error(const Spc& spc, const MatrixXd& h_true, int input) {
  const auto& h = spc.predictor().markov();
  const Eigen::Index rows = std::min(h.rows(), h_true.rows());
  return (h.col(input).head(rows) - h_true.col(input).head(rows)).norm() / h_true.col(input).head(rows).norm();
}

double weak_column_error(const Spc& spc, const MatrixXd& h_true) { return column_error(spc, h_true, 1); }

RunResult hold(const SpcParams& params, std::uint64_t seed, GainChange change = {}) {
  test::InnovationPlant plant = weak_input_plant();
  test::Normal normal(seed);
  const SpcOperatingPoint op{{0.0, 0.0}, {1.0, 1.0}, {0.0, 0.0}, {1.0, 1.0}};
  Spc spc(2, 2, params, op);
  MatrixXd h_true = plant.markov(params.prediction_horizon);
  // 100 s of open-loop PRBS identification data (j = 1000 columns, as in the paper).
  const int j = 1000 + params.past_horizon;
  test::BinaryNoise prbs(2, 1.0, 10, seed + 1);
  MatrixXd U(2, j), Y(2, j);
  for (int k = 0; k < j; ++k) {
    const VectorXd e = plant.noise_std * normal.vector(2);
    Y.col(k) = plant.output(e);
    U.col(k) = prbs.next();
    plant.advance(U.col(k), e);
  }
  spc.initialise(U, Y);  // the closed loop starts from the operating point with a zero past
  plant.x.setZero();
  const VectorXd limit = VectorXd::Constant(2, 3.0), rate = VectorXd::Constant(2, 0.3);
  spc.set_input_limits(-limit, limit, -rate, rate);
  VectorXd r = VectorXd::Zero(2);
  RunResult result;
  int last_above = -1;
  for (int k = 0; k < kHoldSamples; ++k) {
    if (change.input >= 0 && k == change.at) {
      result.error_before_change = column_error(spc, h_true, change.input);
      plant.B(change.input, change.input) *= change.factor;
      h_true = plant.markov(params.prediction_horizon);
    }
    if (change.input >= 0 && k >= change.at) r(0) = ((k - change.at) / 100) % 2 == 0 ? kPulse : -kPulse;
    const VectorXd e = plant.noise_std * normal.vector(2);
    const VectorXd y = plant.output(e);
    if (!(y.cwiseAbs().maxCoeff() <= kEnvelope) && !result.left_envelope) {
      result.left_envelope = true;
      result.first_exit_s = 0.1 * k;
    }
    plant.advance(spc.step(y, r), e);
    if ((k + 1) % 1000 == 0) result.max_markov_error = std::max(result.max_markov_error, weak_column_error(spc, h_true));
    if (change.input >= 0 && k >= change.at && !(column_error(spc, h_true, change.input) < kReadaptThreshold)) last_above = k;
  }
  result.final_markov_error = weak_column_error(spc, h_true);
  if (change.input >= 0) {
    result.readapt_samples = last_above - change.at + 1;
    result.readapted = last_above < kHoldSamples - 1;
  }
  return result;
}

using Runs = std::array<RunResult, kSeeds>;

Runs hold_every_seed(const SpcParams& params) {
  Runs runs;
  for (int s = 0; s < kSeeds; ++s) runs[static_cast<std::size_t>(s)] = hold(params, 1000u + static_cast<unsigned>(s));
  return runs;
}

// Shared by the tests that compare a guard variant with the recommended settings.
const Runs& recommended_runs() {
  static const Runs runs = hold_every_seed(recommended_params());
  return runs;
}

double worst_error(const Runs& runs) {
  double worst = 0.0;
  for (const auto& run : runs) worst = std::max(worst, run.max_markov_error);
  return worst;
}

int exits(const Runs& runs) {
  int count = 0;
  for (const auto& run : runs) count += run.left_envelope ? 1 : 0;
  return count;
}

std::string per_seed_errors(const Runs& runs) {
  std::ostringstream text;
  text.precision(3);
  for (const auto& run : runs) text << ' ' << run.max_markov_error;
  return text.str();
}

std::string summary(const Runs& runs) {
  std::ostringstream times;
  for (const auto& run : runs)
    if (run.left_envelope) times << ' ' << static_cast<int>(run.first_exit_s) << " s";
  std::ostringstream text;
  text << exits(runs) << '/' << kSeeds << " runs out of envelope (first exits:" << times.str()
       << "), worst weak-input Markov error " << worst_error(runs);
  return text.str();
}

TEST(SpcLongRun, RecommendedSettingsHoldTwentyMinutesOnEverySeed) {
  const Runs& runs = recommended_runs();
  const std::string text = summary(runs);
  RecordProperty("recommended", text);
  std::printf("[ SpcLongRun ] recommended settings: %s\n", text.c_str());
  for (int s = 0; s < kSeeds; ++s) {
    EXPECT_FALSE(runs[static_cast<std::size_t>(s)].left_envelope) << "seed " << s;
    EXPECT_LT(runs[static_cast<std::size_t>(s)].max_markov_error, 1.0) << "seed " << s;
  }
}

TEST(SpcLongRun, PaperLiteralSettingsAreRunAndReported) {
  const Runs runs = hold_every_seed(paper_params());
  const std::string text = summary(runs);
  RecordProperty("paper_literal", text);
  std::printf("[ SpcLongRun ] paper literal settings: %s\n", text.c_str());
  int finished = 0;
  for (const auto& run : runs) finished += std::isfinite(run.final_markov_error) ? 1 : 0;
  EXPECT_EQ(finished, kSeeds);  // every run completes; the outcome itself is reported
}

// Finding: plain λ = 0.999 drifts in long holds, the prior floor keeps the Markov error flat.
TEST(SpcLongRun, WithoutThePriorFloorTheRecommendedSettingsDrift) {
  SpcParams params = recommended_params();
  params.prior_floor = 0.0;
  const Runs runs = hold_every_seed(params);
  const Runs& floored = recommended_runs();
  const std::string text = summary(runs);
  RecordProperty("no_prior_floor", text);
  std::printf("[ SpcLongRun ] recommended without prior floor: %s\n", text.c_str());
  std::printf("[ SpcLongRun ] worst error per seed, floor 0.1:%s; no floor:%s\n", per_seed_errors(floored).c_str(),
              per_seed_errors(runs).c_str());
  for (std::size_t s = 0; s < runs.size(); ++s)
    EXPECT_GT(runs[s].max_markov_error, 10.0 * floored[s].max_markov_error) << "seed " << s;
}

// Finding: a ridge toward zero does not do the floor's job (the prototype also saw more envelope
// exits; that part is recorded, not asserted: docs/spc.md §3).
TEST(SpcLongRun, RidgeTowardZeroInPlaceOfThePriorFloorDrifts) {
  SpcParams params = recommended_params();
  params.prior_floor = 0.0;
  params.ridge = 0.01;  // the prototype's smallest harmful δ
  const Runs runs = hold_every_seed(params);
  const Runs& floored = recommended_runs();
  const std::string text = summary(runs);
  RecordProperty("ridge", text);
  std::printf("[ SpcLongRun ] recommended, ridge 0.01 instead of the prior floor: %s\n", text.c_str());
  std::printf("[ SpcLongRun ] worst error per seed, ridge:%s\n", per_seed_errors(runs).c_str());
  for (std::size_t s = 0; s < runs.size(); ++s)
    EXPECT_GT(runs[s].max_markov_error, 10.0 * floored[s].max_markov_error) << "seed " << s;
}

// Finding: with the floor the predictor still re-adapts after a fault (17 s on the 747). Here:
// the weak input's gain flips sign at 5 min, the reference then pulses; 2 seeds.
TEST(SpcLongRun, WithThePriorFloorReadaptsToAWeakInputSignFlip) {
  constexpr int kReadaptBound = 3000;  // samples (300 s); measured 514 and 2107
  for (unsigned s = 0; s < 2; ++s) {
    const RunResult run = hold(recommended_params(), 1000u + s, {1, 3000, -1.0});
    std::printf("[ SpcLongRun ] weak-input sign flip, seed %u: error %.3f before, re-adapted (error < %.1f for good) "
                "after %d samples; %s envelope\n",
                s, run.error_before_change, kReadaptThreshold, run.readapt_samples, run.left_envelope ? "left the" : "inside the");
    EXPECT_TRUE(run.readapted) << "seed " << s;
    EXPECT_LE(run.readapt_samples, kReadaptBound) << "seed " << s;
    EXPECT_FALSE(run.left_envelope) << "seed " << s;
  }
}

}  // namespace
}  // namespace b747::control
