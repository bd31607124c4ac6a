// Creating HDF5 files and objects that the same content always writes byte for byte: the run log
// and the linearisation file both start here.
#pragma once

#include <string>

#include "h5_handle.h"

namespace b747::app::h5 {

// Creates (truncates) `path` with attributes kept in creation order and no modification times,
// after switching off HDF5's own error printout (failures become LogError with context instead).
File create_reproducible_file(const std::string& path);

// A creation property list (H5P_DATASET_CREATE, H5P_GROUP_CREATE) that stores no modification
// times; `path` names the object in error messages.
PropertyList untimed_creation(hid_t class_id, const std::string& path);

}  // namespace b747::app::h5
