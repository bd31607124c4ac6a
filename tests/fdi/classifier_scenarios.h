// A linear test bank (5 inputs, 8 states, 7 outputs) with three anticipated faults, and a
// closed scenario runner that injects faults into the truth simulation.
#pragma once

#include <cmath>
#include <functional>
#include <limits>

#include "fdi/classifier.h"
#include "linear_test_systems.h"

namespace b747::fdi::testing {

inline ClassifierParams test_classifier_params() {
  ClassifierParams p;
  p.sample_time_s = kDt;
  p.weight_floor = 1e-4;
  p.onset_probability = 1e-4;
  p.recovery_probability = 1e-4;
  p.weight_threshold = 0.9;
  p.anticipated_dwell_s = 1.0;
  p.nis_window_s = 2.0;
  p.nis_false_alarm_probability = 1e-4;
  p.unanticipated_dwell_s = 3.0;
  return p;
}

inline FaultModelParams test_fault_model_params() {
  FaultModelParams p;
  p.surface_tracking_std = 0.05;
  p.lock_walk_std_per_sqrt_s = 1e-4;
  p.runaway_rate_std_per_s = 0.5;
  p.runaway_rate_walk_std_per_s_sqrt_s = 0.01;
  return p;
}

// Faults: 1 input 0 locks; 2 inputs 1 and 2 lock antisymmetrically (an aileron pair);
// 3 input 3 runs away at an unknown rate. Input 4 has no fault model.
inline std::vector<InputFault> test_faults() {
  Eigen::VectorXd lock0 = Eigen::VectorXd::Zero(5), pair = lock0, runaway = lock0;
  lock0[0] = 1;
  pair[1] = 1;
  pair[2] = -1;
  runaway[3] = 1;
  return {{"lock_0", lock0, StuckDynamics::lock},
          {"lock_pair_12", pair, StuckDynamics::lock},
          {"runaway_3", runaway, StuckDynamics::runaway}};
}

inline NominalModel test_plant() { return random_plant(8, 5, 7, 7); }

inline ModelSet test_model_set(const NominalModel& plant) {
  return build_fault_model_set(plant, test_faults(), test_fault_model_params(), kDt);
}

struct Outcome {
  FaultMode first{};  // the first declaration
  double first_time_s = std::numeric_limits<double>::quiet_NaN();
  FaultMode final{};
  double final_time_s = std::numeric_limits<double>::quiet_NaN();
  Eigen::VectorXd parameters;          // at the end
  Eigen::VectorXd parameter_std;       // posterior std of each parameter at the end
  Eigen::VectorXd final_weights;
  Eigen::Index nominal_window_exceedances = 0;  // full windows where nominal failed its test
  Eigen::Index full_windows = 0;
};

// `effective(t, u_cmd)` gives the inputs that act on the truth (the fault injection); `truth`
// may differ from the model set's nominal (e.g. a sign-flipped gain).
inline Outcome run_scenario(const NominalModel& truth, const ModelSet& set, double duration_s,
                            std::uint64_t seed,
                            const std::function<Eigen::VectorXd(double, const Eigen::VectorXd&)>&
                                effective,
                            const ClassifierParams& params = test_classifier_params()) {
  PlantSimulator simulator(truth, seed);
  StepExcitation excitation(truth.B.cols(), seed + 1000);
  Classifier classifier(set, params);
  Outcome out;
  const int steps = static_cast<int>(std::lround(duration_s / kDt));
  for (int k = 1; k <= steps; ++k) {
    const double t = k * kDt;
    const Eigen::VectorXd& u = excitation.next();
    const Eigen::VectorXd y = simulator.step(effective(t, u));
    classifier.step(t, y, u);
    if (!classifier.mode().nominal() && out.first.nominal()) {
      out.first = classifier.mode();
      out.first_time_s = classifier.mode_time_s();
    }
    if (classifier.nis_window_full()) {
      ++out.full_windows;
      if (classifier.nis_window()[0] > classifier.nis_threshold()) ++out.nominal_window_exceedances;
    }
  }
  out.final = classifier.mode();
  out.final_time_s = classifier.mode_time_s();
  out.parameters = classifier.parameters();
  out.final_weights = classifier.weights();
  out.parameter_std.resize(out.parameters.size());
  Eigen::Index i = 0;
  for (std::size_t j = 0; j < set.models.size(); ++j) {
    const Eigen::MatrixXd& P = classifier.imm().filter(static_cast<Eigen::Index>(j)).P();
    for (const FaultParameter& p : set.models[j].parameters) {
      out.parameter_std[i++] = std::abs(p.scale) * std::sqrt(P(p.state, p.state));
    }
  }
  return out;
}

}  // namespace b747::fdi::testing
