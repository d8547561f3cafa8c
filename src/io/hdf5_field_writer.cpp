#include "rheochaos/io/hdf5_field_writer.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

#include "hdf5_series.hpp"

namespace rheochaos::io {
namespace {

constexpr const char* format_name = "rheochaos-fields";
constexpr std::int64_t format_version = 2;

hsize_t chunk_rows(std::size_t points) {
  // About 64 KiB per chunk, at least one row, at most 64 rows.
  const std::size_t rows = (std::size_t{1} << 16) / (8 * std::max<std::size_t>(points, 1));
  return static_cast<hsize_t>(std::clamp<std::size_t>(rows, 1, 64));
}

// The datasets a field file holds: its `quantities`, or the model's three (format version 1).
std::vector<std::string> stored_quantities(hid_t file, const std::string& context) {
  const auto attributes = h5::read_attributes(file, context);
  const auto format = find_attribute(attributes, "format");
  if (format && to_text(*format) != format_name) throw std::runtime_error(context + " is not a field file (format)");
  if (const auto names = find_attribute(attributes, "quantities")) return h5::split_names(to_text(*names));
  return {"sigma", "w", "gdot"};
}

}  // namespace

const std::vector<FieldQuantity>& model_field_quantities() {
  static const std::vector<FieldQuantity> quantities{{"sigma", "shear stress sigma(t, y)", {}},
                                                     {"w", "microstructure variable w(t, y)", {}},
                                                     {"gdot", "local strain rate gdot(t, y)", {}}};
  return quantities;
}

struct Hdf5FieldWriter::Impl {
  std::filesystem::path path;
  std::string context;
  h5::Handle file;
  h5::Series series;
  std::size_t points = 0;
};

Hdf5FieldWriter::Hdf5FieldWriter(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}

Hdf5FieldWriter::Hdf5FieldWriter(const std::filesystem::path& path, std::span<const double> y,
                                 const Attributes& attributes, const std::vector<FieldQuantity>& quantities)
    : impl_(std::make_unique<Impl>()) {
  if (y.empty()) throw std::invalid_argument("field file '" + path.string() + "': empty grid");
  h5::silence_errors();
  auto& s = *impl_;
  s.path = path;
  s.context = "field file '" + path.string() + "'";
  s.points = y.size();
  std::vector<h5::Series::Quantity> series_quantities;
  std::vector<std::string> names;
  for (const auto& q : quantities) {
    series_quantities.push_back({q.name, q.description});
    names.push_back(q.name);
  }
  h5::Series::validate(names, {"y"}, s.context);
  s.file = h5::file(H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT), s.context);
  h5::write_attribute(s.file.get(), "format", std::string(format_name), s.context);
  h5::write_attribute(s.file.get(), "format_version", format_version, s.context);
  h5::write_attribute(s.file.get(), "quantities", h5::join_names(names), s.context);
  for (const auto& attribute : provenance_attributes()) {
    h5::write_attribute(s.file.get(), attribute.name, attribute.value, s.context);
  }
  for (const auto& attribute : attributes) h5::write_attribute(s.file.get(), attribute.name, attribute.value, s.context);
  h5::write_vector(s.file.get(), "y", std::vector<double>(y.begin(), y.end()), s.context);
  {
    auto y_set = h5::dataset(H5Dopen2(s.file.get(), "y", H5P_DEFAULT), s.context);
    h5::write_attribute(y_set.get(), "description", std::string("grid points y in [0, L]"), s.context);
  }
  s.series = h5::Series::create(s.file.get(), series_quantities, {static_cast<hsize_t>(s.points)},
                                chunk_rows(s.points), "t, y", {"y"}, s.context);
  h5::check(H5Fflush(s.file.get(), H5F_SCOPE_GLOBAL), "H5Fflush", s.context);
}

