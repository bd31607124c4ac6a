// Goldfarb–Idnani dual active-set method for min ½xᵀHx + gᵀx s.t. Ax ≤ b (docs/qp.md).
//
// Invariant between active-set changes: x minimises the objective subject to a_jᵀx = b_j for the
// active rows j (with one violated row p partly enforced during a chain of drops), and the
// active multipliers are λ ≥ 0, so every iterate is dual feasible; each step raises the dual
// objective until no row is violated. The factorisation kept is J = L⁻ᵀQ with H = LLᵀ and
// L⁻¹N_A = Q[R; 0]; then JᵀHJ = I, J₂ = J(:, q:n) spans the H-orthogonal complement of the
// active normals, and adds/drops are Givens rotations of J's columns and R's rows.
#include "control/qp.h"

#include <algorithm>

#include <Eigen/Jacobi>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace b747::control {
namespace {

// A row is taken as dependent on the active normals when its component in the complement,
// ‖J₂ᵀa‖, is below this fraction of ‖Jᵀa‖: adding it would make R numerically singular.
constexpr double kDependenceTol = 1e-10;
// A row whose norm is below this fraction of the largest row norm is treated as 0·x ≤ b.
constexpr double kZeroRowTol = 1e-14;

constexpr double kInf = std::numeric_limits<double>::infinity();

}  // namespace

const char* to_string(QpStatus status) {
  switch (status) {
    case QpStatus::solved: return "solved";
    case QpStatus::max_iterations: return "max_iterations";
    case QpStatus::infeasible: return "infeasible";
    case QpStatus::numerical_failure: return "numerical_failure";
  }
  return "unknown";
}

DenseQp::DenseQp(int num_variables, int num_constraints, QpSettings settings)
    // constructed in place: assigning a temporary LLT copies its uninitialised status fields
    : n_(num_variables), m_(num_constraints), settings_(settings), llt_(std::max(num_variables, 1)) {
  if (n_ < 1) throw std::invalid_argument("DenseQp: need at least one variable");
  if (m_ < 0) throw std::invalid_argument("DenseQp: negative number of constraints");
  if (settings_.max_iterations < 0) throw std::invalid_argument("DenseQp: max_iterations < 0");
  if (!(settings_.feasibility_tol > 0.0)) {
    throw std::invalid_argument("DenseQp: feasibility_tol must be positive");
  }
  J_.setZero(n_, n_);
  R_.setZero(n_, n_);
  x_.setZero(n_);
  lambda_active_.setZero(n_);
  a_row_.setZero(n_);
  d_.setZero(n_);
  z_.setZero(n_);
  r_.setZero(n_);
  w_.setZero(n_);
  Ax_.setZero(m_);
  inv_row_norm_.setZero(m_);
  row_kind_.assign(static_cast<std::size_t>(m_), RowKind::skipped);
  active_.assign(static_cast<std::size_t>(n_), -1);
  x_solved_.setZero(n_);
  lambda_solved_.setZero(m_);
  solved_active_.assign(static_cast<std::size_t>(n_), -1);
}

QpStatus DenseQp::solve(const Eigen::Ref<const Eigen::MatrixXd>& H,
                        const Eigen::Ref<const Eigen::VectorXd>& g,
                        const Eigen::Ref<const Eigen::MatrixXd>& A,
                        const Eigen::Ref<const Eigen::VectorXd>& b) {
  if (H.rows() != n_ || H.cols() != n_ || g.size() != n_ || A.rows() != m_ ||
      A.cols() != n_ || b.size() != m_) {
    throw std::invalid_argument("DenseQp::solve: sizes differ from the constructor's (n = " +
                                std::to_string(n_) + ", m = " + std::to_string(m_) + ")");
  }
  iterations_ = 0;
  const QpStatus status = run(H, g, A, b);
  if (status != QpStatus::solved) return status;

  x_solved_ = x_;
  lambda_solved_.setZero();
  for (int j = 0; j < q_; ++j) {
    lambda_solved_(active_[j]) = lambda_active_(j);
    solved_active_[j] = active_[j];
  }
  num_solved_active_ = q_;
  num_solved_active_warm_ = q_;
  return status;
}

