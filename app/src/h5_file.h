// Creating an HDF5 file that the same content always writes byte for byte: the run log and the
// linearisation file both start here.
#pragma once

#include <string>

#include "h5_handle.h"

namespace b747::app::h5 {

// Creates (truncates) `path` with attributes kept in creation order and no modification times,
// after switching off HDF5's own error printout (failures become LogError with context instead).
File create_reproducible_file(const std::string& path);

}  // namespace b747::app::h5
