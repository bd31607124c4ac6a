// A dense convex QP solver on Eigen, sized once at construction (no allocation in solve()):
//
//   minimise   ½ xᵀ H x + gᵀ x     over x ∈ ℝⁿ
//   subject to A x ≤ b              (m rows; a row with b = +∞ is inactive and never added)
//
// H must be symmetric positive definite. The algorithm is the Goldfarb–Idnani dual active-set
// method, warm-started from the previous solve's active set when the sizes match. A status
// says how a solve ended; only misuse (wrong sizes) throws. solution() holds the last *solved*
// x and is never overwritten by an intermediate iterate.
#pragma once

#include <Eigen/Core>

namespace b747::control {

enum class QpStatus { solved, max_iterations, infeasible, numerical_failure };

const char* to_string(QpStatus status);

struct QpSettings {
  int max_iterations = 200;         // active-set changes per solve
  double feasibility_tol = 1e-9;    // accepted A x - b violation
  bool warm_start = true;           // start from the previous active set
};

class DenseQp {
 public:
  DenseQp(int num_variables, int num_constraints, QpSettings settings = {});

  QpStatus solve(const Eigen::Ref<const Eigen::MatrixXd>& H,
                 const Eigen::Ref<const Eigen::VectorXd>& g,
                 const Eigen::Ref<const Eigen::MatrixXd>& A,
                 const Eigen::Ref<const Eigen::VectorXd>& b);

  // The last solved minimiser and its multipliers (λ ≥ 0, one per row of A).
  const Eigen::VectorXd& solution() const;
  const Eigen::VectorXd& multipliers() const;
  int iterations() const;           // of the last solve
  int active_set_size() const;      // of the last solve
  void clear_warm_start();

 private:
  // implementation-defined workspace, all sized in the constructor
  struct Workspace;
  // (the implementation chooses its members; this header fixes only the public contract)
};

}  // namespace b747::control
