// The classifier's 747 model set, derived from the configured plant's trim and linearisation at
// the paper's condition (980 m, 92.6 m/s, heading 180 deg, flaps 20), on a linear simulation of
// the full 42-state linearisation (servo states included) with turbulence and Table 2 noise.
// Lives in app_tests because only the app reads config/b747_100_200.yaml.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <cstdio>
#include <algorithm>
#include <functional>
#include <memory>
#include <numbers>
#include <random>
#include <sstream>
#include <fstream>
#include <filesystem>

#include "aircraft/aircraft_params.h"
#include "aircraft/dryden_scales.h"
#include "aircraft/linearize.h"
#include "aircraft/rigid_body.h"
#include "aircraft/state.h"
#include "aircraft/sensors.h"
#include "aircraft/trim.h"
#include "../fdi/linear_test_systems.h"
#include "app/config_reader.h"
#include "config_errors.h"
#include "paper_condition.h"
#include "paper_model.h"
#include "fdi/b747_models.h"
#include "fdi/classifier.h"
#include "fdi/discretize.h"
#include "fdi/fdi_config.h"
#include "fdi/kalman_filter.h"

namespace b747::fdi {
namespace {

using aircraft::Control;
constexpr double kDeg = std::numbers::pi / 180.0;
constexpr double kDt = 0.1;
constexpr double kFaultTime_s = 18;  // the paper's onset

const aircraft::Model& model() { return test::paper_model(); }

const aircraft::TrimResult& paper_trim() {
  static const aircraft::TrimResult t = aircraft::trim(model(), aircraft::make_data(model()), test::paper_condition());
  return t;
}

const FdiConfig& fdi_config() {
  static const FdiConfig c =
      app::load_config<FdiConfig>(std::string(B747SIM_SOURCE_DIR) + "/config/fdi.yaml");
  return c;
}
// The classifier's model of the harness's own turbulence (kTruthGust*, below): translational
// gusts only. config/fdi.yaml models the nonlinear flight's Dryden field instead (rotary gusts,
// a shorter correlation time); the flights of tests/python/test_fdi_flights.py test that one.
const B747ModelParams& model_params();
const ClassifierParams& classifier_params() { return fdi_config().classifier; }

// Truth: the full linearisation (rigid + 30 servos) with three Gauss–Markov gust states, exact
// ZOH at 10 Hz; servo states of faulted surfaces are overwritten after each step. Its gusts are
// its own (light turbulence, 0.5 m/s with a 2 s correlation), not the classifier's model of them
// (config/fdi.yaml, tuned on the nonlinear flight).
constexpr double kTruthGustStd_mps = 0.5;
constexpr double kTruthGustCorrelation_s = 2.0;

const B747ModelParams& model_params() {
  static const B747ModelParams p = [] {
    B747ModelParams m = fdi_config().models;
    m.turbulence_std_mps = kTruthGustStd_mps;
    m.turbulence_correlation_time_s = kTruthGustCorrelation_s;
    m.turbulence_rate_std_radps = 0;
    m.turbulence_slow_std_mps = 0;
    m.exact_kinematics = false;  // the harness's truth is the linearisation, kinematics included
    return m;
  }();
  return p;
}
class Linear747 {
 public:
  explicit Linear747(std::uint64_t seed) : normal(seed) {
    const aircraft::LinearModel lin =
        aircraft::linearize(model(), aircraft::make_data(model()), paper_trim().x, paper_trim().u);
    const Eigen::Index n = lin.A.rows(), na = n + 3;
    Eigen::MatrixXd Ac = Eigen::MatrixXd::Zero(na, na), Bc = Eigen::MatrixXd::Zero(na, lin.B.cols());
    Ac.topLeftCorner(n, n) = lin.A;
    Ac.topRightCorner(n, 3) = -lin.A.middleCols(0, 3);
    Ac.block(11, n, 1, 3).setZero();  // h_m: kinematic
    Ac.block(9, n, 2, 3).setZero();   // horizontal position: kinematic
    const double tau = kTruthGustCorrelation_s;
    Ac.bottomRightCorner(3, 3) = -Eigen::Matrix3d::Identity() / tau;
    Bc.topRows(n) = lin.B;
    const DiscreteSystem d = discretize_zoh(Ac, Bc, kDt);
    A_ = d.A;
    B_ = d.B;
    C_.resize(lin.C.rows(), na);
    C_ << lin.C, -lin.C.middleCols(0, 3);
    gust_decay_ = std::exp(-kDt / tau);
    gust_drive_ = kTruthGustStd_mps * std::sqrt(1 - gust_decay_ * gust_decay_);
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
  testing::Normal normal;
  Eigen::MatrixXd A_, B_, C_;
  Eigen::VectorXd x_, y_trim_;
  double gust_decay_ = 0, gust_drive_ = 0;
};

// A closed loop like the app's, on the measured outputs only (the classifier must work on
// commands that answer turbulence and references, not on a designed excitation): the paper's
// trajectory (heading 180 → 300 deg at 100 s, descent 980 → 100 m at 200 s) by pitch and bank
// attitude holds on the elevators and ailerons, a sideslip damper on the rudders and a speed
// hold on the four engines. Gains by hand on the linear 747; signs: elevator and aileron
// (right) trailing edge down give nose down and left wing up, rudder positive gives nose left.
class AttitudeHold {
 public:
  explicit AttitudeHold(const Eigen::VectorXd& y_trim) : y_trim_(y_trim) {}
  // Command deviations for the next 0.1 s from the measurement at t_s.
  const Eigen::VectorXd& step(double t_s, const Eigen::VectorXd& y) {
    using aircraft::Output;
    const auto at = [&](Output o) { return y[static_cast<Eigen::Index>(aircraft::index(o))] - y_trim_[static_cast<Eigen::Index>(aircraft::index(o))]; };
    const double phi = at(Output::phi), theta = at(Output::theta), psi = at(Output::psi);
    const double V = at(Output::V_tas), alpha = at(Output::alpha), beta = at(Output::beta);
    const double h = at(Output::h);
    const double psi_ref = t_s >= 100 ? 120 * kDeg : 0.0;
    const double h_ref = t_s >= 200 ? -880.0 : 0.0;
    const double climb_mps = 92.6 * (theta - alpha);
    // Attitude references limited in angle and rate, as an outer loop flies a manoeuvre.
    const double theta_target = std::clamp(0.002 * (h_ref - h) - 0.01 * climb_mps, -6 * kDeg, 6 * kDeg);
    const double phi_target = std::clamp(0.6 * (psi_ref - psi), -15 * kDeg, 15 * kDeg);
    theta_ref_ += std::clamp(theta_target - theta_ref_, -1 * kDeg * kDt, 1 * kDeg * kDt);
    phi_ref_ += std::clamp(phi_target - phi_ref_, -3 * kDeg * kDt, 3 * kDeg * kDt);
    const double theta_ref = theta_ref_, phi_ref = phi_ref_;
    const double theta_rate = first_ ? 0.0 : (theta - theta_prev_) / kDt;
    const double phi_rate = first_ ? 0.0 : (phi - phi_prev_) / kDt;
    first_ = false;
    theta_prev_ = theta;
    phi_prev_ = phi;
    const double elevator = std::clamp(2.0 * (theta - theta_ref) + 1.0 * theta_rate, -15 * kDeg, 15 * kDeg);
    const double aileron = std::clamp(1.0 * (phi - phi_ref) + 0.5 * phi_rate, -15 * kDeg, 15 * kDeg);
    const double rudder = std::clamp(-1.0 * beta, -15 * kDeg, 15 * kDeg);
    const double epr = std::clamp(-0.02 * V, -0.3, 0.3);
    du_.setZero();
    auto set = [&](Control c, double v) { du_[static_cast<Eigen::Index>(aircraft::index(c))] = v; };
    for (Control c : {Control::right_inner_elevator, Control::left_inner_elevator,
                      Control::right_outer_elevator, Control::left_outer_elevator}) set(c, elevator);
    set(Control::right_inner_aileron, aileron);
    set(Control::right_outer_aileron, aileron);
    set(Control::left_inner_aileron, -aileron);
    set(Control::left_outer_aileron, -aileron);
    set(Control::upper_rudder, rudder);
    set(Control::lower_rudder, rudder);
    for (Control c : {Control::engine_1, Control::engine_2, Control::engine_3, Control::engine_4}) set(c, epr);
    return du_;
  }

