// Test problems and checks for DenseQp: seeded random QPs, an MPC-shaped QP sequence like the
// SPC's (paper eqs. 20-30, with one soft-output slack), KKT residuals and a brute-force
// active-set enumeration oracle. Shared by tests/control/qp_*_test.cpp and tests/bench/qp_bench.cpp.
#pragma once

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>
#include <optional>
#include <random>
#include <stdexcept>
#include <vector>

#include "control/qp.h"

namespace b747::control::qp_test {

inline constexpr double kInf = std::numeric_limits<double>::infinity();

// Bit-reproducible variates on mt19937_64 (std:: distributions are not specified bit for bit).
class Random {
 public:
  explicit Random(std::uint64_t seed) : engine_(seed) {}
  double uniform() {  // in (0, 1)
    return (static_cast<double>(engine_() >> 11) + 0.5) * 0x1.0p-53;
  }
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
  double normal() {  // Box–Muller, one of the pair
    return std::sqrt(-2.0 * std::log(uniform())) * std::cos(2.0 * std::numbers::pi * uniform());
  }
  int integer(int lo, int hi) {  // inclusive
    return lo + static_cast<int>(engine_() % static_cast<std::uint64_t>(hi - lo + 1));
  }
  Eigen::MatrixXd uniform_matrix(int rows, int cols) {
    Eigen::MatrixXd M(rows, cols);
    for (int j = 0; j < cols; ++j)
      for (int i = 0; i < rows; ++i) M(i, j) = uniform(-1.0, 1.0);
    return M;
  }
  Eigen::VectorXd uniform_vector(int size) { return uniform_matrix(size, 1).col(0); }

