// Steady (mean) wind, given in NED as a speed and the direction it blows FROM (meteorological,
// degrees clockwise from true north), and rotated into body axes with the attitude the plant
// provides. Stateless; add it to the turbulence of dryden.h to form the Gust.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace b747::aircraft {

// constant: the same speed at every altitude. logarithmic: the MIL-F-8785C low-altitude shear
// W(h) = W_ref ln(h / z0) / ln(h_ref / z0), with h clamped to [3 ft, 1000 ft] (its stated range).
enum class WindProfile { constant, logarithmic };

struct WindParams {
  double speed_mps = 0;              // at reference_altitude_m
  double from_deg = 0;               // 0 = from the north, 90 = from the east
  WindProfile profile = WindProfile::constant;
  double reference_altitude_m = 6.096;   // optional; default 20 ft, the MIL-F-8785C W20 height
  double roughness_length_m = 0.04572;   // optional; default 0.15 ft, MIL-F-8785C Category C
  template <class V>
  void visit(V& v) {
    v.field("speed_mps", speed_mps, 0.0, 100.0);
    v.field("from_deg", from_deg, 0.0, 360.0);
    v.choice("profile", profile,
             {{"constant", WindProfile::constant}, {"logarithmic", WindProfile::logarithmic}});
    v.optional("reference_altitude_m", reference_altitude_m, 0.5, 20000.0);
    v.optional("roughness_length_m", roughness_length_m, 1e-4, 1.0);
  }
  template <class C>
  void check(C& c) const {
    if (profile == WindProfile::logarithmic && !(reference_altitude_m > roughness_length_m)) {
      c.fail("reference_altitude_m", "must exceed roughness_length_m for a logarithmic profile");
    }
  }
};

class SteadyWind {
 public:
  explicit SteadyWind(const WindParams& params);

  // Air velocity in NED at altitude above ground h_agl_m (zero vertical component).
  Eigen::Vector3d velocity_n_mps(double h_agl_m) const;
  // The same in body axes. q_b_to_n rotates body-axis vectors into NED (v_n = q_b_to_n * v_b);
  // C_b_to_n is its matrix. Both give v_b = C_b_to_n^T v_n; q_b_to_n must be normalised.
  Eigen::Vector3d velocity_b_mps(const Eigen::Quaterniond& q_b_to_n, double h_agl_m) const;
  Eigen::Vector3d velocity_b_mps(const Eigen::Matrix3d& C_b_to_n, double h_agl_m) const;

 private:
  WindParams params_;
  Eigen::Vector3d unit_to_n_;  // direction the air moves towards, NED
};

}  // namespace b747::aircraft
