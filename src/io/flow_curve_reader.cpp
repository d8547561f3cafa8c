#include "rheochaos/io/flow_curve_reader.hpp"

#include <charconv>
#include <fstream>
#include <initializer_list>
#include <stdexcept>
#include <string_view>

#include "rheochaos/io/numeric_table.hpp"

namespace rheochaos::io {
namespace {

std::string trim(std::string_view text) {
  const auto first = text.find_first_not_of(" \t\r");
  if (first == std::string_view::npos) return {};
  const auto last = text.find_last_not_of(" \t\r");
  return std::string(text.substr(first, last - first + 1));
}

Metadata read_metadata(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot read flow-curve file '" + path.string() + "'");
  Metadata metadata;
  for (std::string line; std::getline(in, line);) {
    const std::string text = trim(line);
    if (text.empty()) continue;
    if (text.front() != '#') break;  // metadata precede the table
    const auto colon = text.find(':');
    if (colon == std::string::npos) continue;
    metadata.emplace_back(trim(std::string_view(text).substr(1, colon - 1)), trim(std::string_view(text).substr(colon + 1)));
  }
  return metadata;
}

const std::vector<double>* find_column(const NumericTable& table, std::initializer_list<std::string_view> names,
                                       std::string* found) {
  for (const auto name : names) {
    for (std::size_t j = 0; j < table.names.size(); ++j) {
      if (table.names[j] == name) {
        if (found) *found = table.names[j];
        return &table.columns[j];
      }
    }
  }
  return nullptr;
}

std::string listed(const std::vector<std::string>& names) {
  std::string text;
  for (const auto& n : names) text += (text.empty() ? "" : ", ") + n;
  return text.empty() ? "none" : text;
}

}  // namespace

FlowCurveTable read_flow_curve(const std::filesystem::path& path) {
  FlowCurveTable result;
  result.metadata = read_metadata(path);
  const NumericTable table = read_numeric_table(path);
  if (table.names.empty()) {
    throw std::runtime_error("flow-curve file '" + path.string() +
                             "' has no header row of column names (expected e.g. sigma, gdot[, sigma_err, gdot_err])");
  }
  const auto* rate = find_column(table, {"rate", "gdot", "gamma_dot", "mean_gdot", "strain_rate"}, &result.rate_column);
  const auto* sigma = find_column(table, {"sigma_xy", "sigma", "mean_sigma", "stress"}, &result.sigma_column);
  if (rate == nullptr || sigma == nullptr) {
    throw std::runtime_error("flow-curve file '" + path.string() + "' has no " + (sigma == nullptr ? "stress" : "strain-rate") +
                             " column (looked for " +
                             (sigma == nullptr ? "sigma_xy, sigma, mean_sigma, stress" : "rate, gdot, gamma_dot, mean_gdot, strain_rate") +
                             "; it has " + listed(table.names) + ")");
  }
  result.rate = *rate;
  result.sigma = *sigma;
  if (const auto* e = find_column(table, {"rate_err", "gdot_err", "gamma_dot_err", "strain_rate_err"}, nullptr)) result.rate_err = *e;
  if (const auto* e = find_column(table, {"sigma_err", "sigma_xy_err", "stress_err"}, nullptr)) result.sigma_err = *e;
  if (const auto* e = find_column(table, {"jammed"}, nullptr)) result.jammed = *e;
  for (const auto& [key, value] : result.metadata) {
    if (key == "control") result.control = value;
    if (key == "phi") {
      double phi = 0.0;
      const auto end = value.data() + value.size();
      const auto parsed = std::from_chars(value.data(), end, phi);
      if (parsed.ec != std::errc() || parsed.ptr != end) {
        throw std::runtime_error("flow-curve file '" + path.string() + "': metadata 'phi: " + value + "' is not a number");
      }
      result.phi = phi;
    }
  }
  return result;
}

}  // namespace rheochaos::io
