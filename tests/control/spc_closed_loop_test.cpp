// SPC in closed loop on LTI plants: offset-free step tracking, hard input/rate bounds, soft
// output bounds, limits shrunk at run time, and re-adaptation after abrupt plant changes.
#include "control/spc.h"

#include <gtest/gtest.h>

#include <Eigen/LU>
#include <Eigen/SVD>

#include <algorithm>
#include <cmath>
#include <functional>
#include <vector>

#include "spc_test_plants.h"

namespace b747::control {
namespace {

using Eigen::MatrixXd;
using Eigen::VectorXd;
using test::InnovationPlant;
using test::Normal;

constexpr int kInputs = 3, kOutputs = 3;
// Documented re-adaptation bound (docs/spc.md): samples after an abrupt plant change until the
// tracking error stays below threshold, with adaptation_params() (10 Hz: 20 s).
constexpr int kRecoverySamples = 200;

SpcParams loop_params() {
  SpcParams params;
  params.past_horizon = 10;
  params.prediction_horizon = 20;
  params.control_horizon = 5;
  params.forgetting = 0.995;
  params.output_weight = {1.0, 1.0, 0.0};  // the third output is only watched
  params.input_weight = {0.0, 0.0, 0.0};
  params.input_rate_weight = {0.05, 0.05, 0.05};
  return params;
}

// Faster forgetting for the re-adaptation tests: in closed loop the only excitation is the
// noise and the reference steps, so the time to overturn the pre-change data scales like
// ln(old/new information)/(1 − λ); p = 5 keeps 1/(1 − λ) = 50 > p(m + l) = 30 regressors.
SpcParams adaptation_params() {
  SpcParams params = loop_params();
  params.past_horizon = 5;
  params.forgetting = 0.98;
  return params;
}

// A stable 3×3 plant, 5 states, whose tracked outputs can be steered by any two inputs.
InnovationPlant loop_plant(double noise_std) {
  Normal normal(1234);
  for (;;) {
    InnovationPlant plant = test::stable_plant(5, kInputs, kOutputs, 0.85, 0.8, normal);
    plant.noise_std = noise_std;
    const MatrixXd I = MatrixXd::Identity(5, 5);
    const MatrixXd dc = (plant.C * (I - plant.A).inverse() * plant.B).topRows(2);
    bool ok = true;
    for (int dropped = 0; dropped < kInputs; ++dropped) {
      MatrixXd pair(2, 2);
      for (int i = 0, c = 0; i < kInputs; ++i)
        if (i != dropped) pair.col(c++) = dc.col(i);
      const Eigen::JacobiSVD<MatrixXd> svd(pair);
      ok = ok && svd.singularValues()(1) > 0.3 * svd.singularValues()(0) && svd.singularValues()(1) > 0.5;
    }
    if (ok) return plant;
  }
}

// Physical plant around an operating point: input u − u0, output y0 + C x + e.
struct Loop {
  InnovationPlant plant;
  VectorXd u0, y0;
  Normal noise{99};
  Spc spc;

