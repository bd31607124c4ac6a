// The 30 controls of the paper's Table A1, in its order, with the snake_case names that the
// log and the scenario files use. Every component indexes controls through this table.
#pragma once

#include <array>
#include <cstddef>
#include <optional>
#include <string_view>

namespace b747::aircraft {

enum class Control : std::size_t {
  right_inner_aileron, left_inner_aileron, right_outer_aileron, left_outer_aileron,
  spoiler_01, spoiler_02, spoiler_03, spoiler_04, spoiler_05, spoiler_06,
  spoiler_07, spoiler_08, spoiler_09, spoiler_10, spoiler_11, spoiler_12,
  right_inner_elevator, left_inner_elevator, right_outer_elevator, left_outer_elevator,
  stabilizer, upper_rudder, lower_rudder, outer_flaps, inner_flaps,
  engine_1, engine_2, engine_3, engine_4, landing_gear,
};

inline constexpr std::size_t kNumControls = 30;

// Table A1 number (1-based) of a control.
constexpr std::size_t table_a1_number(Control c) { return static_cast<std::size_t>(c) + 1; }
constexpr std::size_t index(Control c) { return static_cast<std::size_t>(c); }

std::string_view name(Control c);
std::optional<Control> control_from_name(std::string_view name);

// Surfaces deflect in radians; engines take an EPR command; the gear a 0 (up) .. 1 (down) fraction.
bool is_engine(Control c);
bool is_surface(Control c);

// Every control in Table A1 order, for range-for loops.
const std::array<Control, kNumControls>& all_controls();

// A value per control, indexed by Control.
template <class T>
struct PerControl {
  std::array<T, kNumControls> values{};
  T& operator[](Control c) { return values[index(c)]; }
  const T& operator[](Control c) const { return values[index(c)]; }
};

}  // namespace b747::aircraft
