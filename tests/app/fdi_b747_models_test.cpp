// The classifier's 747 model set, derived from the configured plant's trim and linearisation at
// the paper's condition (980 m, 92.6 m/s, heading 180 deg, flaps 20), on a linear simulation of
// the full 42-state linearisation (servo states included) with turbulence and Table 2 noise.
// Lives in app_tests because only the app reads config/b747_100_200.yaml.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <cstdio>
#include <functional>
#include <numbers>
#include <random>

#include "aircraft/aircraft_params.h"
#include "aircraft/linearize.h"
#include "aircraft/sensors.h"
#include "aircraft/trim.h"
#include "app/config_reader.h"
#include "fdi/b747_models.h"
#include "fdi/classifier.h"
#include "fdi/discretize.h"

namespace b747::fdi {
namespace {

using aircraft::Control;
constexpr double kDeg = std::numbers::pi / 180.0;
constexpr double kDt = 0.1;
constexpr double kFaultTime_s = 18;  // the paper's onset

const aircraft::Model& model() {
  static const aircraft::Model m = aircraft::build_model(app::load_config<aircraft::AircraftParams>(
      std::string(B747SIM_SOURCE_DIR) + "/config/b747_100_200.yaml"));
  return m;
}

const aircraft::TrimResult& paper_trim() {
  static const aircraft::TrimResult t = [] {
    aircraft::TrimSpec s;
    s.h_m = 980.0;
    s.V_tas_mps = 92.6;
    s.heading_deg = 180.0;
    s.flap_deg = 20.0;
    return aircraft::trim(model(), aircraft::make_data(model()), s);
  }();
  return t;
}

B747ModelParams model_params() {
  B747ModelParams p;
  p.sample_time_s = kDt;
  p.static_servo_time_constant_s = 0.3;
  p.held_controls = {"outer_flaps", "inner_flaps", "landing_gear"};
  p.turbulence_std_mps = 0.5;
  p.turbulence_correlation_time_s = 2.0;
  p.sensor_noise_scale = 1.0;
  // The residualised 0.05 s servo lag, seen through the tiny Table 2 angle noise.
  p.output_model_error_std = {2e-4, 2e-4, 2e-4, 5e-2, 2e-4, 2e-4, 5e-2};
  p.faults.surface_tracking_std = 0.2 * kDeg;
  p.faults.lock_walk_std_per_sqrt_s = 1e-3 * kDeg;
  p.faults.runaway_rate_std_per_s = 0.5 * kDeg;
  p.faults.runaway_rate_walk_std_per_s_sqrt_s = 0.05 * kDeg;
  return p;
}

ClassifierParams classifier_params() {
  ClassifierParams p;
  p.sample_time_s = kDt;
  p.weight_floor = 1e-4;
  p.onset_probability = 1e-4;
  p.recovery_probability = 1e-4;
  p.weight_threshold = 0.9;
  p.anticipated_dwell_s = 1.0;
  p.nis_window_s = 2.0;
  p.nis_false_alarm_probability = 1e-4;
  p.unanticipated_dwell_s = 3.0;
  return p;
}

// Truth: the full linearisation (rigid + 30 servos) with three Gauss–Markov gust states, exact
// ZOH at 10 Hz; servo states of faulted surfaces are overwritten after each step.
class Linear747 {
 public:
  explicit Linear747(std::uint64_t seed) : engine_(seed) {
    const aircraft::LinearModel lin =
        aircraft::linearize(model(), aircraft::make_data(model()), paper_trim().x, paper_trim().u);
    const B747ModelParams p = model_params();
    const Eigen::Index n = lin.A.rows(), na = n + 3;
    Eigen::MatrixXd Ac = Eigen::MatrixXd::Zero(na, na), Bc = Eigen::MatrixXd::Zero(na, lin.B.cols());
    Ac.topLeftCorner(n, n) = lin.A;
    Ac.topRightCorner(n, 3) = -lin.A.middleCols(0, 3);
    Ac.block(11, n, 1, 3).setZero();  // h_m: kinematic
    Ac.block(9, n, 2, 3).setZero();   // horizontal position: kinematic
    const double tau = p.turbulence_correlation_time_s;
    Ac.bottomRightCorner(3, 3) = -Eigen::Matrix3d::Identity() / tau;
    Bc.topRows(n) = lin.B;
    const DiscreteSystem d = discretize_zoh(Ac, Bc, kDt);
    A_ = d.A;
    B_ = d.B;
    C_.resize(lin.C.rows(), na);
    C_ << lin.C, -lin.C.middleCols(0, 3);
    gust_decay_ = std::exp(-kDt / tau);
    gust_drive_ = p.turbulence_std_mps * std::sqrt(1 - gust_decay_ * gust_decay_);
    x_ = Eigen::VectorXd::Zero(na);
    const aircraft::Outputs y0 = aircraft::true_outputs(
        aircraft::observe(model(), aircraft::make_data(model()), paper_trim().x.data()));
    y_trim_ = Eigen::Map<const Eigen::VectorXd>(y0.values.data(), 7);
  }
  static Eigen::Index servo(Control c) {
    return static_cast<Eigen::Index>(aircraft::kNumRigidStates + aircraft::index(c));
  }
  double& servo_deviation(Control c) { return x_[servo(c)]; }
  // Advances one 0.1 s sample under the command deviation du; returns absolute measurements.
  Eigen::VectorXd step(const Eigen::VectorXd& du) {
    Eigen::VectorXd w = Eigen::VectorXd::Zero(x_.size());
    for (Eigen::Index i = 0; i < 3; ++i) w[x_.size() - 3 + i] = gust_drive_ * normal();
    // The gust block of A is e^{−T/τ} I: adding the drive gives the exact Gauss–Markov step.
    x_ = A_ * x_ + B_ * du + w;
    Eigen::VectorXd y = y_trim_ + C_ * x_;
    for (std::size_t i = 0; i < aircraft::kNumOutputs; ++i) {
      y[static_cast<Eigen::Index>(i)] += aircraft::kTable2NoiseSigma[i] * normal();
    }
    return y;
  }

