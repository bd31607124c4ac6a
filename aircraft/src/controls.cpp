#include "aircraft/controls.h"

namespace b747::aircraft {
namespace {

constexpr std::array<std::string_view, kNumControls> kNames = {
    "right_inner_aileron", "left_inner_aileron", "right_outer_aileron", "left_outer_aileron",
    "spoiler_01", "spoiler_02", "spoiler_03", "spoiler_04", "spoiler_05", "spoiler_06",
    "spoiler_07", "spoiler_08", "spoiler_09", "spoiler_10", "spoiler_11", "spoiler_12",
    "right_inner_elevator", "left_inner_elevator", "right_outer_elevator", "left_outer_elevator",
    "stabilizer", "upper_rudder", "lower_rudder", "outer_flaps", "inner_flaps",
    "engine_1", "engine_2", "engine_3", "engine_4", "landing_gear",
};

constexpr std::array<Control, kNumControls> make_all() {
  std::array<Control, kNumControls> all{};
  for (std::size_t i = 0; i < kNumControls; ++i) all[i] = static_cast<Control>(i);
  return all;
}

constexpr std::array<Control, kNumControls> kAll = make_all();

}  // namespace

std::string_view name(Control c) { return kNames[index(c)]; }

std::optional<Control> control_from_name(std::string_view n) {
  for (std::size_t i = 0; i < kNumControls; ++i)
    if (kNames[i] == n) return static_cast<Control>(i);
  return std::nullopt;
}

bool is_engine(Control c) { return c >= Control::engine_1 && c <= Control::engine_4; }
bool is_surface(Control c) { return !is_engine(c) && c != Control::landing_gear; }

const std::array<Control, kNumControls>& all_controls() { return kAll; }

}  // namespace b747::aircraft
