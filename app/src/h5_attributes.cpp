#include "h5_attributes.h"

#include <string>
#include <vector>

namespace b747::app::h5 {
namespace {

struct Target {
  hid_t object;
  std::string_view object_path;
  std::string key;
  std::string where() const { return std::string(object_path) + " attribute " + key; }
};

void write(const Target& t, hid_t file_type, hid_t memory_type, const Dataspace& space,
           const void* data) {
  // Overwrite: an attribute cannot be resized in place.
  if (check(H5Aexists(t.object, t.key.c_str()), "attribute exists", t.where()) > 0) {
    check(H5Adelete(t.object, t.key.c_str()), "attribute delete", t.where());
  }
  Attribute attribute(H5Acreate2(t.object, t.key.c_str(), file_type, space.get(), H5P_DEFAULT,
                                 H5P_DEFAULT),
                      "attribute create", t.where());
  check(H5Awrite(attribute.get(), memory_type, data), "attribute write", t.where());
}

Dataspace scalar(const Target& t) {
  return Dataspace(H5Screate(H5S_SCALAR), "scalar dataspace", t.where());
}

}  // namespace

void write_attribute(hid_t object, std::string_view object_path, std::string_view key,
                     const AttributeValue& value) {
  const Target t{object, object_path, std::string(key)};
  struct Writer {
    const Target& t;
    void operator()(const std::string& s) const {
      const Datatype type = vlen_utf8_string();
      const char* text = s.c_str();
      write(t, type.get(), type.get(), scalar(t), &text);
    }
    void operator()(std::int64_t i) const {
      write(t, H5T_STD_I64LE, H5T_NATIVE_INT64, scalar(t), &i);
    }
    void operator()(std::uint64_t u) const {
      write(t, H5T_STD_U64LE, H5T_NATIVE_UINT64, scalar(t), &u);
    }
    void operator()(double d) const { write(t, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, scalar(t), &d); }
    void operator()(const AttributeValue::Strings& strings) const {
      const Datatype type = vlen_utf8_string();
      std::vector<const char*> texts;
      texts.reserve(strings.size());
      for (const std::string& s : strings) texts.push_back(s.c_str());
      const hsize_t n = strings.size();
      const Dataspace space(H5Screate_simple(1, &n, nullptr), "string array dataspace",
                            t.where());
      write(t, type.get(), type.get(), space, texts.data());
    }
  };
  std::visit(Writer{t}, value.value);
}

}  // namespace b747::app::h5