 private:
  double normal() {
    // Box–Muller on mt19937_64 (bit-reproducible across standard libraries).
    if (has_spare_) {
      has_spare_ = false;
      return spare_;
    }
    const double u1 = (static_cast<double>(engine_() >> 11) + 1.0) * 0x1.0p-53;
    const double u2 = static_cast<double>(engine_() >> 11) * 0x1.0p-53;
    const double r = std::sqrt(-2 * std::log(u1));
    spare_ = r * std::sin(2 * std::numbers::pi * u2);
    has_spare_ = true;
    return r * std::cos(2 * std::numbers::pi * u2);
  }
  std::mt19937_64 engine_;
  bool has_spare_ = false;
  double spare_ = 0;
  Eigen::MatrixXd A_, B_, C_;
  Eigen::VectorXd x_, y_trim_;
  double gust_decay_ = 0, gust_drive_ = 0;
};

// Step-wise commands on the controller's groups (Table 1): elevators together, ailerons
// antisymmetric, rudders together, engines together; each group holds a random level 1..3 s.
class GroupExcitation {
 public:
  explicit GroupExcitation(std::uint64_t seed) : engine_(seed) {}
  const Eigen::VectorXd& next() {
    for (std::size_t g = 0; g < kGroups; ++g) {
      if (hold_[g]-- <= 0) {
        level_[g] = kStd[g] * (2 * uniform() - 1) * std::sqrt(3.0);
        hold_[g] = 10 + static_cast<int>(engine_() % 21);
      }
    }
    du_.setZero();
    auto set = [&](Control c, double v) { du_[static_cast<Eigen::Index>(aircraft::index(c))] = v; };
    for (Control c : {Control::right_inner_elevator, Control::left_inner_elevator,
                      Control::right_outer_elevator, Control::left_outer_elevator}) set(c, level_[0]);
    set(Control::right_inner_aileron, level_[1]);
    set(Control::right_outer_aileron, level_[1]);
    set(Control::left_inner_aileron, -level_[1]);
    set(Control::left_outer_aileron, -level_[1]);
    set(Control::upper_rudder, level_[2]);
    set(Control::lower_rudder, level_[2]);
    for (Control c : {Control::engine_1, Control::engine_2, Control::engine_3, Control::engine_4}) set(c, level_[3]);
    return du_;
  }

