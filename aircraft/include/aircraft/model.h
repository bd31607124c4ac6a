// The constant part of the plant (MuJoCo's mjModel): every parameter in SI, lateral derivatives
// already rotated into body axes, servo limits in radians. Built once from AircraftParams and
// shared read-only by every derivative evaluation; what changes during a run lives in Data.
#pragma once

#include <array>
#include <cstddef>
#include <stdexcept>
#include <vector>

#include <Eigen/Core>

#include "aircraft/aircraft_params.h"
#include "aircraft/controls.h"
#include "aircraft/mass_properties.h"

namespace b747::aircraft {

// Body-axis coefficient set of one configuration, stored as an array so that two configurations
// blend by flap and gear in one loop.
enum class Aero : std::size_t {
  alpha_ref, mach_ref, stabilizer_ref,
  CL_ref, CD0, k_polar, Cm_ref,
  CL_alpha, CL_alphadot, CL_q, CL_M, CL_de, CL_ds,
  Cm_alpha, Cm_alphadot, Cm_q, Cm_M, Cm_de, Cm_ds,
  CY_beta, Cl_beta, Cn_beta,
  Cl_p, Cl_r, Cn_p, Cn_r,
  Cl_da, Cn_da,
  CY_dr, Cl_dr, Cn_dr,
  CL_max, alpha_stall, post_stall_fraction,
  count
};
inline constexpr std::size_t kNumAero = static_cast<std::size_t>(Aero::count);

struct AeroSet {
  std::array<double, kNumAero> c{};
  double& operator[](Aero a) { return c[static_cast<std::size_t>(a)]; }
  double operator[](Aero a) const { return c[static_cast<std::size_t>(a)]; }
};

// One published condition as a body-axis set: the stability-axis lateral derivatives (at
// alpha_ref) rotated into body axes, the drag polar through CD and CD_alpha, the stabiliser
// effectiveness from the elevator's (C_ds = C_de / tau).
AeroSet body_axis_aero_set(const AeroPointParams& p, double stabilizer_elevator_tau);

struct SpoilerPanel {
  double y_m = 0;
  double CL_per_rad = 0;
  double CD_per_rad = 0;
};

struct Servo {
  double min = 0, max = 0;          // stops: rad, EPR or gear fraction
  double rate_up = 0, rate_down = 0;  // per second, both positive
  double time_constant_s = 0;
  double blowdown_onset_qbar_Pa = 0;  // 0: no hinge-moment limit
  FloatFlow float_flow = FloatFlow::none;
  double float_gain = 0;
};

struct EngineMount {
  Eigen::Vector3d position_b_m = Eigen::Vector3d::Zero();
  double mass_kg = 0;
  double separation_CL = 0;
  double separation_CD = 0;
};

inline constexpr std::size_t kNumEngines = 4;

struct Model {
  double wing_area_m2 = 0, span_m = 0, mac_m = 0;
  MassProperties nominal_mass;

  AeroSet approach;  // flaps 20, gear up (CR-2144 FC2)
  AeroSet landing;   // flaps 30, gear down (CR-2144 FC1), minus the gear increment
  double flap_approach_rad = 0, flap_landing_rad = 0;
  double gear_CD = 0;

  double aileron_inboard_share = 0;
  double aileron_lockout_full_flap_rad = 0;
  double elevator_inboard_share = 0;
  double elevator_inboard_y_m = 0, elevator_outboard_y_m = 0;
  double rudder_upper_force_share = 0, rudder_upper_roll_share = 0;
  std::array<SpoilerPanel, 12> spoilers{};

  double alpha_min_rad = 0, alpha_max_rad = 0, beta_max_rad = 0, V_min_mps = 0, V_max_mps = 0;

  double rated_thrust_N = 0, idle_thrust_fraction = 0, epr_idle = 0, epr_max = 0;
  Eigen::Vector3d thrust_direction_b = Eigen::Vector3d::UnitX();
  std::vector<double> lapse_mach, lapse_altitude_m, lapse;
  std::array<EngineMount, kNumEngines> engines{};

  PerControl<Servo> servos;
};

// Parameters that pass their ranges but do not make a consistent aircraft (a user's error).
class ModelError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

// Validates and converts; throws ModelError naming the inconsistent parameter.
Model build_model(const AircraftParams& params);

// The engine index (0..3) of an engine control.
constexpr std::size_t engine_index(Control c) {
  return index(c) - index(Control::engine_1);
}

}  // namespace b747::aircraft
