#pragma once
// The time series of a DEM run (notes/io-formats.md, "DEM runs"): io::TimeSeriesWriter's
// standard columns, so every reader of model runs reads it, then the DEM's own:
//   t, mean_gdot, wall_velocity, sigma_min, sigma_max, gdot_min, gdot_max, steps, rhs_evals,
//   jac_evals | sigma_imposed, mean_sigma, strain, sigma_xy, sigma_xy_contact, pressure,
//   coordination, sliding_fraction, wall_displacement
// with mean_gdot = the sample's γ̇ (imposed rate, V_wall/H, or the controller's rate),
// sigma_min = sigma_max = mean_sigma = sigma_xy = the measured σ_xy (a DEM run has no σ field
// to take extrema of), sigma_imposed = σ₀(t) (nan under rate control), steps = DEM steps of the
// run, gdot_min/max, rhs_evals, jac_evals = nan. One row per sample, flushed as written.
#include <filesystem>
#include <string>
#include <vector>

#include "rheochaos/dem/samples.hpp"
#include "rheochaos/io/time_series_writer.hpp"

namespace rheochaos::recording {

// All columns, in order (the standard ones, then dem_extra_columns()).
[[nodiscard]] const std::vector<std::string>& dem_time_series_columns();
[[nodiscard]] const std::vector<std::string>& dem_extra_columns();

class DemTimeSeriesWriter {
 public:
  // Creates (truncates) the file with the metadata lines and the header row.
  DemTimeSeriesWriter(const std::filesystem::path& path, const io::Metadata& metadata);

  // Reopens a DEM time series to continue a run (io::TimeSeriesWriter::resume: rows with
  // t <= t_keep kept, a torn last line dropped, atomic rewrite). Throws std::runtime_error
  // naming the file if it is missing or lacks a DEM column.
  [[nodiscard]] static DemTimeSeriesWriter resume(const std::filesystem::path& path, double t_keep);

  void write(const dem::Sample& sample);
  [[nodiscard]] std::size_t rows() const { return series_.rows(); }

 private:
  explicit DemTimeSeriesWriter(io::TimeSeriesWriter series) : series_(std::move(series)) {}
  io::TimeSeriesWriter series_;
};

}  // namespace rheochaos::recording
