// A dense convex QP solver on Eigen, sized once at construction (no allocation in solve()):
//
//   minimise   ½ xᵀ H x + gᵀ x     over x ∈ ℝⁿ
//   subject to A x ≤ b              (m constraints; one with b = +∞ is inactive and never added)
//
// A two-sided soft bound l − ε ≤ cᵀu ≤ h + ε is the row pair [c e] ≤ h, [−c e] ≤ −l, whose
// coefficients agree up to the sign of c. A QpMirror passes such pairs once: the last `rows` rows
// of the matrix given to solve() also stand for their mirror images, the rows with their first
// `columns` coefficients negated. The mirrors are constraints m − rows … m − 1, in the order of
// the rows they mirror, so b, multipliers() and active_set() count m constraints while the
// matrix has m − rows.
//
// H must be symmetric positive definite (only its lower triangle is read). The algorithm is the
// Goldfarb–Idnani dual active-set method, warm-started from the previous solve's active set when
// one exists. A status says how a solve ended; only misuse (wrong sizes) throws. solution(),
// multipliers() and active_set() describe the last *solved* problem and are never overwritten by
// an intermediate iterate. docs/qp.md derives the steps and lists the tests.
#pragma once

#include <Eigen/Core>
#include <span>
#include <vector>

namespace b747::control {

enum class QpStatus {
  solved,             // KKT point found: Hx + g + Aᵀλ = 0, Ax ≤ b (within tolerance), λ ≥ 0
  max_iterations,     // active-set change budget spent before optimality
  infeasible,         // a certificate was found: a violated row is a nonpositive combination
                      // of active rows (dual unbounded), a zero row with b < 0, or b = −∞
  numerical_failure,  // H not positive definite, or a non-finite number in the data
};

const char* to_string(QpStatus status);

struct QpMirror {
  int rows = 0;     // mirrored rows, the last of the matrix
  int columns = 0;  // leading columns whose sign a mirror flips
};

struct QpSettings {
  int max_iterations = 200;        // active-set changes (adds + drops) per solve, ≥ 0
  double feasibility_tol = 1e-9;   // accepted violation (a_iᵀx − b_i)/‖a_i‖, a distance in x
  bool warm_start = true;          // start from the previous solved active set
};

class DenseQp {
 public:
  DenseQp(int num_variables, int num_constraints, QpSettings settings = {}, QpMirror mirror = {});

  // Throws std::invalid_argument unless H is n×n, g n, A (m − mirror rows)×n, b m.
  QpStatus solve(const Eigen::Ref<const Eigen::MatrixXd>& H,
                 const Eigen::Ref<const Eigen::VectorXd>& g,
                 const Eigen::Ref<const Eigen::MatrixXd>& A,
                 const Eigen::Ref<const Eigen::VectorXd>& b);

  // The last solved minimiser and its multipliers (λ ≥ 0, one per constraint, mirrors included;
  // zero off the active set). Zero before the first successful solve.
  const Eigen::VectorXd& solution() const { return x_solved_; }
  const Eigen::VectorXd& multipliers() const { return lambda_solved_; }
  int iterations() const { return iterations_; }  // of the last call, whatever its status
  int active_set_size() const { return num_solved_active_; }  // of the last solved problem
  // Row indices of the last solved problem's active set, in the order they were added.
  std::span<const int> active_set() const {
    return {solved_active_.data(), static_cast<std::size_t>(num_solved_active_)};
  }
  void clear_warm_start() { num_solved_active_warm_ = 0; }

  int num_variables() const { return n_; }
  int num_constraints() const { return m_; }
  int num_matrix_rows() const { return m_ - mirror_.rows; }  // rows of the A that solve() takes
  const QpSettings& settings() const { return settings_; }

 private:
  enum class RowKind : unsigned char { skipped, candidate, active };

  QpStatus run(const Eigen::Ref<const Eigen::MatrixXd>& H,
               const Eigen::Ref<const Eigen::VectorXd>& g,
               const Eigen::Ref<const Eigen::MatrixXd>& A,
               const Eigen::Ref<const Eigen::VectorXd>& b);
  // H = UᵀU; false unless H is positive definite.
  bool factorize(const Eigen::Ref<const Eigen::MatrixXd>& H);
  // J = L⁻ᵀ, no active rows, x = −H⁻¹g.
  void start_from_empty_set(const Eigen::Ref<const Eigen::VectorXd>& g,
                            const Eigen::Ref<const Eigen::VectorXd>& b);
  // Ax_ = A x and the squared row norms into inv_row_norm_, in one pass over A.
  void product_and_row_norms(const Eigen::Ref<const Eigen::MatrixXd>& A);
  void product(const Eigen::Ref<const Eigen::MatrixXd>& A);  // Ax_ = A x
  void add_mirrors(const Eigen::Ref<const Eigen::MatrixXd>& A);  // the mirrors' Ax from their rows'
  // From the squared row norms in inv_row_norm_: skipped rows, 1/‖a_i‖ and b_i/‖a_i‖.
  QpStatus classify_rows(const Eigen::Ref<const Eigen::VectorXd>& b);
  void load_warm_start(const Eigen::Ref<const Eigen::VectorXd>& g,
                       const Eigen::Ref<const Eigen::MatrixXd>& A,
                       const Eigen::Ref<const Eigen::VectorXd>& b);
  // d = Jᵀ a_row; returns whether a_row is independent of the active normals.
  bool project_row(const Eigen::Ref<const Eigen::MatrixXd>& A, int row);
  void add_projected_row(int row);  // after project_row(row) returned true
  void drop_active(int position);
  // x and λ_A of the equality-constrained minimiser on the active set (λ as computed: the warm
  // start reads its sign).
  void solve_on_active_set(const Eigen::Ref<const Eigen::VectorXd>& g,
                           const Eigen::Ref<const Eigen::VectorXd>& b);

  int n_;
  int m_;
  QpSettings settings_;
  QpMirror mirror_;

  Eigen::MatrixXd U_;  // upper Cholesky factor, H = UᵀU (U = Lᵀ)
  Eigen::MatrixXd J_;  // L⁻ᵀQ: columns [0, q) span the active normals, [q, n) their complement
  Eigen::MatrixXd R_;  // q×q upper-triangular: Jᵀ N_A = [R; 0]
  Eigen::VectorXd x_;
  Eigen::VectorXd lambda_active_;  // multipliers of active_[0..q)
  Eigen::VectorXd a_row_;          // the row being added, contiguous
  Eigen::VectorXd d_;              // Jᵀ a_row
  Eigen::VectorXd z_;              // primal step direction
  Eigen::VectorXd r_;              // dual step direction of the active multipliers
  Eigen::VectorXd w_;              // scratch: Jᵀg, or J₂v of a Householder add
  Eigen::VectorXd Ax_;             // A x, then the scaled violations
  Eigen::VectorXd inv_row_norm_;   // 1/‖a_i‖, 0 on skipped rows
  Eigen::VectorXd b_scaled_;       // b_i/‖a_i‖, +∞ on skipped rows
  std::vector<RowKind> row_kind_;
  std::vector<int> active_;
  int q_ = 0;
  int iterations_ = 0;
  bool warm_set_conflicts_ = false;

  Eigen::VectorXd x_solved_;
  Eigen::VectorXd lambda_solved_;
  std::vector<int> solved_active_;
  int num_solved_active_ = 0;
  int num_solved_active_warm_ = 0;  // how much of solved_active_ a warm start may use
};

}  // namespace b747::control
