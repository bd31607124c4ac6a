// The hypotheses of the multiple-model bank: discrete linear models sampled at the classifier
// rate, x⁺ = A x + B u + w, y = C x + v, in deviations from an operating point (trim).
#pragma once

#include <Eigen/Dense>
#include <memory>
#include <string>
#include <vector>

namespace b747::fdi {

// A quantity a model estimates as one of its states, e.g. the angle a surface is stuck at.
// Its physical value is offset + scale * x[state] (the offset restores the operating point).
struct FaultParameter {
  std::string label;
  Eigen::Index state = 0;
  double scale = 1;
  double offset = 0;
};

// Dynamics known exactly as a function of the state that the linear models carry only to first
// order about their operating point. Its remainder r(x), the function minus its first-order
// Taylor expansion (r(0) = 0, ∂r/∂x(0) = 0), enters every model as a known input,
// x⁺ = A x + B u + E r(x), taken at each filter's estimate: an extended Kalman filter's mean
// prediction, while the covariance keeps A (e.g. the rigid-body kinematics of a 25° roll-in
// about a wings-level operating point).
class KnownRemainder {
 public:
  virtual ~KnownRemainder() = default;
  virtual Eigen::Index size() const = 0;
  // r(x) of the deviation x from the operating point; no allocation.
  virtual void evaluate(const Eigen::Ref<const Eigen::VectorXd>& x, Eigen::Ref<Eigen::VectorXd> r) const = 0;
};

// One hypothesis. w ~ N(0, Q); the models of a set share the sensor noise v ~ N(0, R).
struct LinearModel {
  std::string label;
  Eigen::MatrixXd A, B, C, Q;
  std::vector<FaultParameter> parameters;
};

// The bank: [0] nominal, [k] anticipated fault k (k >= 1, the numbering of FaultMode). All
// models share the state, input and output spaces (fault states are augmented into every
// model) so that the IMM can mix their estimates.
struct ModelSet {
  std::vector<LinearModel> models;
  Eigen::MatrixXd R;         // sensor noise covariance
  Eigen::VectorXd x0;        // initial state estimate (deviation)
  Eigen::MatrixXd P0;        // its covariance
  Eigen::VectorXd u_op;      // operating-point inputs, subtracted from the measured commands
  Eigen::VectorXd y_op;      // operating-point outputs, subtracted from the measurements
  // Angle outputs whose deviation is taken the short way round, in (−π, π] (a heading of
  // 180 deg measured as −179 deg is a deviation of 1 deg).
  std::vector<Eigen::Index> wrapped_outputs;
  // Optional: the known remainder and its discrete input matrix E (n x remainder->size()).
  std::shared_ptr<const KnownRemainder> remainder;
  Eigen::MatrixXd remainder_input;

  Eigen::Index num_states() const { return x0.size(); }
  Eigen::Index num_inputs() const { return u_op.size(); }
  Eigen::Index num_outputs() const { return y_op.size(); }
  // The labels of models 1..N-1, as FaultMode's describe() takes them.
  std::vector<std::string> fault_labels() const;
  // Throws std::invalid_argument naming the first inconsistent size or non-finite entry.
  void validate() const;
};

}  // namespace b747::fdi
