// International Standard Atmosphere (ICAO Doc 7488, the 1976 US Standard Atmosphere below 20 km):
// the air the aerodynamics and the engines see at a geometric altitude over a flat Earth.
#pragma once

namespace b747::aircraft {

struct AirState {
  double temperature_K = 0;
  double pressure_Pa = 0;
  double density_kgpm3 = 0;
  double speed_of_sound_mps = 0;
};

inline constexpr double kGravity_mps2 = 9.80665;
inline constexpr double kIsaMinAltitude_m = -1000.0;
inline constexpr double kIsaMaxAltitude_m = 20000.0;

// Valid on [kIsaMinAltitude_m, kIsaMaxAltitude_m]: troposphere (lapse 6.5 K/km) and the
// isothermal layer above 11 km. Callers check the range; outside it the formula is extrapolated.
AirState isa(double h_m) noexcept;

}  // namespace b747::aircraft
