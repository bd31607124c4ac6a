// Cost of one 10 Hz classifier step for the whole bank at the 747's sizes: 7 outputs, nominal +
// elevator lock + stabilizer runaway + aileron lock (4 more states: the stuck positions and the
// runaway rate) on a base model of 12 states (longitudinal + lateral), 17 (the first 747
// binding: 10 rigid, 4 engines, 3 gust states) or 20 (the binding now: 6 gust states, rotary
// gusts included), with 4, 8 or all 30 inputs; the last also with the rigid-body kinematics
// carried exactly (fdi/b747_models.h, RigidKinematics), and 21 with them: the slow gust state too,
// as config/fdi.yaml flies it. ClassifierStep747 is the bank itself, built from config/ at the
// paper's trim as the app builds it: its structure (states that evolve on their own) is real.
#include <benchmark/benchmark.h>

#include <memory>
#include <string>
#include <vector>

#include "../fdi/linear_test_systems.h"
#include "aircraft/trim.h"
#include "app/config_reader.h"
#include "fdi/b747_models.h"
#include "fdi/classifier.h"
#include "fdi/fdi_config.h"
#include "paper_condition.h"
#include "paper_model.h"

namespace b747::fdi {
namespace {

ClassifierParams bench_params() {
  ClassifierParams p;
  p.sample_time_s = testing::kDt;
  p.weight_floor = 1e-4;
  p.onset_probability = 1e-4;
  p.recovery_probability = 1e-4;
  p.weight_threshold = 0.9;
  p.anticipated_dwell_s = 1;
  p.nis_window_s = 2;
  p.nis_false_alarm_probability = 1e-4;
  p.unanticipated_dwell_s = 3;
  return p;
}

// Inputs 0..2 stand for the elevator, stabilizer and aileron groups; the others are healthy.
void ClassifierStep(benchmark::State& state) {
  const auto base_states = static_cast<Eigen::Index>(state.range(0));
  const auto num_inputs = static_cast<Eigen::Index>(state.range(1));
  const NominalModel plant = testing::random_plant(base_states, num_inputs, 7, 3);
  auto unit = [&](Eigen::Index i) {
    Eigen::VectorXd d = Eigen::VectorXd::Zero(num_inputs);
    d[i] = 1;
    return d;
  };
  const std::vector<InputFault> faults{{"elevator_lock", unit(0), StuckDynamics::lock},
                                       {"stabilizer_runaway", unit(1), StuckDynamics::runaway},
                                       {"aileron_lock", unit(2), StuckDynamics::lock}};
  FaultModelParams fp;
  fp.surface_tracking_std = 0.01;
  fp.lock_walk_std_per_sqrt_s = 1e-4;
  fp.runaway_rate_std_per_s = 0.01;
  fp.runaway_rate_walk_std_per_s_sqrt_s = 1e-3;
  ModelSet set = build_fault_model_set(plant, faults, fp, testing::kDt);
  if (state.range(2) != 0) {
    RigidState z0;
    z0 << 92.3, 0, 7.4, 0, 0, 0, 0, 0.08, 3.14, 980;  // the paper's condition
    aircraft::MassProperties mass;
    mass.mass_kg = 2.9e5;
    mass.inertia_kgm2 = Eigen::Vector3d(1.8e7, 4.1e7, 5.7e7).asDiagonal();
    mass.inverse_inertia_kgm2 = mass.inertia_kgm2.inverse();
    set.remainder = std::make_shared<RigidKinematics>(z0, mass);
    // the cost, not the effect: the random plant's states are no aircraft's
    set.remainder_input = Eigen::MatrixXd::Zero(set.num_states(), 10);
  }
  Classifier classifier(std::move(set), bench_params());

  testing::PlantSimulator simulator(plant, 4);
  testing::StepExcitation excitation(num_inputs, 5);
  const int samples = 1000;
  std::vector<Eigen::VectorXd> u, y;
  for (int k = 0; k < samples; ++k) {
    u.push_back(excitation.next());
    y.push_back(simulator.step(u.back()));
  }
  std::size_t k = 0;
  double t = 0;
  for (auto _ : state) {
    classifier.step(t, y[k], u[k]);
    benchmark::DoNotOptimize(classifier.weights().data());
    k = (k + 1) % u.size();
    t += testing::kDt;
  }
  state.counters["states"] = static_cast<double>(classifier.imm().models().num_states());
  state.counters["models"] = static_cast<double>(classifier.imm().num_models());
}
BENCHMARK(ClassifierStep)
    ->ArgNames({"base_states", "inputs", "exact_kinematics"})
    ->Args({12, 4, 0})
    ->Args({12, 8, 0})
    ->Args({12, 30, 0})
    ->Args({17, 30, 0})
    ->Args({20, 30, 0})
    ->Args({20, 30, 1})
    ->Args({21, 30, 1})
    ->Unit(benchmark::kMicrosecond);

// The flown bank on trim outputs with Table 2-sized noise: the cost does not depend on the data.
void ClassifierStep747(benchmark::State& state) {
  const aircraft::Model& model = test::paper_model();
  const FdiConfig config = app::load_config<FdiConfig>(std::string(B747SIM_SOURCE_DIR) + "/config/fdi.yaml");
  const aircraft::Data data = aircraft::make_data(model);
  const aircraft::TrimResult trim = aircraft::trim(model, data, test::paper_condition());
  Classifier classifier(build_b747_model_set(model, data, trim, config.models), config.classifier);
  const Eigen::VectorXd u0 = classifier.imm().models().u_op, y0 = classifier.imm().models().y_op;
  testing::Normal noise(11);
  std::vector<Eigen::VectorXd> y(1000);
  for (Eigen::VectorXd& yk : y) {
    yk = y0;
    for (Eigen::Index i = 0; i < yk.size(); ++i) yk[i] += 1e-3 * noise();
  }
  std::size_t k = 0;
  double t = 0;
  for (auto _ : state) {
    classifier.step(t, y[k], u0);
    benchmark::DoNotOptimize(classifier.weights().data());
    k = (k + 1) % y.size();
    t += config.classifier.sample_time_s;
  }
  state.counters["states"] = static_cast<double>(classifier.imm().models().num_states());
  state.counters["models"] = static_cast<double>(classifier.imm().num_models());
}
BENCHMARK(ClassifierStep747)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace b747::fdi

BENCHMARK_MAIN();
