// The 747 model of config/b747_100_200.yaml through the strict app reader, built once (for the
// test and benchmark executables that link the app library).
#pragma once

#include <string>

#include "aircraft/aircraft_params.h"
#include "aircraft/model.h"
#include "app/config_reader.h"

namespace b747::test {

inline const aircraft::Model& paper_model() {
  static const aircraft::Model m = aircraft::build_model(app::load_config<aircraft::AircraftParams>(
      std::string(B747SIM_SOURCE_DIR) + "/config/b747_100_200.yaml"));
  return m;
}

}  // namespace b747::test
