// The HDF5 objects behind RunLog and LogGroup, kept out of the public header.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "app/run_log.h"
#include "chunk_codec.h"
#include "h5_handle.h"
#include "h5_series.h"

namespace b747::app::detail {

struct EventDatasets {
  h5::Group group;
  h5::Series time;
  h5::Series kind;
  h5::Series text;
};

struct LogFile {
  std::string file_path;  // for error messages
  LogOptions options;
  h5::File file;
  std::unique_ptr<h5::ChunkCodec> codec;  // shared by every dataset; null without deflate
  std::optional<EventDatasets> events;
};

struct GroupDatasets {
  h5::Group group;
  std::vector<h5::Series> values;  // values[0] is the group's time_s
  std::vector<h5::Series> int_values;
};

}  // namespace b747::app::detail
