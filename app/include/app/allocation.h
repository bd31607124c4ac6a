// The SPC input sets of the paper's Table 1 and how each SPC input drives the 30 controls:
// symmetric surfaces together, the ailerons antisymmetrically, the spoilers one-sided per
// wing (only upward), the engines together or per side. Controls not driven by the set stay
// at their trim values. SPC inputs are increments from trim: the operating point is u = 0.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "aircraft/controls.h"
#include "aircraft/plant.h"

namespace b747::app {

enum class InputSetKind { nominal, elevator_lock, unanticipated };

// How many SPC inputs the set of Table 1 has (4, 4, 7).
int input_set_size(InputSetKind kind);

struct Drive {
  aircraft::Control control;
  double gain;   // control command = trim + gain · input
  int side = 0;  // 0: both signs; +1 only for input > 0; -1 only for input < 0 (spoilers)
};

struct SpcInput {
  std::string name;        // as logged: /control/spc/u/<name>
  std::vector<Drive> drives;
  bool is_engine = false;  // EPR; surfaces are in rad
};

class InputSet {
 public:
  InputSet(InputSetKind kind, const aircraft::Commands& trim);

  InputSetKind kind() const { return kind_; }
  int size() const { return static_cast<int>(inputs_.size()); }
  const SpcInput& input(int i) const { return inputs_[static_cast<std::size_t>(i)]; }

  // Reachable input ranges (from the servo stops, intersected over an input's drives) and
  // the change one step of dt_s can make (from the servo rates).
  void limits(const aircraft::Model& model, double dt_s, double* u_min, double* u_max,
              double* rate_min, double* rate_max) const;
  // Writes the controls this set drives; leaves the others as they are.
  void apply(const double* u, aircraft::Commands& commands) const;
  // The SPC input values that reproduce `commands` on the driven controls (the mean over an
  // input's drives, per wing for one-sided ones), for a bumpless switch from another set.
  void read(const aircraft::Commands& commands, double* u) const;

 private:
  InputSetKind kind_;
  aircraft::Commands trim_;
  std::vector<SpcInput> inputs_;
};

std::string_view to_string(InputSetKind kind);

}  // namespace b747::app