 private:
  static constexpr std::size_t kGroups = 4;
  static constexpr std::array<double, kGroups> kStd = {0.5 * kDeg, 0.5 * kDeg, 0.5 * kDeg, 0.005};
  double uniform() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }
  std::mt19937_64 engine_;
  std::array<double, kGroups> level_{};
  std::array<int, kGroups> hold_{};
  Eigen::VectorXd du_ = Eigen::VectorXd::Zero(aircraft::kNumControls);
};

struct Outcome {
  FaultMode first{};
  double first_time_s = std::numeric_limits<double>::quiet_NaN();
  FaultMode final{};
  Eigen::VectorXd parameters;
};

const ModelSet& model_set() {
  static const ModelSet set = build_b747_model_set(model(), aircraft::make_data(model()),
                                                   paper_trim(), model_params());
  return set;
}

Outcome run(std::uint64_t seed, double duration_s,
            const std::function<void(double, Linear747&)>& fault) {
  Linear747 plant(seed);
  GroupExcitation excitation(seed + 1);
  Classifier classifier(model_set(), classifier_params());
  const Eigen::VectorXd u_trim =
      Eigen::Map<const Eigen::VectorXd>(paper_trim().u.values.data(), aircraft::kNumControls);
  Outcome out;
  for (int k = 1; k <= static_cast<int>(std::lround(duration_s / kDt)); ++k) {
    const double t = k * kDt;
    const Eigen::VectorXd du = excitation.next();
    const Eigen::VectorXd y = plant.step(du);
    fault(t, plant);
    classifier.step(t, y, u_trim + du);
    if (out.first.nominal() && !classifier.mode().nominal()) {
      out.first = classifier.mode();
      out.first_time_s = classifier.mode_time_s();
    }
  }
  out.final = classifier.mode();
  out.parameters = classifier.parameters();
  return out;
}

TEST(B747Models, SetHasTheFourModelsAndTheirParameters) {
  const ModelSet& set = model_set();
  ASSERT_EQ(set.models.size(), 4u);
  EXPECT_EQ(set.fault_labels(), (std::vector<std::string>{"elevator_lock", "stabilizer_runaway",
                                                           "aileron_lock"}));
  // 10 rigid + 4 engines + 3 gust states, + 1 + 2 + 1 fault states.
  EXPECT_EQ(set.num_states(), 21);
  EXPECT_EQ(set.num_inputs(), 30);
  EXPECT_EQ(set.num_outputs(), 7);
  EXPECT_NEAR(set.y_op[3], 92.6, 1e-9);
  EXPECT_NEAR(set.y_op[6], 980.0, 1e-9);
}

// The residualised servos change the response only at high frequency: below 1 rad/s the
// reduced model's frequency response matches the full linearisation's.
TEST(B747Models, ReductionKeepsTheLowFrequencyResponse) {
  const aircraft::LinearModel lin =
      aircraft::linearize(model(), aircraft::make_data(model()), paper_trim().x, paper_trim().u);
  const ReducedModel r = reduce(model(), lin, model_params());
  auto response = [](const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, const Eigen::MatrixXd& C,
                     double w) {
    const Eigen::MatrixXcd sI_A =
        std::complex<double>(0, w) * Eigen::MatrixXcd::Identity(A.rows(), A.rows()) - A.cast<std::complex<double>>();
    return Eigen::MatrixXcd(C.cast<std::complex<double>>() * sI_A.lu().solve(B.cast<std::complex<double>>()));
  };
  // Columns of the inputs the controller moves; the held controls' columns are left out.
  for (double w : {0.05, 0.2, 1.0}) {
    const Eigen::MatrixXcd full = response(lin.A, lin.B, lin.C, w);
    const Eigen::MatrixXcd reduced = response(r.A, r.B, r.C, w);
    for (Control c : {Control::right_inner_elevator, Control::stabilizer, Control::left_outer_aileron,
                      Control::upper_rudder, Control::engine_2}) {
      const auto j = static_cast<Eigen::Index>(aircraft::index(c));
      const double rel = (full.col(j) - reduced.col(j)).norm() / full.col(j).norm();
      EXPECT_LT(rel, 0.2 * w) << aircraft::name(c) << " at " << w << " rad/s";
    }
  }
}

TEST(B747Models, RudderRunawayIsUnanticipated) {
  double start = 0;
  const Outcome out = run(31, 40, [&](double t, Linear747& plant) {
    double& upper = plant.servo_deviation(Control::upper_rudder);
    if (t < kFaultTime_s) {
      start = upper;
      return;
    }
    const double trim_rad = paper_trim().u[Control::upper_rudder];
    const double position = std::max(-25 * kDeg - trim_rad, start - 50 * kDeg * (t - kFaultTime_s));
    upper = position;
    plant.servo_deviation(Control::lower_rudder) = position;
  });
  std::printf("[ 747 rudder runaway ] first mode %d at %.1f s (onset %.0f s)\n", out.first.value,
              out.first_time_s, kFaultTime_s);
  EXPECT_EQ(out.first, FaultMode{FaultMode::kUnanticipated});
  EXPECT_LT(out.first_time_s, kFaultTime_s + 8);  // the paper: declared 5.2 s after onset
}

}  // namespace
}  // namespace b747::fdi