QpStatus DenseQp::run(const Eigen::Ref<const Eigen::MatrixXd>& H,
                      const Eigen::Ref<const Eigen::VectorXd>& g,
                      const Eigen::Ref<const Eigen::MatrixXd>& A,
                      const Eigen::Ref<const Eigen::VectorXd>& b) {
  if (!H.allFinite() || !g.allFinite() || b.hasNaN()) return QpStatus::numerical_failure;
  llt_.compute(H);
  if (llt_.info() != Eigen::Success) return QpStatus::numerical_failure;
  J_.setIdentity();
  llt_.matrixU().solveInPlace(J_);  // J = L⁻ᵀ, the factor for an empty active set

  if (const QpStatus rows = classify_rows(A, b); rows != QpStatus::solved) return rows;

  q_ = 0;
  if (settings_.warm_start && num_solved_active_warm_ > 0) {
    load_warm_start(g, A, b);
  } else {
    solve_on_active_set(g, b);  // the unconstrained minimiser −H⁻¹g
  }

  const double tol = settings_.feasibility_tol;
  for (;;) {
    Ax_.noalias() = A * x_;
    int p = -1;
    double worst = tol;
    for (int i = 0; i < m_; ++i) {
      if (row_kind_[i] != RowKind::candidate) continue;
      const double violation = (Ax_(i) - b(i)) * inv_row_norm_(i);
      if (violation > worst) {
        worst = violation;
        p = i;
      }
    }
    if (p < 0) break;

    // Raise λ_p from 0 while keeping stationarity, until row p is active (full step) or an
    // active multiplier reaches 0 (partial step: drop that row and go on with the same p).
    double lambda_p = 0.0;
    for (;;) {
      if (iterations_ >= settings_.max_iterations) return QpStatus::max_iterations;
      const int q = q_;
      const int free_dims = n_ - q;
      const bool independent = project_row(A, p);

      // Dual direction: the active multipliers change by t·r per unit t of λ_p.
      auto r = r_.head(q);
      r = -d_.head(q);
      R_.topLeftCorner(q, q).triangularView<Eigen::Upper>().solveInPlace(r);
      double t_partial = kInf;
      int blocking = -1;
      for (int j = 0; j < q; ++j) {
        if (r(j) < 0.0) {
          const double t = -lambda_active_(j) / r(j);
          if (t < t_partial) {
            t_partial = t;
            blocking = j;
          }
        }
      }

      double t_full = kInf;
      if (independent) {
        const double d2_sq = d_.tail(free_dims).squaredNorm();
        t_full = (a_row_.dot(x_) - b(p)) / d2_sq;
      }
      if (blocking < 0 && !independent) {
        // a_p is a nonpositive combination of active rows that it contradicts: λ_p can grow
        // without bound, the dual is unbounded and the primal infeasible.
        return QpStatus::infeasible;
      }

      if (t_full <= t_partial) {
        add_projected_row(p, lambda_p + t_full);
        ++iterations_;
        solve_on_active_set(g, b);
        lambda_active_.head(q_) = lambda_active_.head(q_).cwiseMax(0.0);  // rounding only
        break;
      }
      if (independent) {
        // Primal direction z = −J₂J₂ᵀa_p, i.e. x moves by −t·J₂d₂.
        z_.noalias() = J_.rightCols(free_dims) * d_.tail(free_dims);
        x_ -= t_partial * z_;
      }
      lambda_active_.head(q) += t_partial * r;
      lambda_p += t_partial;
      drop_active(blocking);
      ++iterations_;
    }
  }
  if (!x_.allFinite() || !lambda_active_.head(q_).allFinite()) {
    return QpStatus::numerical_failure;
  }
  return QpStatus::solved;
}

QpStatus DenseQp::classify_rows(const Eigen::Ref<const Eigen::MatrixXd>& A,
                                const Eigen::Ref<const Eigen::VectorXd>& b) {
  // Squared row norms, accumulated column by column (A is column-major).
  inv_row_norm_.setZero();
  for (int j = 0; j < n_; ++j) inv_row_norm_ += A.col(j).cwiseAbs2();
  double largest = 0.0;
  for (int i = 0; i < m_; ++i) {
    if (b(i) == kInf) continue;
    if (!std::isfinite(inv_row_norm_(i))) return QpStatus::numerical_failure;
    largest = std::max(largest, inv_row_norm_(i));
  }
  const double zero_sq = kZeroRowTol * kZeroRowTol * largest;
  for (int i = 0; i < m_; ++i) {
    const double norm_sq = inv_row_norm_(i);
    if (b(i) == kInf) {
      row_kind_[i] = RowKind::skipped;
    } else if (norm_sq <= zero_sq) {
      if (b(i) < -settings_.feasibility_tol) return QpStatus::infeasible;  // 0 ≤ b < 0
      row_kind_[i] = RowKind::skipped;
    } else if (b(i) == -kInf) {
      return QpStatus::infeasible;
    } else {
      row_kind_[i] = RowKind::candidate;
      inv_row_norm_(i) = 1.0 / std::sqrt(norm_sq);
    }
  }
  return QpStatus::solved;
}

