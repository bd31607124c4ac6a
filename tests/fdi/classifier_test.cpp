// The classifier on simulated linear data: anticipated faults are classified to their model
// (and their stuck positions estimated), unmodelled faults are declared unanticipated, and
// long nominal runs with noise raise no alarm.
#include "fdi/classifier.h"

#include <gtest/gtest.h>

#include <iostream>

#include "classifier_scenarios.h"

namespace b747::fdi {
namespace {

using testing::Outcome;
using testing::run_scenario;

constexpr double kFaultTime_s = 20;

// One line per scenario for the record in docs/fdi.md.
void report(const char* scenario, const Outcome& out) {
  std::cout << "[ outcome  ] " << scenario << ": first declaration " << out.first.value << " at "
            << out.first_time_s - kFaultTime_s << " s after onset, final " << out.final.value
            << "; parameters " << out.parameters.transpose() << " (std "
            << out.parameter_std.transpose() << ")\n";
}

TEST(Classifier, LockAtUnknownAngleIsClassifiedAndItsAngleEstimated) {
  const NominalModel plant = testing::test_plant();
  const ModelSet set = testing::test_model_set(plant);
  const double stuck = 0.37;  // not the command at the lock: the prior is wrong by design
  const Outcome out = run_scenario(plant, set, 60, 1, [&](double t, const Eigen::VectorXd& u) {
    Eigen::VectorXd e = u;
    if (t > kFaultTime_s) e[0] = stuck;
    return e;
  });
  report("lock_0 at 0.37", out);
  EXPECT_EQ(out.first, FaultMode{1});
  EXPECT_EQ(out.final, FaultMode{1});
  EXPECT_GT(out.first_time_s, kFaultTime_s);
  EXPECT_LT(out.first_time_s, kFaultTime_s + 6);
  // Parameter 0 is lock_0.position.
  EXPECT_NEAR(out.parameters[0], stuck, 4 * out.parameter_std[0]);
  EXPECT_NEAR(out.parameters[0], stuck, 5e-3);
}

TEST(Classifier, AntisymmetricPairLockIsClassifiedAndItsAngleEstimated) {
  const NominalModel plant = testing::test_plant();
  const ModelSet set = testing::test_model_set(plant);
  const double stuck = -0.21;
  const Outcome out = run_scenario(plant, set, 60, 2, [&](double t, const Eigen::VectorXd& u) {
    Eigen::VectorXd e = u;
    if (t > kFaultTime_s) {
      e[1] = stuck;
      e[2] = -stuck;
    }
    return e;
  });
  report("pair 1/2 at -0.21/+0.21", out);
  EXPECT_EQ(out.first, FaultMode{2});
  EXPECT_EQ(out.final, FaultMode{2});
  EXPECT_LT(out.first_time_s, kFaultTime_s + 6);
  EXPECT_NEAR(out.parameters[1], stuck, 4 * out.parameter_std[1]);
  EXPECT_NEAR(out.parameters[1], stuck, 5e-3);
}

TEST(Classifier, RunawayToAStopIsClassifiedAndNotEscalated) {
  const NominalModel plant = testing::test_plant();
  const ModelSet set = testing::test_model_set(plant);
  // From the command at the onset, 0.15/s towards a stop at 2, reached after ~13 s, then held.
  double start = 0;
  const Outcome out = run_scenario(plant, set, 70, 3, [&](double t, const Eigen::VectorXd& u) {
    Eigen::VectorXd e = u;
    if (t <= kFaultTime_s) {
      start = u[3];
    } else {
      e[3] = std::min(2.0, start + 0.15 * (t - kFaultTime_s));
    }
    return e;
  });
  report("runaway_3 0.15/s to 2", out);
  EXPECT_EQ(out.first, FaultMode{3});
  EXPECT_EQ(out.final, FaultMode{3});
  EXPECT_LT(out.first_time_s, kFaultTime_s + 8);
  // Parameters 2, 3: runaway_3.position and .rate; at the end the surface rests at the stop.
  EXPECT_NEAR(out.parameters[2], 2.0, 4 * out.parameter_std[2]);
  EXPECT_NEAR(out.parameters[2], 2.0, 0.05);
  EXPECT_NEAR(out.parameters[3], 0.0, 4 * out.parameter_std[3]);
  EXPECT_NEAR(out.parameters[3], 0.0, 0.03);
}

TEST(Classifier, UnmodelledStuckInputIsUnanticipated) {
  const NominalModel plant = testing::test_plant();
  const ModelSet set = testing::test_model_set(plant);
  const Outcome out = run_scenario(plant, set, 60, 4, [&](double t, const Eigen::VectorXd& u) {
    Eigen::VectorXd e = u;
    if (t > kFaultTime_s) e[4] = 0.8;
    return e;
  });
  report("input 4 stuck at 0.8", out);
  EXPECT_EQ(out.first, FaultMode{FaultMode::kUnanticipated});
  EXPECT_GT(out.first_time_s, kFaultTime_s);
  EXPECT_LT(out.first_time_s, kFaultTime_s + 8);
}

TEST(Classifier, GainSignFlipIsUnanticipated) {
  const NominalModel plant = testing::test_plant();
  const ModelSet set = testing::test_model_set(plant);
  const Outcome out = run_scenario(plant, set, 60, 5, [&](double t, const Eigen::VectorXd& u) {
    Eigen::VectorXd e = u;
    if (t > kFaultTime_s) e[0] = -u[0];
    return e;
  });
  report("input 0 gain sign flip", out);
  EXPECT_EQ(out.first, FaultMode{FaultMode::kUnanticipated});
  EXPECT_GT(out.first_time_s, kFaultTime_s);
  EXPECT_LT(out.first_time_s, kFaultTime_s + 8);
}

TEST(Classifier, NoFalseAlarmOverLongNominalRuns) {
  const NominalModel plant = testing::test_plant();
  const ModelSet set = testing::test_model_set(plant);
  int false_declarations = 0;
  Eigen::Index exceedances = 0, windows = 0;
  const int runs = 10;
  const double duration_s = 600;
  for (int run = 0; run < runs; ++run) {
    const Outcome out = run_scenario(plant, set, duration_s, 100 + static_cast<std::uint64_t>(run),
                                     [](double, const Eigen::VectorXd& u) { return u; });
    if (!out.first.nominal()) ++false_declarations;
    exceedances += out.nominal_window_exceedances;
    windows += out.full_windows;
  }
  std::cout << "[ nominal  ] " << runs << " runs x " << duration_s << " s: " << false_declarations
            << " false declarations; nominal NIS window above threshold in " << exceedances
            << " of " << windows << " windows (test size 1e-4)\n";
  EXPECT_EQ(false_declarations, 0);
  // The windows overlap, so exceedances come in bursts; their rate must still be of the order
  // of the test size, which checks the threshold's calibration under the IMM's mixing.
  EXPECT_LT(static_cast<double>(exceedances), 20 * 1e-4 * static_cast<double>(windows));
}


// The lock on input 0 while input 4, which has no fault model, acts 10 % (or 50 %) stronger than
// modelled: the linear lock model then explains the data less well than its noise says, as on
// the nonlinear aircraft. While the lock model dominates within the looser test, the data are
// not "unexplained", and the lock is declared once its window passes; a large mismatch stays
// unanticipated.
TEST(Classifier, DominantFaultModelWithinTheLooserTestHoldsOffUnanticipated) {
  const NominalModel plant = testing::test_plant();
  const ModelSet set = testing::test_model_set(plant);
  auto fly = [&](double mismatch, double factor, std::uint64_t seed) {
    ClassifierParams p = testing::test_classifier_params();
    p.evidence_log_likelihood_ratio = 20;
    p.fault_model_nis_factor = factor;
    return run_scenario(plant, set, 60, seed, [&](double t, const Eigen::VectorXd& u) {
      Eigen::VectorXd e = u;
      if (t > kFaultTime_s) {
        e[0] = 0.37;
        e[4] = (1 + mismatch) * u[4];
      }
      return e;
    }, p);
  };
  int exact_test_takes_the_lock = 0;
  for (std::uint64_t seed = 1; seed <= 3; ++seed) {
    const Outcome loose = fly(0.1, 2.0, seed);
    EXPECT_EQ(loose.first, FaultMode{1}) << "seed " << seed;
    EXPECT_EQ(loose.final, FaultMode{1}) << "seed " << seed;
    EXPECT_LT(loose.first_time_s, kFaultTime_s + 10) << "seed " << seed;
    const Outcome exact = fly(0.1, 1.0, seed);
    exact_test_takes_the_lock += exact.first == FaultMode{1} && exact.final == FaultMode{1};
    EXPECT_EQ(fly(0.5, 2.0, seed).final, FaultMode{FaultMode::kUnanticipated}) << "seed " << seed;
  }
  EXPECT_LT(exact_test_takes_the_lock, 3);  // the exact test alone calls it unanticipated
}

}  // namespace
}  // namespace b747::fdi
