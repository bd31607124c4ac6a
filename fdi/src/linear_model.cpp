#include "fdi/linear_model.h"

#include <stdexcept>

namespace b747::fdi {
namespace {

void require(bool ok, const std::string& what) {
  if (!ok) throw std::invalid_argument("ModelSet: " + what);
}

void require_size(const Eigen::MatrixXd& m, Eigen::Index rows, Eigen::Index cols,
                  const std::string& what) {
  require(m.rows() == rows && m.cols() == cols,
          what + " is " + std::to_string(m.rows()) + "x" + std::to_string(m.cols()) +
              ", expected " + std::to_string(rows) + "x" + std::to_string(cols));
  require(m.allFinite(), what + " has a non-finite entry");
}

}  // namespace

std::vector<std::string> ModelSet::fault_labels() const {
  std::vector<std::string> labels;
  for (std::size_t k = 1; k < models.size(); ++k) labels.push_back(models[k].label);
  return labels;
}

void ModelSet::validate() const {
  const Eigen::Index n = num_states(), m = num_inputs(), p = num_outputs();
  require(!models.empty(), "no models");
  require(n > 0 && p > 0, "empty state or output space");
  require_size(R, p, p, "R");
  require_size(P0, n, n, "P0");
  require(x0.allFinite() && u_op.allFinite() && y_op.allFinite(), "non-finite operating point");
  for (const Eigen::Index i : wrapped_outputs) require(i >= 0 && i < p, "wrapped output out of range");
  if (remainder) require_size(remainder_input, n, remainder->size(), "remainder_input");
  for (const LinearModel& model : models) {
    const std::string name = "model '" + model.label + "' ";
    require_size(model.A, n, n, name + "A");
    require_size(model.B, n, m, name + "B");
    require_size(model.C, p, n, name + "C");
    require_size(model.Q, n, n, name + "Q");
    for (const FaultParameter& parameter : model.parameters) {
      require(parameter.state >= 0 && parameter.state < n,
              name + "parameter '" + parameter.label + "' state out of range");
    }
  }
  require((R - R.transpose()).norm() <= 1e-12 * R.norm() && R.llt().info() == Eigen::Success,
          "R is not symmetric positive definite");
}

}  // namespace b747::fdi
