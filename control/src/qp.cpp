// Goldfarb–Idnani dual active-set method for min ½xᵀHx + gᵀx s.t. Ax ≤ b (docs/qp.md).
//
// Invariant between active-set changes: x minimises the objective subject to a_jᵀx = b_j for the
// active rows j (with one violated row p partly enforced during a chain of drops), and the
// active multipliers are λ ≥ 0, so every iterate is dual feasible; each step raises the dual
// objective until no row is violated. The factorisation kept is J = L⁻ᵀQ with H = LLᵀ = UᵀU and
// L⁻¹N_A = Q[R; 0]; then JᵀHJ = I, J₂ = J(:, q:n) spans the H-orthogonal complement of the
// active normals; an add is a Householder reflection of J₂, a drop Givens rotations of J's
// columns and R's rows.
#include "control/qp.h"

#include <algorithm>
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

// The plane rotation G = [c −s; s c] with Gᵀ[p; q] = [r; 0].
struct Givens {
  double c = 1.0, s = 0.0, r = 0.0;
  Givens(double p, double q) : r(std::sqrt(p * p + q * q)) {
    if (r > 0.0) {
      c = p / r;
      s = q / r;
    }
  }
  // (u, v) ← (c·u + s·v, c·v − s·u): columns times G, or rows times Gᵀ.
  void apply(double& u, double& v) const {
    const double a = u;
    u = c * a + s * v;
    v = c * v - s * a;
  }
  void apply_to_columns(Eigen::MatrixXd& M, Eigen::Index i, Eigen::Index j) const {
    double* u = M.col(i).data();
    double* v = M.col(j).data();
    for (Eigen::Index k = 0; k < M.rows(); ++k) apply(u[k], v[k]);
  }
};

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

DenseQp::DenseQp(int num_variables, int num_constraints, QpSettings settings, QpMirror mirror)
    : n_(num_variables), m_(num_constraints), settings_(settings), mirror_(mirror) {
  if (n_ < 1) throw std::invalid_argument("DenseQp: need at least one variable");
  if (m_ < 0) throw std::invalid_argument("DenseQp: negative number of constraints");
  if (mirror_.rows < 0 || 2 * mirror_.rows > m_ || mirror_.columns < 0 || mirror_.columns > n_)
    throw std::invalid_argument("DenseQp: a mirror needs 0 <= rows <= m/2 and 0 <= columns <= n");
  if (settings_.max_iterations < 0) throw std::invalid_argument("DenseQp: max_iterations < 0");
  if (!(settings_.feasibility_tol > 0.0)) {
    throw std::invalid_argument("DenseQp: feasibility_tol must be positive");
  }
  U_.setZero(n_, n_);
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
  b_scaled_.setZero(m_);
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
  if (H.rows() != n_ || H.cols() != n_ || g.size() != n_ || A.rows() != num_matrix_rows() ||
      A.cols() != n_ || b.size() != m_) {
    throw std::invalid_argument("DenseQp::solve: sizes differ from the constructor's (n = " +
                                std::to_string(n_) + ", m = " + std::to_string(m_) +
                                ", mirrored rows = " + std::to_string(mirror_.rows) + ")");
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
  if (!factorize(H)) return QpStatus::numerical_failure;

  std::fill(row_kind_.begin(), row_kind_.end(), RowKind::candidate);  // until classified
  start_from_empty_set(g, b);
  if (settings_.warm_start && num_solved_active_warm_ > 0) load_warm_start(g, A, b);

  product_and_row_norms(A);
  if (const QpStatus rows = classify_rows(b); rows != QpStatus::solved) return rows;
  if (warm_set_conflicts_) {  // a warm row turned out to be a zero row: start cold instead
    for (int j = 0; j < q_; ++j) {
      if (row_kind_[active_[j]] == RowKind::active) row_kind_[active_[j]] = RowKind::candidate;
    }
    start_from_empty_set(g, b);
    product(A);
  }

  const double tol = settings_.feasibility_tol;
  for (bool have_Ax = true;; have_Ax = false) {
    // Violations (a_iᵀx − b_i)/‖a_i‖; the most violated candidate row enters next.
    if (!have_Ax) product(A);
    Ax_.array() = Ax_.array() * inv_row_norm_.array() - b_scaled_.array();
    int p = -1;
    double worst = tol;
    for (int i = 0; i < m_; ++i) {
      if (Ax_(i) > worst && row_kind_[i] == RowKind::candidate) {
        worst = Ax_(i);
        p = i;
      }
    }
    if (p < 0) break;

    // Raise λ_p from 0 while keeping stationarity, until row p is active (full step) or an
    // active multiplier reaches 0 (partial step: drop that row and go on with the same p).
    // λ_p itself only grows, so it never blocks, and the full step recomputes it.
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
        add_projected_row(p);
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
      drop_active(blocking);
      ++iterations_;
    }
  }
  if (!x_.allFinite() || !lambda_active_.head(q_).allFinite()) {
    return QpStatus::numerical_failure;
  }
  return QpStatus::solved;
}

