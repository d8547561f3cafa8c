#pragma once
// Reads measured flow curves: the DEM's flowcurve.csv (recording/flow_curve_file.hpp) and plain
// CSV/whitespace tables with named columns. Columns are found by name, old and new spellings
// alike (first match wins):
//   strain rate   rate, gdot, gamma_dot, mean_gdot, strain_rate
//   its error     rate_err, gdot_err, gamma_dot_err, strain_rate_err
//   stress        sigma_xy, sigma, mean_sigma, stress
//   its error     sigma_err, sigma_xy_err, stress_err
//   jammed flag   jammed (non-zero: the point is at rest, a constraint of the fit)
// Metadata lines "# key: value" before the header are kept; "# phi: …" gives φ and
// "# control: rate|stress" which quantity was imposed.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "rheochaos/io/csv_writer.hpp"

namespace rheochaos::io {

struct FlowCurveTable {
  std::optional<double> phi;            // from the metadata, if present
  std::string control;                  // "rate", "stress" or "" (not stated)
  std::vector<double> rate, sigma;      // one entry per row
  std::vector<double> rate_err, sigma_err;  // empty where the file has no such column
  std::vector<double> jammed;               // empty where the file has no such column
  std::string rate_column, sigma_column;    // the names that were found
  Metadata metadata;                    // every "# key: value" line, in order
};

// Throws std::runtime_error naming the file (and line) if it cannot be read, has no header of
// names, or lacks a stress or a rate column (the message lists the columns it has).
[[nodiscard]] FlowCurveTable read_flow_curve(const std::filesystem::path& path);

}  // namespace rheochaos::io