void DenseQp::load_warm_start(const Eigen::Ref<const Eigen::VectorXd>& g,
                              const Eigen::Ref<const Eigen::MatrixXd>& A,
                              const Eigen::Ref<const Eigen::VectorXd>& b) {
  // Re-enter the previous active rows that are still constraints and stay independent.
  for (int k = 0; k < num_solved_active_warm_; ++k) {
    const int row = solved_active_[k];
    if (row_kind_[row] != RowKind::candidate) continue;
    if (project_row(A, row)) add_projected_row(row, 0.0);
  }
  // The minimiser on that set is a valid dual start only if its multipliers are ≥ 0; drop the
  // most negative one until they are (ending, at worst, at the empty set: a cold start).
  for (;;) {
    solve_on_active_set(g, b);
    int most_negative = -1;
    double lowest = 0.0;
    for (int j = 0; j < q_; ++j) {
      if (lambda_active_(j) < lowest) {
        lowest = lambda_active_(j);
        most_negative = j;
      }
    }
    if (most_negative < 0) return;
    drop_active(most_negative);
    ++iterations_;
  }
}

bool DenseQp::project_row(const Eigen::Ref<const Eigen::MatrixXd>& A, int row) {
  a_row_ = A.row(row).transpose();
  d_.noalias() = J_.transpose() * a_row_;
  const double d2_sq = d_.tail(n_ - q_).squaredNorm();
  return d2_sq > kDependenceTol * kDependenceTol * d_.squaredNorm();
}

void DenseQp::add_projected_row(int row, double lambda) {
  // Rotate d's complement part into its entry q; the same rotations applied to J's columns keep
  // Jᵀa_row = d, and leave Jᵀ N_A = [R; 0] untouched since they act on columns ≥ q only.
  const int q = q_;
  Eigen::JacobiRotation<double> rotation;
  for (int j = n_ - 1; j > q; --j) {
    double merged = 0.0;
    rotation.makeGivens(d_(j - 1), d_(j), &merged);
    d_(j - 1) = merged;
    d_(j) = 0.0;
    J_.applyOnTheRight(j - 1, j, rotation);
  }
  R_.col(q).head(q + 1) = d_.head(q + 1);
  active_[q] = row;
  lambda_active_(q) = lambda;
  row_kind_[row] = RowKind::active;
  ++q_;
}

void DenseQp::drop_active(int position) {
  row_kind_[active_[position]] = RowKind::candidate;
  const int q = q_;
  for (int c = position; c + 1 < q; ++c) {
    R_.col(c).head(c + 2) = R_.col(c + 1).head(c + 2);
    active_[c] = active_[c + 1];
    lambda_active_(c) = lambda_active_(c + 1);
  }
  // R is now upper Hessenberg from column `position`; restore the triangle row pair by row pair.
  Eigen::JacobiRotation<double> rotation;
  for (int c = position; c + 1 < q; ++c) {
    double merged = 0.0;
    rotation.makeGivens(R_(c, c), R_(c + 1, c), &merged);
    R_(c, c) = merged;
    R_(c + 1, c) = 0.0;
    const int right = q - 2 - c;  // columns c+1 .. q-2
    if (right > 0) R_.middleCols(c + 1, right).applyOnTheLeft(c, c + 1, rotation.adjoint());
    J_.applyOnTheRight(c, c + 1, rotation);
  }
  --q_;
}

void DenseQp::solve_on_active_set(const Eigen::Ref<const Eigen::VectorXd>& g,
                                  const Eigen::Ref<const Eigen::VectorXd>& b) {
  // With x = J y: N_Aᵀx = Rᵀy₁ = b_A, and Jᵀ(Hx + g + N_Aλ) = y + Jᵀg + [R; 0]λ = 0.
  const int q = q_;
  w_.noalias() = J_.transpose() * g;
  auto y1 = z_.head(q);
  for (int j = 0; j < q; ++j) y1(j) = b(active_[j]);
  R_.topLeftCorner(q, q).triangularView<Eigen::Upper>().transpose().solveInPlace(y1);
  auto lambda = lambda_active_.head(q);
  lambda = -(y1 + w_.head(q));
  R_.topLeftCorner(q, q).triangularView<Eigen::Upper>().solveInPlace(lambda);
  z_.tail(n_ - q) = -w_.tail(n_ - q);
  x_.noalias() = J_ * z_;
}

}  // namespace b747::control
