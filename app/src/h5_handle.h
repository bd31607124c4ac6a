// RAII ownership of HDF5 identifiers and the one place where HDF5 return codes become
// exceptions: every negative return throws LogError naming the object it concerned.
#pragma once

#include <hdf5.h>

#include <string>
#include <string_view>
#include <utility>

#include "app/run_log.h"

namespace b747::app::h5 {

[[noreturn]] void fail(std::string_view what, std::string_view object_path);

// Returns the (non-negative) result, or throws LogError("<what> failed for <object_path>").
template <class R>
R check(R result, std::string_view what, std::string_view object_path) {
  if (result < 0) fail(what, object_path);
  return result;
}

// Owns one identifier; Close is the matching H5?close (H5Fclose, H5Dclose, ...).
template <herr_t (*Close)(hid_t)>
class Handle {
 public:
  Handle() = default;
  Handle(hid_t id, std::string_view what, std::string_view object_path)
      : id_(check(id, what, object_path)) {}
  ~Handle() { reset(); }
  Handle(Handle&& other) noexcept : id_(std::exchange(other.id_, H5I_INVALID_HID)) {}
  Handle& operator=(Handle&& other) noexcept {
    if (this != &other) {
      reset();
      id_ = std::exchange(other.id_, H5I_INVALID_HID);
    }
    return *this;
  }
  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;

  hid_t get() const { return id_; }
  bool valid() const { return id_ >= 0; }
  // Closing from a destructor cannot throw; a failed close of an already-written object loses
  // nothing that an explicit check could recover.
  void reset() {
    if (id_ >= 0) Close(id_);
    id_ = H5I_INVALID_HID;
  }
  // The close whose failure matters (the file): reports it.
  void close(std::string_view object_path) {
    const hid_t id = std::exchange(id_, H5I_INVALID_HID);
    if (id >= 0) check(Close(id), "close", object_path);
  }

 private:
  hid_t id_ = H5I_INVALID_HID;
};

using File = Handle<H5Fclose>;
using Group = Handle<H5Gclose>;
using Dataset = Handle<H5Dclose>;
using Dataspace = Handle<H5Sclose>;
using Datatype = Handle<H5Tclose>;
using Attribute = Handle<H5Aclose>;
using PropertyList = Handle<H5Pclose>;

// A variable-length UTF-8 string type (what h5py reads as str).
Datatype vlen_utf8_string();

}  // namespace b747::app::h5