 private:
  std::mt19937_64 engine_;
};

struct Qp {
  Eigen::MatrixXd H;
  Eigen::VectorXd g;
  Eigen::MatrixXd A;
  Eigen::VectorXd b;
};

enum class Vertex { generic, degenerate };

// H = MᵀM/n + δI (condition number up to about 1/δ); rows of A uniform in [-1, 1]; b chosen so
// that a random point x_f is feasible, strictly for a generic problem, and with about a third of
// the rows through x_f for a degenerate one (so the optimum is often a vertex lying on more than
// n rows, where the multipliers are not unique); g pulls the unconstrained minimiser far
// outside, so that many rows end up active. With a mirror, the last mirror.rows rows are the
// mirror images of the rows before them (as QpMirror defines them).
inline Qp random_feasible_qp(Random& random, int n, int m, double delta = 1e-2,
                             Vertex vertex = Vertex::generic, QpMirror mirror = {}) {
  Qp qp;
  const Eigen::MatrixXd M = random.uniform_matrix(n, n);
  qp.H = M.transpose() * M / n + delta * Eigen::MatrixXd::Identity(n, n);
  qp.A = random.uniform_matrix(m, n);
  const int p = mirror.rows, c = mirror.columns;
  qp.A.bottomRows(p) = qp.A.middleRows(m - 2 * p, p);
  qp.A.bottomLeftCorner(p, c) *= -1.0;
  const Eigen::VectorXd x_feasible = random.uniform_vector(n);
  qp.b = qp.A * x_feasible;
  for (int i = 0; i < m; ++i) {
    qp.b(i) += vertex == Vertex::degenerate ? std::max(0.0, random.uniform(-0.5, 1.0))
                                            : random.uniform(0.01, 1.0);
  }
  const Eigen::VectorXd x_target = x_feasible + 3.0 * random.uniform_vector(n);
  qp.g = -qp.H * x_target;
  return qp;
}

struct KktResiduals {
  double stationarity = 0;     // ‖Hx + g + Aᵀλ‖∞ / (1 + ‖Hx‖∞ + ‖g‖∞)
  double primal = 0;           // max (a_iᵀx − b_i)₊ / ‖a_i‖
  double dual = 0;             // max (−λ_i)₊, and |λ_i| on rows with b = +∞
  double complementarity = 0;  // max λ_i |a_iᵀx − b_i| / ((1 + ‖Hx‖∞ + ‖g‖∞)(1 + ‖x‖∞))
  double max() const { return std::max({stationarity, primal, dual, complementarity}); }
};

inline KktResiduals kkt_residuals(const Qp& qp, const Eigen::VectorXd& x,
                                  const Eigen::VectorXd& lambda) {
  KktResiduals k;
  const Eigen::VectorXd Hx = qp.H * x;
  const double scale = 1.0 + Hx.lpNorm<Eigen::Infinity>() + qp.g.lpNorm<Eigen::Infinity>();
  const Eigen::VectorXd Ax = qp.A * x;
  Eigen::VectorXd grad = Hx + qp.g;
  for (int i = 0; i < qp.A.rows(); ++i) {
    if (qp.b(i) == kInf) {
      k.dual = std::max(k.dual, std::abs(lambda(i)));
      continue;
    }
    grad += lambda(i) * qp.A.row(i).transpose();
    const double slack = Ax(i) - qp.b(i);
    const double norm = qp.A.row(i).norm();
    if (norm > 0) k.primal = std::max(k.primal, slack / norm);
    else if (qp.b(i) < 0) k.primal = kInf;
    k.dual = std::max(k.dual, -lambda(i));
    k.complementarity = std::max(
        k.complementarity,
        lambda(i) * std::abs(slack) / (scale * (1.0 + x.lpNorm<Eigen::Infinity>())));
  }
  k.stationarity = grad.lpNorm<Eigen::Infinity>() / scale;
  return k;
}

// Exact oracle for tiny problems: the KKT point is the equality-constrained minimiser of some
// linearly independent subset S of at most n rows (Carathéodory) that is primal feasible with
// λ_S ≥ 0. Returns nothing when no subset qualifies, i.e. when the problem is infeasible.
inline std::optional<Eigen::VectorXd> brute_force_minimiser(const Qp& qp) {
  const int n = static_cast<int>(qp.H.rows());
  const int m = static_cast<int>(qp.A.rows());
  const double tol = 1e-10;
  for (unsigned subset = 0; subset < (1u << m); ++subset) {
    int size = 0;
    for (int i = 0; i < m; ++i) size += (subset >> i) & 1u;
    if (size > n) continue;
    bool usable = true;
    for (int i = 0; i < m; ++i)
      if (((subset >> i) & 1u) && qp.b(i) == kInf) usable = false;
    if (!usable) continue;
    Eigen::MatrixXd K = Eigen::MatrixXd::Zero(n + size, n + size);
    Eigen::VectorXd rhs(n + size);
    K.topLeftCorner(n, n) = qp.H;
    rhs.head(n) = -qp.g;
    for (int i = 0, k = 0; i < m; ++i) {
      if (!((subset >> i) & 1u)) continue;
      K.block(n + k, 0, 1, n) = qp.A.row(i);
      K.block(0, n + k, n, 1) = qp.A.row(i).transpose();
      rhs(n + k) = qp.b(i);
      ++k;
    }
    const Eigen::FullPivLU<Eigen::MatrixXd> lu(K);
    if (!lu.isInvertible()) continue;
    const Eigen::VectorXd sol = lu.solve(rhs);
    const Eigen::VectorXd x = sol.head(n);
    bool kkt = (sol.tail(size).array() >= -tol).all();
    for (int i = 0; i < m && kkt; ++i) {
      if (qp.b(i) == kInf) continue;
      const double norm = qp.A.row(i).norm();
      const double slack = qp.A.row(i).dot(x) - qp.b(i);
      kkt = norm > 0 ? slack <= tol * (1.0 + norm * x.lpNorm<Eigen::Infinity>()) : qp.b(i) >= 0;
    }
    if (kkt) return x;
  }
  return std::nullopt;
}

// A receding-horizon MPC on a random stable plant, condensed as in the paper (eqs. 20-30):
// x = [u_t … u_{t+N_c−1}; ε], cost ‖ŷ − r‖² + ρ_u‖u‖² + ρ_Δ‖Δu‖² + ρ₂ε² + ρ₁ε, hard u and Δu
// bounds and soft output bounds. H and A are fixed; g and b change each step with the plant
// state, the previous input and the reference, so consecutive problems vary slowly.
// Rows: u, −u, Δu, −Δu bounds, then the upper output bounds [G −1], the lower ones [−G −1] and
// ε ≥ 0; with Rows::mirrored_last, ε ≥ 0 comes before the output bounds, so that the lower ones
// are the mirrors (QpMirror) of the upper ones and solve() may take A without them.
class MpcSequence {
 public:
  static constexpr int kOutputs = 7, kStates = 8, kControlHorizon = 5, kPredictionHorizon = 20;
  enum class Rows { slack_last, mirrored_last };

