#pragma once
// The files of `rheochaos fit`: flow-curve data and step responses (CSV files or LAMMPS logs)
// read into the fit's types,
// and the residual table written (formats: notes/io-formats.md). Joins fit/ and io/.
#include <cstddef>
#include <filesystem>
#include <optional>
#include <vector>

#include "rheochaos/fit/flow_curve_data.hpp"
#include "rheochaos/fit/flow_curve_fit.hpp"
#include "rheochaos/fit/gamma_fit.hpp"
#include "rheochaos/fit/gamma_statistics_fit.hpp"
#include "rheochaos/recording/lammps_fit_input.hpp"

namespace rheochaos::recording {

struct FlowCurveReading {
  std::optional<double> phi;     // overrides the file's "# phi:" line
  bool ignore_errors = false;    // unit weights (errors from the scatter)
  bool drop_unestimated = false; // drop points whose error is NaN (too few samples for blocks)
  std::optional<double> jammed_below{};  // points with rate ≤ this are jammed (constraints g ≤ 0)
  DataFormat format = DataFormat::automatic;  // CSV table or LAMMPS log (by content)
  LammpsAveraging lammps{};                   // a LAMMPS log's transient and blocks
};

// A flow-curve file (the DEM's flowcurve.csv or a CSV with sigma, gdot[, sigma_err, gdot_err]
// [, jammed]); a point is jammed if its `jammed` column is non-zero or its rate ≤ jammed_below.
// `dropped` (may be null) receives how many points drop_unestimated removed. Throws
// std::invalid_argument naming the file for an unreadable or mismatched file.
[[nodiscard]] fit::FlowCurveData read_flow_curve_data(const std::filesystem::path& path, const FlowCurveReading& how,
                                                      std::size_t* dropped = nullptr);

// One input of `fit flowcurve`: a CSV file's flow curve, or the one point of a LAMMPS log of a
// rate-controlled run (lammps_point: read_lammps_flow_point, its rate with error 0 like the
// DEM's rate scans, φ from `how.phi` or the log's title). `how` applies to both (a NaN σ error
// with drop_unestimated leaves a LAMMPS input without its point). Throws
// std::invalid_argument naming the file.
struct FlowCurveInput {
  fit::FlowCurveData data;
  bool lammps_point = false;
  std::size_t dropped = 0;  // points drop_unestimated removed
};
[[nodiscard]] FlowCurveInput read_flow_curve_input(const std::filesystem::path& path, const FlowCurveReading& how);
// The data sets of the fit, in the order of their first input: every CSV input (or array) is
// its own set; the LAMMPS points with one φ form one set (the logs of one packing, one rate
// each; its source names them). Throws std::invalid_argument naming the log for a LAMMPS
// point whose φ is not known (give --phi).
[[nodiscard]] std::vector<fit::FlowCurveData> assemble_flow_curves(std::vector<FlowCurveInput> inputs);

// The mean strain rate after a stress step at t_step from a time series (model or DEM
// time_series.csv): the rows after t_step, with t measured from the step, and their errors
// if the file has a column mean_gdot_err (e.g. the standard error of a mean over repeated
// runs; otherwise unit weights). Throws std::invalid_argument naming the file if it cannot be
// read. A LAMMPS log (`format`; by content with automatic) is read by lammps_step_response.
[[nodiscard]] fit::StepResponseData read_step_response(const std::filesystem::path& path, double t_step,
                                                       DataFormat format = DataFormat::automatic);

// The mean strain rate of a stress-controlled run (model or DEM time_series.csv) after t_start,
// for the statistics fit: times as in the file. Throws std::invalid_argument naming the file if
// it cannot be read. A LAMMPS log is read by lammps_rate_series.
[[nodiscard]] fit::RateSeriesData read_rate_series(const std::filesystem::path& path, double t_start,
                                                   DataFormat format = DataFormat::automatic);

// residuals.csv: set, phi, sigma, gdot, gdot_fit, residual, jammed — one row per point of every
// set; a jammed point has its fitted g(σ) as gdot_fit, residual nan and jammed 1.
void write_residuals(const std::filesystem::path& path, const std::vector<fit::FlowCurveData>& data,
                     const fit::FlowCurveFit& fit);

}  // namespace rheochaos::recording
