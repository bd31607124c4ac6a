#include "h5_file.h"

namespace b747::app::h5 {

File create_reproducible_file(const std::string& path) {
  // Errors become exceptions with context; HDF5's own stack printout would only be noise.
  check(H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr), "disable error printing", path);
  // Root attributes are kept in creation order, so readers list them as written (`status` last).
  PropertyList create(H5Pcreate(H5P_FILE_CREATE), "file property list", path);
  check(H5Pset_attr_creation_order(create.get(), H5P_CRT_ORDER_TRACKED | H5P_CRT_ORDER_INDEXED),
        "attribute creation order", path);
  // Without modification times, the same content writes the same bytes.
  check(H5Pset_obj_track_times(create.get(), 0), "disable time tracking", path);
  return File(H5Fcreate(path.c_str(), H5F_ACC_TRUNC, create.get(), H5P_DEFAULT), "file create", path);
}

PropertyList untimed_creation(hid_t class_id, const std::string& path) {
  PropertyList list(H5Pcreate(class_id), "property list", path);
  check(H5Pset_obj_track_times(list.get(), 0), "disable time tracking", path);
  return list;
}

}  // namespace b747::app::h5