  MpcSequence(int num_inputs, std::uint64_t seed, Rows rows = Rows::slack_last)
      : mu_(num_inputs), rows_(rows), random_(seed) {
    // Plant: 2×2 rotation blocks with radius 0.85-0.97, random B and C.
    Ap_.setZero(kStates, kStates);
    for (int k = 0; k < kStates; k += 2) {
      const double radius = random_.uniform(0.85, 0.97), angle = random_.uniform(0.05, 0.6);
      Ap_(k, k) = Ap_(k + 1, k + 1) = radius * std::cos(angle);
      Ap_(k, k + 1) = radius * std::sin(angle);
      Ap_(k + 1, k) = -Ap_(k, k + 1);
    }
    Bp_ = random_.uniform_matrix(kStates, mu_) * 0.3;
    Cp_ = random_.uniform_matrix(kOutputs, kStates);
    state_.setZero(kStates);
    u_previous_.setZero(mu_);
    reference_.setZero(kOutputs);

    const int nu = kControlHorizon * mu_, l = kOutputs, np = kPredictionHorizon;
    n_ = nu + 1;
    m_ = 4 * nu + 2 * np * l + 1;
    slack_row_ = rows == Rows::slack_last ? m_ - 1 : 4 * nu;
    upper0_ = rows == Rows::slack_last ? 4 * nu : 4 * nu + 1;
    // Free-response matrix O (y_{t+k} = C A^k x_t) and the blocked forced response G.
    O_.setZero(np * l, kStates);
    G_.setZero(np * l, nu);
    Eigen::MatrixXd Apow = Ap_;  // A^k
    std::vector<Eigen::MatrixXd> markov;  // C A^j B, j = 0..np-1
    Eigen::MatrixXd Aj = Eigen::MatrixXd::Identity(kStates, kStates);
    for (int j = 0; j < np; ++j) {
      markov.push_back(Cp_ * Aj * Bp_);
      Aj = Ap_ * Aj;
    }
    for (int k = 1; k <= np; ++k) {
      O_.middleRows((k - 1) * l, l) = Cp_ * Apow;
      Apow = Ap_ * Apow;
      for (int j = 0; j < k; ++j) {  // u_{t+j} acts on y_{t+k} through C A^{k−1−j} B
        const int block = std::min(j, kControlHorizon - 1);
        G_.block((k - 1) * l, block * mu_, l, mu_) += markov[k - 1 - j];
      }
    }
    Eigen::MatrixXd S = Eigen::MatrixXd::Identity(nu, nu);  // Δū = S ū − E u_{t−1}
    S.bottomLeftCorner(nu - mu_, nu - mu_) -= Eigen::MatrixXd::Identity(nu - mu_, nu - mu_);
    S_delta_ = S;
    qp_.H.setZero(n_, n_);
    qp_.H.topLeftCorner(nu, nu) =
        2.0 * (G_.transpose() * G_ + kInputWeight * Eigen::MatrixXd::Identity(nu, nu) +
               kRateWeight * S.transpose() * S);
    qp_.H(nu, nu) = 2.0 * kSlackQuadratic;
    qp_.A.setZero(m_, n_);
    const Eigen::MatrixXd I = Eigen::MatrixXd::Identity(nu, nu);
    qp_.A.block(0, 0, nu, nu) = I;
    qp_.A.block(nu, 0, nu, nu) = -I;
    qp_.A.block(2 * nu, 0, nu, nu) = S;
    qp_.A.block(3 * nu, 0, nu, nu) = -S;
    qp_.A.block(upper0_, 0, np * l, nu) = G_;
    qp_.A.block(upper0_ + np * l, 0, np * l, nu) = -G_;
    qp_.A.block(upper0_, nu, 2 * np * l, 1).setConstant(-1.0);
    qp_.A(slack_row_, nu) = -1.0;
    qp_.g.setZero(n_);
    qp_.b.setZero(m_);
    update_problem();
  }

