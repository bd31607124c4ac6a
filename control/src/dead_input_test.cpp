#include "control/dead_input_test.h"

#include <algorithm>
#include <limits>
#include <stdexcept>

namespace b747::control {

DeadInputTest::DeadInputTest(int num_inputs, int num_outputs, int past_horizon, int window)
    : m_(num_inputs), l_(num_outputs), p_(past_horizon), q_(num_inputs + num_outputs), window_(window) {
  if (window_ < 1) throw std::invalid_argument("DeadInputTest: window must be >= 1 sample");
  terms_.setZero(window_, 1 + 3 * m_);
  e_.setZero(l_);
  f_.setZero(l_);
  b_.setZero(l_);
  evidence_.setZero(m_);
  estimate_.setZero(m_);
  sums_.setZero(1 + 3 * m_);
  travel_lo_.setConstant(m_, -std::numeric_limits<double>::infinity());
  travel_hi_.setConstant(m_, std::numeric_limits<double>::infinity());
}

void DeadInputTest::set_travel(const Eigen::Ref<const Eigen::VectorXd>& lo, const Eigen::Ref<const Eigen::VectorXd>& hi) {
  if (lo.size() != m_ || hi.size() != m_ || (lo.array() > hi.array()).any())
    throw std::invalid_argument("DeadInputTest::set_travel: m bounds, lo <= hi");
  travel_lo_ = lo;
  travel_hi_ = hi;
}

void DeadInputTest::clear() {
  terms_.setZero();
  next_ = samples_ = 0;
  evidence_.setZero();
  estimate_.setZero();
}

void DeadInputTest::add(const SpcPredictor& predictor, const Eigen::Ref<const Eigen::VectorXd>& past_window,
                        const Eigen::Ref<const Eigen::VectorXd>& innovation) {
  const auto xi = predictor.xi();
  e_ = innovation;
  predictor.whiten(e_);
  auto row = terms_.row(next_);
  row(0) = e_.squaredNorm();
  for (int i = 0; i < m_; ++i) {
    f_ = innovation;
    b_.setZero();
    for (int s = 0; s < p_; ++s) {
      const int c = s * q_ + i;
      f_.noalias() += xi.col(c) * past_window(c);
      b_ += xi.col(c);
    }
    predictor.whiten(f_);
    predictor.whiten(b_);
    row(1 + 3 * i) = f_.squaredNorm();
    row(2 + 3 * i) = b_.dot(f_);
    row(3 + 3 * i) = b_.squaredNorm();
  }
  next_ = (next_ + 1) % window_;
  if (samples_ < window_) ++samples_;

  sums_.noalias() = terms_.colwise().sum().transpose();
  const Eigen::VectorXd& sums = sums_;
  for (int i = 0; i < m_; ++i) {
    const double ff = sums(1 + 3 * i), fb = sums(2 + 3 * i), bb = sums(3 + 3 * i);
    // b̃ = 0: the predictor gives input i no steady effect; H_i is then H_0 with input i's
    // moves removed, c is free
    const double free = bb > 0.0 ? fb / bb : 0.0;
    estimate_(i) = std::clamp(free, travel_lo_(i), travel_hi_(i));
    // the least-squares c within the input's travel; J_i(c) = ff − 2c·fb + c²·bb, by its closed
    // form where the travel does not bind (fewer roundings, and the unbounded test unchanged)
    const double j_i = estimate_(i) == free ? (bb > 0.0 ? ff - fb * fb / bb : ff)
                                            : ff - 2.0 * estimate_(i) * fb + estimate_(i) * estimate_(i) * bb;
    evidence_(i) = sums(0) - j_i;
  }
}

}  // namespace b747::control
