#include "h5_series.h"

#include <bit>
#include <cstdint>
#include <span>

#include "chunk_codec.h"

namespace b747::app::h5 {
namespace {

hid_t file_type(Element element, hid_t string_type) {
  switch (element) {
    case Element::float64: return H5T_IEEE_F64LE;
    case Element::int32: return H5T_STD_I32LE;
    case Element::utf8_string: return string_type;
  }
  return H5I_INVALID_HID;
}

hid_t memory_type(Element element, hid_t string_type) {
  switch (element) {
    case Element::float64: return H5T_NATIVE_DOUBLE;
    case Element::int32: return H5T_NATIVE_INT32;
    case Element::utf8_string: return string_type;
  }
  return H5I_INVALID_HID;
}

std::size_t element_size(Element element) {
  switch (element) {
    case Element::float64: return sizeof(double);
    case Element::int32: return sizeof(std::int32_t);
    case Element::utf8_string: return sizeof(const char*);
  }
  return 0;
}

}  // namespace

bool deflate_available() {
  for (H5Z_filter_t filter : {H5Z_FILTER_DEFLATE, H5Z_FILTER_SHUFFLE}) {
    if (H5Zfilter_avail(filter) <= 0) return false;
    unsigned int config = 0;
    if (H5Zget_filter_info(filter, &config) < 0) return false;
    if ((config & H5Z_FILTER_CONFIG_ENCODE_ENABLED) == 0) return false;
  }
  return true;
}

Series::Series(hid_t parent, std::string path, std::string_view name, Element element,
               const void* fill, std::size_t chunk_samples, int deflate_level)
    : path_(std::move(path)), element_size_(element_size(element)), chunk_samples_(chunk_samples) {
  if (element == Element::utf8_string) string_type_ = vlen_utf8_string();
  memory_type_ = memory_type(element, string_type_.get());

  const hsize_t initial = 0;
  const hsize_t unlimited = H5S_UNLIMITED;
  Dataspace space(H5Screate_simple(1, &initial, &unlimited), "dataspace create", path_);

  PropertyList create(H5Pcreate(H5P_DATASET_CREATE), "dataset property list", path_);
  const hsize_t chunk = chunk_samples;
  check(H5Pset_chunk(create.get(), 1, &chunk), "set chunk", path_);
  if (deflate_level > 0) {
    check(H5Pset_shuffle(create.get()), "set shuffle", path_);
    check(H5Pset_deflate(create.get(), static_cast<unsigned>(deflate_level)), "set deflate",
          path_);
  }
  if (element != Element::utf8_string) {
    check(H5Pset_fill_value(create.get(), memory_type_, fill), "set fill value", path_);
  }
  // Without modification times, the same run writes the same bytes.
  check(H5Pset_obj_track_times(create.get(), 0), "disable time tracking", path_);

  PropertyList link(H5Pcreate(H5P_LINK_CREATE), "link property list", path_);
  check(H5Pset_create_intermediate_group(link.get(), 1), "intermediate groups", path_);
  check(H5Pset_char_encoding(link.get(), H5T_CSET_UTF8), "link name encoding", path_);

  const std::string dataset_name(name);
  dataset_ = Dataset(H5Dcreate2(parent, dataset_name.c_str(), file_type(element, string_type_.get()),
                                space.get(), link.get(), create.get(), H5P_DEFAULT),
                     "dataset create", path_);
}

void Series::append(const void* data, std::size_t n) {
  if (n == 0) return;
  const hsize_t start = size_;
  const hsize_t count = n;
  const hsize_t new_size = size_ + n;
  check(H5Dset_extent(dataset_.get(), &new_size), "set extent", path_);
  Dataspace file_space(H5Dget_space(dataset_.get()), "get dataspace", path_);
  check(H5Sselect_hyperslab(file_space.get(), H5S_SELECT_SET, &start, nullptr, &count, nullptr),
        "select hyperslab", path_);
  Dataspace memory_space(H5Screate_simple(1, &count, nullptr), "memory dataspace", path_);
  check(H5Dwrite(dataset_.get(), memory_type_, memory_space.get(), file_space.get(), H5P_DEFAULT,
                 data),
        "write", path_);
  size_ = new_size;
}

// The chunk's bytes go to the file as they are in memory: the file types are little-endian.
static_assert(std::endian::native == std::endian::little);

void Series::append_chunk(const void* chunk, std::size_t n, ChunkCodec* codec) {
  if (n == 0) return;
  if (n > chunk_samples_ || size_ % chunk_samples_ != 0 || string_type_.valid())
    fail("direct chunk write (not one aligned numeric chunk)", path_);
  const hsize_t new_size = size_ + n;
  check(H5Dset_extent(dataset_.get(), &new_size), "set extent", path_);
  const hsize_t offset = size_;
  const std::size_t raw_bytes = chunk_samples_ * element_size_;
  const std::span<const unsigned char> bytes =
      codec ? codec->encode(chunk, chunk_samples_, element_size_)
            : std::span<const unsigned char>(static_cast<const unsigned char*>(chunk), raw_bytes);
  // filter mask 0: every filter of the dataset's pipeline was applied
  check(H5Dwrite_chunk(dataset_.get(), H5P_DEFAULT, 0, &offset, bytes.size(), bytes.data()),
        "write chunk", path_);
  size_ = new_size;
}

}  // namespace b747::app::h5
