#include "app/config_writer.h"

namespace b747::app::config_detail {

// Doubles go out as the shortest text that reads back to the same value, not through the
// emitter's own fixed-precision formatting.
void write_leaf(YAML::Emitter& out, double value) { out << format_number(value); }
void write_leaf(YAML::Emitter& out, int value) { out << value; }
void write_leaf(YAML::Emitter& out, bool value) { out << (value ? "true" : "false"); }
void write_leaf(YAML::Emitter& out, const std::string& value) { out << value; }

}  // namespace b747::app::config_detail
