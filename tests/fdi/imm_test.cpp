#include "fdi/imm.h"

#include <gtest/gtest.h>

#include <stdexcept>

#include "linear_test_systems.h"

namespace b747::fdi {
namespace {

using testing::PlantSimulator;
using testing::StepExcitation;

TEST(WeightFloor, KeepsFlooredEntriesAtTheFloorAndSumsToOne) {
  Eigen::VectorXd w(4);
  w << 1 - 3e-9, 1e-9, 1e-9, 1e-9;
  apply_weight_floor(w, 1e-3);
  EXPECT_NEAR(w.sum(), 1, 1e-15);
  EXPECT_DOUBLE_EQ(w[1], 1e-3);
  EXPECT_DOUBLE_EQ(w[3], 1e-3);
  EXPECT_NEAR(w[0], 1 - 3e-3, 1e-15);

  // Scaling the free entries down can push one of them under the floor: it is floored too.
  Eigen::VectorXd v(3);
  v << 0.9, 0.0011, 0.0;
  apply_weight_floor(v, 1e-3);
  EXPECT_NEAR(v.sum(), 1, 1e-15);
  EXPECT_GE(v.minCoeff(), 1e-3);
}

TEST(TransitionMatrix, IsRowStochasticWithTheRequestedSwitching) {
  const Eigen::MatrixXd T = fault_transition_matrix(4, 1e-3, 2e-3, 1e-4);
  EXPECT_LT((T.rowwise().sum().array() - 1).abs().maxCoeff(), 1e-15);
  EXPECT_DOUBLE_EQ(T(0, 2), 1e-3);
  EXPECT_DOUBLE_EQ(T(2, 0), 2e-3);
  EXPECT_DOUBLE_EQ(T(2, 3), 1e-4);
  EXPECT_DOUBLE_EQ(T(0, 0), 1 - 3e-3);
  EXPECT_THROW(fault_transition_matrix(4, 0.4, 0, 0), std::invalid_argument);
}

// Three models that differ in one input's effectiveness and in the dynamics.
ModelSet three_models(const NominalModel& plant) {
  ModelSet set;
  const LinearModel nominal{"nominal", plant.A, plant.B, plant.C, plant.Q, {}};
  LinearModel weak_input = nominal;
  weak_input.label = "weak_input_0";
  weak_input.B.col(0) *= 0.3;
  LinearModel slow = nominal;
  slow.label = "slow";
  slow.A = 0.5 * (plant.A + Eigen::MatrixXd::Identity(plant.A.rows(), plant.A.rows()));
  set.models = {nominal, weak_input, slow};
  set.R = plant.R;
  set.x0 = Eigen::VectorXd::Zero(plant.A.rows());
  set.P0 = plant.P0;
  set.u_op = plant.u_op;
  set.y_op = plant.y_op;
  return set;
}

TEST(Imm, WeightsConvergeToTheTrueModel) {
  const NominalModel plant = testing::random_plant(8, 4, 7, 21);
  const ModelSet set = three_models(plant);
  for (std::size_t truth = 0; truth < set.models.size(); ++truth) {
    NominalModel truth_plant = plant;
    truth_plant.A = set.models[truth].A;
    truth_plant.B = set.models[truth].B;
    PlantSimulator simulator(truth_plant, 30 + truth);
    StepExcitation excitation(4, 40 + truth);
    Imm imm(set, fault_transition_matrix(3, 1e-3, 1e-3, 1e-3), 1e-4);
    double mean_weight = 0;
    const int steps = 600, scored_from = 100;
    for (int k = 0; k < steps; ++k) {
      const Eigen::VectorXd u = excitation.next();
      imm.step(u, simulator.step(u));
      EXPECT_NEAR(imm.weights().sum(), 1, 1e-12);
      if (k >= scored_from) mean_weight += imm.weights()[static_cast<Eigen::Index>(truth)];
    }
    mean_weight /= steps - scored_from;
    EXPECT_GT(mean_weight, 0.99) << "true model " << set.models[truth].label;
  }
}

TEST(Imm, RejectsNonStochasticTransitionsAndBadFloors) {
  const NominalModel plant = testing::random_plant(4, 2, 3, 5);
  const ModelSet set = three_models(plant);
  EXPECT_THROW(Imm(set, Eigen::MatrixXd::Identity(3, 3) * 0.5, 1e-3), std::invalid_argument);
  EXPECT_THROW(Imm(set, fault_transition_matrix(3, 1e-3, 1e-3, 0), 0.4), std::invalid_argument);
  EXPECT_THROW(Imm(set, fault_transition_matrix(2, 1e-3, 1e-3, 0), 1e-3), std::invalid_argument);
}

// r(x) = (x0², x0·x1): second order, as a KnownRemainder must be.
class Quadratic final : public KnownRemainder {
 public:
  Eigen::Index size() const override { return 2; }
  void evaluate(const Eigen::Ref<const Eigen::VectorXd>& x, Eigen::Ref<Eigen::VectorXd> r) const override {
    r << x[0] * x[0], x[0] * x[1];
  }
};

TEST(Imm, PredictsWithTheKnownRemainderAtEachFiltersEstimate) {
  const NominalModel plant = testing::random_plant(4, 2, 3, 9);
  ModelSet set = three_models(plant);
  set.models.resize(1);  // one model: mixing leaves the estimate where it is
  set.x0 = Eigen::VectorXd::LinSpaced(4, 0.5, 2.0);
  set.remainder = std::make_shared<Quadratic>();
  set.remainder_input = Eigen::MatrixXd::Random(4, 2);
  const Eigen::Vector2d u(0.3, -0.2);
  Eigen::VectorXd r(2);
  Quadratic().evaluate(set.x0, r);
  const LinearModel& model = set.models[0];
  const Eigen::VectorXd predicted = model.A * set.x0 + model.B * u + set.remainder_input * r;

  Imm with(set, Eigen::MatrixXd::Ones(1, 1), 1e-3);
  with.step(u, model.C * predicted);
  EXPECT_LT(with.filter(0).innovation().norm(), 1e-12 * predicted.norm());

  set.remainder = nullptr;
  Imm without(set, Eigen::MatrixXd::Ones(1, 1), 1e-3);
  without.step(u, model.C * predicted);
  EXPECT_GT(without.filter(0).innovation().norm(), 0.1 * (model.C * set.remainder_input * r).norm());

  set.remainder = std::make_shared<Quadratic>();
  set.remainder_input = Eigen::MatrixXd::Zero(3, 2);
  EXPECT_THROW(set.validate(), std::invalid_argument);
}

}  // namespace
}  // namespace b747::fdi
