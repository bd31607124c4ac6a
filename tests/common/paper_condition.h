// The paper's initial condition (Sec. V) as the trim the tests and benchmarks start from:
// straight and level at 980 m, 92.6 m/s, heading 180 deg, flaps 20.
#pragma once

#include "aircraft/trim.h"

namespace b747::test {

inline aircraft::TrimSpec paper_condition() {
  aircraft::TrimSpec s;
  s.h_m = 980.0;
  s.V_tas_mps = 92.6;
  s.heading_deg = 180.0;
  s.flap_deg = 20.0;
  return s;
}

}  // namespace b747::test
