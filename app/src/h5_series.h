// One appendable 1-D dataset: chunked, extendible (H5S_UNLIMITED), optionally shuffle+deflate.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

#include "h5_handle.h"

namespace b747::app::h5 {

class ChunkCodec;

enum class Element { float64, int32, utf8_string };

class Series {
 public:
  // `fill` points at one element of the memory type (ignored for strings).
  Series(hid_t parent, std::string path, std::string_view name, Element element,
         const void* fill, std::size_t chunk_samples, int deflate_level);

  // Extends the dataset by n elements and writes them from `data` (memory type: double,
  // int32_t, or const char* for strings).
  void append(const void* data, std::size_t n);

  // Extends the dataset by n <= chunk_samples elements and writes the whole chunk that holds
  // them, bypassing HDF5's filter pipeline (H5Dwrite_chunk): `chunk` holds chunk_samples
  // numeric elements, the first n new and the rest fill values; `codec` encodes it as the
  // dataset's shuffle + deflate pipeline would, or is null for a dataset without filters.
  // Only at a chunk boundary (size() a multiple of chunk_samples).
  void append_chunk(const void* chunk, std::size_t n, ChunkCodec* codec);

  hid_t id() const { return dataset_.get(); }
  const std::string& path() const { return path_; }
  std::size_t size() const { return size_; }
  void release() { dataset_.reset(); }

 private:
  std::string path_;
  Datatype string_type_;  // kept for string series: the memory type must outlive the writes
  hid_t memory_type_;
  std::size_t element_size_;  // bytes of one numeric element in memory and in the file
  std::size_t chunk_samples_;
  Dataset dataset_;
  std::size_t size_ = 0;
};

// Whether deflate and shuffle are both compiled in and able to encode.
bool deflate_available();

}  // namespace b747::app::h5
