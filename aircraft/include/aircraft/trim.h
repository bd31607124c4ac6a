// Trim: steady straight, climbing/descending or turning flight at a given altitude, airspeed,
// heading, flap and gear. Newton iteration on alpha, theta, the pitch trim surface, a common EPR,
// aileron, rudder and sideslip or bank, to |accelerations| < tolerance.
#pragma once

#include <stdexcept>
#include <string>

#include "aircraft/plant.h"

namespace b747::aircraft {

enum class PitchTrimSurface { stabilizer, elevator };
// The lateral degree of freedom the trim frees besides aileron and rudder: bank with zero
// sideslip (coordinated; the choice for turns) or sideslip with wings level.
enum class LateralTrim { zero_sideslip, wings_level };

struct TrimSpec {
  double h_m = 0;
  double V_tas_mps = 0;
  double heading_deg = 0;
  double flight_path_deg = 0;     // climb positive
  double turn_rate_deg_s = 0;     // right turn positive
  double flap_deg = 0;            // inner and outer flaps
  bool gear_down = false;
  PitchTrimSurface pitch_surface = PitchTrimSurface::stabilizer;  // default: stabiliser trims
  double elevator_deg = 0;        // held when the stabiliser trims
  double stabilizer_deg = 0;      // held when the elevators trim
  LateralTrim lateral = LateralTrim::zero_sideslip;  // default: coordinated
  double tolerance = 1e-8;        // on the 6 body accelerations and the flight-path residual
  int max_iterations = 50;

  template <class V> void visit(V& v) {
    v.field("h_m", h_m, -500.0, 15000.0);
    v.field("V_tas_mps", V_tas_mps, 30.0, 300.0);
    v.field("heading_deg", heading_deg, -360.0, 360.0);
    v.optional("flight_path_deg", flight_path_deg, -15.0, 15.0);
    v.optional("turn_rate_deg_s", turn_rate_deg_s, -10.0, 10.0);
    v.field("flap_deg", flap_deg, 0.0, 30.0);
    v.field("gear_down", gear_down);
    v.optional_choice("pitch_surface", pitch_surface,
             {{"stabilizer", PitchTrimSurface::stabilizer}, {"elevator", PitchTrimSurface::elevator}});
    v.optional("elevator_deg", elevator_deg, -30.0, 30.0);
    v.optional("stabilizer_deg", stabilizer_deg, -15.0, 5.0);
    v.optional_choice("lateral", lateral,
             {{"zero_sideslip", LateralTrim::zero_sideslip}, {"wings_level", LateralTrim::wings_level}});
    v.optional("tolerance", tolerance, 1e-14, 1e-3);
    v.optional("max_iterations", max_iterations, 1, 1000);
  }
};

class TrimError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct TrimResult {
  State x{};            // servos at their commands: the run starts trimmed
  Commands u;
  double alpha_rad = 0, beta_rad = 0, phi_rad = 0, theta_rad = 0;
  double epr = 0;
  double residual_norm = 0;
  int iterations = 0;
};

// Throws TrimError with the residual and the offending unknown when it does not converge or the
// solution needs a control beyond its stops (or its blowdown limit) or an EPR beyond the range.
TrimResult trim(const Model& model, const Data& data, const TrimSpec& spec);

}  // namespace b747::aircraft