void DenseQp::start_from_empty_set(const Eigen::Ref<const Eigen::VectorXd>& g,
                                   const Eigen::Ref<const Eigen::VectorXd>& b) {
  // J = L⁻ᵀ = U⁻¹, column by column: U J(:, k) = e_k gives
  // J(0:k, k) = −J(0:k, 0:k) U(0:k, k) / U(k, k), a triangular product with the columns before.
  J_.setZero();
  for (int k = 0; k < n_; ++k) {
    const double inv_diag = 1.0 / U_(k, k);
    auto column = J_.col(k).head(k);
    column.noalias() = J_.topLeftCorner(k, k).triangularView<Eigen::Upper>() * U_.col(k).head(k);
    column *= -inv_diag;
    J_(k, k) = inv_diag;
  }
  q_ = 0;
  solve_on_active_set(g, b);  // the unconstrained minimiser −H⁻¹g
}

void DenseQp::product_and_row_norms(const Eigen::Ref<const Eigen::MatrixXd>& A) {
  // Reading A dominates the cost at these sizes, so the squared row norms share the first pass
  // over A with the first product Ax, four columns per sweep to cut loads and stores of the
  // m-vectors by four.
  const int rows = num_matrix_rows();
  auto Ax = Ax_.head(rows);
  auto norm_sq = inv_row_norm_.head(rows);
  Ax.setZero();
  norm_sq.setZero();
  int j = 0;
  for (; j + 4 <= n_; j += 4) {
    Ax += x_(j) * A.col(j) + x_(j + 1) * A.col(j + 1) + x_(j + 2) * A.col(j + 2) +
          x_(j + 3) * A.col(j + 3);
    norm_sq += A.col(j).cwiseAbs2() + A.col(j + 1).cwiseAbs2() + A.col(j + 2).cwiseAbs2() +
               A.col(j + 3).cwiseAbs2();
  }
  for (; j < n_; ++j) {
    Ax += x_(j) * A.col(j);
    norm_sq += A.col(j).cwiseAbs2();
  }
  inv_row_norm_.tail(mirror_.rows) = norm_sq.tail(mirror_.rows);
  add_mirrors(A);
}

void DenseQp::product(const Eigen::Ref<const Eigen::MatrixXd>& A) {
  Ax_.head(num_matrix_rows()).noalias() = A * x_;
  add_mirrors(A);
}

void DenseQp::add_mirrors(const Eigen::Ref<const Eigen::MatrixXd>& A) {
  // [−c e]x = 2·ex − [c e]x: the rows of A are multiplied as if there were no mirrors, and a
  // mirror reads only its row's unflipped columns again.
  const int p = mirror_.rows, c = mirror_.columns;
  auto mirrors = Ax_.tail(p);
  mirrors.noalias() = A.bottomRows(p).rightCols(n_ - c) * x_.tail(n_ - c);
  mirrors = 2.0 * mirrors - Ax_.segment(num_matrix_rows() - p, p);
}

bool DenseQp::factorize(const Eigen::Ref<const Eigen::MatrixXd>& H) {
  // Bordered Cholesky H = UᵀU from the lower triangle (the documented contract: callers such as
  // the SPC fill only that one): Uᵀ(0:k, 0:k) U(0:k, k) = H(k, 0:k)ᵀ and
  // U(k, k)² = H(k, k) − ‖U(0:k, k)‖². Hand-written because at n ≈ 36 Eigen's blocked LLT and
  // the matching triangular inverse spend more time packing blocks than computing.
  for (int k = 0; k < n_; ++k) {
    auto column = U_.col(k).head(k);
    column = H.row(k).head(k).transpose();
    U_.topLeftCorner(k, k).triangularView<Eigen::Upper>().transpose().solveInPlace(column);
    const double pivot = H(k, k) - column.squaredNorm();
    if (!(pivot > 0.0)) return false;  // not positive definite (or NaN)
    U_(k, k) = std::sqrt(pivot);
  }
  return true;
}

