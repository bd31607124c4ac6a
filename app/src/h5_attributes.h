// Writes (or overwrites) one attribute of a file, group or dataset.
#pragma once

#include <string_view>

#include "app/run_log.h"
#include "h5_handle.h"

namespace b747::app::h5 {

void write_attribute(hid_t object, std::string_view object_path, std::string_view key,
                     const AttributeValue& value);

}  // namespace b747::app::h5