 private:
  Eigen::VectorXd y_trim_;
  Eigen::VectorXd du_ = Eigen::VectorXd::Zero(aircraft::kNumControls);
  double theta_prev_ = 0, phi_prev_ = 0, theta_ref_ = 0, phi_ref_ = 0;
  bool first_ = true;
};

struct Outcome {
  FaultMode first{};
  double first_time_s = std::numeric_limits<double>::quiet_NaN();
  FaultMode final{};
  Eigen::VectorXd parameters;
  Eigen::VectorXd y_end;
};

const ModelSet& model_set() {
  static const ModelSet set = build_b747_model_set(model(), aircraft::make_data(model()),
                                                   paper_trim(), model_params());
  return set;
}

// A fault pins surfaces of the truth: it sets their servo deviations and the commands the truth
// servos see (so they hold there through the step); the classifier still gets the controller's.
using Fault = std::function<void(double t_s, Eigen::VectorXd& du_truth, Linear747& plant)>;

Outcome run(std::uint64_t seed, double duration_s, const Fault& fault) {
  Linear747 plant(seed);
  AttitudeHold controller(model_set().y_op);
  Classifier classifier(model_set(), classifier_params());
  const Eigen::VectorXd u_trim =
      Eigen::Map<const Eigen::VectorXd>(paper_trim().u.values.data(), aircraft::kNumControls);
  Outcome out;
  Eigen::VectorXd y = model_set().y_op, du_truth;
  for (int k = 1; k <= static_cast<int>(std::lround(duration_s / kDt)); ++k) {
    const double t = k * kDt;
    const Eigen::VectorXd du = controller.step(t - kDt, y);
    du_truth = du;
    fault(t - kDt, du_truth, plant);
    y = plant.step(du_truth);
    classifier.step(t, y, u_trim + du);
    if (out.first.nominal() && !classifier.mode().nominal()) {
      out.first = classifier.mode();
      out.first_time_s = classifier.mode_time_s();
    }
  }
  out.final = classifier.mode();
  out.parameters = classifier.parameters();
  out.y_end = y;
  return out;
}

void no_fault(double, Eigen::VectorXd&, Linear747&) {}

// Pins the surfaces `controls` at the absolute position position_rad(t) from kFaultTime_s on.
Fault pinned(std::vector<Control> controls, std::function<double(double t_s, double start_rad)> position_rad) {
  auto start = std::make_shared<std::vector<double>>(controls.size(), 0.0);
  return [=](double t, Eigen::VectorXd& du, Linear747& plant) {
    for (std::size_t i = 0; i < controls.size(); ++i) {
      const double trim_rad = paper_trim().u[controls[i]];
      if (t < kFaultTime_s) {
        (*start)[i] = trim_rad + plant.servo_deviation(controls[i]);
        continue;
      }
      const double deviation = position_rad(t, (*start)[i]) - trim_rad;
      plant.servo_deviation(controls[i]) = deviation;
      du[static_cast<Eigen::Index>(aircraft::index(controls[i]))] = deviation;
    }
  };
}

TEST(B747Models, SetHasTheFourModelsAndTheirParameters) {
  const ModelSet& set = model_set();
  ASSERT_EQ(set.models.size(), 4u);
  EXPECT_EQ(set.fault_labels(), (std::vector<std::string>{"elevator_lock", "stabilizer_runaway",
                                                           "aileron_lock"}));
  // 10 rigid + 4 engines + 6 gust states (u v w, p q r), + 1 + 2 + 1 fault states.
  EXPECT_EQ(set.num_states(), 24);
  EXPECT_EQ(set.num_inputs(), 30);
  EXPECT_EQ(set.num_outputs(), 7);
  EXPECT_NEAR(set.y_op[3], 92.6, 1e-9);
  EXPECT_NEAR(set.y_op[6], 980.0, 1e-9);
}

// config/fdi.yaml's slow gust is the Dryden u-component of light turbulence at the paper's
// condition (MIL-F-8785C: sigma_u, L_u / V), a Gauss–Markov state sampled exactly, seen by the
// outputs as the fast u gust is.
TEST(B747Models, SlowGustIsTheDrydenUComponentAtItsOwnScale) {
  const B747ModelParams& p = fdi_config().models;
  const aircraft::DrydenScales light = aircraft::dryden_scales(aircraft::TurbulenceIntensity::light, 980.0);
  EXPECT_NEAR(p.turbulence_slow_std_mps, light.sigma_u_mps, 0.01);
  EXPECT_NEAR(p.turbulence_slow_correlation_time_s, light.L_u_m / 92.6, 0.05);

  const ModelSet set = build_b747_model_set(model(), aircraft::make_data(model()), paper_trim(), p);
  ASSERT_EQ(set.num_states(), 25);  // 10 rigid, 4 engines, 6 gusts, the slow gust, 4 fault states
  const Eigen::Index fast_u = 14, slow_u = 20;
  const LinearModel& nominal = set.models[0];
  const double T = p.sample_time_s, tau = p.turbulence_slow_correlation_time_s, s = p.turbulence_slow_std_mps;
  EXPECT_NEAR(nominal.A(slow_u, slow_u), std::exp(-T / tau), 1e-12);
  EXPECT_NEAR(nominal.Q(slow_u, slow_u), s * s * (1 - std::exp(-2 * T / tau)), 1e-9 * s * s);
  EXPECT_LT((nominal.C.col(slow_u) - nominal.C.col(fast_u)).norm(), 1e-12 * nominal.C.col(fast_u).norm());
  EXPECT_GT(nominal.C.col(fast_u).norm(), 0.0);
}

// The set starts from the filtered covariance after 2^9 samples; the doubling that computes it
// must agree with the sample-by-sample recursion also on the 747, whose attitude sensors have
// a tiny R.
TEST(B747Models, StartingCovarianceIsTheRecursionsAfter512Samples) {
  const ModelSet& set = model_set();
  Eigen::Index n0 = set.num_states();
  for (const LinearModel& m : set.models)
    for (const FaultParameter& parameter : m.parameters) n0 = std::min(n0, parameter.state);
  const LinearModel& healthy = set.models[0];
  const LinearModel airframe{"", healthy.A.topLeftCorner(n0, n0), healthy.B.topRows(n0),
                             healthy.C.leftCols(n0), healthy.Q.topLeftCorner(n0, n0), {}};
  const Eigen::VectorXd u = Eigen::VectorXd::Zero(set.num_inputs());
  const Eigen::VectorXd y = Eigen::VectorXd::Zero(set.num_outputs());
  KalmanFilter filter(n0, set.num_outputs());
  filter.set(Eigen::VectorXd::Zero(n0), airframe.Q);
  for (int sample = 1; sample < 512; ++sample) {
    filter.update(airframe.C, set.R, y);
    filter.predict(airframe, u);
  }
  filter.update(airframe.C, set.R, y);
  const Eigen::MatrixXd P0 = set.P0.topLeftCorner(n0, n0);
  EXPECT_LT((P0 - filter.P()).norm(), 1e-8 * filter.P().norm());
  // positive semidefinite: some directions carry no process noise, so to rounding
  const Eigen::VectorXd eigenvalues = P0.selfadjointView<Eigen::Lower>().eigenvalues();
  EXPECT_GT(eigenvalues.minCoeff(), -1e-15 * eigenvalues.maxCoeff());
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


// The remainder's kinematics must be the plant's. In a steady descending right turn (bank about
// 25 deg, flight path -3 deg): with no aerodynamic or propulsive load, the plant's own rigid-body
// equations give the same velocity, rate and altitude derivatives; the Euler-angle rows agree with
// the plant's linearisation (they hold kinematics alone there) and give the trim's turn rate.
TEST(B747Models, RigidKinematicsAreThePlantsInATurn) {
  aircraft::TrimSpec s = test::paper_condition();
  s.turn_rate_deg_s = 2.8;
  s.flight_path_deg = -3.0;
  const aircraft::Data data = aircraft::make_data(model());
  const aircraft::TrimResult turn = aircraft::trim(model(), data, s);
  const aircraft::LinearModel lin = aircraft::linearize(model(), data, turn.x, turn.u);
  auto lin_index = [](Eigen::Index i) { return i < 9 ? i : Eigen::Index{11}; };  // drop x_north, y_east
  RigidState z0;
  for (Eigen::Index i = 0; i < 10; ++i) z0[i] = lin.operating_point[lin_index(i)];
  ASSERT_GT(z0[6], 20.0 * std::numbers::pi / 180);

  const RigidState k0 = rigid_kinematics(z0, data.mass);
  aircraft::State xdot{};
  aircraft::rigid_body_derivatives(data.mass, turn.x.data(), Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(),
                                   xdot.data());
  const double plant[] = {xdot[aircraft::kU], xdot[aircraft::kV], xdot[aircraft::kW],
                          xdot[aircraft::kP], xdot[aircraft::kQ], xdot[aircraft::kR]};
  for (Eigen::Index i = 0; i < 6; ++i) EXPECT_NEAR(k0[i], plant[i], 1e-12 * std::max(1.0, std::abs(plant[i]))) << i;
  EXPECT_NEAR(k0[9], -xdot[aircraft::kZDown], 1e-10);
  EXPECT_NEAR(k0[6], 0.0, 1e-8);                                   // phi-dot
  EXPECT_NEAR(k0[7], 0.0, 1e-8);                                   // theta-dot
  EXPECT_NEAR(k0[8], 2.8 * std::numbers::pi / 180, 1e-8);          // psi-dot
  EXPECT_NEAR(k0[9], 92.6 * std::sin(-3.0 * std::numbers::pi / 180), 1e-6);  // h-dot

  const RigidKinematics remainder(z0, data.mass);
  const Eigen::Matrix<double, 10, 10>& J = remainder.jacobian();
  for (Eigen::Index row = 6; row < 10; ++row) {
    for (Eigen::Index col = 0; col < 10; ++col) {
      EXPECT_NEAR(J(row, col), lin.A(lin_index(row), lin_index(col)), 1e-6 * std::max(1.0, std::abs(J(row, col))))
          << lin.state_names[static_cast<std::size_t>(lin_index(row))] << " by "
          << lin.state_names[static_cast<std::size_t>(lin_index(col))];
    }
  }

  // The remainder vanishes to first order: halving a deviation quarters it.
  Eigen::VectorXd x = Eigen::VectorXd::Zero(12), r1(10), r2(10);
  x.head(10) << 0.5, -0.4, 0.3, 0.01, -0.02, 0.015, 0.05, -0.03, 0.2, 3.0;
  remainder.evaluate(x, r1);
  remainder.evaluate(0.5 * x, r2);
  EXPECT_GT(r1.norm(), 1e-6);
  EXPECT_NEAR(r2.norm() / r1.norm(), 0.25, 0.02);
}

// A slow gust needs its correlation time: rejected at the key, before anything is built.
TEST(B747Models, SlowGustWithoutCorrelationTimeIsRejected) {
  std::ifstream in(std::string(B747SIM_SOURCE_DIR) + "/config/fdi.yaml");
  std::stringstream text;
  text << in.rdbuf();
  std::string yaml = text.str();
  const std::string from = "turbulence_slow_correlation_time_s: 5.76";
  const std::size_t at = yaml.find(from);
  ASSERT_NE(at, std::string::npos);
  yaml.replace(at, from.size(), "turbulence_slow_correlation_time_s: 0");
  const std::string path = (std::filesystem::temp_directory_path() / "b747sim_fdi_slow_gust.yaml").string();
  std::ofstream(path) << yaml;
  const std::vector<std::string> errors = app::test::config_errors([&] { app::load_config<FdiConfig>(path); });
  std::filesystem::remove(path);
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_NE(errors[0].find(path + ":"), std::string::npos) << errors[0];
  EXPECT_NE(errors[0].find("models.turbulence_slow_correlation_time_s"), std::string::npos) << errors[0];
}

// A gust correlation time under the sample time is white noise at 10 Hz, and its Van Loan
// discretisation is not finite (the run used to stop with an internal error): rejected at the key.
TEST(B747Models, GustCorrelationTimesUnderTheSampleTimeAreRejected) {
  std::ifstream in(std::string(B747SIM_SOURCE_DIR) + "/config/fdi.yaml");
  std::stringstream text;
  text << in.rdbuf();
  for (const std::string key : {"turbulence_correlation_time_s", "turbulence_rate_correlation_time_s"}) {
    std::string yaml = text.str();
    const std::size_t at = yaml.find("  " + key + ": ");
    ASSERT_NE(at, std::string::npos) << key;
    const std::size_t end = yaml.find('\n', at);
    yaml.replace(at, end - at, "  " + key + ": 0.05");
    const std::string path = (std::filesystem::temp_directory_path() / "b747sim_fdi_gust_tau.yaml").string();
    std::ofstream(path) << yaml;
    const std::vector<std::string> errors = app::test::config_errors([&] { app::load_config<FdiConfig>(path); });
    std::filesystem::remove(path);
    ASSERT_EQ(errors.size(), 1u) << key;
    EXPECT_NE(errors[0].find("models." + key + ": must be at least sample_time_s"), std::string::npos) << errors[0];
  }
}

TEST(B747Models, ConfigLoads) {
  const FdiConfig& c = fdi_config();
  EXPECT_EQ(c.models.sample_time_s, 0.1);
  EXPECT_EQ(c.classifier.sample_time_s, 0.1);
  EXPECT_GT(c.classifier.weight_floor, 100 * c.classifier.onset_probability);
  EXPECT_NO_THROW(Classifier(model_set(), c.classifier));
}

// The attitude holds fly the paper's trajectory on the linear truth (so the commands below are
// a closed loop's, and the tests' premise holds).
TEST(B747Models, HarnessFliesThePaperTrajectory) {
  const Outcome out = run(5, 300, no_fault);
  const Eigen::VectorXd dy = out.y_end - model_set().y_op;
  std::printf("[ 747 harness ] at 300 s: dpsi %.1f deg, dh %.1f m, dV %.2f m/s\n", dy[2] / kDeg,
              dy[6], dy[3]);
  EXPECT_NEAR(dy[2], 120 * kDeg, 3 * kDeg);
  EXPECT_LT(dy[6], -600);  // descending (from 980 m towards 100 m; 100 s are not enough)
  EXPECT_NEAR(dy[3], 0, 8);
}

// Nominal flights over the whole trajectory with Table 2 noise and turbulence: no declaration.
TEST(B747Models, NominalFlightsDeclareNothing) {
  constexpr int kSeeds = 20;
  int declared = 0;
  for (int seed = 1; seed <= kSeeds; ++seed) {
    const Outcome out = run(static_cast<std::uint64_t>(100 + seed), 300, no_fault);
    if (!out.first.nominal()) {
      ++declared;
      std::printf("[ 747 nominal ] seed %d: mode %d at %.1f s\n", seed, out.first.value, out.first_time_s);
    }
  }
  std::printf("[ 747 nominal ] %d declarations in %d flights of 300 s\n", declared, kSeeds);
  EXPECT_EQ(declared, 0);
}

const std::vector<Control> kElevators = {Control::right_inner_elevator, Control::left_inner_elevator,
                                         Control::right_outer_elevator, Control::left_outer_elevator};

// The paper's Sec. V.B: all four elevators lock at 2.33 deg at T = 18 s; classified at 28 s.
TEST(B747Models, ElevatorLockIsClassifiedWithItsAngle) {
  for (std::uint64_t seed : {1u, 2u, 3u}) {
    const Outcome out = run(seed, 60, pinned(kElevators, [](double, double) { return 2.33 * kDeg; }));
    const double angle = out.parameters[0];  // elevator_lock.position
    std::printf("[ 747 elevator lock ] seed %llu: mode %d at %.1f s (onset %.0f s), angle %.3f deg\n",
                static_cast<unsigned long long>(seed), out.first.value, out.first_time_s, kFaultTime_s,
                angle / kDeg);
    EXPECT_EQ(out.first, FaultMode{1});
    EXPECT_EQ(out.final, FaultMode{1});
    EXPECT_LT(out.first_time_s, kFaultTime_s + 10);
    EXPECT_NEAR(angle, 2.33 * kDeg, 0.1 * kDeg);
  }
}

// The paper's Sec. V.C: both rudders run away at 50 deg/s to −25 deg at T = 18 s; declared
// unanticipated at 23.2 s.
TEST(B747Models, RudderRunawayIsUnanticipated) {
  for (std::uint64_t seed : {1u, 2u, 3u}) {
    const Outcome out = run(seed, 40, pinned({Control::upper_rudder, Control::lower_rudder},
                                             [](double t, double start_rad) {
                                               return std::max(-25 * kDeg, start_rad - 50 * kDeg * (t - kFaultTime_s));
                                             }));
    std::printf("[ 747 rudder runaway ] seed %llu: first mode %d at %.1f s (onset %.0f s)\n",
                static_cast<unsigned long long>(seed), out.first.value, out.first_time_s, kFaultTime_s);
    EXPECT_EQ(out.first, FaultMode{FaultMode::kUnanticipated});
    EXPECT_LT(out.first_time_s, kFaultTime_s + 5.2);
  }
}

}  // namespace
}  // namespace b747::fdi
