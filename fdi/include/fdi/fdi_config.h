// The classifier's whole configuration as config/fdi.yaml holds it: how the 747 model set is
// built and how the classifier decides.
#pragma once

#include "fdi/b747_models.h"
#include "fdi/classifier.h"

namespace b747::fdi {

// When the flight condition has moved this far from the one the model set was linearised at,
// the app re-trims there (a steady turn at the measured bank) and rebuilds the set: a linear
// model at wings level does not explain a 25 deg banked turn. Conditions are averaged over
// averaging_s so turbulence does not trigger it. The rebuilt filters start at the new trim
// with these standard deviations added to the rigid states' covariance, so the first
// measurement moves them to where the aircraft is without failing a test.
struct SchedulingParams {
  double bank_step_rad = 0;
  double airspeed_step_mps = 0;
  double altitude_step_m = 0;
  double averaging_s = 0;
  double restart_velocity_std_mps = 0;
  double restart_rate_std_radps = 0;
  double restart_attitude_std_rad = 0;
  double restart_altitude_std_m = 0;
  template <class V>
  void visit(V& v) {
    v.field("bank_step_rad", bank_step_rad, 1e-3, 1.0);
    v.field("airspeed_step_mps", airspeed_step_mps, 0.1, 100.0);
    v.field("altitude_step_m", altitude_step_m, 1.0, 10000.0);
    v.field("averaging_s", averaging_s, 0.1, 10.0);
    v.field("restart_velocity_std_mps", restart_velocity_std_mps, 0.0, 100.0);
    v.field("restart_rate_std_radps", restart_rate_std_radps, 0.0, 1.0);
    v.field("restart_attitude_std_rad", restart_attitude_std_rad, 0.0, 1.0);
    v.field("restart_altitude_std_m", restart_altitude_std_m, 0.0, 1000.0);
  }
};

struct FdiConfig {
  B747ModelParams models;
  ClassifierParams classifier;
  SchedulingParams scheduling;

  template <class V>
  void visit(V& v) {
    v.field("models", models);
    v.field("classifier", classifier);
    v.field("scheduling", scheduling);
  }
  template <class C>
  void check(C& c) const {
    if (models.sample_time_s != classifier.sample_time_s) {
      c.fail("classifier.sample_time_s", "differs from models.sample_time_s");
    }
  }
};

}  // namespace b747::fdi