  int num_variables() const { return n_; }
  int num_constraints() const { return m_; }
  const Qp& qp() const { return qp_; }
  // With Rows::mirrored_last: the lower output bounds as mirrors, and A without them.
  QpMirror mirror() const {
    if (rows_ != Rows::mirrored_last) throw std::logic_error("MpcSequence::mirror: rows are not mirrored_last");
    return {kPredictionHorizon * kOutputs, n_ - 1};
  }
  auto matrix_without_mirrors() const { return qp_.A.topRows(m_ - mirror().rows); }

  // Applies the first move of a solution, advances the plant one step, and forms the next QP.
  void advance(const Eigen::VectorXd& solution, int step) {
    const Eigen::VectorXd u = solution.head(mu_);
    state_ = Ap_ * state_ + Bp_ * u;
    u_previous_ = u;
    if (step % 40 == 0) {  // a new reference every 4 s at 10 Hz
      for (int i = 0; i < kOutputs; ++i) reference_(i) = random_.uniform(-1.2, 1.2);
    }
    update_problem();
  }

 private:
  static constexpr double kInputWeight = 0.05, kRateWeight = 0.5;
  static constexpr double kSlackQuadratic = 10.0, kSlackLinear = 100.0;
  static constexpr double kUMax = 1.0, kDuMax = 0.15, kYMax = 1.0;

  void update_problem() {
    const int nu = kControlHorizon * mu_, l = kOutputs, np = kPredictionHorizon;
    const Eigen::VectorXd y_free = O_ * state_;
    const Eigen::VectorXd r_f = reference_.replicate(np, 1);
    Eigen::VectorXd Eu = Eigen::VectorXd::Zero(nu);
    Eu.head(mu_) = u_previous_;
    qp_.g.head(nu) = 2.0 * (G_.transpose() * (y_free - r_f) -
                            kRateWeight * S_delta_.transpose() * Eu);
    qp_.g(nu) = kSlackLinear;
    qp_.b.segment(0, nu).setConstant(kUMax);
    qp_.b.segment(nu, nu).setConstant(kUMax);
    qp_.b.segment(2 * nu, nu) = Eu + Eigen::VectorXd::Constant(nu, kDuMax);
    qp_.b.segment(3 * nu, nu) = -Eu + Eigen::VectorXd::Constant(nu, kDuMax);
    qp_.b.segment(upper0_, np * l) = Eigen::VectorXd::Constant(np * l, kYMax) - y_free;
    qp_.b.segment(upper0_ + np * l, np * l) = Eigen::VectorXd::Constant(np * l, kYMax) + y_free;
    qp_.b(slack_row_) = 0.0;
  }

  int mu_;
  Rows rows_;
  int n_ = 0, m_ = 0, slack_row_ = 0, upper0_ = 0;
  Random random_;
  Eigen::MatrixXd Ap_, Bp_, Cp_, O_, G_, S_delta_;
  Eigen::VectorXd state_, u_previous_, reference_;
  Qp qp_;
};

}  // namespace b747::control::qp_test
