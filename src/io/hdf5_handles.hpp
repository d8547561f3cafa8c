#pragma once
// Private to src/io: move-only owners of HDF5 C handles, one `check` for every return code,
// and the few typed read/write helpers the field file and the checkpoint share. Nothing of
// HDF5 reaches include/.
#include <hdf5.h>

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "rheochaos/io/attributes.hpp"

namespace rheochaos::io::h5 {

// Turns HDF5's automatic error printing off once per process (errors become exceptions here).
void silence_errors();

// Throws std::runtime_error "<what> failed" (with `context`, e.g. the file) if code < 0.
herr_t check(herr_t code, const std::string& what, const std::string& context);
hid_t check_id(hid_t id, const std::string& what, const std::string& context);

using Closer = herr_t (*)(hid_t);

// One HDF5 identifier and the function that releases it.
class Handle {
 public:
  Handle() = default;
  Handle(hid_t id, Closer closer) : id_(id), closer_(closer) {}
  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;
  Handle(Handle&& other) noexcept : id_(std::exchange(other.id_, H5I_INVALID_HID)), closer_(other.closer_) {}
  Handle& operator=(Handle&& other) noexcept {
    if (this != &other) {
      reset();
      id_ = std::exchange(other.id_, H5I_INVALID_HID);
      closer_ = other.closer_;
    }
    return *this;
  }
  ~Handle() { reset(); }
  [[nodiscard]] hid_t get() const { return id_; }
  [[nodiscard]] explicit operator bool() const { return id_ >= 0; }
  // Releases the identifier now; throws if HDF5 reports an error (e.g. a failed final flush).
  void close(const std::string& context);
  void reset() noexcept {
    if (id_ >= 0 && closer_) closer_(id_);
    id_ = H5I_INVALID_HID;
  }

 private:
  hid_t id_ = H5I_INVALID_HID;
  Closer closer_ = nullptr;
};

Handle file(hid_t id, const std::string& context);
Handle dataset(hid_t id, const std::string& context);
Handle dataspace(hid_t id, const std::string& context);
Handle datatype(hid_t id, const std::string& context);
Handle plist(hid_t id, const std::string& context);
Handle attribute(hid_t id, const std::string& context);
Handle group(hid_t id, const std::string& context);

// Root or group attributes.
void write_attribute(hid_t object, const std::string& name, const AttributeValue& value,
                     const std::string& context);
// All attributes of an object, in name order.
[[nodiscard]] Attributes read_attributes(hid_t object, const std::string& context);

// A fixed-size 1D double dataset.
void write_vector(hid_t location, const std::string& name, const std::vector<double>& values,
                  const std::string& context);
[[nodiscard]] std::vector<double> read_vector(hid_t location, const std::string& name,
                                              const std::string& context);
// Current extent of a dataset (rank ≤ 3).
[[nodiscard]] std::vector<hsize_t> extent(hid_t dataset, const std::string& context);

}  // namespace rheochaos::io::h5
