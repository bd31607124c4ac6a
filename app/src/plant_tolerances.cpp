#include "app/plant_tolerances.h"

#include "aircraft/state.h"

namespace b747::app {

std::vector<double> plant_absolute_tolerances(double absolute_tol, const PlantToleranceScales& s) {
  using namespace aircraft;
  std::vector<double> tol(kNumStates);
  for (std::size_t i = kXNorth; i <= kZDown; ++i) tol[i] = s.position_m;
  for (std::size_t i = kU; i <= kW; ++i) tol[i] = s.velocity_mps;
  for (std::size_t i = kQuatW; i <= kQuatZ; ++i) tol[i] = s.attitude;
  for (std::size_t i = kP; i <= kR; ++i) tol[i] = s.rate_radps;
  for (Control c : all_controls())
    tol[servo_state(c)] = is_engine(c) ? s.engine_epr : is_surface(c) ? s.surface_rad : s.gear;
  for (double& t : tol) t *= absolute_tol;
  return tol;
}

}  // namespace b747::app
