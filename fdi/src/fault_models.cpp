#include "fdi/fault_models.h"

#include <stdexcept>

namespace b747::fdi {
namespace {

struct FaultStates {
  Eigen::Index position = 0;
  Eigen::Index rate = -1;  // -1: a lock has no rate state
  Eigen::Index first_input = 0;
};

Eigen::Index first_nonzero(const Eigen::VectorXd& v) {
  for (Eigen::Index i = 0; i < v.size(); ++i) {
    if (v[i] != 0) return i;
  }
  return -1;
}

}  // namespace

ModelSet build_fault_model_set(const NominalModel& nominal, const std::vector<InputFault>& faults,
                               const FaultModelParams& params, double dt_s) {
  const Eigen::Index n0 = nominal.A.rows(), m = nominal.B.cols(), p = nominal.C.rows();
  if (nominal.A.cols() != n0 || nominal.B.rows() != n0 || nominal.C.cols() != n0 ||
      nominal.Q.rows() != n0 || nominal.Q.cols() != n0 || nominal.P0.rows() != n0 ||
      nominal.P0.cols() != n0 || nominal.u_op.size() != m || nominal.y_op.size() != p ||
      !(dt_s > 0)) {
    throw std::invalid_argument("build_fault_model_set: inconsistent nominal model sizes");
  }
  std::vector<FaultStates> states;
  Eigen::Index n = n0;
  for (const InputFault& fault : faults) {
    const Eigen::Index first = fault.direction.size() == m ? first_nonzero(fault.direction) : -1;
    if (first < 0) {
      throw std::invalid_argument("fault '" + fault.label + "': direction needs " +
                                  std::to_string(m) + " entries, not all zero");
    }
    FaultStates s{n++, -1, first};
    if (fault.dynamics == StuckDynamics::runaway) s.rate = n++;
    states.push_back(s);
  }

  const double tracking_var = params.surface_tracking_std * params.surface_tracking_std;
  const double rate_var = params.runaway_rate_std_per_s * params.runaway_rate_std_per_s;
  const double lock_walk_var = params.lock_walk_std_per_sqrt_s * params.lock_walk_std_per_sqrt_s * dt_s;
  const double rate_walk_var =
      params.runaway_rate_walk_std_per_s_sqrt_s * params.runaway_rate_walk_std_per_s_sqrt_s * dt_s;

  // The healthy model: the airframe as given, each stuck position copying the command of its
  // surfaces (θ⁺ = g'u / g'g) and each rate zero, both with their prior spread as noise.
  LinearModel healthy;
  healthy.label = "nominal";
  healthy.A = Eigen::MatrixXd::Zero(n, n);
  healthy.B = Eigen::MatrixXd::Zero(n, m);
  healthy.C = Eigen::MatrixXd::Zero(p, n);
  healthy.Q = Eigen::MatrixXd::Zero(n, n);
  healthy.A.topLeftCorner(n0, n0) = nominal.A;
  healthy.B.topRows(n0) = nominal.B;
  healthy.C.leftCols(n0) = nominal.C;
  healthy.Q.topLeftCorner(n0, n0) = nominal.Q;
  for (std::size_t k = 0; k < faults.size(); ++k) {
    const Eigen::VectorXd& g = faults[k].direction;
    healthy.B.row(states[k].position) = g.transpose() / g.squaredNorm();
    healthy.Q(states[k].position, states[k].position) = tracking_var;
    if (states[k].rate >= 0) healthy.Q(states[k].rate, states[k].rate) = rate_var;
  }

  ModelSet set;
  set.models.push_back(healthy);
  for (std::size_t k = 0; k < faults.size(); ++k) {
    const InputFault& fault = faults[k];
    const FaultStates& s = states[k];
    LinearModel model = healthy;
    model.label = fault.label;
    const Eigen::VectorXd column = nominal.B * fault.direction;
    for (Eigen::Index i = 0; i < m; ++i) {
      if (fault.direction[i] != 0) model.B.col(i).head(n0).setZero();
    }
    model.A.col(s.position).head(n0) = column;
    model.B.row(s.position).setZero();
    model.A(s.position, s.position) = 1;
    model.Q(s.position, s.position) = lock_walk_var;
    const double scale = fault.direction[s.first_input];
    const double offset = nominal.u_op[s.first_input];
    model.parameters.push_back({fault.label + ".position", s.position, scale, offset});
    if (s.rate >= 0) {
      model.A(s.position, s.rate) = dt_s;
      model.A(s.rate, s.rate) = 1;
      model.Q(s.rate, s.rate) = rate_walk_var;
      model.parameters.push_back({fault.label + ".rate", s.rate, scale, 0});
    }
    set.models.push_back(std::move(model));
  }

  set.R = nominal.R;
  set.u_op = nominal.u_op;
  set.y_op = nominal.y_op;
  set.x0 = Eigen::VectorXd::Zero(n);
  set.P0 = Eigen::MatrixXd::Zero(n, n);
  set.P0.topLeftCorner(n0, n0) = nominal.P0;
  for (const FaultStates& s : states) {
    set.P0(s.position, s.position) = tracking_var;
    if (s.rate >= 0) set.P0(s.rate, s.rate) = rate_var;
  }
  set.validate();
  return set;
}

}  // namespace b747::fdi
