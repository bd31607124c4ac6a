#include "fdi/mode.h"

#include <stdexcept>

namespace b747::fdi {

std::string describe(FaultMode mode, const std::vector<std::string>& fault_labels) {
  if (mode.nominal()) return "nominal";
  if (mode.unanticipated()) return "unanticipated";
  const auto k = static_cast<std::size_t>(mode.value);
  if (k > fault_labels.size()) throw std::out_of_range("fault mode beyond the model set");
  return fault_labels[k - 1];
}

}  // namespace b747::fdi
