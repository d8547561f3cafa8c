#include "hdf5_handles.hpp"

#include <mutex>
#include <stdexcept>

namespace rheochaos::io::h5 {

void silence_errors() {
  static std::once_flag once;
  std::call_once(once, [] { H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr); });
}

herr_t check(herr_t code, const std::string& what, const std::string& context) {
  if (code < 0) throw std::runtime_error(context + ": HDF5 " + what + " failed");
  return code;
}

hid_t check_id(hid_t id, const std::string& what, const std::string& context) {
  if (id < 0) throw std::runtime_error(context + ": HDF5 " + what + " failed");
  return id;
}

void Handle::close(const std::string& context) {
  if (id_ < 0) return;
  const hid_t id = std::exchange(id_, H5I_INVALID_HID);
  check(closer_(id), "close", context);
}

Handle file(hid_t id, const std::string& context) { return {check_id(id, "H5Fopen/H5Fcreate", context), H5Fclose}; }
Handle dataset(hid_t id, const std::string& context) { return {check_id(id, "H5Dopen/H5Dcreate", context), H5Dclose}; }
Handle dataspace(hid_t id, const std::string& context) { return {check_id(id, "dataspace", context), H5Sclose}; }
Handle datatype(hid_t id, const std::string& context) { return {check_id(id, "datatype", context), H5Tclose}; }
Handle plist(hid_t id, const std::string& context) { return {check_id(id, "property list", context), H5Pclose}; }
Handle attribute(hid_t id, const std::string& context) { return {check_id(id, "attribute", context), H5Aclose}; }
Handle group(hid_t id, const std::string& context) { return {check_id(id, "group", context), H5Gclose}; }

namespace {

Handle utf8_string_type(const std::string& context) {
  auto type = datatype(H5Tcopy(H5T_C_S1), context);
  check(H5Tset_size(type.get(), H5T_VARIABLE), "H5Tset_size", context);
  check(H5Tset_cset(type.get(), H5T_CSET_UTF8), "H5Tset_cset", context);
  return type;
}

herr_t collect_name(hid_t, const char* name, const H5A_info_t*, void* data) noexcept {
  try {
    static_cast<std::vector<std::string>*>(data)->emplace_back(name);
    return 0;
  } catch (...) {
    return -1;  // no exception crosses the C boundary
  }
}

}  // namespace

void write_attribute(hid_t object, const std::string& name, const AttributeValue& value,
                     const std::string& context) {
  const std::string where = context + " attribute '" + name + "'";
  if (H5Aexists(object, name.c_str()) > 0) check(H5Adelete(object, name.c_str()), "H5Adelete", where);
  auto space = dataspace(H5Screate(H5S_SCALAR), where);
  if (const auto* text = std::get_if<std::string>(&value)) {
    auto type = utf8_string_type(where);
    auto attr = attribute(H5Acreate2(object, name.c_str(), type.get(), space.get(), H5P_DEFAULT, H5P_DEFAULT), where);
    const char* pointer = text->c_str();
    check(H5Awrite(attr.get(), type.get(), &pointer), "H5Awrite", where);
  } else if (const auto* number = std::get_if<double>(&value)) {
    auto attr = attribute(H5Acreate2(object, name.c_str(), H5T_IEEE_F64LE, space.get(), H5P_DEFAULT, H5P_DEFAULT), where);
    check(H5Awrite(attr.get(), H5T_NATIVE_DOUBLE, number), "H5Awrite", where);
  } else {
    const auto integer = std::get<std::int64_t>(value);
    auto attr = attribute(H5Acreate2(object, name.c_str(), H5T_STD_I64LE, space.get(), H5P_DEFAULT, H5P_DEFAULT), where);
    check(H5Awrite(attr.get(), H5T_NATIVE_INT64, &integer), "H5Awrite", where);
  }
}

Attributes read_attributes(hid_t object, const std::string& context) {
  std::vector<std::string> names;
  hsize_t index = 0;
  check(H5Aiterate2(object, H5_INDEX_NAME, H5_ITER_INC, &index, collect_name, &names), "H5Aiterate2", context);
  Attributes result;
  for (const auto& name : names) {
    const std::string where = context + " attribute '" + name + "'";
    auto attr = attribute(H5Aopen(object, name.c_str(), H5P_DEFAULT), where);
    auto type = datatype(H5Aget_type(attr.get()), where);
    auto space = dataspace(H5Aget_space(attr.get()), where);
    if (H5Sget_simple_extent_npoints(space.get()) != 1) continue;  // only scalars are ours
    switch (H5Tget_class(type.get())) {
      case H5T_STRING: {
        if (H5Tis_variable_str(type.get()) > 0) {
          auto memtype = utf8_string_type(where);
          char* pointer = nullptr;
          check(H5Aread(attr.get(), memtype.get(), &pointer), "H5Aread", where);
          std::string text = pointer ? pointer : "";
          H5free_memory(pointer);
          result.push_back({name, text});
        } else {
          const std::size_t size = H5Tget_size(type.get());
          std::string text(size, '\0');
          check(H5Aread(attr.get(), type.get(), text.data()), "H5Aread", where);
          text.resize(text.find('\0') == std::string::npos ? size : text.find('\0'));
          result.push_back({name, text});
        }
        break;
      }
      case H5T_FLOAT: {
        double number = 0;
        check(H5Aread(attr.get(), H5T_NATIVE_DOUBLE, &number), "H5Aread", where);
        result.push_back({name, number});
        break;
      }
      case H5T_INTEGER: {
        std::int64_t integer = 0;
        check(H5Aread(attr.get(), H5T_NATIVE_INT64, &integer), "H5Aread", where);
        result.push_back({name, integer});
        break;
      }
      default:
        break;
    }
  }
  return result;
}

void write_vector(hid_t location, const std::string& name, const std::vector<double>& values,
                  const std::string& context) {
  const std::string where = context + " dataset '" + name + "'";
  const hsize_t size = values.size();
  auto space = dataspace(H5Screate_simple(1, &size, nullptr), where);
  auto set = dataset(H5Dcreate2(location, name.c_str(), H5T_IEEE_F64LE, space.get(), H5P_DEFAULT,
                                H5P_DEFAULT, H5P_DEFAULT), where);
  if (!values.empty()) {
    check(H5Dwrite(set.get(), H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data()), "H5Dwrite", where);
  }
}

std::vector<double> read_vector(hid_t location, const std::string& name, const std::string& context) {
  const std::string where = context + " dataset '" + name + "'";
  if (H5Lexists(location, name.c_str(), H5P_DEFAULT) <= 0) throw std::runtime_error(where + " is missing");
  auto set = dataset(H5Dopen2(location, name.c_str(), H5P_DEFAULT), where);
  const auto dims = extent(set.get(), where);
  if (dims.size() != 1) throw std::runtime_error(where + " is not one-dimensional");
  std::vector<double> values(dims[0]);
  if (!values.empty()) {
    check(H5Dread(set.get(), H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data()), "H5Dread", where);
  }
  return values;
}

std::vector<hsize_t> extent(hid_t set, const std::string& context) {
  auto space = dataspace(H5Dget_space(set), context);
  const int rank = H5Sget_simple_extent_ndims(space.get());
  if (rank < 0 || rank > 3) throw std::runtime_error(context + ": unexpected dataset rank");
  std::vector<hsize_t> dims(static_cast<std::size_t>(rank));
  if (rank > 0) check(H5Sget_simple_extent_dims(space.get(), dims.data(), nullptr), "H5Sget_simple_extent_dims", context);
  return dims;
}

}  // namespace rheochaos::io::h5
