#include "h5_handle.h"

namespace b747::app::h5 {

void fail(std::string_view what, std::string_view object_path) {
  throw LogError("HDF5 " + std::string(what) + " failed for " + std::string(object_path));
}

Datatype vlen_utf8_string() {
  Datatype type(H5Tcopy(H5T_C_S1), "string type copy", "(vlen string type)");
  check(H5Tset_size(type.get(), H5T_VARIABLE), "string type size", "(vlen string type)");
  check(H5Tset_cset(type.get(), H5T_CSET_UTF8), "string type charset", "(vlen string type)");
  return type;
}

}  // namespace b747::app::h5
