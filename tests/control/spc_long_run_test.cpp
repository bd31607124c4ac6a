// Long-run robustness (the slowest SPC test, a few seconds): 20-minute constant-reference holds
// at 10 Hz on an LTI plant with a weakly visible input (like thrust → airspeed) and noise on the
// outputs, over 8 seeds. The recommended settings must keep the Markov-parameter error bounded
// and every run inside a two-sided envelope; the paper's literal settings are run too and their
// outcome is recorded (docs/spc.md reports both), not asserted away.
#include <gtest/gtest.h>

#include <algorithm>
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

struct RunResult {
  bool left_envelope = false;
  double first_exit_s = 0.0;
  double max_markov_error = 0.0;  // relative, weak-input column, sampled every 100 s
  double final_markov_error = 0.0;
};

double weak_column_error(const Spc& spc, const MatrixXd& h_true) {
  const auto& h = spc.predictor().markov();
  const Eigen::Index rows = std::min(h.rows(), h_true.rows());
  return (h.col(1).head(rows) - h_true.col(1).head(rows)).norm() / h_true.col(1).head(rows).norm();
}

RunResult hold(const SpcParams& params, std::uint64_t seed) {
  test::InnovationPlant plant = weak_input_plant();
  test::Normal normal(seed);
  const SpcOperatingPoint op{{0.0, 0.0}, {1.0, 1.0}, {0.0, 0.0}, {1.0, 1.0}};
  Spc spc(2, 2, params, op);
  const MatrixXd h_true = plant.markov(params.prediction_horizon);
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
  const VectorXd r = VectorXd::Zero(2);
  RunResult result;
  for (int k = 0; k < kHoldSamples; ++k) {
    const VectorXd e = plant.noise_std * normal.vector(2);
    const VectorXd y = plant.output(e);
    if (!(y.cwiseAbs().maxCoeff() <= kEnvelope) && !result.left_envelope) {
      result.left_envelope = true;
      result.first_exit_s = 0.1 * k;
    }
    plant.advance(spc.step(y, r), e);
    if ((k + 1) % 1000 == 0) result.max_markov_error = std::max(result.max_markov_error, weak_column_error(spc, h_true));
  }
  result.final_markov_error = weak_column_error(spc, h_true);
  return result;
}

std::string summary(const RunResult (&runs)[kSeeds]) {
  int exits = 0;
  double worst = 0.0;
  std::ostringstream times;
  for (const auto& run : runs) {
    exits += run.left_envelope ? 1 : 0;
    worst = std::max(worst, run.max_markov_error);
    if (run.left_envelope) times << ' ' << static_cast<int>(run.first_exit_s) << " s";
  }
  std::ostringstream text;
  text << exits << '/' << kSeeds << " runs out of envelope (first exits:" << times.str()
       << "), worst weak-input Markov error " << worst;
  return text.str();
}

TEST(SpcLongRun, RecommendedSettingsHoldTwentyMinutesOnEverySeed) {
  RunResult runs[kSeeds];
  for (int s = 0; s < kSeeds; ++s) runs[s] = hold(recommended_params(), 1000u + static_cast<unsigned>(s));
  const std::string text = summary(runs);
  RecordProperty("recommended", text);
  std::printf("[ SpcLongRun ] recommended settings: %s\n", text.c_str());
  for (int s = 0; s < kSeeds; ++s) {
    EXPECT_FALSE(runs[s].left_envelope) << "seed " << s;
    EXPECT_LT(runs[s].max_markov_error, 1.0) << "seed " << s;
  }
}

TEST(SpcLongRun, PaperLiteralSettingsAreRunAndReported) {
  RunResult runs[kSeeds];
  for (int s = 0; s < kSeeds; ++s) runs[s] = hold(paper_params(), 1000u + static_cast<unsigned>(s));
  const std::string text = summary(runs);
  RecordProperty("paper_literal", text);
  std::printf("[ SpcLongRun ] paper literal settings: %s\n", text.c_str());
  int finished = 0;
  for (const auto& run : runs) finished += std::isfinite(run.final_markov_error) ? 1 : 0;
  EXPECT_EQ(finished, kSeeds);  // every run completes; the outcome itself is reported
}

}  // namespace
}  // namespace b747::control
