#include "rheochaos/io/series_file.hpp"

#include <optional>
#include <stdexcept>

#include "rheochaos/io/numeric_table.hpp"

namespace rheochaos::io {
namespace {

std::optional<std::size_t> named(const NumericTable& table, const std::string& name) {
  for (std::size_t j = 0; j < table.names.size(); ++j) {
    if (table.names[j] == name) return j;
  }
  return std::nullopt;
}

std::size_t pick_column(const NumericTable& table, const std::string& wanted) {
  if (wanted.empty()) return named(table, "mean_gdot").value_or(1);
  if (const auto j = named(table, wanted)) return *j;
  if (wanted.size() <= 6 && wanted.find_first_not_of("0123456789") == std::string::npos) {
    const auto position = std::stoul(wanted);
    if (position >= 1 && position <= table.columns.size()) return position - 1;
  }
  std::string list;
  for (const auto& n : table.names) list += (list.empty() ? "" : ", ") + n;
  throw std::invalid_argument("--column '" + wanted + "' is not a column of the table (" +
                              (list.empty() ? std::to_string(table.columns.size()) + " unnamed columns" : list) + ")");
}

}  // namespace

SeriesColumn read_series_column(const std::filesystem::path& path, const std::string& column, double t_min) {
  NumericTable table;
  try {
    table = read_numeric_table(path);
  } catch (const std::runtime_error& e) {
    throw std::invalid_argument(e.what());  // an unreadable or malformed input is bad input
  }
  if (table.columns.size() < 2) throw std::invalid_argument("'" + path.string() + "' has one column; need t and a value");
  const std::size_t value_column = pick_column(table, column);
  const std::size_t time_column = named(table, "t").value_or(0);
  SeriesColumn out;
  out.name = table.names.empty() ? "column " + std::to_string(value_column + 1) : table.names[value_column];
  for (std::size_t i = 0; i < table.columns[0].size(); ++i) {
    if (table.columns[time_column][i] < t_min) continue;
    out.t.push_back(table.columns[time_column][i]);
    out.values.push_back(table.columns[value_column][i]);
  }
  return out;
}

}  // namespace rheochaos::io
