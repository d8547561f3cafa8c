#include "rheochaos/io/profile_file.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <stdexcept>
#include <string>

#include "rheochaos/base/validation.hpp"
#include "rheochaos/io/hdf5_field_writer.hpp"
#include "rheochaos/io/numeric_table.hpp"

namespace rheochaos::io {
namespace {

using base::format_value;

bool is_hdf5(const std::filesystem::path& file) {
  std::ifstream probe(file, std::ios::binary);
  char magic[8] = {};
  probe.read(magic, 8);
  return probe.gcount() == 8 && std::string(magic, 8) == "\x89HDF\r\n\x1a\n";
}

struct Columns {
  std::vector<double> y, sigma, w;
};

Columns read_columns(const std::filesystem::path& file) {
  Columns c;
  if (!std::filesystem::is_regular_file(file)) throw std::runtime_error("not a readable file");
  if (is_hdf5(file)) {
    const auto fields = read_field_file(file);
    if (fields.rows() == 0) throw std::runtime_error("field file has no rows");
    const auto n = static_cast<long>(fields.points()), last = static_cast<long>(fields.rows()) - 1;
    c.y = fields.y;
    c.sigma.assign(fields.sigma.begin() + last * n, fields.sigma.begin() + (last + 1) * n);
    c.w.assign(fields.w.begin() + last * n, fields.w.begin() + (last + 1) * n);
    return c;
  }
  const auto table = read_numeric_table(file);
  const auto column = [&](const std::string& name) -> const std::vector<double>* {
    for (std::size_t j = 0; j < table.names.size(); ++j) {
      if (table.names[j] == name) return &table.columns[j];
    }
    return nullptr;
  };
  if (column("sigma") && column("w")) {
    c.sigma = *column("sigma");
    c.w = *column("w");
    if (column("y")) c.y = *column("y");
  } else if (table.names.empty() && (table.columns.size() == 2 || table.columns.size() == 3)) {
    const std::size_t k = table.columns.size() - 2;
    if (k == 1) c.y = table.columns[0];
    c.sigma = table.columns[k];
    c.w = table.columns[k + 1];
  } else {
    throw std::runtime_error("needs columns sigma, w (optionally y), or 2-3 unnamed columns [y,] sigma, w");
  }
  return c;
}

}  // namespace

Profile read_profile(const std::filesystem::path& file, std::span<const double> nodes) {
  const std::string what = "initial profile '" + file.string() + "'";
  Columns c;
  try {
    c = read_columns(file);
  } catch (const std::exception& e) {
    throw std::invalid_argument(what + ": " + e.what());
  }
  for (double v : c.sigma) base::require_finite(what + " sigma", v);
  for (double v : c.w) base::require_finite(what + " w", v);
  if (c.y.empty()) {
    if (c.sigma.size() != nodes.size()) {
      throw std::invalid_argument(what + " has " + std::to_string(c.sigma.size()) + " rows, the grid " +
                                  std::to_string(nodes.size()) + " nodes (give a y column to interpolate)");
    }
    return {c.sigma, c.w};
  }
  const auto& y = c.y;
  for (std::size_t i = 1; i < y.size(); ++i) {
    if (!(y[i] > y[i - 1])) throw std::invalid_argument(what + ": y is not strictly increasing");
  }
  const double slack = 1e-9 * std::max(1.0, std::fabs(nodes.back() - nodes.front()));
  if (y.front() > nodes.front() + slack || y.back() < nodes.back() - slack) {
    throw std::invalid_argument(what + ": y covers [" + format_value(y.front()) + ", " + format_value(y.back()) +
                                "], the grid [" + format_value(nodes.front()) + ", " + format_value(nodes.back()) + "]");
  }
  Profile out{std::vector<double>(nodes.size()), std::vector<double>(nodes.size())};
  std::size_t k = 0;
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    const double x = std::clamp(nodes[i], y.front(), y.back());
    while (k + 2 < y.size() && y[k + 1] < x) ++k;
    const double f = y.size() > 1 ? (x - y[k]) / (y[k + 1] - y[k]) : 0.0;
    const std::size_t k1 = y.size() > 1 ? k + 1 : k;
    out.sigma[i] = c.sigma[k] + f * (c.sigma[k1] - c.sigma[k]);
    out.w[i] = c.w[k] + f * (c.w[k1] - c.w[k]);
  }
  return out;
}

}  // namespace rheochaos::io
