#include "rheochaos/io/hdf5_map_writer.hpp"

#include <stdexcept>
#include <string>

#include "hdf5_series.hpp"
#include "rheochaos/base/validation.hpp"

namespace rheochaos::io {
namespace {

constexpr const char* format_name = "rheochaos-maps";

std::vector<std::string> stored_quantities(hid_t file, const std::string& context) {
  const auto attributes = h5::read_attributes(file, context);
  const auto format = find_attribute(attributes, "format");
  if (!format || to_text(*format) != format_name) throw std::runtime_error(context + " is not a map file (format)");
  const auto names = find_attribute(attributes, "quantities");
  if (!names) throw std::runtime_error(context + " lacks the 'quantities' attribute");
  return h5::split_names(to_text(*names));
}

}  // namespace

struct Hdf5MapWriter::Impl {
  std::filesystem::path path;
  std::string context;
  h5::Handle file;
  h5::Series series;
  std::size_t nx = 0, ny = 0;
};

Hdf5MapWriter::Hdf5MapWriter(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}

Hdf5MapWriter::Hdf5MapWriter(const std::filesystem::path& path, std::span<const double> x, std::span<const double> y,
                             const std::vector<std::string>& quantities, const Attributes& attributes)
    : impl_(std::make_unique<Impl>()) {
  auto& s = *impl_;
  s.path = path;
  s.context = "map file '" + path.string() + "'";
  if (x.empty() || y.empty()) throw std::invalid_argument(s.context + ": empty grid");
  h5::Series::validate(quantities, {"x", "y"}, s.context);
  h5::silence_errors();
  s.nx = x.size();
  s.ny = y.size();
  std::vector<h5::Series::Quantity> series_quantities;
  for (const auto& name : quantities) series_quantities.push_back({name, ""});
  s.file = h5::file(H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT), s.context);
  for (const auto& attribute : provenance_attributes()) {
    h5::write_attribute(s.file.get(), attribute.name, attribute.value, s.context);
  }
  for (const auto& attribute : attributes) h5::write_attribute(s.file.get(), attribute.name, attribute.value, s.context);
  h5::write_attribute(s.file.get(), "format", std::string(format_name), s.context);
  h5::write_attribute(s.file.get(), "format_version", std::int64_t{1}, s.context);
  h5::write_attribute(s.file.get(), "quantities", h5::join_names(quantities), s.context);
  h5::write_vector(s.file.get(), "x", std::vector<double>(x.begin(), x.end()), s.context);
  h5::write_vector(s.file.get(), "y", std::vector<double>(y.begin(), y.end()), s.context);
  for (const char* axis : {"x", "y"}) {
    auto set = h5::dataset(H5Dopen2(s.file.get(), axis, H5P_DEFAULT), s.context);
    h5::write_attribute(set.get(), "description", std::string("cell centres along ") + axis, s.context);
  }
  // one map per chunk
  s.series = h5::Series::create(s.file.get(), series_quantities, {static_cast<hsize_t>(s.ny), static_cast<hsize_t>(s.nx)},
                                1, "t, y, x", {"x", "y"}, s.context);
  h5::check(H5Fflush(s.file.get(), H5F_SCOPE_GLOBAL), "H5Fflush", s.context);
}

Hdf5MapWriter Hdf5MapWriter::reopen(const std::filesystem::path& path, double t_keep, std::size_t nx, std::size_t ny,
                                    const std::vector<std::string>& quantities) {
  h5::silence_errors();
  auto impl = std::make_unique<Impl>();
  auto& s = *impl;
  s.path = path;
  s.context = "map file '" + path.string() + "'";
  if (!std::filesystem::exists(path)) throw std::runtime_error(s.context + " does not exist");
  s.file = h5::file(H5Fopen(path.c_str(), H5F_ACC_RDWR, H5P_DEFAULT), s.context);
  const auto names = stored_quantities(s.file.get(), s.context);
  if (names != quantities) {
    throw std::runtime_error(s.context + " holds quantities '" + h5::join_names(names) + "', the run writes '" +
                             h5::join_names(quantities) + "'");
  }
  const auto x = h5::read_vector(s.file.get(), "x", s.context);
  const auto y = h5::read_vector(s.file.get(), "y", s.context);
  if (x.size() != nx || y.size() != ny) {
    throw std::runtime_error(s.context + " has " + std::to_string(x.size()) + " x " + std::to_string(y.size()) +
                             " cells, the run has " + std::to_string(nx) + " x " + std::to_string(ny));
  }
  s.nx = nx;
  s.ny = ny;
  s.series = h5::Series::reopen(s.file.get(), names, {static_cast<hsize_t>(ny), static_cast<hsize_t>(nx)}, t_keep,
                                s.context);
  return Hdf5MapWriter(std::move(impl));
}

Hdf5MapWriter::Hdf5MapWriter(Hdf5MapWriter&&) noexcept = default;
Hdf5MapWriter& Hdf5MapWriter::operator=(Hdf5MapWriter&&) noexcept = default;
Hdf5MapWriter::~Hdf5MapWriter() = default;

void Hdf5MapWriter::append(double t, const std::vector<std::span<const double>>& maps) {
  if (!impl_ || !impl_->file) throw std::logic_error("append to a closed map file");
  impl_->series.append(impl_->file.get(), t, maps);
}

void Hdf5MapWriter::set_attribute(const Attribute& attribute) {
  if (!impl_ || !impl_->file) throw std::logic_error("attribute on a closed map file");
  h5::write_attribute(impl_->file.get(), attribute.name, attribute.value, impl_->context);
  h5::check(H5Fflush(impl_->file.get(), H5F_SCOPE_GLOBAL), "H5Fflush", impl_->context);
}

std::size_t Hdf5MapWriter::maps() const { return impl_ ? impl_->series.rows() : 0; }
std::size_t Hdf5MapWriter::nx() const { return impl_ ? impl_->nx : 0; }
std::size_t Hdf5MapWriter::ny() const { return impl_ ? impl_->ny : 0; }
const std::vector<std::string>& Hdf5MapWriter::quantities() const { return impl_->series.names(); }
const std::filesystem::path& Hdf5MapWriter::path() const { return impl_->path; }

void Hdf5MapWriter::close() {
  if (!impl_ || !impl_->file) return;
  impl_->series.close();
  impl_->file.close(impl_->context);
}

const std::vector<double>* MapFile::quantity(const std::string& name) const {
  for (const auto& [n, values] : quantities) {
    if (n == name) return &values;
  }
  return nullptr;
}

MapFile read_map_file(const std::filesystem::path& path) {
  h5::silence_errors();
  const std::string context = "map file '" + path.string() + "'";
  if (!std::filesystem::exists(path)) throw std::runtime_error(context + " does not exist");
  auto file = h5::file(H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), context);
  MapFile result;
  result.attributes = h5::read_attributes(file.get(), context);
  const auto names = stored_quantities(file.get(), context);
  result.x = h5::read_vector(file.get(), "x", context);
  result.y = h5::read_vector(file.get(), "y", context);
  result.t = h5::read_vector(file.get(), "t", context);
  const std::vector<hsize_t> shape{static_cast<hsize_t>(result.y.size()), static_cast<hsize_t>(result.x.size())};
  for (const auto& name : names) {
    result.quantities.emplace_back(name, h5::read_rows(file.get(), name, result.t.size(), shape, context));
  }
  return result;
}

}  // namespace rheochaos::io
