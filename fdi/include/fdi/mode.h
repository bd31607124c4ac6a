// The classifier's verdict, as the log stores it in /fdi/mode.
#pragma once

#include <string>
#include <vector>

namespace b747::fdi {

// 0 nominal, k > 0 the k-th anticipated fault (1-based into the model set's labels),
// -1 unanticipated.
struct FaultMode {
  static constexpr int kNominal = 0;
  static constexpr int kUnanticipated = -1;
  int value = kNominal;

  bool nominal() const { return value == kNominal; }
  bool unanticipated() const { return value == kUnanticipated; }
  bool anticipated() const { return value > 0; }
  friend bool operator==(FaultMode, FaultMode) = default;
};

// "nominal", "unanticipated" or the anticipated fault's label.
std::string describe(FaultMode mode, const std::vector<std::string>& fault_labels);

}  // namespace b747::fdi