  Loop(const InnovationPlant& p, const SpcParams& params)
      : plant(p), u0(VectorXd::LinSpaced(kInputs, 0.5, 1.5)), y0(VectorXd::LinSpaced(kOutputs, -2.0, 3.0)),
        spc(kInputs, kOutputs, params, operating_point()) {
    identify(600 + params.past_horizon);
  }
  SpcOperatingPoint operating_point() const {
    SpcOperatingPoint op;
    op.u0.assign(u0.data(), u0.data() + kInputs);
    op.y0.assign(y0.data(), y0.data() + kOutputs);
    op.u_scale.assign(kInputs, 1.0);
    op.y_scale.assign(kOutputs, 2.0);
    return op;
  }
  VectorXd measure() {
    e = plant.noise_std * noise.vector(kOutputs);
    return y0 + plant.output(e);
  }
  void apply(const VectorXd& u) { plant.advance(u - u0, e); }
  void identify(int samples) {
    test::BinaryNoise prbs(kInputs, 1.0, 5, 7);
    MatrixXd U(kInputs, samples), Y(kOutputs, samples);
    for (int k = 0; k < samples; ++k) {
      Y.col(k) = measure();
      U.col(k) = u0 + prbs.next();
      apply(U.col(k));
    }
    spc.initialise(U, Y);
  }
  VectorXd e = VectorXd::Zero(kOutputs);
};

VectorXd reference(double r0, double r1) {
  VectorXd r(kOutputs);
  r << r0, r1, 0.0;
  return r;
}

TEST(SpcClosedLoop, TracksStepsWithoutSteadyStateError) {
  Loop loop(loop_plant(0.01), loop_params());
  const VectorXd targets[] = {reference(1.0, -0.5), reference(-0.8, 0.7), reference(0.3, 1.2)};
  for (const VectorXd& r_dev : targets) {
    const VectorXd r = loop.y0 + r_dev;
    VectorXd error_sum = VectorXd::Zero(2);
    for (int k = 0; k < 150; ++k) {
      const VectorXd y = loop.measure();
      if (k >= 100) error_sum += (y - r).head(2);
      loop.apply(loop.spc.step(y, r));
      ASSERT_EQ(loop.spc.report().status, SpcStatus::solved);
    }
    // The mean error over the last 50 samples is at the noise level (σ = 0.01 → σ/√50 ≈ 0.0014).
    EXPECT_LT((error_sum / 50.0).cwiseAbs().maxCoeff(), 0.006) << r_dev.transpose();
  }
  EXPECT_EQ(loop.spc.health().qp_failures, 0);
  EXPECT_GT(loop.spc.health().updates, 400);
}

TEST(SpcClosedLoop, RespectsInputRateAndSoftOutputBounds) {
  Loop loop(loop_plant(0.01), loop_params());
  const VectorXd u_min = loop.u0.array() - 0.6, u_max = loop.u0.array() + 0.6;
  const VectorXd rate = VectorXd::Constant(kInputs, 0.05);
  loop.spc.set_input_limits(u_min, u_max, -rate, rate);
  // Output 0 is asked for 1.0 but softly bounded to 0.5: the bound wins, exactly (exact penalty).
  VectorXd y_min = VectorXd::Constant(kOutputs, -INFINITY), y_max = VectorXd::Constant(kOutputs, INFINITY);
  y_max(0) = loop.y0(0) + 0.5;
  loop.spc.set_output_limits(y_min, y_max);
  const VectorXd r = loop.y0 + reference(1.0, -0.3);
  VectorXd u_last = loop.u0, y_sum = VectorXd::Zero(kOutputs);
  int saturated_steps = 0;
  for (int k = 0; k < 300; ++k) {
    const VectorXd y = loop.measure();
    const VectorXd u = loop.spc.step(y, r);
    ASSERT_EQ(loop.spc.report().status, SpcStatus::solved);
    EXPECT_TRUE((u.array() >= u_min.array() - 1e-8).all() && (u.array() <= u_max.array() + 1e-8).all()) << k;
    EXPECT_LE((u - u_last).cwiseAbs().maxCoeff(), 0.05 + 1e-8) << k;
    if ((u - u_last).cwiseAbs().maxCoeff() > 0.05 - 1e-8) ++saturated_steps;
    if (k >= 200) y_sum += y;
    u_last = u;
    loop.apply(u);
  }
  EXPECT_GT(saturated_steps, 0);  // the rate bound was active, not merely slack
  const VectorXd y_mean = y_sum / 100.0;
  EXPECT_NEAR(y_mean(0), y_max(0), 0.01);
  EXPECT_LT(loop.spc.report().slack, 1e-6);
  EXPECT_NEAR(y_mean(1), r(1), 0.01);  // the other output still tracks
}

// Every output softly bounded, the references beyond the bounds: the plan keeps every bound at
// every horizon step up to the slack (the QP's output rows are G's, written by columns).
TEST(SpcClosedLoop, ThePlanKeepsEveryOutputBoundUpToTheSlack) {
  Loop loop(loop_plant(0.01), loop_params());
  const VectorXd rate = VectorXd::Constant(kInputs, 0.05);
  loop.spc.set_input_limits(loop.u0.array() - 0.6, loop.u0.array() + 0.6, -rate, rate);
  const VectorXd y_min = loop.y0.array() - 0.45, y_max = loop.y0.array() + 0.45;
  loop.spc.set_output_limits(y_min, y_max);
  const int np = loop_params().prediction_horizon;
  int slack_steps = 0, on_bound_steps = 0;
  for (int k = 0; k < 400; ++k) {
    const VectorXd r = loop.y0 + reference(k % 100 < 50 ? 1.0 : -1.0, -0.3);
    const VectorXd y = loop.measure();
    loop.apply(loop.spc.step(y, r));
    const SpcStepReport& report = loop.spc.report();
    ASSERT_EQ(report.status, SpcStatus::solved) << k;
    if (report.slack > 1e-9) ++slack_steps;
    const double allowed = 2.0 * report.slack + 1e-8;  // slack in scaled units, y_scale 2
    const VectorXd plan = loop.spc.predicted_outputs();
    double closest = INFINITY;
    for (int s = 0; s < np; ++s) {
      const VectorXd y_s = plan.segment(s * kOutputs, kOutputs);
      EXPECT_LE((y_s - y_max).maxCoeff(), allowed) << "step " << k << ", horizon " << s;
      EXPECT_LE((y_min - y_s).maxCoeff(), allowed) << "step " << k << ", horizon " << s;
      const double to_max = (y_max - y_s).minCoeff(), to_min = (y_s - y_min).minCoeff();
      closest = std::min(closest, std::min(to_max, to_min));
    }
    if (closest < 1e-6) ++on_bound_steps;
  }
  EXPECT_GT(on_bound_steps, 100);  // the bounds shaped the plan, not merely allowed it
  EXPECT_GT(slack_steps, 0);
}

// An infinite bound adds no QP rows, a finite one that never binds adds rows that change nothing:
// the two loops must fly the same inputs, and the one-sided bound must still shape the plan.
TEST(SpcClosedLoop, InfiniteOutputBoundsActLikeBoundsThatNeverBind) {
  Loop with_inf(loop_plant(0.01), loop_params()), with_far(loop_plant(0.01), loop_params());
  const VectorXd rate = VectorXd::Constant(kInputs, 0.05);
  VectorXd y_min(kOutputs), y_max(kOutputs);
  // output 0 not bounded, output 1 below only (its reference is under the bound), output 2 on
  // both sides: the QP's bounded outputs are 1 and 2, and must be matched to their bounds
  y_min << -INFINITY, with_inf.y0(1) - 0.2, with_inf.y0(2) - 5.0;
  y_max << INFINITY, INFINITY, with_inf.y0(2) + 5.0;
  const VectorXd far = VectorXd::Constant(kOutputs, 1e6);
  for (Loop* loop : {&with_inf, &with_far})
    loop->spc.set_input_limits(loop->u0.array() - 0.6, loop->u0.array() + 0.6, -rate, rate);
  with_inf.spc.set_output_limits(y_min, y_max);
  with_far.spc.set_output_limits(y_min.cwiseMax(-far), y_max.cwiseMin(far));
  int on_bound_steps = 0;
  for (int k = 0; k < 300; ++k) {
    const VectorXd r = with_inf.y0 + reference(k % 100 < 50 ? 1.0 : -1.0, -0.3);
    const VectorXd u_inf = with_inf.spc.step(with_inf.measure(), r);
    const VectorXd u_far = with_far.spc.step(with_far.measure(), r);
    ASSERT_EQ(with_inf.spc.report().status, SpcStatus::solved) << k;
    ASSERT_LT((u_inf - u_far).cwiseAbs().maxCoeff(), 1e-9) << k;
    with_inf.apply(u_inf);
    with_far.apply(u_far);
    const VectorXd plan = with_inf.spc.predicted_outputs();
    double closest = INFINITY;
    for (int s = 0; s < loop_params().prediction_horizon; ++s)
      closest = std::min(closest, plan(s * kOutputs + 1) - y_min(1));
    if (closest < 1e-6) ++on_bound_steps;
  }
  EXPECT_GT(on_bound_steps, 50);
}

// Output 0 is far above a bound set at run time, which the rate limits cannot reach within the
// horizon's first steps, and output 1's reference lies above its own bound. With one slack for
// all bounds, output 0's violation lets output 1 pass its bound at no cost; with a slack per
// output (slack_per_output), output 1 keeps its bound.
TEST(SpcClosedLoop, APerOutputSlackKeepsTheOtherBoundsWhenOneCannotBeKept) {
  for (const bool per_output : {false, true}) {
    SCOPED_TRACE(per_output ? "a slack per output" : "one slack");
    SpcParams params = loop_params();
    params.slack_per_output = per_output;
    Loop loop(loop_plant(0.01), params);
    const VectorXd rate = VectorXd::Constant(kInputs, 0.05);
    loop.spc.set_input_limits(loop.u0.array() - 2.0, loop.u0.array() + 2.0, -rate, rate);
    for (int k = 0; k < 150; ++k) loop.apply(loop.spc.step(loop.measure(), loop.y0 + reference(1.0, 0.0)));
    VectorXd y_min = VectorXd::Constant(kOutputs, -INFINITY), y_max = VectorXd::Constant(kOutputs, INFINITY);
    y_max(0) = loop.y0(0) + 0.2;
    y_max(1) = loop.y0(1) + 0.1;
    loop.spc.set_output_limits(y_min, y_max);
    loop.spc.step(loop.measure(), loop.y0 + reference(1.0, 0.5));
    ASSERT_EQ(loop.spc.report().status, SpcStatus::solved);
    EXPECT_GT(loop.spc.report().slack, 0.1);  // output 0's bound cannot be kept
    const VectorXd plan = loop.spc.predicted_outputs();
    double over = -INFINITY;  // output 1 beyond its bound, most over the horizon
    for (int s = 0; s < loop_params().prediction_horizon; ++s) over = std::max(over, plan(s * kOutputs + 1) - y_max(1));
    if (per_output)
      EXPECT_LT(over, 1e-6);
    else
      EXPECT_GT(over, 1e-3);
  }
}

TEST(SpcClosedLoop, RelaxesInputBoundsThatTheRateCannotReachAfterTheyShrink) {
  Loop loop(loop_plant(0.01), loop_params());
  const VectorXd rate = VectorXd::Constant(kInputs, 0.05);
  loop.spc.set_input_limits(loop.u0.array() - 2.0, loop.u0.array() + 2.0, -rate, rate);
  const VectorXd r = loop.y0 + reference(1.5, -1.0);
  for (int k = 0; k < 150; ++k) {
    const VectorXd y = loop.measure();
    loop.apply(loop.spc.step(y, r));
  }
  const VectorXd u_before = loop.spc.input();
  ASSERT_GT((u_before - loop.u0).cwiseAbs().maxCoeff(), 0.4);
  // A fault shrinks the box to ±0.1 around u0: out of reach of one 0.05 move.
  const VectorXd u_min = loop.u0.array() - 0.1, u_max = loop.u0.array() + 0.1;
  loop.spc.set_input_limits(u_min, u_max, -rate, rate);
  const int samples_to_enter = static_cast<int>(std::ceil(((u_before - loop.u0).cwiseAbs().maxCoeff() - 0.1) / 0.05));
  VectorXd u_last = u_before;
  for (int k = 1; k <= samples_to_enter + 5; ++k) {
    const VectorXd y = loop.measure();
    const VectorXd u = loop.spc.step(y, r);
    ASSERT_EQ(loop.spc.report().status, SpcStatus::solved) << k;
    EXPECT_LE((u - u_last).cwiseAbs().maxCoeff(), 0.05 + 1e-8);
    // An input that cannot reach the box in one move goes toward it at the full rate; one that
    // can is inside it.
    for (int i = 0; i < kInputs; ++i) {
      if (u_last(i) > u_max(i) + 0.05) {
        EXPECT_NEAR(u(i), u_last(i) - 0.05, 1e-8);
      } else if (u_last(i) < u_min(i) - 0.05) {
        EXPECT_NEAR(u(i), u_last(i) + 0.05, 1e-8);
      } else {
        EXPECT_TRUE(u(i) >= u_min(i) - 1e-8 && u(i) <= u_max(i) + 1e-8) << k;
      }
    }
    if (k == 1) {
      EXPECT_TRUE(loop.spc.report().limits_relaxed);
    }
    u_last = u;
    loop.apply(u);
  }
  EXPECT_FALSE(loop.spc.report().limits_relaxed);
  EXPECT_TRUE((u_last.array() >= u_min.array() - 1e-8).all() && (u_last.array() <= u_max.array() + 1e-8).all());
  EXPECT_GT(loop.spc.health().relaxed_limits, 0);
  EXPECT_THROW(loop.spc.set_input_limits(u_max, u_min, -rate, rate), std::invalid_argument);
}

// The square-wave references that keep the loop excited: ±(0.5, −0.4) from trim, 60 samples each.
VectorXd square_wave(const Loop& loop, int k) {
  const double sign = (k / 60) % 2 == 0 ? 1.0 : -1.0;
  return loop.y0 + reference(0.5 * sign, -0.4 * sign);
}

struct Recovery {
  int last_bad_before = -1;  // last badly tracked sample before the change (−1: none)
  int samples_after = -1;    // last badly tracked sample after the change, minus change_at
};

// Square-wave references keep the loop excited. A sample is "bad" when the 20-sample moving RMS
// tracking error exceeds `threshold`; the first 25 samples of each reference level (the step
// transient itself) are not judged.
Recovery track_through_change(Loop& loop, int samples, int change_at, double threshold,
                              const std::function<void(InnovationPlant&)>& change) {
  Recovery recovery;
  std::vector<double> squared;
  const VectorXd rate = VectorXd::Constant(kInputs, 0.2);
  loop.spc.set_input_limits(loop.u0.array() - 2.0, loop.u0.array() + 2.0, -rate, rate);
  for (int k = 0; k < samples; ++k) {
    if (k == change_at) change(loop.plant);
    const VectorXd r = square_wave(loop, k);
    const VectorXd y = loop.measure();
    squared.push_back((y - r).head(2).squaredNorm());
    loop.apply(loop.spc.step(y, r));
    if (k < 60 || k % 60 < 25) continue;
    double sum = 0.0;
    for (int i = k - 19; i <= k; ++i) sum += squared[static_cast<size_t>(i)];
    if (std::sqrt(sum / 20.0) <= threshold) continue;
    if (k < change_at) recovery.last_bad_before = k;
    else recovery.samples_after = k - change_at;
  }
  return recovery;
}

TEST(SpcClosedLoop, ReadaptsAfterAnInputGainFlipsSign) {
  Loop loop(loop_plant(0.02), adaptation_params());
  const Recovery recovery =
      track_through_change(loop, 1200, 300, 0.1, [](InnovationPlant& plant) { plant.B.col(0) *= -1.0; });
  RecordProperty("sign_flip_recovery_samples", recovery.samples_after);
  EXPECT_EQ(recovery.last_bad_before, -1);
  EXPECT_GT(recovery.samples_after, 0);  // the flip does upset the loop
  EXPECT_LT(recovery.samples_after, kRecoverySamples);
  EXPECT_EQ(loop.spc.health().qp_failures, 0);
}

TEST(SpcClosedLoop, ReadaptsAfterAnInputSticks) {
  Loop loop(loop_plant(0.02), adaptation_params());
  const Recovery recovery =
      track_through_change(loop, 1200, 300, 0.1, [](InnovationPlant& plant) { plant.B.col(1).setZero(); });
  RecordProperty("stuck_input_recovery_samples", recovery.samples_after);
  EXPECT_EQ(recovery.last_bad_before, -1);
  EXPECT_LT(recovery.samples_after, kRecoverySamples);
  // The stuck input's learned effect has collapsed relative to the live ones.
  const VectorXd effect = loop.spc.health().input_effect;
  EXPECT_LT(effect(1), 0.3 * std::min(effect(0), effect(2)));
}


// The dead-input test (docs/spc.md §8) on the loop above, used as the app uses it: healthy
// inputs under square-wave references and noise are never declared; after an input sticks away
// from its command, the loop stops learning (the fault is suspected), then hands its flown past
// to a reset (the reconfiguration), and the input is declared within the test window and held
// where it sits. The test's hypothesis, "input i has sat at c over the
// whole past window", holds only once the input has been dead for p samples: hence the reset.
SpcParams dead_input_params() {
  SpcParams params = loop_params();
  params.past_horizon = 15;  // 0.8^15 ≈ 0.04: the VARX is close to exact on loop_plant
  params.dead_input_window = 15;
  params.dead_input_evidence = 100.0;
  params.dead_input_share = 0.3;
  params.learning_delay = 15;
  return params;
}

// The plan's outputs are the predictor run forward from the flown window over the planned
// inputs (free response plus forced response, by linearity), a held input at its value
// throughout: so a dead input, which is no QP variable, still acts in the plan. u, y: flown
// so far, the last column the sample just planned from and its first move.
void expect_plan_is_the_forecast(const Loop& loop, const MatrixXd& u, const MatrixXd& y) {
  const SpcParams& params = loop.spc.params();
  const int p = params.past_horizon, q = kInputs + kOutputs, n = static_cast<int>(u.cols());
  const MatrixXd moves = loop.spc.planned_moves();
  ASSERT_LT((moves.col(0) - u.col(n - 1)).cwiseAbs().maxCoeff(), 1e-12);
  VectorXd window(p * q), y_next(kOutputs);
  for (int s = 0; s < p; ++s) {
    window.segment(s * q, kInputs) = u.col(n - p + s) - loop.u0;  // u_scale 1
    window.segment(s * q + kInputs, kOutputs) = (y.col(n - p + s) - loop.y0) / 2.0;  // y_scale 2
  }
  const VectorXd plan = loop.spc.predicted_outputs();
  for (int r = 1; r <= params.prediction_horizon; ++r) {
    loop.spc.predictor().predict_one(window, y_next);
    const VectorXd expected = loop.y0 + 2.0 * y_next;
    ASSERT_LT((plan.segment((r - 1) * kOutputs, kOutputs) - expected).cwiseAbs().maxCoeff(), 1e-8) << "step " << r;
    const VectorXd next_u = moves.col(std::min(r, params.control_horizon - 1)) - loop.u0;
    window.head((p - 1) * q) = window.tail((p - 1) * q).eval();
    window.segment((p - 1) * q, kInputs) = next_u;
    window.tail(kOutputs) = y_next;
  }
}

// As the app flies a fault: learning stops when it is suspected (stuck_at), and the
// reconfiguration (reset_at) resets the SPC from the flown past and learns again.
void follow_fault_schedule(Loop& loop, int k, int stuck_at, int reset_at, const MatrixXd& u_flown,
                           const MatrixXd& y_flown) {
  const int p = loop.spc.params().past_horizon;
  if (k == stuck_at) loop.spc.set_learning(false);
  if (k == reset_at) {
    loop.spc.reset(u_flown.middleCols(k - p, p), y_flown.middleCols(k - p, p));
    loop.spc.set_learning(true);
  }
}

TEST(SpcDeadInput, HealthyInputsAreNeverDeclaredDead) {
  Loop loop(loop_plant(0.02), dead_input_params());
  const VectorXd rate = VectorXd::Constant(kInputs, 0.2);
  loop.spc.set_input_limits(loop.u0.array() - 2.0, loop.u0.array() + 2.0, -rate, rate);
  const int p = dead_input_params().past_horizon;
  MatrixXd u_flown(kInputs, p), y_flown(kOutputs, p);
  double max_evidence = 0.0;
  for (int k = 0; k < 3000 + p; ++k) {
    if (k == p) loop.spc.reset(u_flown, y_flown);  // arms the test
    const VectorXd y = loop.measure();
    const VectorXd u = loop.spc.step(y, square_wave(loop, k));
    if (k < p) {
      u_flown.col(k) = u;
      y_flown.col(k) = y;
    }
    loop.apply(u);
    ASSERT_EQ(loop.spc.report().input_declared_dead, -1) << k;
    max_evidence = std::max(max_evidence, loop.spc.health().dead_evidence.maxCoeff());
  }
  RecordProperty("healthy_max_evidence", std::to_string(max_evidence));
  EXPECT_EQ(loop.spc.health().dead.sum(), 0);
  EXPECT_LT(max_evidence, 0.5 * dead_input_params().dead_input_evidence);
}

TEST(SpcDeadInput, DeclaresAStuckInputAndHoldsItWhereItSits) {
  const SpcParams params = dead_input_params();
  Loop loop(loop_plant(0.02), params);
  const VectorXd rate = VectorXd::Constant(kInputs, 0.2);
  loop.spc.set_input_limits(loop.u0.array() - 2.0, loop.u0.array() + 2.0, -rate, rate);
  constexpr int kStuckAt = 300, kResetAt = 340, kStuck = 1;
  const double stuck_value = loop.u0(kStuck) + 0.8;
  int declared_at = -1;
  double held = 0.0;
  MatrixXd u_flown(kInputs, 1200), y_flown(kOutputs, 1200);
  std::vector<double> error;
  for (int k = 0; k < 1200; ++k) {
    follow_fault_schedule(loop, k, kStuckAt, kResetAt, u_flown, y_flown);
    const VectorXd r = square_wave(loop, k);
    const VectorXd y = loop.measure();
    error.push_back((y - r).head(2).norm());
    VectorXd u = loop.spc.step(y, r);
    if (loop.spc.report().input_declared_dead >= 0) {
      ASSERT_EQ(declared_at, -1) << "a second declaration at " << k;
      ASSERT_EQ(loop.spc.report().input_declared_dead, kStuck) << k;
      declared_at = k;
      held = u(kStuck);
    }
    // held: it moves only when the test re-places it where the data put it
    if (declared_at >= 0) {
      ASSERT_NEAR(u(kStuck), stuck_value, 0.1) << k;
    }
    u_flown.col(k) = u;
    y_flown.col(k) = y;
    if (declared_at >= 0 && k % 50 == 0) expect_plan_is_the_forecast(loop, u_flown.leftCols(k + 1), y_flown.leftCols(k + 1));
    if (k >= kStuckAt) u(kStuck) = stuck_value;
    loop.apply(u);
  }
  RecordProperty("declared_after_reset_samples", declared_at - kResetAt);
  ASSERT_GE(declared_at, kResetAt);
  EXPECT_LE(declared_at - kResetAt, 2 * params.dead_input_window);
  // a near-exact model: the held value is where the input sits
  EXPECT_NEAR(held, stuck_value, 0.1);
  // and the two live inputs track again
  double late = 0.0;
  for (int k = 1100; k < 1200; ++k)
    if (k % 60 >= 25) late = std::max(late, error[static_cast<size_t>(k)]);
  EXPECT_LT(late, 0.3);
}

// The data may put a dead input beyond its stops (a model that under-rates it, or one that
// blames it for the rest of the mismatch): c is sought within the input's travel, so it is held
// at the stop. Here the plant's input sits 0.8 from trim while the SPC's limits say 0.5.
TEST(SpcDeadInput, TheHeldValueStaysWithinTheInputsTravel) {
  const SpcParams params = dead_input_params();
  Loop loop(loop_plant(0.02), params);
  const VectorXd rate = VectorXd::Constant(kInputs, 0.2);
  loop.spc.set_input_limits(loop.u0.array() - 0.5, loop.u0.array() + 0.5, -rate, rate);
  constexpr int kStuckAt = 300, kResetAt = 340, kStuck = 1;
  MatrixXd u_flown(kInputs, 600), y_flown(kOutputs, 600);
  int declared_at = -1;
  for (int k = 0; k < 600; ++k) {
    follow_fault_schedule(loop, k, kStuckAt, kResetAt, u_flown, y_flown);
    const VectorXd y = loop.measure();
    VectorXd u = loop.spc.step(y, square_wave(loop, k));
    if (loop.spc.report().input_declared_dead >= 0) {
      ASSERT_EQ(declared_at, -1) << "a second declaration at " << k;
      ASSERT_EQ(loop.spc.report().input_declared_dead, kStuck) << k;
      declared_at = k;
    }
    if (declared_at >= 0) {
      ASSERT_EQ(u(kStuck), loop.u0(kStuck) + 0.5) << k;
    }
    u_flown.col(k) = u;
    y_flown.col(k) = y;
    if (k >= kStuckAt) u(kStuck) = loop.u0(kStuck) + 0.8;
    loop.apply(u);
  }
  ASSERT_GE(declared_at, kResetAt);
  EXPECT_LE(declared_at - kResetAt, 2 * params.dead_input_window);
}

// Two inputs stick (dead_input_max 2): both are declared and held, one after the other, and the
// plan stays the predictor's forecast with two inputs held, when the QP solves (one live input
// left) and when it does not (a NaN reference: the held-input fallback). observe() does not
// move a held input: the next step sends it where it is held. A declaration (or a
// re-placement) puts the held value into the whole past window, and so does the record here.
TEST(SpcDeadInput, TwoStuckInputsAreBothHeldAndThePlanStaysTheForecast) {
  SpcParams params = dead_input_params();
  params.dead_input_max = 2;
  Loop loop(loop_plant(0.02), params);
  const VectorXd rate = VectorXd::Constant(kInputs, 0.2);
  loop.spc.set_input_limits(loop.u0.array() - 2.0, loop.u0.array() + 2.0, -rate, rate);
  constexpr int kStuckAt = 300, kResetAt = 340, kSteps = 1200;
  const int p = params.past_horizon;
  const VectorXd stuck = loop.u0 + VectorXd((VectorXd(kInputs) << 0.8, -0.6, 0.0).finished());
  MatrixXd u_flown(kInputs, kSteps + 1), y_flown(kOutputs, kSteps + 1);
  const auto record = [&](int k, const VectorXd& u, const VectorXd& y) {
    u_flown.col(k) = u;
    y_flown.col(k) = y;
    for (int i = 0; i < kInputs; ++i)
      if (loop.spc.health().dead(i) && u_flown(i, k - 1) != u(i)) u_flown.row(i).segment(k - p + 1, p).setConstant(u(i));
  };
  int checked = 0;
  for (int k = 0; k < kSteps; ++k) {
    follow_fault_schedule(loop, k, kStuckAt, kResetAt, u_flown, y_flown);
    const VectorXd y = loop.measure();
    VectorXd u = loop.spc.step(y, square_wave(loop, k));
    record(k, u, y);
    if (loop.spc.health().dead.sum() == 2 && k % 5 == 0) {
      ASSERT_EQ(loop.spc.report().status, SpcStatus::solved) << k;
      expect_plan_is_the_forecast(loop, u_flown.leftCols(k + 1), y_flown.leftCols(k + 1));
      ++checked;
    }
    if (k >= kStuckAt) u.head(2) = stuck.head(2);
    loop.apply(u);
  }
  ASSERT_EQ(loop.spc.health().dead.head(2).sum(), 2);
  EXPECT_EQ(loop.spc.health().dead(2), 0);
  EXPECT_GT(checked, 10);

  const VectorXd y = loop.measure();
  const VectorXd held = loop.spc.step(y, VectorXd::Constant(kOutputs, NAN));
  ASSERT_EQ(loop.spc.report().status, SpcStatus::held_last_input);
  record(kSteps, held, y);
  expect_plan_is_the_forecast(loop, u_flown, y_flown);

  loop.spc.observe(loop.measure(), loop.u0);  // another controller flew this sample
  const VectorXd u = loop.spc.step(loop.measure(), loop.y0);
  EXPECT_EQ(u(0), held(0));
  EXPECT_EQ(u(1), held(1));
}

// dead_input_max ≤ 0 allows no declaration, however strong the evidence (and needs no QP for a
// dead input).
TEST(SpcDeadInput, NoDeclarationWhenNoneIsAllowed) {
  SpcParams params = dead_input_params();
  params.dead_input_max = -1;
  Loop loop(loop_plant(0.02), params);
  const VectorXd rate = VectorXd::Constant(kInputs, 0.2);
  loop.spc.set_input_limits(loop.u0.array() - 2.0, loop.u0.array() + 2.0, -rate, rate);
  const int p = params.past_horizon;
  MatrixXd u_flown(kInputs, 600), y_flown(kOutputs, 600);
  double max_evidence = 0.0;
  for (int k = 0; k < 600; ++k) {
    if (k == 340) loop.spc.reset(u_flown.middleCols(k - p, p), y_flown.middleCols(k - p, p));
    const VectorXd y = loop.measure();
    VectorXd u = loop.spc.step(y, square_wave(loop, k));
    u_flown.col(k) = u;
    y_flown.col(k) = y;
    max_evidence = std::max(max_evidence, loop.spc.health().dead_evidence.maxCoeff());
    if (k >= 300) u(1) = loop.u0(1) + 0.8;
    loop.apply(u);
  }
  EXPECT_GT(max_evidence, params.dead_input_evidence);  // a declaration would have been due
  EXPECT_EQ(loop.spc.health().dead.sum(), 0);
}

// The learning gate: a jump of the plant shuts learning for the hold; a reset from flown data
// waits learning_delay samples.
TEST(SpcLearningGate, ShutsOnAnOutlierAndAfterAReset) {
  SpcParams params = adaptation_params();
  params.learning_gate_innovation = 25.0;
  params.learning_gate_hold = 20;
  params.learning_delay = 7;
  Loop loop(loop_plant(0.02), params);
  const VectorXd r = loop.y0;
  for (int k = 0; k < 100; ++k) {
    loop.apply(loop.spc.step(loop.measure(), r));
    if (k > params.past_horizon) {
      ASSERT_TRUE(loop.spc.report().predictor_updated) << k;
    }
  }
  loop.plant.x += VectorXd::Constant(loop.plant.x.size(), 5.0);  // an upset no model predicts
  int shut = 0;
  for (int k = 0; k < 60; ++k) {
    loop.apply(loop.spc.step(loop.measure(), r));
    if (!loop.spc.report().predictor_updated) ++shut;
    if (k == 0) {
      EXPECT_GT(loop.spc.health().innovation_normalised, params.learning_gate_innovation);
    }
  }
  EXPECT_GE(shut, params.learning_gate_hold);
  EXPECT_TRUE(loop.spc.report().predictor_updated);  // re-opened once the data fit again

  // the flown past, as a reconfiguration hands it over
  MatrixXd u_past(kInputs, params.past_horizon), y_past(kOutputs, params.past_horizon);
  for (int k = 0; k < params.past_horizon; ++k) {
    y_past.col(k) = loop.measure();
    u_past.col(k) = loop.spc.step(y_past.col(k), r);
    loop.apply(u_past.col(k));
  }
  loop.spc.reset(u_past, y_past);
  for (int k = 0; k < params.learning_delay + 3; ++k) {
    loop.apply(loop.spc.step(loop.measure(), r));
    EXPECT_EQ(loop.spc.report().predictor_updated, k >= params.learning_delay) << k;
  }
}

}  // namespace
}  // namespace b747::control
