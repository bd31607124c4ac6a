// The classifier's model set for the 747, derived from the plant's trim and linearisation at the
// current flight condition: nominal, elevator lock (all four elevators at one unknown angle),
// stabilizer runaway, aileron lock (the four ailerons antisymmetrically at one unknown angle),
// in that order (FaultMode 1, 2, 3). Inputs: all 30 commands; outputs: the Table 2 seven.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "aircraft/linearize.h"
#include "aircraft/mass_properties.h"
#include "aircraft/model.h"
#include "aircraft/outputs.h"
#include "aircraft/plant.h"
#include "aircraft/trim.h"
#include "fdi/fault_models.h"
#include "fdi/linear_model.h"

namespace b747::fdi {

struct B747ModelParams {
  double sample_time_s = 0;
  // Servos with a shorter time constant are taken as static (their position = the command):
  // the surfaces (0.05..0.1 s) against the 0.1 s sample; the engines' 1 s lag stays a state.
  double static_servo_time_constant_s = 0;
  // Controls the scenario holds at trim (flaps, gear): their servo states are left out.
  std::vector<std::string> held_controls;
  // Turbulence as white noise through the air-relative velocity, density 2 σ² τ per axis.
  double turbulence_std_mps = 0;
  double turbulence_correlation_time_s = 0;
  // Rotary gusts (p, q, r) the same way, acting on the aerodynamic damping moments.
  double turbulence_rate_std_radps = 0;
  double turbulence_rate_correlation_time_s = 0;
  // Optional: a second, slow longitudinal gust, the Dryden u-component at its own scale L_u/V,
  // acting as the fast one's u (0: none). The fast gust stands for the sample-to-sample change;
  // this one holds a long gust's airspeed offset.
  double turbulence_slow_std_mps = 0;
  double turbulence_slow_correlation_time_s = 0;
  // Multiplies the Table 2 sensor noise (1 = the paper's sensors).
  double sensor_noise_scale = 0;
  // Added to the sensor noise, SI, in Output order: what the linear model cannot explain of the
  // nonlinear plant (and the residualised servo lag).
  std::array<double, aircraft::kNumOutputs> output_model_error_std{};
  // Carry the rigid-body kinematics and gravity exactly (RigidKinematics below) instead of
  // linearised: the bank then explains a roll-in away from the bank it was built at.
  bool exact_kinematics = false;
  FaultModelParams faults;

  template <class V>
  void visit(V& v) {
    v.field("sample_time_s", sample_time_s, 1e-3, 10.0);
    v.field("static_servo_time_constant_s", static_servo_time_constant_s, 0.0, 10.0);
    v.field("held_controls", held_controls);
    v.field("turbulence_std_mps", turbulence_std_mps, 0.0, 20.0);
    v.field("turbulence_correlation_time_s", turbulence_correlation_time_s, 1e-3, 100.0);
    v.field("turbulence_rate_std_radps", turbulence_rate_std_radps, 0.0, 1.0);
    v.field("turbulence_rate_correlation_time_s", turbulence_rate_correlation_time_s, 1e-3, 100.0);
    v.optional("turbulence_slow_std_mps", turbulence_slow_std_mps, 0.0, 20.0);
    v.optional("turbulence_slow_correlation_time_s", turbulence_slow_correlation_time_s, 0.0, 1000.0);
    v.field("sensor_noise_scale", sensor_noise_scale, 1e-6, 1e6);
    v.field("output_model_error_std", output_model_error_std);
    v.optional("exact_kinematics", exact_kinematics);
    v.field("faults", faults);
  }
  template <class C>
  void check(C& c) const {
    if (turbulence_slow_std_mps > 0 && !(turbulence_slow_correlation_time_s > 0))
      c.fail("turbulence_slow_correlation_time_s", "must be > 0 with a slow gust (turbulence_slow_std_mps > 0)");
    // shorter than a sample it is white noise at the filter's rate, and its discretisation fails
    if (turbulence_correlation_time_s < sample_time_s)
      c.fail("turbulence_correlation_time_s", "must be at least sample_time_s");
    if (turbulence_rate_correlation_time_s < sample_time_s)
      c.fail("turbulence_rate_correlation_time_s", "must be at least sample_time_s");
  }
};

// The reduced continuous model the bank is built from: rigid states u v w p q r phi theta psi h
// (the horizontal position does not act on the dynamics) and the slow servos not held, with the
// fast servos eliminated by singular perturbation.
struct ReducedModel {
  Eigen::MatrixXd A, B, C;  // continuous, deviations; B over all 30 commands
  Eigen::MatrixXd G;        // turbulence input: d(state)/dt per m/s of gust (u, v, w), per rad/s (p, q, r)
  std::vector<std::string> state_names;
};
ReducedModel reduce(const aircraft::Model& model, const aircraft::LinearModel& lin,
                    const B747ModelParams& params);

// What the 747's equations of motion hold besides the aerodynamic and propulsive loads, for the
// reduced rigid state z = u v w p q r phi theta psi h (absolute, body axes, velocity over
// ground): the Coriolis and gravity accelerations, the gyroscopic coupling −I⁻¹(ω × Iω), the
// Euler-angle kinematics and the altitude rate. (The plant's u and w rows also pass gravity
// through its alpha-dot lift; that 3-5 % is left to the linear model.)
using RigidState = Eigen::Matrix<double, 10, 1>;
RigidState rigid_kinematics(const RigidState& z, const aircraft::MassProperties& mass);

// The remainder of rigid_kinematics about an operating point z0: r(x) = k(z0 + x) − k(z0) − J x,
// J its Jacobian at z0 (central differences), x the deviation in the bank's leading states.
class RigidKinematics final : public KnownRemainder {
 public:
  RigidKinematics(const RigidState& z0, const aircraft::MassProperties& mass);
  Eigen::Index size() const override { return 10; }
  void evaluate(const Eigen::Ref<const Eigen::VectorXd>& x, Eigen::Ref<Eigen::VectorXd> r) const override;
  const Eigen::Matrix<double, 10, 10>& jacobian() const { return J_; }

 private:
  aircraft::MassProperties mass_;
  RigidState z0_, k0_;
  Eigen::Matrix<double, 10, 10> J_;
};

// Trims nothing: takes the trim the app flies from, linearises the plant there and builds the
// set. Throws std::invalid_argument for an unknown held control or an ill-posed reduction.
ModelSet build_b747_model_set(const aircraft::Model& model, const aircraft::Data& data,
                              const aircraft::TrimResult& trim, const B747ModelParams& params);

// The fault directions over the 30 commands, for the tests and the log.
std::vector<InputFault> b747_faults();

}  // namespace b747::fdi
