#pragma once
// Typed name/value pairs recorded in output files (HDF5 attributes, checkpoint metadata), and
// the versions of the libraries that produced a file.
#include <cstdint>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "rheochaos/io/csv_writer.hpp"

namespace rheochaos::io {

using AttributeValue = std::variant<std::string, double, std::int64_t>;

struct Attribute {
  std::string name;
  AttributeValue value;
  friend bool operator==(const Attribute&, const Attribute&) = default;
};
using Attributes = std::vector<Attribute>;

// The value of the attribute `name`, or nullopt.
[[nodiscard]] std::optional<AttributeValue> find_attribute(const Attributes& attributes,
                                                           const std::string& name);
// Text of a value as written to CSV headers and error messages ("0.7975", "42", "cvode").
[[nodiscard]] std::string to_text(const AttributeValue& value);

// Versions of the C libraries linked into rheochaos, as (name, version) pairs:
// hdf5_version (H5get_libversion), sundials_version (SUNDIALS_VERSION), fftw_version.
[[nodiscard]] Metadata library_versions();

// provenance() and library_versions() together, as attributes.
[[nodiscard]] Attributes provenance_attributes();

}  // namespace rheochaos::io
