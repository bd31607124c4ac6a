// The /plant group of the log: the fixed names of docs/log-format.md, one record per tick.
#pragma once

#include "aircraft/plant.h"
#include "app/run_log.h"

namespace b747::app {

class PlantChannels {
 public:
  explicit PlantChannels(LogGroup& group);
  void record(double t_s, const aircraft::FlightState& s, const aircraft::Commands& commands,
              const aircraft::Gust& gust);

 private:
  LogGroup& group_;
  Channel h_m_, V_tas_mps_, alpha_deg_, beta_deg_, phi_deg_, theta_deg_, psi_deg_;
  Channel p_degps_, q_degps_, r_degps_, x_north_m_, y_east_m_, mach_, qbar_Pa_;
  aircraft::PerControl<Channel> surfaces_, commands_;
  std::array<Channel, aircraft::kNumEngines> thrust_N_;
  std::array<Channel, 3> wind_mps_, wind_degps_;
};

}  // namespace b747::app