Hdf5FieldWriter Hdf5FieldWriter::reopen(const std::filesystem::path& path, double t_keep, std::size_t points,
                                        const std::vector<FieldQuantity>& quantities) {
  h5::silence_errors();
  auto impl = std::make_unique<Impl>();
  auto& s = *impl;
  s.path = path;
  s.context = "field file '" + path.string() + "'";
  if (!std::filesystem::exists(path)) throw std::runtime_error(s.context + " does not exist");
  s.file = h5::file(H5Fopen(path.c_str(), H5F_ACC_RDWR, H5P_DEFAULT), s.context);
  const auto stored = stored_quantities(s.file.get(), s.context);
  std::vector<std::string> names;
  for (const auto& q : quantities) {
    auto candidates = q.former_names;
    candidates.insert(candidates.begin(), q.name);
    const auto found = std::find_first_of(candidates.begin(), candidates.end(), stored.begin(), stored.end());
    if (found == candidates.end()) throw std::runtime_error(s.context + " has no dataset '" + q.name + "'");
    names.push_back(*found);
  }
  const auto y = h5::read_vector(s.file.get(), "y", s.context);
  if (y.size() != points) {
    throw std::runtime_error(s.context + " has " + std::to_string(y.size()) + " grid points, the run has " +
                             std::to_string(points));
  }
  s.points = points;
  s.series = h5::Series::reopen(s.file.get(), names, {static_cast<hsize_t>(points)}, t_keep, s.context);
  return Hdf5FieldWriter(std::move(impl));
}

Hdf5FieldWriter::Hdf5FieldWriter(Hdf5FieldWriter&&) noexcept = default;
Hdf5FieldWriter& Hdf5FieldWriter::operator=(Hdf5FieldWriter&&) noexcept = default;
Hdf5FieldWriter::~Hdf5FieldWriter() = default;

void Hdf5FieldWriter::append(double t, const std::vector<std::span<const double>>& rows) {
  if (!impl_ || !impl_->file) throw std::logic_error("append to a closed field file");
  impl_->series.append(impl_->file.get(), t, rows);
}

void Hdf5FieldWriter::append(double t, std::span<const double> sigma, std::span<const double> w,
                             std::span<const double> gdot) {
  append(t, std::vector<std::span<const double>>{sigma, w, gdot});
}

void Hdf5FieldWriter::set_attribute(const Attribute& attribute) {
  if (!impl_ || !impl_->file) throw std::logic_error("attribute on a closed field file");
  h5::write_attribute(impl_->file.get(), attribute.name, attribute.value, impl_->context);
  h5::check(H5Fflush(impl_->file.get(), H5F_SCOPE_GLOBAL), "H5Fflush", impl_->context);
}

std::size_t Hdf5FieldWriter::rows() const { return impl_ ? impl_->series.rows() : 0; }
std::size_t Hdf5FieldWriter::points() const { return impl_ ? impl_->points : 0; }
const std::vector<std::string>& Hdf5FieldWriter::quantities() const { return impl_->series.names(); }
const std::filesystem::path& Hdf5FieldWriter::path() const { return impl_->path; }

void Hdf5FieldWriter::close() {
  if (!impl_ || !impl_->file) return;
  impl_->series.close();
  impl_->file.close(impl_->context);
}

const std::vector<double>* FieldFile::quantity(const std::string& name,
                                               const std::vector<std::string>& former_names) const {
  auto candidates = former_names;
  candidates.insert(candidates.begin(), name);
  for (const auto& candidate : candidates) {
    if (std::find(quantities.begin(), quantities.end(), candidate) == quantities.end()) continue;
    if (candidate == "sigma") return &sigma;
    if (candidate == "w") return &w;
    if (candidate == "gdot") return &gdot;
    for (const auto& [n, values] : other) {
      if (n == candidate) return &values;
    }
  }
  return nullptr;
}

FieldFile read_field_file(const std::filesystem::path& path) {
  h5::silence_errors();
  const std::string context = "field file '" + path.string() + "'";
  if (!std::filesystem::exists(path)) throw std::runtime_error(context + " does not exist");
  auto file = h5::file(H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), context);
  FieldFile result;
  result.quantities = stored_quantities(file.get(), context);
  result.attributes = h5::read_attributes(file.get(), context);
  result.y = h5::read_vector(file.get(), "y", context);
  result.t = h5::read_vector(file.get(), "t", context);
  const std::vector<hsize_t> shape{static_cast<hsize_t>(result.y.size())};
  for (const auto& name : result.quantities) {
    auto values = h5::read_rows(file.get(), name, result.t.size(), shape, context);
    if (name == "sigma") {
      result.sigma = std::move(values);
    } else if (name == "w") {
      result.w = std::move(values);
    } else if (name == "gdot") {
      result.gdot = std::move(values);
    } else {
      result.other.emplace_back(name, std::move(values));
    }
  }
  return result;
}

}  // namespace rheochaos::io
