// Same inputs give bit-identical results: across two instances, and after reset().
#include <gtest/gtest.h>

#include <vector>

#include "classifier_scenarios.h"

namespace b747::fdi {
namespace {

struct Trace {
  std::vector<double> values;  // weights, window NIS and parameters of every step, in order
  FaultMode mode{};
  double mode_time_s = 0;
};

Trace run(Classifier& classifier, const std::vector<Eigen::VectorXd>& u,
          const std::vector<Eigen::VectorXd>& y) {
  Trace trace;
  for (std::size_t k = 0; k < u.size(); ++k) {
    classifier.step(0.1 * static_cast<double>(k + 1), y[k], u[k]);
    for (const Eigen::VectorXd* v :
         {&classifier.weights(), &classifier.nis_window(), &classifier.parameters()}) {
      trace.values.insert(trace.values.end(), v->data(), v->data() + v->size());
    }
  }
  trace.mode = classifier.mode();
  trace.mode_time_s = classifier.mode_time_s();
  return trace;
}

TEST(Classifier, IsBitReproducibleAndResetRestartsIt) {
  const NominalModel plant = testing::test_plant();
  testing::PlantSimulator simulator(plant, 31);
  testing::StepExcitation excitation(5, 32);
  std::vector<Eigen::VectorXd> u, y;
  for (int k = 0; k < 400; ++k) {
    u.push_back(excitation.next());
    Eigen::VectorXd effective = u.back();
    if (k > 200) effective[0] = -0.4;
    y.push_back(simulator.step(effective));
  }
  Classifier a(testing::test_model_set(plant), testing::test_classifier_params());
  Classifier b(testing::test_model_set(plant), testing::test_classifier_params());
  const Trace first = run(a, u, y);
  EXPECT_EQ(first.mode, FaultMode{1});
  const Trace other_instance = run(b, u, y);
  a.reset();
  EXPECT_TRUE(a.mode().nominal());
  EXPECT_FALSE(a.nis_window_full());
  const Trace after_reset = run(a, u, y);
  EXPECT_EQ(first.values, other_instance.values);  // exact equality: bit-identical
  EXPECT_EQ(first.values, after_reset.values);
  EXPECT_EQ(first.mode_time_s, after_reset.mode_time_s);
}

}  // namespace
}  // namespace b747::fdi
