// Parameters of the Boeing 747-100/200 plant as read from config/b747_100_200.yaml through the
// configuration protocol (visit/check). Units at this edge follow the field names (degrees where a
// name says _deg); build_model() converts everything to SI radians.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "aircraft/controls.h"

namespace b747::aircraft {

struct GeometryParams {
  double wing_area_m2 = 0;
  double span_m = 0;
  double mac_m = 0;
  template <class V> void visit(V& v) {
    v.field("wing_area_m2", wing_area_m2, 10.0, 2000.0);
    v.field("span_m", span_m, 5.0, 120.0);
    v.field("mac_m", mac_m, 0.5, 30.0);
  }
};

// Mass, CG and inertia. Body axes (x forward, y right, z down); Ixz is the positive product
// integral of x z dm, so the tensor's off-diagonal is -Ixz. The CG is measured from the
// aerodynamic moment reference point (25 % MAC, CR-2144's CG) in body axes.
struct MassParams {
  double mass_kg = 0;
  double Ixx_kgm2 = 0;
  double Iyy_kgm2 = 0;
  double Izz_kgm2 = 0;
  double Ixz_kgm2 = 0;
  std::array<double, 3> cg_b_m{};
  template <class V> void visit(V& v) {
    v.field("mass_kg", mass_kg, 1.0e4, 5.0e5);
    v.field("Ixx_kgm2", Ixx_kgm2, 1.0e5, 1.0e9);
    v.field("Iyy_kgm2", Iyy_kgm2, 1.0e5, 1.0e9);
    v.field("Izz_kgm2", Izz_kgm2, 1.0e5, 1.0e9);
    v.field("Ixz_kgm2", Ixz_kgm2, -1.0e8, 1.0e8);
    v.field("cg_b_m", cg_b_m);
  }
};

// One published low-speed flight condition (CR-2144 Table IX-1 or IX-2): the coefficients at the
// trim point and their derivatives, per radian. Longitudinal rate derivatives are normalised by
// c/2V, lateral ones by b/2V. Lateral-directional derivatives are in STABILITY axes at alpha_ref
// (build_model() rotates them into body axes). Plus the synthesised stall shape.
struct AeroPointParams {
  double flap_deg = 0;
  double mach_ref = 0;
  double alpha_ref_deg = 0;
  double stabilizer_ref_deg = 0;
  double CL = 0, CD = 0, Cm = 0;
  double CL_alpha = 0, CD_alpha = 0, Cm_alpha = 0;
  double CL_alphadot = 0, Cm_alphadot = 0;
  double CL_q = 0, Cm_q = 0;
  double CL_M = 0, Cm_M = 0;
  double CL_de = 0, Cm_de = 0;
  double CY_beta = 0, Cl_beta = 0, Cn_beta = 0;
  double Cl_p = 0, Cn_p = 0, Cl_r = 0, Cn_r = 0;
  double Cl_da = 0, Cn_da = 0;
  double CY_dr = 0, Cl_dr = 0, Cn_dr = 0;
  double CL_max = 0;
  double alpha_stall_deg = 0;
  double post_stall_CL_fraction = 0;
  template <class V> void visit(V& v) {
    v.field("flap_deg", flap_deg, 0.0, 40.0);
    v.field("mach_ref", mach_ref, 0.05, 0.9);
    v.field("alpha_ref_deg", alpha_ref_deg, -5.0, 15.0);
    v.field("stabilizer_ref_deg", stabilizer_ref_deg, -15.0, 5.0);
    v.field("CL", CL, 0.0, 3.0);
    v.field("CD", CD, 0.0, 1.0);
    v.field("Cm", Cm, -1.0, 1.0);
    v.field("CL_alpha", CL_alpha, 0.0, 10.0);
    v.field("CD_alpha", CD_alpha, 0.0, 5.0);
    v.field("Cm_alpha", Cm_alpha, -5.0, 1.0);
    v.field("CL_alphadot", CL_alphadot, -20.0, 20.0);
    v.field("Cm_alphadot", Cm_alphadot, -20.0, 5.0);
    v.field("CL_q", CL_q, -20.0, 20.0);
    v.field("Cm_q", Cm_q, -60.0, 0.0);
    v.field("CL_M", CL_M, -5.0, 5.0);
    v.field("Cm_M", Cm_M, -5.0, 5.0);
    v.field("CL_de", CL_de, 0.0, 2.0);
    v.field("Cm_de", Cm_de, -5.0, 0.0);
    v.field("CY_beta", CY_beta, -5.0, 0.0);
    v.field("Cl_beta", Cl_beta, -2.0, 1.0);
    v.field("Cn_beta", Cn_beta, -1.0, 2.0);
    v.field("Cl_p", Cl_p, -3.0, 0.0);
    v.field("Cn_p", Cn_p, -2.0, 2.0);
    v.field("Cl_r", Cl_r, -2.0, 2.0);
    v.field("Cn_r", Cn_r, -3.0, 0.0);
    v.field("Cl_da", Cl_da, 0.0, 1.0);
    v.field("Cn_da", Cn_da, -1.0, 1.0);
    v.field("CY_dr", CY_dr, -2.0, 2.0);
    v.field("Cl_dr", Cl_dr, -1.0, 1.0);
    v.field("Cn_dr", Cn_dr, -2.0, 0.0);
    v.field("CL_max", CL_max, 0.5, 4.0);
    v.field("alpha_stall_deg", alpha_stall_deg, 5.0, 35.0);
    v.field("post_stall_CL_fraction", post_stall_CL_fraction, 0.2, 1.0);
  }
  template <class C> void check(C& c) const {
    if (CL_max <= CL) c.fail("CL_max", "must exceed the trim CL");
    if (alpha_stall_deg <= alpha_ref_deg) c.fail("alpha_stall_deg", "must exceed alpha_ref_deg");
  }
};

struct SpoilerPanelParams {
  double y_m = 0;          // spanwise centre of the panel, right wing positive
  double CL_per_rad = 0;   // lift change per radian of panel deflection (negative: lift dump)
  double CD_per_rad = 0;   // drag change per radian
  template <class V> void visit(V& v) {
    v.field("y_m", y_m, -40.0, 40.0);
    v.field("CL_per_rad", CL_per_rad, -1.0, 0.0);
    v.field("CD_per_rad", CD_per_rad, 0.0, 1.0);
  }
};

// How the per-surface controls share the published lumped derivatives, and the increments that
// CR-2144 does not separate (gear drag, stabiliser). Most of these are synthesised (see config).
struct SurfaceEffectParams {
  double aileron_inboard_share = 0;       // of C_l_da, C_n_da; outboard gets the rest
  double aileron_lockout_full_flap_deg = 0;  // outboard ailerons fully active above this flap
  double elevator_inboard_share = 0;      // of C_L_de, C_m_de
  double elevator_inboard_y_m = 0;
  double elevator_outboard_y_m = 0;
  double stabilizer_elevator_tau = 0;     // elevator effectiveness relative to the stabiliser
  double rudder_upper_force_share = 0;    // of C_Y_dr, C_n_dr
  double rudder_upper_roll_share = 0;     // of C_l_dr (the upper rudder sits higher)
  double gear_CD = 0;                     // drag increment with the gear fully down
  std::vector<SpoilerPanelParams> spoilers;  // panels #1..#12, left outboard to right outboard
  template <class V> void visit(V& v) {
    v.field("aileron_inboard_share", aileron_inboard_share, 0.0, 1.0);
    v.field("aileron_lockout_full_flap_deg", aileron_lockout_full_flap_deg, 0.1, 30.0);
    v.field("elevator_inboard_share", elevator_inboard_share, 0.0, 1.0);
    v.field("elevator_inboard_y_m", elevator_inboard_y_m, 0.0, 20.0);
    v.field("elevator_outboard_y_m", elevator_outboard_y_m, 0.0, 20.0);
    v.field("stabilizer_elevator_tau", stabilizer_elevator_tau, 0.1, 1.0);
    v.field("rudder_upper_force_share", rudder_upper_force_share, 0.0, 1.0);
    v.field("rudder_upper_roll_share", rudder_upper_roll_share, 0.0, 1.0);
    v.field("gear_CD", gear_CD, 0.0, 0.1);
    v.field("spoilers", spoilers);
  }
  template <class C> void check(C& c) const {
    if (spoilers.size() != 12) c.fail("spoilers", "needs exactly 12 panels (Table A1 #5..#16)");
  }
};

// Where the model's tables stop being trustworthy: the derivatives report out_of_envelope beyond.
struct EnvelopeParams {
  double alpha_min_deg = 0, alpha_max_deg = 0;
  double beta_max_deg = 0;
  double V_min_mps = 0, V_max_mps = 0;
  template <class V> void visit(V& v) {
    v.field("alpha_min_deg", alpha_min_deg, -90.0, 0.0);
    v.field("alpha_max_deg", alpha_max_deg, 0.0, 90.0);
    v.field("beta_max_deg", beta_max_deg, 0.0, 90.0);
    v.field("V_min_mps", V_min_mps, 1.0, 200.0);
    v.field("V_max_mps", V_max_mps, 50.0, 400.0);
  }
  template <class C> void check(C& c) const {
    if (!(V_min_mps < V_max_mps)) c.fail("V_max_mps", "must exceed V_min_mps");
  }
};

struct AeroParams {
  AeroPointParams approach;  // CR-2144 FC2: flaps 20, gear up
  AeroPointParams landing;   // CR-2144 FC1: flaps 30, gear down
  SurfaceEffectParams surfaces;
  EnvelopeParams envelope;
  template <class V> void visit(V& v) {
    v.field("approach", approach);
    v.field("landing", landing);
    v.field("surfaces", surfaces);
    v.field("envelope", envelope);
  }
  template <class C> void check(C& c) const {
    if (landing.flap_deg <= approach.flap_deg)
      c.fail("landing.flap_deg", "must exceed approach.flap_deg (the model blends by flap)");
  }
};

// A mounted engine: where its thrust acts and what leaves with it on separation.
struct EngineMountParams {
  std::array<double, 3> position_b_m{};  // from the aerodynamic reference point, body axes
  double mass_kg = 0;                    // engine + nacelle + pylon, removed on separation
  double separation_CL = 0;              // wing lift change at this station after separation
  double separation_CD = 0;              // wing drag change at this station after separation
  template <class V> void visit(V& v) {
    v.field("position_b_m", position_b_m);
    v.field("mass_kg", mass_kg, 0.0, 2.0e4);
    v.field("separation_CL", separation_CL, -0.5, 0.5);
    v.field("separation_CD", separation_CD, 0.0, 0.5);
  }
};

struct EngineParams {
  double rated_thrust_N = 0;
  double idle_thrust_fraction = 0;
  double epr_idle = 0;
  double epr_max = 0;
  double thrust_inclination_deg = 0;   // thrust line pitched nose-up from the body x axis
  double time_constant_s = 0;
  double epr_rate_up_per_s = 0;
  double epr_rate_down_per_s = 0;
  std::vector<double> lapse_mach;       // thrust lapse table axes
  std::vector<double> lapse_altitude_m;
  std::vector<double> lapse;            // row-major [altitude][mach], fraction of rated
  std::vector<EngineMountParams> mounts;  // engines #1..#4 (left outboard .. right outboard)
  template <class V> void visit(V& v) {
    v.field("rated_thrust_N", rated_thrust_N, 1.0e4, 1.0e6);
    v.field("idle_thrust_fraction", idle_thrust_fraction, 0.0, 0.5);
    v.field("epr_idle", epr_idle, 0.5, 2.0);
    v.field("epr_max", epr_max, 0.5, 3.0);
    v.field("thrust_inclination_deg", thrust_inclination_deg, -10.0, 10.0);
    v.field("time_constant_s", time_constant_s, 0.05, 20.0);
    v.field("epr_rate_up_per_s", epr_rate_up_per_s, 0.001, 10.0);
    v.field("epr_rate_down_per_s", epr_rate_down_per_s, 0.001, 10.0);
    v.field("lapse_mach", lapse_mach);
    v.field("lapse_altitude_m", lapse_altitude_m);
    v.field("lapse", lapse);
    v.field("mounts", mounts);
  }
  template <class C> void check(C& c) const {
    if (epr_max <= epr_idle) c.fail("epr_max", "must exceed epr_idle");
    if (mounts.size() != 4) c.fail("mounts", "needs exactly 4 engines");
    if (lapse_mach.size() < 2) c.fail("lapse_mach", "needs at least 2 points");
    if (lapse_altitude_m.size() < 2) c.fail("lapse_altitude_m", "needs at least 2 points");
    if (lapse.size() != lapse_mach.size() * lapse_altitude_m.size())
      c.fail("lapse", "needs lapse_altitude_m.size() x lapse_mach.size() values");
    for (std::size_t i = 1; i < lapse_mach.size(); ++i)
      if (lapse_mach[i] <= lapse_mach[i - 1]) c.fail("lapse_mach", "must increase");
    for (std::size_t i = 1; i < lapse_altitude_m.size(); ++i)
      if (lapse_altitude_m[i] <= lapse_altitude_m[i - 1]) c.fail("lapse_altitude_m", "must increase");
  }
};

// Which flow angle moves a surface's zero-hinge-moment (float) position.
enum class FloatFlow { none, alpha, beta };

// One control-surface servo: a first-order lag with a rate limit and mechanical stops, plus the
// hinge-moment model for blowdown and float. Degrees at this edge; positive = trailing edge down
// (ailerons, elevators, stabiliser, flaps), up (spoilers), left (rudders, CR-2144 sign).
struct SurfaceServoParams {
  double min_deg = 0;
  double max_deg = 0;
  double rate_deg_s = 0;
  double time_constant_s = 0;
  double blowdown_onset_qbar_Pa = 0;  // 0: the stops govern at every dynamic pressure
  FloatFlow float_flow = FloatFlow::none;
  double float_gain = 0;              // d(float position)/d(flow angle)
  template <class V> void visit(V& v) {
    v.field("min_deg", min_deg, -90.0, 90.0);
    v.field("max_deg", max_deg, -90.0, 90.0);
    v.field("rate_deg_s", rate_deg_s, 0.01, 500.0);
    v.field("time_constant_s", time_constant_s, 0.001, 10.0);
    v.optional("blowdown_onset_qbar_Pa", blowdown_onset_qbar_Pa, 0.0, 1.0e6);
    v.choice("float_flow", float_flow,
             {{"none", FloatFlow::none}, {"alpha", FloatFlow::alpha}, {"beta", FloatFlow::beta}});
    v.field("float_gain", float_gain, -5.0, 5.0);
  }
  template <class C> void check(C& c) const {
    if (max_deg <= min_deg) c.fail("max_deg", "must exceed min_deg");
  }
};

// The 25 surface servos keyed by their Table A1 names.
struct SurfaceServoTable {
  PerControl<SurfaceServoParams> servo;
  template <class V> void visit(V& v) {
    for (Control c : all_controls())
      if (is_surface(c)) v.field(name(c).data(), servo[c]);
  }
};

struct GearParams {
  double rate_per_s = 0;       // fraction of full travel per second
  double time_constant_s = 0;
  template <class V> void visit(V& v) {
    v.field("rate_per_s", rate_per_s, 0.001, 10.0);
    v.field("time_constant_s", time_constant_s, 0.001, 10.0);
  }
};

struct AircraftParams {
  std::string name;
  GeometryParams geometry;
  MassParams mass;
  AeroParams aero;
  EngineParams engines;
  SurfaceServoTable servos;
  GearParams gear;
  template <class V> void visit(V& v) {
    v.field("name", name);
    v.field("geometry", geometry);
    v.field("mass", mass);
    v.field("aero", aero);
    v.field("engines", engines);
    v.field("servos", servos);
    v.field("gear", gear);
  }
};

}  // namespace b747::aircraft
