#include "hdf5_series.hpp"

#include <algorithm>
#include <functional>
#include <numeric>
#include <set>
#include <stdexcept>

#include "rheochaos/base/validation.hpp"

namespace rheochaos::io::h5 {
namespace {

std::vector<hsize_t> with_rows(hsize_t rows, const std::vector<hsize_t>& shape) {
  std::vector<hsize_t> dims{rows};
  dims.insert(dims.end(), shape.begin(), shape.end());
  return dims;
}

Handle create_extendible(hid_t file, const std::string& name, const std::vector<hsize_t>& shape, hsize_t chunk_rows,
                         const std::string& context) {
  const std::string where = context + " dataset '" + name + "'";
  const auto dims = with_rows(0, shape);
  auto max_dims = dims;
  max_dims[0] = H5S_UNLIMITED;
  const auto chunk = with_rows(chunk_rows, shape);
  const int rank = static_cast<int>(dims.size());
  auto space = dataspace(H5Screate_simple(rank, dims.data(), max_dims.data()), where);
  auto properties = plist(H5Pcreate(H5P_DATASET_CREATE), where);
  check(H5Pset_chunk(properties.get(), rank, chunk.data()), "H5Pset_chunk", where);
  return dataset(H5Dcreate2(file, name.c_str(), H5T_IEEE_F64LE, space.get(), H5P_DEFAULT, properties.get(),
                            H5P_DEFAULT), where);
}

bool valid_name(const std::string& n) {
  return !n.empty() && std::all_of(n.begin(), n.end(), [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_';
  });
}

}  // namespace

std::string join_names(const std::vector<std::string>& names) {
  std::string out;
  for (const auto& n : names) out += (out.empty() ? "" : ",") + n;
  return out;
}

std::vector<std::string> split_names(const std::string& text) {
  std::vector<std::string> out;
  std::size_t start = 0;
  while (start <= text.size()) {
    const auto end = text.find(',', start);
    out.push_back(text.substr(start, end == std::string::npos ? std::string::npos : end - start));
    if (end == std::string::npos) break;
    start = end + 1;
  }
  return out;
}

void Series::validate(const std::vector<std::string>& names, const std::vector<std::string>& reserved,
                      const std::string& context) {
  if (names.empty()) throw std::invalid_argument(context + ": no quantities");
  std::set<std::string> seen(reserved.begin(), reserved.end());
  seen.insert("t");
  for (const auto& name : names) {
    if (!valid_name(name)) throw std::invalid_argument(context + ": bad quantity name '" + name + "'");
    if (!seen.insert(name).second) throw std::invalid_argument(context + ": quantity '" + name + "' given twice");
  }
}

Series Series::create(hid_t file, const std::vector<Quantity>& quantities, const std::vector<hsize_t>& shape,
                      hsize_t chunk_rows, const std::string& dimensions, const std::vector<std::string>& reserved,
                      const std::string& context) {
  std::vector<std::string> names;
  for (const auto& q : quantities) names.push_back(q.name);
  validate(names, reserved, context);
  Series s;
  s.context_ = context;
  s.shape_ = shape;
  s.t_ = create_extendible(file, "t", {}, 256, context);
  write_attribute(s.t_.get(), "description", std::string("output times t"), context);
  for (const auto& q : quantities) {
    s.names_.push_back(q.name);
    s.sets_.push_back(create_extendible(file, q.name, shape, chunk_rows, context));
    if (!q.description.empty()) write_attribute(s.sets_.back().get(), "description", q.description, context);
    write_attribute(s.sets_.back().get(), "dimensions", dimensions, context);
  }
  return s;
}

Series Series::reopen(hid_t file, const std::vector<std::string>& names, const std::vector<hsize_t>& shape,
                      double t_keep, const std::string& context) {
  Series s;
  s.context_ = context;
  s.shape_ = shape;
  s.names_ = names;
  const auto times = read_vector(file, "t", context);
  s.t_ = dataset(H5Dopen2(file, "t", H5P_DEFAULT), context);
  std::size_t complete = times.size();
  for (const auto& name : names) {
    const std::string where = context + " dataset '" + name + "'";
    if (H5Lexists(file, name.c_str(), H5P_DEFAULT) <= 0) throw std::runtime_error(where + " is missing");
    s.sets_.push_back(dataset(H5Dopen2(file, name.c_str(), H5P_DEFAULT), where));
    const auto dims = extent(s.sets_.back().get(), where);
    if (dims.size() != shape.size() + 1 || !std::equal(shape.begin(), shape.end(), dims.begin() + 1)) {
      throw std::runtime_error(where + " is malformed");
    }
    complete = std::min<std::size_t>(complete, dims[0]);
  }
  std::size_t keep = 0;
  while (keep < complete && times[keep] <= t_keep) ++keep;
  s.set_rows(s.t_.get(), keep, true);
  for (auto& set : s.sets_) s.set_rows(set.get(), keep, false);
  check(H5Fflush(file, H5F_SCOPE_GLOBAL), "H5Fflush", context);
  s.rows_ = keep;
  s.last_t_ = keep > 0 ? times[keep - 1] : 0.0;
  return s;
}

std::size_t Series::row_size() const {
  return std::accumulate(shape_.begin(), shape_.end(), std::size_t{1}, std::multiplies<>());
}

void Series::set_rows(hid_t set, std::size_t rows, bool is_time) const {
  const auto dims = with_rows(rows, is_time ? std::vector<hsize_t>{} : shape_);
  check(H5Dset_extent(set, dims.data()), "H5Dset_extent", context_);
}

void Series::write_row(hid_t set, std::size_t row, const double* data, bool is_time) const {
  const std::string where = context_ + " append";
  set_rows(set, row + 1, is_time);
  auto file_space = dataspace(H5Dget_space(set), where);
  auto start = with_rows(row, is_time ? std::vector<hsize_t>{} : shape_);
  std::fill(start.begin() + 1, start.end(), 0);
  const auto block = with_rows(1, is_time ? std::vector<hsize_t>{} : shape_);
  check(H5Sselect_hyperslab(file_space.get(), H5S_SELECT_SET, start.data(), nullptr, block.data(), nullptr),
        "H5Sselect_hyperslab", where);
  auto memory_space = dataspace(H5Screate_simple(static_cast<int>(block.size()), block.data(), nullptr), where);
  check(H5Dwrite(set, H5T_NATIVE_DOUBLE, memory_space.get(), file_space.get(), H5P_DEFAULT, data), "H5Dwrite", where);
}

void Series::append(hid_t file, double t, const std::vector<std::span<const double>>& rows) {
  if (rows.size() != names_.size()) {
    throw std::invalid_argument(context_ + ": " + std::to_string(rows.size()) + " rows for " +
                                std::to_string(names_.size()) + " quantities");
  }
  for (std::size_t q = 0; q < rows.size(); ++q) {
    if (rows[q].size() != row_size()) {
      throw std::invalid_argument(context_ + ": " + names_[q] + " has " + std::to_string(rows[q].size()) +
                                  " values, the file " + std::to_string(row_size()) + " per row");
    }
  }
  if (rows_ > 0 && !(t >= last_t_)) {
    throw std::invalid_argument(context_ + ": output time t = " + base::format_value(t) +
                                " precedes the last row's t = " + base::format_value(last_t_));
  }
  for (std::size_t q = 0; q < rows.size(); ++q) write_row(sets_[q].get(), rows_, rows[q].data(), false);
  write_row(t_.get(), rows_, &t, true);  // last: len(/t) counts complete rows
  check(H5Fflush(file, H5F_SCOPE_GLOBAL), "H5Fflush", context_);
  ++rows_;
  last_t_ = t;
}

void Series::close() {
  for (auto& set : sets_) set.close(context_);
  t_.close(context_);
}

std::vector<double> read_rows(hid_t file, const std::string& name, std::size_t rows, const std::vector<hsize_t>& shape,
                              const std::string& context) {
  const std::string where = context + " dataset '" + name + "'";
  if (H5Lexists(file, name.c_str(), H5P_DEFAULT) <= 0) throw std::runtime_error(where + " is missing");
  auto set = dataset(H5Dopen2(file, name.c_str(), H5P_DEFAULT), where);
  const auto dims = extent(set.get(), where);
  if (dims.size() != shape.size() + 1 || dims[0] < rows || !std::equal(shape.begin(), shape.end(), dims.begin() + 1)) {
    throw std::runtime_error(where + " does not match /t and the grid");
  }
  const auto count = with_rows(rows, shape);
  std::vector<double> values(std::accumulate(count.begin(), count.end(), std::size_t{1}, std::multiplies<>()));
  if (values.empty()) return values;
  auto file_space = dataspace(H5Dget_space(set.get()), where);
  const std::vector<hsize_t> start(count.size(), 0);
  check(H5Sselect_hyperslab(file_space.get(), H5S_SELECT_SET, start.data(), nullptr, count.data(), nullptr),
        "H5Sselect_hyperslab", where);
  auto memory_space = dataspace(H5Screate_simple(static_cast<int>(count.size()), count.data(), nullptr), where);
  check(H5Dread(set.get(), H5T_NATIVE_DOUBLE, memory_space.get(), file_space.get(), H5P_DEFAULT, values.data()),
        "H5Dread", where);
  return values;
}

}  // namespace rheochaos::io::h5
