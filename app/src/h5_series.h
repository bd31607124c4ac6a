// One appendable 1-D dataset: chunked, extendible (H5S_UNLIMITED), optionally shuffle+deflate.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

#include "h5_handle.h"

namespace b747::app::h5 {

enum class Element { float64, int32, utf8_string };

class Series {
 public:
  // `fill` points at one element of the memory type (ignored for strings).
  Series(hid_t parent, std::string path, std::string_view name, Element element,
         const void* fill, std::size_t chunk_samples, int deflate_level);

  // Extends the dataset by n elements and writes them from `data` (memory type: double,
  // int32_t, or const char* for strings).
  void append(const void* data, std::size_t n);

  hid_t id() const { return dataset_.get(); }
  const std::string& path() const { return path_; }
  std::size_t size() const { return size_; }
  void release() { dataset_.reset(); }

 private:
  std::string path_;
  Datatype string_type_;  // kept for string series: the memory type must outlive the writes
  hid_t memory_type_;
  Dataset dataset_;
  std::size_t size_ = 0;
};

// Whether deflate and shuffle are both compiled in and able to encode.
bool deflate_available();

}  // namespace b747::app::h5