QpStatus DenseQp::classify_rows(const Eigen::Ref<const Eigen::VectorXd>& b) {
  auto& norm_sq = inv_row_norm_;  // on entry
  double largest = 0.0;
  for (int i = 0; i < m_; ++i) {
    if (b(i) == kInf) continue;
    if (!std::isfinite(norm_sq(i))) return QpStatus::numerical_failure;
    largest = std::max(largest, norm_sq(i));
  }
  const double zero_sq = kZeroRowTol * kZeroRowTol * largest;
  // Skipped rows get scaled bound +∞ and weight 0, so the scan sees them as −∞ (or NaN for a
  // non-finite row with b = +∞), never as the most violated row.
  // 1/‖a_i‖ for every row in one vectorised pass (most rows are kept), then the exceptions.
  b_scaled_ = norm_sq.cwiseSqrt().cwiseInverse();
  warm_set_conflicts_ = false;
  for (int i = 0; i < m_; ++i) {
    if (b(i) == kInf || norm_sq(i) <= zero_sq) {
      if (b(i) < -settings_.feasibility_tol) return QpStatus::infeasible;  // 0·x ≤ b < 0
      warm_set_conflicts_ = warm_set_conflicts_ || row_kind_[i] == RowKind::active;
      row_kind_[i] = RowKind::skipped;
      norm_sq(i) = 0.0;
      b_scaled_(i) = kInf;
    } else if (b(i) == -kInf) {
      return QpStatus::infeasible;
    } else {
      norm_sq(i) = b_scaled_(i);
      b_scaled_(i) = b(i) * norm_sq(i);
    }
  }
  return QpStatus::solved;
}

void DenseQp::load_warm_start(const Eigen::Ref<const Eigen::VectorXd>& g,
                              const Eigen::Ref<const Eigen::MatrixXd>& A,
                              const Eigen::Ref<const Eigen::VectorXd>& b) {
  // Re-enter the previous active rows that are still finite constraints and stay independent
  // (this also rejects exact zero rows; tiny ones are caught when the rows are classified).
  for (int k = 0; k < num_solved_active_warm_; ++k) {
    const int row = solved_active_[k];
    if (!std::isfinite(b(row))) continue;
    if (project_row(A, row)) add_projected_row(row);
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
  const int rows = num_matrix_rows();
  a_row_ = A.row(row < rows ? row : row - mirror_.rows).transpose();
  if (row >= rows) a_row_.head(mirror_.columns) = -a_row_.head(mirror_.columns);
  // A bound or a rate row has one or two nonzeros: Jᵀa is then that many rows of J, scaled and
  // summed, which is what the dense product computes too (its other terms are exact zeros).
  int nonzero[2], count = 0;
  for (int k = 0; k < n_ && count <= 2; ++k)
    if (a_row_(k) != 0.0) {
      if (count < 2) nonzero[count] = k;
      ++count;
    }
  if (count <= 2) {
    d_.setZero();
    for (int c = 0; c < count; ++c) d_ += a_row_(nonzero[c]) * J_.row(nonzero[c]).transpose();
  } else {
    d_.noalias() = J_.transpose() * a_row_;
  }
  const double d2_sq = d_.tail(n_ - q_).squaredNorm();
  return d2_sq > kDependenceTol * kDependenceTol * d_.squaredNorm();
}

void DenseQp::add_projected_row(int row) {
  // A Householder reflection P of the complement maps d₂ to αe₁; with J₂ ← J₂P (P = Pᵀ) the
  // relation Jᵀa_row = d still holds, and Jᵀ N_A = [R; 0] is untouched since J₁ is unchanged.
  // One reflection costs 4n(n−q) flops against 6n(n−q) for a chain of Givens rotations.
  const int q = q_;
  const int free_dims = n_ - q;
  auto d2 = d_.tail(free_dims);
  if (free_dims > 1 && d2.tail(free_dims - 1).squaredNorm() > 0.0) {
    const double alpha = d2(0) > 0.0 ? -d2.norm() : d2.norm();
    d2(0) -= alpha;  // d₂ becomes v = d₂ − αe₁
    const double beta = 2.0 / d2.squaredNorm();
    auto w = w_.head(n_);
    w.noalias() = J_.rightCols(free_dims) * d2;
    w *= beta;
    J_.rightCols(free_dims).noalias() -= w * d2.transpose();
    d2.setZero();
    d2(0) = alpha;
  }
  R_.col(q).head(q + 1) = d_.head(q + 1);
  active_[q] = row;
  lambda_active_(q) = 0.0;  // set by the solve_on_active_set that follows every add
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
  for (int c = position; c + 1 < q; ++c) {
    const Givens rotation(R_(c, c), R_(c + 1, c));
    R_(c, c) = rotation.r;
    R_(c + 1, c) = 0.0;
    for (int k = c + 1; k + 1 < q; ++k) rotation.apply(R_(c, k), R_(c + 1, k));
    rotation.apply_to_columns(J_, c, c + 1);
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
